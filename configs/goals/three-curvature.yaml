# three-curvature.yaml: a 3D shape with three curvatures on the paper's
# second prototype (paper-b, mechanisms on disks 0, 4 and 12, as in the
# paper's case 3): disks 0-4 bend towards x, 4-12 back, 12-16 out of the
# plane towards tendon 2. It needs all three mechanisms and three steps.
name: three-curvature
description: "Three curvatures on paper-b (case-3 mechanisms)"
robot: ../robots/paper-b.yaml
gravity: [0, 0, -9.81]
target:
  disks:
    - {disk: 4, position: [0.0175, 0.0001, 0.0565]}
    - {disk: 8, position: [0.0412, 0.0005, 0.1112]}
    - {disk: 12, position: [0.0421, 0.0009, 0.1708]}
    - {disk: 16, position: [0.0249, 0.0121, 0.2266]}
  tolerance: 0.002
stiffness: {objective: none}
limits: {mechanisms: [0, 4, 12], steps: 3, tension_max: 10.0}
search: {seed: 1}
