# case1.yaml: case 1 of the paper (section V-A), proximal portion locked.
# Robot paper-a (mechanisms on disks 0, 8, 16). Disk 0 is locked and the
# robot is bent by tau1; then disk 8 is locked too, which holds the
# backbone lengths of disks 0..8, and tau2 bends the distal half:
#   Z1 = {({0}, tau1), ({0, 8}, tau2)}
# The paper does not list its tensions; these are picked from its 50-450 g
# range of hanging weights (the robot's 50 g pretension is added on top).
# Base at the bottom, z up: gravity along -z.
name: case1
description: "Case 1: locks {0} then {0, 8}, tendon 1 then tendon 2"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [0]
    tension_g: [300, 0, 0]       # g of hanging weight per tendon
  - lock: [0, 8]
    tension_g: [0, 250, 0]
