# case1-tipload.yaml: case 1 (see case1.yaml) followed by a tip load, as in
# the paper's Table II: at the end of the sequence a 3 g weight hangs from
# the tip disk on a cable, i.e. a force of -0.003 kg * 9.80665 m/s^2 along
# z on disk 16. The last step keeps the locks and tensions of step 2, so
# the load is the only change.
name: case1-tipload
description: "Case 1, then a 3 g weight hung from the tip"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [0]
    tension_g: [300, 0, 0]       # g of hanging weight per tendon
  - lock: [0, 8]
    tension_g: [0, 250, 0]
  - lock: [0, 8]
    tension_g: [0, 250, 0]
    loads:
      - {disk: 16, force: [0, 0, -0.02941995]}   # N, 3 g hanging
