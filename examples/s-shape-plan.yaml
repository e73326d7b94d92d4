---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.81]
steps:
  - lock: [0]
    tension: [6.925953366394025, 3.832743292242396, 3.8292460513222477]
  - lock: [0, 8]
    tension: [0.5224483368074873, 6.558429757017458, 6.620981302163349]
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
    worst_ratio: 0.2013348675280834
    worst_disk: 0.00040266973505616684
    worst_disk_pct_length: 0.16777905627340287
    terms:
      - term: "disk"
        disk: 4
        target: [0.0127, 0.0, 0.0582]
        position: [0.012572676085791353, 7.5218956419298725e-06, 0.05820465414878338]
        error: 0.00012763079230482252
        error_pct_length: 0.05317949679367605
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.0476, 0.0, 0.1065]
        position: [0.047492653903435995, 3.645619215607788e-05, 0.1065226758484115]
        error: 0.0001156132885754569
        error_pct_length: 0.048172203573107045
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.0834, 0.0, 0.1542]
        position: [0.08337665261831831, -3.4543498006252364e-05, 0.15422481567090127]
        error: 4.851980016630728e-05
        error_pct_length: 0.02021658340262803
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.2116]
        position: [0.1000349586071136, -0.00031569732469971187, 0.2115147206493289]
        error: 0.00040266973505616684
        error_pct_length: 0.16777905627340287
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.42794412564316753
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.42794412564316864
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 8.591716664186702e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 85917.16664186702
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.36861293077402135
    log10_cmi3: -4.0659200534798545
    cmi6_below_floor: false
    cmi6_floor: 0.42794412564316753
    cmi3_below_floor: false
    cmi3_floor: 8.591716664186702e-05
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 8.591716664186702e-05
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
    stiffest_value: 8.591716664186702e-05
    stiffest_below_floor: false
    compliant_rank: 4
    compliant_structure: "{16} -> {8,16}"
    compliant_value: 0.00428636453543383
    ratio: 49.88950058491695
    ratio_is_lower_bound: false
  tip: [0.1000349586071136, -0.00031569732469971187, 0.2115147206493289]
  solves: 1578
  time_s: 1.0198889829998734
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
        - [6.925953366394025, 3.832743292242396, 3.8292460513222477]
        - [0.5224483368074873, 6.558429757017458, 6.620981302163349]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.2013348675280834
      worst_disk: 0.00040266973505616684
      cmi6: 0.42794412564316753
      cmi3: 8.591716664186702e-05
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
        - [3.4627677190881823, 0.3843533001397841, 0.38999757778384386]
        - [1.1526865076539667, 7.530501592302601, 7.531256235862904]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.2080584731283787
      worst_disk: 0.00041611694625675737
      cmi6: 0.41972137640435464
      cmi3: 8.876078124036428e-05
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
        - [0.7993063652214626, 5.343199096805078, 5.37480336566316]
        - [5.840644229679573, 2.148331243414769, 2.1311058901724915]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.5494621141177154
      worst_disk: 0.0010989242282354308
      cmi6: 0.8968612098147182
      cmi3: 0.0038787596751200097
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
        - [0.30225330601347133, 4.953826949607562, 4.9536597459075855]
        - [3.631112427404659, 0.030226511965821386, 0.030196237629367437]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.18719285578694989
      worst_disk: 0.00037438571157389977
      cmi6: 1.040999334043831
      cmi3: 0.00428636453543383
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
        - [6.452564606955969, 4.615510218922569, 4.619369390491206]
        - [5.296376760635573e-15, 4.577435966399428, 4.618085668984962]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.043289218753024
      worst_disk: 0.01608657843750605
      cmi6: 3.2329290467343e-14
      cmi3: 3.283012401802952e-05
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
        - [3.0524204819392664, 1.244453868515002, 1.2494130508075414]
        - [8.0, 1.4416214206095124, 1.2484249320827794]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.086362733052948
      worst_disk: 0.016172725466105896
      cmi6: 1.389196446049341e-10
      cmi3: 3.094931493303628e-05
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
        - [3.7474618989024626, 2.037052019455852, 1.9790030538283454]
        - [7.738852003867788, 2.0358427977615725, 2.518116968172825]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.11985062101553
      worst_disk: 0.01623970124203106
      cmi6: 6.912880806765898e-07
      cmi3: 0.0005960507652464334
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
        - [1.8144214393329239, 0.0, 4.163336342344338e-19]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.143699458477672
      worst_disk: 0.016287398916955343
      cmi6: 650.4834538619542
      cmi3: 0.05517256598740356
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
        - [5.840644229679573, 2.148331243414769, 2.1311058901724915]
        - [0.7993063652214626, 5.343199096805078, 5.37480336566316]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 18.001770768787598
      worst_disk: 0.03600354153757519
      cmi6: 1.0969321607317788
      cmi3: 0.00016122527323919535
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
        - [0.5224483368074873, 6.558429757017458, 6.620981302163349]
        - [6.925953366394025, 3.832743292242396, 3.8292460513222477]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 21.598841072525197
      worst_disk: 0.043197682145050396
      cmi6: 1.0777500071420085
      cmi3: 0.0036014115135738424
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: ""
