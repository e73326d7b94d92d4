# paper-b-elastic.yaml: paper-b.yaml (the paper's second prototype, case 3)
# with elastic tendons, for displacement-driven sequences
# (docs/displacement.md): tendons.axial_stiffness E*A = 5000 N, e.g. a
# 0.3 mm braided line (ASSUMED: the paper gives no tendon data; it hung
# weights on its tendons). With inextensible tendons the displacements
# hardly determine the tendons' common tension, so displacement input
# wants this key.
robot:
  length: 0.240            # m
  disks: 16                # disk 0 is the base
  disk_mass: 1.0e-3        # kg per disk 1..16 (assumed)
  disk_radius: 6.0e-3      # m (assumed)
  youngs_modulus: 60.0e9   # Pa, Nitinol (assumed)
  poisson_ratio: 0.33      # (assumed)
  central_backbone:
    radius: 0.5e-3         # m (assumed)
    inner_radius: 0.0      # m, solid rod
  passive_backbones:
    radius: 0.25e-3        # m (assumed)
    pitch_radius: 4.25e-3  # m
    angles_deg: [60, 180, 300]
  tendons:
    pitch_radius: 4.25e-3  # m
    angles_deg: [0, 120, 240]
    end_disk: 16
    friction: 0.1          # capstan coefficient (assumed)
    pretension_g: 50       # g of hanging weight on every tendon (paper)
    axial_stiffness: 5000  # N, E*A of each tendon (assumed)
  locks:
    disks: [0, 4, 12]
    mass: 2.0e-3           # kg per mechanism (assumed)
