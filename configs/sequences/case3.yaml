# case3.yaml: case 3 of the paper (section V-A, Fig. 4), three mechanisms.
# Robot paper-b (mechanisms on disks 0, 4, 12). Disk 0 is locked and tau1
# applied; then disk 4 is locked (portion 0..4 held) and tau2 applied;
# then disk 12 (portion 4..12 held) and tau3 applied:
#   Z3 = {({0}, tau1), ({0, 4}, tau2), ({0, 4, 12}, tau3)}
# The paper does not list its tensions; these are picked from its 50-450 g
# range of hanging weights (the robot's 50 g pretension is added on top).
# Base at the bottom, z up: gravity along -z.
name: case3
description: "Case 3: locks {0}, {0, 4}, {0, 4, 12}"
robot: ../robots/paper-b.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [0]
    tension_g: [250, 0, 0]       # g of hanging weight per tendon
  - lock: [0, 4]
    tension_g: [0, 300, 0]
  - lock: [0, 4, 12]
    tension_g: [100, 0, 250]
