# ideal-16-elastic.yaml: ideal-16.yaml with elastic locks (locks.model:
# elastic, an option; the paper's rigid locks are the default). The clamped
# passive rods are axial springs (E A / L per rod, rigid clamps), so a
# locked portion bends like a composite beam with the rods at the pitch
# radius, a fully locked robot has a finite compliance, and the twist of a
# locked portion is held only by the lock's torsion_rigidity (0 here: the
# rods' stretch does not resist twist at first order). See
# configs/robots/README.md, "Locks".
robot:
  length: 0.240            # m
  disks: 16
  disk_mass: 0.0           # kg
  disk_radius: 6.0e-3      # m (assumed)
  youngs_modulus: 60.0e9   # Pa (assumed)
  poisson_ratio: 0.33      # (assumed)
  central_backbone:
    radius: 0.5e-3         # m (assumed)
    inner_radius: 0.0      # m
  passive_backbones:
    radius: 0.25e-3        # m (assumed)
    pitch_radius: 4.25e-3  # m
    angles_deg: [60, 180, 300]
  tendons:
    pitch_radius: 4.25e-3  # m
    angles_deg: [0, 120, 240]
    end_disk: 16
    friction: 0.0
    pretension: 0.0        # N
  locks:
    disks: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
    mass: 0.0              # kg
    model: elastic         # rods as springs (default: rigid, the paper's)
    torsion_rigidity: 0.0  # N*m^2, the lock's own hold against twist
