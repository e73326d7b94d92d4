# unreachable.yaml: a tip position farther from the base than the robot is
# long (0.24 m). No plan reaches it: lockplan plan writes the closest one,
# marked reached: false, and exits with code 4.
name: unreachable
description: "Tip out of reach of paper-a"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]
target:
  disks:
    - {disk: 16, position: [0.25, 0.0, 0.05]}
  tolerance: 0.002
limits: {steps: 2}
search: {seed: 1}
