# placement-3-every-6.yaml: placement-3.yaml with its first 6 targets of 100.
# The same 680 designs and settings, so target k and every plan's seed are
# the full study's and its rows are the full study's rows for targets 0..5
# (8,160 plans, about 20 minutes on two idle cores): the whole placement
# space, with the coarse medians of 6 targets. docs/studies.md shows it.
#
# From placement-3.yaml: which placement of three locking mechanisms on the
# paper's robot (paper-a's body: 240 mm, 16 disks) gives the widest
# stiffness range? Every placement of 3 mechanisms on disks 0..16
# (C(17, 3) = 680 designs) against 100 shapes sampled from the workspace
# (S- and C-shapes in turn, each the shape of a random sequence on a random
# design, gravity on), each planned for the stiffest (min_cmi) and the most
# compliant (max_cmi) plan: 136,000 plans. The stiffness range of a design
# for a target is cmi3(max_cmi plan) / cmi3(min_cmi plan), both reached.
# The paper's prototypes, paper-a [0, 8, 16] and paper-b [0, 4, 12], are
# marked in the summary and the chart. See configs/studies/README.md; the
# docs/studies.md says what this costs and which subset was run.
name: placement-3-every-6
description: "Every placement of 3 mechanisms on paper-a's body, the first 6 of placement-3's 100 S/C shapes, min/max CMI"
robot: ../robots/paper-a.yaml
designs:
  every: 3
targets:
  sample:
    count: 6
    seed: 7
    shapes: [s, c]
    terms: [disks]            # disk positions every fourth disk (4, 8, 12, 16)
    every: 4
    gravity: [0, 0, -9.81]    # m/s^2, base at the bottom
    tension_fraction: 0.6     # tensions up to 0.6 tau_quarter
    tolerance: 0.002          # m
objectives: [min_cmi, max_cmi]
measure: cmi3
limits: {steps: 3}
search: {seed: 1, time_limit_s: 60, beam_width: 8, refine: 8, max_solves: 20000}
summary:
  quantiles: [0.1, 0.5, 0.9]
  mark: [[0, 8, 16], [0, 4, 12]]
