# fig7.yaml: the compliance study of the paper (section VI-C, Fig. 7).
# A 16-disk robot with mechanisms at 0, d and 16, d = 1..15 (each run's
# robot carries mechanisms exactly on the disks its case engages).
#   configuration 1 (proximal portion locked): {({0}, t1), ({0, d}, t2)}
#   configuration 2 (distal portion locked):   {({16}, t1), ({d, 16}, t2)}
#   C-shape: t1 = t2 = [tau, 0, 0]
#   S-shape: t1 = [tau, 0, 0], t2 = 2 [0, tau, tau] for configuration 1,
#            interchanged for configuration 2 (its reversed-order counterpart)
# with tau = pi / (2 l r_d) E (I_c + 3 I_b), the tension that bends the
# straight robot by about 90 degrees; and the unlocked robot (one lock, at 0)
# under [tau, 0, 0], drawn as a horizontal line. No gravity, no friction
# (the robot file has none). Format: README.md in this folder.
name: fig7
description: "Paper Fig. 7: CMI against the position d of the middle lock"
robot: ../robots/ideal-16.yaml
tension_unit: tau             # tensions are multiples of tau (of each run's robot)
gravity: [0, 0, 0]            # m/s^2
grid:
  d: {from: 1, to: n-1}       # the middle mechanism's disk
chart:
  cmi: cmi6_si
  title: "Fig. 7: log10 CMI6 against the middle lock disk d (ideal-16)"
cases:
  - name: "C-shape, configuration 1"
    configuration: "1"
    shape: C
    steps:
      - {lock: [0], tension: [1, 0, 0]}
      - {lock: [0, d], tension: [1, 0, 0]}
  - name: "C-shape, configuration 2"
    configuration: "2"
    shape: C
    steps:
      - {lock: [n], tension: [1, 0, 0]}
      - {lock: [d, n], tension: [1, 0, 0]}
  - name: "S-shape, configuration 1"
    configuration: "1"
    shape: S
    steps:
      - {lock: [0], tension: [1, 0, 0]}
      - {lock: [0, d], tension: [0, 2, 2]}
  - name: "S-shape, configuration 2"
    configuration: "2"
    shape: S
    steps:
      - {lock: [n], tension: [0, 2, 2]}
      - {lock: [d, n], tension: [1, 0, 0]}
  - name: "unlocked, C-shape"
    configuration: unlocked
    shape: C
    steps:
      - {lock: [0], tension: [1, 0, 0]}
