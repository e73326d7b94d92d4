---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.81]
steps:
  - lock: [0]
    tension: [4.234749038836925, 1.1602069452761543, 1.1795213543460377]
  - lock: [0, 8]
    tension: [1.2273751279721676, 7.348086873643123, 7.262514082347736]
plan:
  tool: "lockplan 0.1.0"
  goal: "configs/goals/s-shape-stiff.yaml"
  reached: true
  structure: "{0} -> {0,8}"
  origin: "search"
  pair_rank: 6
  units:
    length: "m"
    force: "N"
    angle: "deg where a key ends in _deg, else rad"
    time: "s"
    cmi6: "rad^3/N^6"
    cmi3: "m^3/N^3"
  shape_error:
    within_tolerance: true
    worst_ratio: 0.8999920807184564
    worst_disk: 0.0017999841614369128
    worst_disk_pct_length: 0.7499934005987137
    terms:
      - term: "disk"
        disk: 4
        target: [0.0127, 0.0, 0.0582]
        position: [0.012519955190638907, -6.520482464270873e-05, 0.058218004681969374]
        error: 0.00019233296937180806
        error_pct_length: 0.08013873723825336
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.0476, 0.0, 0.1065]
        position: [0.04747680400919756, -0.0002521898879513063, 0.1064984061269312]
        error: 0.0002806769177649782
        error_pct_length: 0.11694871573540759
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.0834, 0.0, 0.1542]
        position: [0.08374435437508228, -0.00035651770287481997, 0.15392969164829864]
        error: 0.0005645807409936589
        error_pct_length: 0.23524197541402453
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.2116]
        position: [0.10145773974657343, -0.00018909957305693288, 0.21092466062936915]
        error: 0.0017999841614369128
        error_pct_length: 0.7499934005987137
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.4348199627223909
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.43481996272238654
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 8.142993672282365e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 81429.93672282365
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.3616905255306356
    log10_cmi3: -4.08921590268646
    cmi6_below_floor: false
    cmi6_floor: 0.4348199627223909
    cmi3_below_floor: false
    cmi3_floor: 8.142993672282365e-05
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 8.142993672282365e-05
    below_floor: false
    unit: "m^3/N^3"
    cmi_min: null
    cmi_max: null
    within_bounds: true
  whole_backbone_locked: false
  range:
    measure: "cmi3"
    unit: "m^3/N^3"
    stiffest_rank: 1
    stiffest_structure: "{0} -> {0,8}"
    stiffest_value: 8.142993672282365e-05
    stiffest_below_floor: false
    compliant_rank: 6
    compliant_structure: "{16} -> {8,16}"
    compliant_value: 0.004275783125839062
    ratio: 52.50873693287076
    ratio_is_lower_bound: false
  tip: [0.10145773974657343, -0.00018909957305693288, 0.21092466062936915]
  solves: 2084
  time_s: 0.40222378300040873
  stopped_by: null
  search:
    seed: 1
    structures_scored: 5
    structures_refined: 7
    beam_width: 8
    exhaustive: false
    max_solves: 20000
    time_limit_s: 10.0
  alternatives:
    - rank: 1
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 6
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [4.234749038836925, 1.1602069452761543, 1.1795213543460377]
        - [1.2273751279721676, 7.348086873643123, 7.262514082347736]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999920807184564
      worst_disk: 0.0017999841614369128
      cmi6: 0.4348199627223909
      cmi3: 8.142993672282365e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 2
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 11
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [5.115397175418525, 2.0384762275021138, 2.0180416644295196]
        - [1.427097991042042, 7.516016661237733, 7.622770606138262]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999763059575974
      worst_disk: 0.0017999526119151948
      cmi6: 0.43249169342787036
      cmi3: 8.147609971136165e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 3
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 5
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [4.234749038836925, 1.1602069452761543, 1.1795213543460377]
        - [0.8226352346487549, 7.120869723560864, 6.979977907663141]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.1260082122682693
      worst_disk: 0.0002520164245365386
      cmi6: 0.4222698117533557
      cmi3: 8.770325150087365e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "none"
      optimizer: "reach: FORCED_STOP (within tolerance)"
    - rank: 4
      structure: "{16} -> {8,16}"
      origin: "search"
      pair_rank: 10
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [0.7997755995654408, 5.343706281405525, 5.375290813150637]
        - [5.840855899564224, 2.148549115017956, 2.1312832927379586]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.5496913590570561
      worst_disk: 0.0010993827181141123
      cmi6: 0.8968483203995237
      cmi3: 0.0038787030118778627
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 5
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 3
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.5804126766940136, 6.235294438021328, 6.263376846439926]
        - [3.7253655688707923, 0.1268105085529833, 0.1189948824086704]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.21928632282155563
      worst_disk: 0.00043857264564311127
      cmi6: 1.030661134620856
      cmi3: 0.004238249427299179
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "none"
      optimizer: "reach: FORCED_STOP (within tolerance)"
    - rank: 6
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 1
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.997593538955383, 6.705194737534638, 6.651901252069913]
        - [3.7269714396976594, 0.10221006786926932, 0.11543379011245317]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.22101633522588846
      worst_disk: 0.0004420326704517769
      cmi6: 1.0399751886082924
      cmi3: 0.004275783125839062
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 7
      structure: "{0} -> {0,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 16]
      tensions:
        - [1.8120869650710107, 0.07577131231285393, 0.0757525239111412]
        - [8.0, 0.07383239056410669, 0.0738323905773341]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 7.78072499491752
      worst_disk: 0.01556144998983504
      cmi6: 2.2336503273370046e-16
      cmi3: 0.0005887275285246679
      free_length: 0.0
      whole_backbone_locked: true
      found_for: "min_cmi"
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 8
      structure: "{0} -> {0,8,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 8, 16]
      tensions:
        - [1.8044551894178065, 0.006900601919148683, 0.00689983503043799]
        - [7.999999999999999, 0.006796698250826885, 0.006796700158832421]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.08289578193368
      worst_disk: 0.016165791563867358
      cmi6: 1.1935130388882252e-19
      cmi3: 3.0699526395531987e-05
      free_length: 0.0
      whole_backbone_locked: true
      found_for: "min_cmi"
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 9
      structure: "{0}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
      tensions:
        - [1.814421465721414, 0.0, 0.0]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.143699012616054
      worst_disk: 0.01628739802523211
      cmi6: 650.4834653100481
      cmi3: 0.05517256685102689
      free_length: 0.24
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: XTOL_REACHED"
    - rank: 10
      structure: "{0} -> {0,8}"
      origin: "counterpart"
      pair_rank: 4
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [5.840855899564224, 2.148549115017956, 2.1312832927379586]
        - [0.7997755995654408, 5.343706281405525, 5.375290813150637]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 18.002143150921835
      worst_disk: 0.03600428630184367
      cmi6: 1.0969515917746087
      cmi3: 0.0001612317875033707
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: ""
    - rank: 11
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 2
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.427097991042042, 7.516016661237733, 7.622770606138262]
        - [5.115397175418525, 2.0384762275021138, 2.0180416644295196]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 19.98302286708233
      worst_disk: 0.03996604573416466
      cmi6: 1.1645889145169717
      cmi3: 0.0037112518106632297
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: ""
