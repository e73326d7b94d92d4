# ideal-16.yaml: the robot of the paper's compliance study (section VI) and
# of the tests: the geometry of the prototypes (240 mm, 16 disks, tendons at
# 0/120/240 deg and passive backbones at 60/180/300 deg, 4.25 mm pitch
# radius) without disk or lock mass, friction or pretension.
#
# A locking mechanism sits on every disk 0..16, so that a sequence can
# engage {0, d, 16} for any d, as the study does.
#
# ASSUMPTIONS: as in paper-a.yaml, the rod radii, Young's modulus, Poisson's
# ratio and disk radius are plausible Nitinol values, not the paper's.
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
