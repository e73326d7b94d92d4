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
  time_s: 0.17708436699922459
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
      displacements:
        - [0.005731719904227994, -0.0027505167321084656, -0.002760106906829235]
        - [0.0005159850548782097, -0.00014358363569993982, -9.478136804774717e-05]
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
      displacements:
        - [0.005759264671087366, -0.0027754355719603607, -0.002759787185737883]
        - [0.0004696409012261149, -9.676157964136345e-05, -8.53464002832649e-05]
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
      displacements:
        - [-0.007412002762170411, 0.003862066430224048, 0.0039404812905495246]
        - [0.0004545481920523453, -9.988465381072231e-05, -9.364566183969747e-05]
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
      displacements:
        - [-0.007525688717042761, 0.003964517340592222, 0.003964104318008144]
        - [0.00047107342345040215, -0.00010102979858650496, -0.00010127455238928551]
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
      displacements:
        - [0.0037328189861525196, -0.001824633728950309, -0.0018129589719851624]
        - [0.003732918390141199, -0.0018245267090603867, -0.001812851924059472]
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
      displacements:
        - [0.003701255402170922, -0.0018112752790142017, -0.0017961546211777701]
        - [0.003701457243927342, -0.0018110599706260277, -0.001795936025573014]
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
      displacements:
        - [0.0035782420362839296, -0.0016563941671938198, -0.0018340505410838759]
        - [0.0035792196308151447, -0.0016553390975909688, -0.0018330172852234206]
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
      displacements:
        - [0.003724996612331999, -0.0018149546992283772, -0.0018149546992283772]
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
      displacements:
        - [0.006596608193094655, -0.00312993694002886, -0.003175313151733694]
        - [0.0020136973077926057, -0.0008747874975257586, -0.0008778980811816883]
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
      displacements:
        - [-0.008956451024303064, 0.004692641316257462, 0.00483408837454069]
        - [-0.0010294304402366228, 0.0006138828911325112, 0.0006766206766383454]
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
