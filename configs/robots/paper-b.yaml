# paper-b.yaml: the second prototype of the paper (section V-B), used for
# case 3: 240 mm long, 16 disks, three tendons at 0/120/240 deg and
# three passive backbones at 60/180/300 deg, all at 4.25 mm pitch radius,
# locking mechanisms on disks 0, 4 and 12.
#
# ASSUMPTIONS: the paper gives only the geometry above and the 50 g tendon
# pretension. Everything else here is a plausible value for a Nitinol
# prototype, not a measured one: rod radii, Young's modulus (the paper
# calibrates E against its measurements), Poisson's ratio, disk and lock
# masses, disk radius and the tendon-hole friction coefficient. The holding
# moment of the set-screw locks is unknown and left out (unlimited).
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
  locks:
    disks: [0, 4, 12]
    mass: 2.0e-3           # kg per mechanism (assumed)
