# case2.yaml: case 2 of the paper (section V-A), distal portion locked.
# Robot paper-a (mechanisms on disks 0, 8, 16). Disk 16 is locked and the
# robot is bent by tau1; then disk 8 is locked too, which holds the
# backbone lengths of disks 8..16, and tau2 bends the proximal half:
#   Z2 = {({16}, tau1), ({8, 16}, tau2)}
# The paper does not list its tensions; these are picked from its 50-450 g
# range of hanging weights (the robot's 50 g pretension is added on top).
# Base at the bottom, z up: gravity along -z.
name: case2
description: "Case 2: locks {16} then {8, 16}, tendon 1 then tendon 3"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [16]
    tension_g: [250, 0, 0]       # g of hanging weight per tendon
  - lock: [8, 16]
    tension_g: [0, 0, 300]
