# s-shape-range.yaml: the S-shape of s-shape-stiff.yaml (paper-a, gravity
# on), asking for its stiffness range (objective range): the plan carries
# the stiffest and the most compliant reached sequences for the same shape
# and the ratio of their translational CMIs (cmi3, m^3/N^3). With three
# steps the distal half can be locked too; limits.full_lock: false keeps the paper's framing (section
# VI-C disregards shapes whose whole backbone is locked), so the stiffest
# plan leaves some backbone free.
name: s-shape-range
description: "S-shape on paper-a: stiffest and most compliant plans, whole lock excluded"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]
target:
  disks:
    - {disk: 4, position: [0.0127, 0.0, 0.0582]}
    - {disk: 8, position: [0.0476, 0.0, 0.1065]}
    - {disk: 12, position: [0.0834, 0.0, 0.1542]}
    - {disk: 16, position: [0.0998, 0.0, 0.2116]}
  tolerance: 0.002
stiffness: {objective: range, measure: cmi3}
limits: {mechanisms: [0, 8, 16], steps: 3, tension_max: [8.0, 8.0, 8.0], full_lock: false}
search: {seed: 1, time_limit_s: 20}
