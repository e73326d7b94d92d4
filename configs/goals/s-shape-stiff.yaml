# s-shape-stiff.yaml: an S-shape on the paper's first prototype (paper-a,
# mechanisms on disks 0, 8 and 16), as stiff as it can be made in two steps.
#
# The target is the shape of the paper's S (section VI-C): the proximal half
# bent one way, the distal half back the other way, here with gravity on.
# In two steps it is reached by proximal locking, {0} -> {0, 8}, and by its
# reversed-order counterpart (paper VI-B), {16} -> {8, 16}, with the tensions
# swapped (and corrected for gravity and friction). Both reach the shape; the
# planner picks the one with the smaller translational CMI (cmi3, m^3/N^3:
# the 6x6 CMI of the two is almost the same) and lists the other as its pair.
# With steps: 3 it may also lock the whole S ({0} -> {0,8} -> {0,8,16}).
name: s-shape-stiff
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: ../robots/paper-a.yaml            # relative to this file
gravity: [0, 0, -9.81]                   # m/s^2, base frame: base at the bottom
target:
  disks:                                 # m, base frame (every fourth disk)
    - {disk: 4, position: [0.0127, 0.0, 0.0582]}
    - {disk: 8, position: [0.0476, 0.0, 0.1065]}
    - {disk: 12, position: [0.0834, 0.0, 0.1542]}
    - {disk: 16, position: [0.0998, 0.0, 0.2116]}
  tolerance: 0.002                       # m, on the worst listed disk
stiffness: {objective: min_cmi, measure: cmi3}
limits: {mechanisms: [0, 8, 16], steps: 2, tension_max: [8.0, 8.0, 8.0]}   # N, applied
search: {seed: 1, time_limit_s: 10}
