---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.81]
steps:
  - lock: [0]
    tension: [5.131884612638476, 2.03889954043363, 2.039636169112693]
  - lock: [0, 8]
    tension: [1.3682334320601353, 7.528318421196918, 7.521476114674197]
plan:
  tool: "lockplan 0.1.0"
  goal: "configs/goals/s-shape-stiff.yaml"
  reached: true
  structure: "{0} -> {0,8}"
  origin: "search"
  pair_rank: 10
  units:
    length: "m"
    force: "N"
    angle: "deg where a key ends in _deg, else rad"
    time: "s"
    cmi6: "rad^3/N^6"
    cmi3: "m^3/N^3"
  shape_error:
    within_tolerance: true
    worst_ratio: 0.8999949217063263
    worst_disk: 0.0017999898434126528
    worst_disk_pct_length: 0.7499957680886054
    terms:
      - term: "disk"
        disk: 4
        target: [0.0127, 0.0, 0.0582]
        position: [0.012533019268045825, -2.1540992691188273e-06, 0.05821383136997456]
        error: 0.00016756643990664216
        error_pct_length: 0.0698193499611009
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.0476, 0.0, 0.1065]
        position: [0.047558295333206185, -8.892606930077279e-06, 0.10644065007379834]
        error: 7.308058176108353e-05
        error_pct_length: 0.03045024240045147
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.0834, 0.0, 0.1542]
        position: [0.0838546539156301, -6.026339512138787e-06, 0.1538428918959165]
        error: 0.0005781632103202509
        error_pct_length: 0.2409013376334379
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.2116]
        position: [0.10144598000696761, 1.9463689509316355e-05, 0.21087175936817404]
        error: 0.0017999898434126528
        error_pct_length: 0.7499957680886054
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.4328020106720554
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.43280201067205476
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 8.209366097168072e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 82093.66097168073
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.3637107302911584
    log10_cmi3: -4.085690376514011
    cmi6_below_floor: false
    cmi6_floor: 0.4328020106720554
    cmi3_below_floor: false
    cmi3_floor: 8.209366097168072e-05
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 8.209366097168072e-05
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
    stiffest_value: 8.209366097168072e-05
    stiffest_below_floor: false
    compliant_rank: 4
    compliant_structure: "{16} -> {8,16}"
    compliant_value: 0.004286364532702056
    ratio: 52.21310003680662
    ratio_is_lower_bound: false
  tip: [0.10144598000696761, 1.9463689509316355e-05, 0.21087175936817404]
  solves: 1598
  time_s: 0.2514755019983568
  stopped_by: null
  search:
    seed: 1
    structures_scored: 5
    structures_refined: 8
    beam_width: 8
    exhaustive: false
    max_solves: 20000
    time_limit_s: 10.0
  alternatives:
    - rank: 1
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 10
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [5.131884612638476, 2.03889954043363, 2.039636169112693]
        - [1.3682334320601353, 7.528318421196918, 7.521476114674197]
      displacements:
        - [0.005757065671089245, -0.002767821235123563, -0.002765790938812962]
        - [0.0006050211528867144, -0.00016288309094439346, -0.00016754393821794]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999949217063263
      worst_disk: 0.0017999898434126528
      cmi6: 0.4328020106720554
      cmi3: 8.209366097168072e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 2
      structure: "{0} -> {0,8}"
      origin: "counterpart"
      pair_rank: 4
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [3.4627677001979897, 0.38435346337735027, 0.38999750831497093]
        - [1.1526867346552045, 7.530501516493166, 7.531256129291387]
      displacements:
        - [0.005759264574355855, -0.0027754352047605346, -0.00275978746362604]
        - [0.0004696410330295442, -9.676142098744012e-05, -8.534671188575871e-05]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.20805680048406452
      worst_disk: 0.00041611360096812907
      cmi6: 0.4197213747247777
      cmi3: 8.876077060607676e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["none", "min_cmi"]
      optimizer: "reach: FORCED_STOP (within tolerance)"
    - rank: 3
      structure: "{16} -> {8,16}"
      origin: "search"
      pair_rank: 9
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [0.7990993787477418, 5.343148003344587, 5.374659702743033]
        - [5.840281744903494, 2.1479404403655766, 2.1307751367330052]
      displacements:
        - [-0.007412129580149418, 0.0038622516396051576, 0.003940436302941996]
        - [0.00045451368354421096, -9.98638665641316e-05, -9.36264294097433e-05]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.5491831635738449
      worst_disk: 0.0010983663271476897
      cmi6: 0.8968836804884904
      cmi3: 0.0038787798650979856
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 4
      structure: "{16} -> {8,16}"
      origin: "search"
      pair_rank: 2
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [0.30225330262367534, 4.953826940761178, 4.9536597600082315]
        - [3.6311124301789923, 0.030226512840031874, 0.030196239700256942]
      displacements:
        - [-0.007525688723738683, 0.003964517315957955, 0.003964104350057229]
        - [0.0004710734213019818, -0.00010102981155135637, -0.00010127453698410838]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.18719285727540244
      worst_disk: 0.0003743857145508049
      cmi6: 1.040999334102745
      cmi3: 0.004286364532702056
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["none", "min_cmi"]
      optimizer: "reach: FORCED_STOP (within tolerance)"
    - rank: 5
      structure: "{0} -> {0,8,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 8, 16]
      tensions:
        - [6.4525645460243615, 4.615510159949687, 4.619369336803605]
        - [8.773214227622234e-17, 4.577433506969506, 4.618083158653646]
      displacements:
        - [0.003732818978440716, -0.0018246337332835927, -0.0018129589603240182]
        - [0.003732918382353817, -0.0018245267134748555, -0.0018128519124797071]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.04328940976711
      worst_disk: 0.016086578819534222
      cmi6: 3.232924314612351e-14
      cmi3: 3.2830124218382416e-05
      free_length: 0.0
      whole_backbone_locked: true
      found_for: ["min_cmi"]
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 6
      structure: "{0} -> {0,8,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 8, 16]
      tensions:
        - [3.052420394387723, 1.2444537800194657, 1.2494129609095634]
        - [8.0, 1.4416214788540629, 1.2484249268414105]
      displacements:
        - [0.0037012554056570224, -0.0018112752785297281, -0.0017961546249691263]
        - [0.0037014572474123875, -0.0018110599701428032, -0.0017959360293654247]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.086362700017224
      worst_disk: 0.01617272540003445
      cmi6: 1.3891964899117935e-10
      cmi3: 3.0949314995242094e-05
      free_length: 0.0
      whole_backbone_locked: true
      found_for: ["min_cmi"]
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 7
      structure: "{0} -> {0,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 16]
      tensions:
        - [3.747461853620947, 2.0370519637979303, 1.9790030054004417]
        - [7.738851789200902, 2.035842713637008, 2.518116880942978]
      displacements:
        - [0.0035782420487862066, -0.0016563941842507313, -0.0018340505359390469]
        - [0.003579219643287168, -0.0016553391146801044, -0.0018330172801105105]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.11985055030278
      worst_disk: 0.01623970110060556
      cmi6: 6.912880444155465e-07
      cmi3: 0.0005960507695673567
      free_length: 0.0
      whole_backbone_locked: true
      found_for: ["min_cmi"]
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 8
      structure: "{0}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
      tensions:
        - [1.8144214660373785, 6.328026738691357e-14, 6.134389238537274e-14]
      displacements:
        - [0.0037249966601498596, -0.0018149547219308282, -0.0018149547219308282]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.143699007278892
      worst_disk: 0.016287398014557784
      cmi6: 650.4834636857872
      cmi3: 0.05517256682662582
      free_length: 0.24
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: "reach: XTOL_REACHED"
    - rank: 9
      structure: "{0} -> {0,8}"
      origin: "counterpart"
      pair_rank: 3
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [5.840281744903494, 2.1479404403655766, 2.1307751367330052]
        - [0.7990993787477418, 5.343148003344587, 5.374659702743033]
      displacements:
        - [0.006596613526953232, -0.003130018388706274, -0.003175236470238818]
        - [0.002013616276538399, -0.000874757429988271, -0.0008778417948040462]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 18.001287796423657
      worst_disk: 0.036002575592847315
      cmi6: 1.0968937053887051
      cmi3: 0.00016121626603829957
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: ""
    - rank: 10
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 1
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.3682334320601353, 7.528318421196918, 7.521476114674197]
        - [5.131884612638476, 2.03889954043363, 2.039636169112693]
      displacements:
        - [-0.00901351175652515, 0.0048027103621873235, 0.004787364011140438]
        - [-0.0009587037711348001, 0.0006182713838300546, 0.0006121874193860677]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 19.94408389835985
      worst_disk: 0.0398881677967197
      cmi6: 1.1675515079370282
      cmi3: 0.003717428633689868
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: ""
