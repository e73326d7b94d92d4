# placement-3-small.yaml: the subset of placement-3.yaml that docs/studies.md
# shows (the full study is 136,000 plans, about 12 CPU-hours: docs/studies.md
# and docs/performance.md). Every placement of 3 mechanisms on the even disks
# 0, 2, .., 16 (C(9, 3) = 84 designs, the paper's prototypes [0, 8, 16] and
# [0, 4, 12] among them) against 6 shapes sampled from the workspace (S and C
# in turn, drawn on these designs), with min_cmi and max_cmi: 1,008 plans,
# the same settings as placement-3.yaml otherwise.
name: placement-3-small
description: "Every placement of 3 mechanisms on even disks of paper-a's body, 6 S/C shapes, min/max CMI"
robot: ../robots/paper-a.yaml
designs:
  placements: [
    [0, 2, 4], [0, 2, 6], [0, 2, 8], [0, 2, 10], [0, 2, 12], [0, 2, 14], [0, 2, 16], [0, 4, 6],
    [0, 4, 8], [0, 4, 10], [0, 4, 12], [0, 4, 14], [0, 4, 16], [0, 6, 8], [0, 6, 10], [0, 6, 12],
    [0, 6, 14], [0, 6, 16], [0, 8, 10], [0, 8, 12], [0, 8, 14], [0, 8, 16], [0, 10, 12],
    [0, 10, 14], [0, 10, 16], [0, 12, 14], [0, 12, 16], [0, 14, 16], [2, 4, 6], [2, 4, 8],
    [2, 4, 10], [2, 4, 12], [2, 4, 14], [2, 4, 16], [2, 6, 8], [2, 6, 10], [2, 6, 12],
    [2, 6, 14], [2, 6, 16], [2, 8, 10], [2, 8, 12], [2, 8, 14], [2, 8, 16], [2, 10, 12],
    [2, 10, 14], [2, 10, 16], [2, 12, 14], [2, 12, 16], [2, 14, 16], [4, 6, 8], [4, 6, 10],
    [4, 6, 12], [4, 6, 14], [4, 6, 16], [4, 8, 10], [4, 8, 12], [4, 8, 14], [4, 8, 16],
    [4, 10, 12], [4, 10, 14], [4, 10, 16], [4, 12, 14], [4, 12, 16], [4, 14, 16], [6, 8, 10],
    [6, 8, 12], [6, 8, 14], [6, 8, 16], [6, 10, 12], [6, 10, 14], [6, 10, 16], [6, 12, 14],
    [6, 12, 16], [6, 14, 16], [8, 10, 12], [8, 10, 14], [8, 10, 16], [8, 12, 14], [8, 12, 16],
    [8, 14, 16], [10, 12, 14], [10, 12, 16], [10, 14, 16], [12, 14, 16]
  ]
targets:
  sample: {count: 6, seed: 7, shapes: [s, c], terms: [disks], every: 4,
           gravity: [0, 0, -9.81], tension_fraction: 0.6, tolerance: 0.002}
objectives: [min_cmi, max_cmi]
measure: cmi3
limits: {steps: 3}
search: {seed: 1, time_limit_s: 60, beam_width: 8, refine: 8, max_solves: 20000}
summary:
  quantiles: [0.1, 0.5, 0.9]
  mark: [[0, 8, 16], [0, 4, 12]]
