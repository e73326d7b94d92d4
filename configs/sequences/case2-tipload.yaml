# case2-tipload.yaml: case 2 (see case2.yaml) followed by a tip load, as in
# the paper's Table II: at the end of the sequence a 4 g weight hangs from
# the tip disk on a cable, i.e. a force of -0.004 kg * 9.80665 m/s^2 along
# z on disk 16. The last step keeps the locks and tensions of step 2, so
# the load is the only change.
name: case2-tipload
description: "Case 2, then a 4 g weight hung from the tip"
robot: ../robots/paper-a.yaml
gravity: [0, 0, -9.81]           # m/s^2, base frame
steps:
  - lock: [16]
    tension_g: [250, 0, 0]       # g of hanging weight per tendon
  - lock: [8, 16]
    tension_g: [0, 0, 300]
  - lock: [8, 16]
    tension_g: [0, 0, 300]
    loads:
      - {disk: 16, force: [0, 0, -0.0392266], moment: [0, 0, 0]}   # N, N*m; 4 g hanging
