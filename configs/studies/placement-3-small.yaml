# placement-3-small.yaml: a small subset of placement-3.yaml that runs in
# about a minute on two cores: 8 placements of 3 mechanisms (the paper's two
# prototypes among them) against 10 sampled S- and C-shapes, with min_cmi and
# max_cmi (160 plans).
name: placement-3-small
robot: ../robots/paper-a.yaml
designs:
  placements:
    - [0, 8, 16]     # paper-a
    - [0, 4, 12]     # paper-b
    - [0, 4, 8]
    - [0, 8, 12]
    - [4, 8, 16]
    - [0, 12, 16]
    - [2, 9, 16]
    - [0, 6, 11]
targets:
  sample: {count: 10, seed: 7, shapes: [s, c], terms: [disks], every: 4,
           gravity: [0, 0, -9.81], tension_fraction: 0.6, tolerance: 0.002}
objectives: [min_cmi, max_cmi]
measure: cmi3
limits: {steps: 3}
search: {seed: 1, time_limit_s: 60, max_solves: 20000}
summary:
  quantiles: [0.1, 0.5, 0.9]
  mark: [[0, 8, 16], [0, 4, 12]]
