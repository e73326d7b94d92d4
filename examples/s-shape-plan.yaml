---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.8100000000000005]
steps:
  - lock: [0]
    tension: [4.6006909767573818, 1.5852806697099908, 1.5847811846139506]
  - lock: [0, 8]
    tension: [1.8359700545741053, 7.9998134358297044, 8.0]
plan:
  tool: "lockplan 0.1.0"
  goal: "configs/goals/s-shape-stiff.yaml"
  reached: true
  structure: "{0} -> {0,8}"
  origin: "search"
  pair_rank: 2
  units:
    length: "m"
    force: "N"
    angle: "deg where a key ends in _deg, else rad"
    time: "s"
    cmi6: "rad^3/N^6"
    cmi3: "m^3/N^3"
  shape_error:
    within_tolerance: true
    worst_ratio: 0.89999580590878892
    worst_disk: 0.0017999916118175779
    worst_disk_pct_length: 0.74999650492399084
    terms:
      - term: "disk"
        disk: 4
        target: [0.012699999999999999, 0.0, 0.058200000000000002]
        position: [0.01248602734276744, 1.896500444912946e-06, 0.058228091307788749]
        error: 0.00021581708998682703
        error_pct_length: 0.08992378749451127
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.047600000000000003, 0.0, 0.1065]
        position: [0.047374794088142873, 7.0173267061747037e-06, 0.10655798840446505]
        error: 0.00023265768988345417
        error_pct_length: 0.096940704118105916
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.083400000000000002, 0.0, 0.1542]
        position: [0.08361577976938328, 1.3678636620187273e-05, 0.15401331208875307]
        error: 0.00028565782009360363
        error_pct_length: 0.11902409170566819
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.21160000000000001]
        position: [0.10148554593527338, 2.0277994280571073e-05, 0.21096873657982981]
        error: 0.0017999916118175779
        error_pct_length: 0.74999650492399084
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.42423080110235856
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.42423080110235967
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 7.9168343081089036e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 79168.343081089042
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.37239780290297314
    log10_cmi3: -4.1014484443399404
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 7.9168343081089036e-05
    unit: "m^3/N^3"
    cmi_min: null
    cmi_max: null
    within_bounds: true
  tip: [0.10148554593527338, 2.0277994280571073e-05, 0.21096873657982981]
  solves: 719
  time_s: 1.5217735029998494
  stopped_by: null
  search:
    seed: 1
    structures_scored: 5
    structures_refined: 4
    beam_width: 8
    max_solves: 20000
    time_limit_s: 10.0
  alternatives:
    - rank: 1
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 2
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [4.6006909767573818, 1.5852806697099908, 1.5847811846139506]
        - [1.8359700545741053, 7.9998134358297044, 8.0]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.89999580590878892
      worst_disk: 0.0017999916118175779
      cmi6: 0.42423080110235856
      cmi3: 7.9168343081089036e-05
      free_length: 0.12
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 2
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 1
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [2.5780390251043004, 7.2290392814832618, 7.2614688041645294]
        - [3.683404709534527, 0.13401841081658789, 0.1219244667618181]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.84563877490302675
      worst_disk: 0.0016912775498060535
      cmi6: 1.0504029673682806
      cmi3: 0.0041698900515453009
      free_length: 0.12
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 3
      structure: "{0} -> {0,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 16]
      tensions:
        - [1.8006699286734336, 0.070645640372263022, 0.070662648445816059]
        - [7.9999999999999689, 0.070608729927807951, 0.070608735169558554]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 7.7520744778072093
      worst_disk: 0.015504148955614418
      cmi6: 1.8367553801831097e-16
      cmi3: 0.00058255765937684993
      free_length: 0.0
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 4
      structure: "{0} -> {0,8,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 8, 16]
      tensions:
        - [1.7998910788162734, 0.0068972005929565806, 0.0068956153640152553]
        - [7.9999999999999973, 0.0067236306390284582, 0.0067236334313160303]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.0594863485080115
      worst_disk: 0.016118972697016024
      cmi6: 4.6113630541184772e-20
      cmi3: 3.0504845560093265e-05
      free_length: 0.0
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 5
      structure: "{0}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
      tensions:
        - [1.8099836514534908, 1.7061870397606667e-16, 1.3526777354472275e-16]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.1324083887196501
      worst_disk: 0.016264816777439302
      cmi6: 649.37380052087553
      cmi3: 0.054245216089252139
      free_length: 0.23999999999999999
      optimizer: "reach: MAXEVAL_REACHED"
