# c-shape.yaml: a C-shape on paper-a given by bends, not positions: 30 deg in
# each half of the robot, both towards tendon 1 (plane 0), i.e. an even 60 deg
# arc. Under gravity one tendon alone bends the base more than the tip, so an
# even arc needs a locked portion; the planner looks for the most compliant
# plan that holds the shape (max_cmi on the 6x6 CMI).
name: c-shape
description: "Even 60 deg C-shape on paper-a, maximum CMI"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]
target:
  portions:                              # bend of disk `to` seen from disk `from`
    - {from: 0, to: 8, bend_deg: 30, plane_deg: 0}
    - {from: 8, to: 16, bend_deg: 30, plane_deg: 0}
  tip_direction: [0.866, 0.0, 0.5]       # 60 deg from z towards x
  tolerance_deg: 2.0                     # on bends and directions
stiffness: {objective: max_cmi, measure: cmi6}
limits: {steps: 3}                       # all mechanisms; tension_max: 2 tau_quarter
search: {seed: 1}
