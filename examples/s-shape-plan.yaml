---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.81]
steps:
  - lock: [0]
    tension: [4.749051543787835, 1.6680484360237968, 1.6661553037673944]
  - lock: [0, 8]
    tension: [1.4548601740521572, 7.603371850978069, 7.611834578262866]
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
    worst_ratio: 0.8999933145705633
    worst_disk: 0.0017999866291411267
    worst_disk_pct_length: 0.7499944288088028
    terms:
      - term: "disk"
        disk: 4
        target: [0.0127, 0.0, 0.0582]
        position: [0.012509289042527117, 6.357244693626459e-06, 0.058220506768836416]
        error: 0.0001919156362270369
        error_pct_length: 0.07996484842793204
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.0476, 0.0, 0.1065]
        position: [0.04749578542938406, 2.4601812578251732e-05, 0.10647561693295463]
        error: 0.00010982012506521577
        error_pct_length: 0.04575838544383991
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.0834, 0.0, 0.1542]
        position: [0.08378642922677186, 3.4592767052342254e-05, 0.15388511225589893]
        error: 0.0004996783947909863
        error_pct_length: 0.20819933116291095
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.2116]
        position: [0.10145526743097891, 1.770660405833521e-05, 0.21089308552624803]
        error: 0.0017999866291411267
        error_pct_length: 0.7499944288088028
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.43203907908606587
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.43203907908606487
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 8.144550693402166e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 81445.50693402166
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.3644769683150893
    log10_cmi3: -4.089132869214082
    cmi6_below_floor: false
    cmi6_floor: 0.43203907908606587
    cmi3_below_floor: false
    cmi3_floor: 8.144550693402166e-05
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 8.144550693402166e-05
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
    stiffest_value: 8.144550693402166e-05
    stiffest_below_floor: false
    compliant_rank: 4
    compliant_structure: "{16} -> {8,16}"
    compliant_value: 0.004286364532532804
    ratio: 52.628618740198306
    ratio_is_lower_bound: false
  tip: [0.10145526743097891, 1.770660405833521e-05, 0.21089308552624803]
  solves: 1593
  time_s: 0.2732790219997696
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
        - [4.749051543787835, 1.6680484360237968, 1.6661553037673944]
        - [1.4548601740521572, 7.603371850978069, 7.611834578262866]
      displacements:
        - [0.005747660472465943, -0.0027597994628837386, -0.002765026898968792]
        - [0.0006138905008492568, -0.000172246240634083, -0.0001683442253849199]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999933145705633
      worst_disk: 0.0017999866291411267
      cmi6: 0.43203907908606587
      cmi3: 8.144550693402166e-05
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
        - [3.4627677276847684, 0.38435325668507303, 0.38999760424504354]
        - [1.1526864450401582, 7.5305016127841125, 7.5312562660447755]
      displacements:
        - [0.0057592646961603655, -0.0027754356804435, -0.0027597871004034213]
        - [0.00046964086356043877, -9.676162876962047e-05, -8.53463077175598e-05]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.20805895217948592
      worst_disk: 0.00041611790435897185
      cmi6: 0.4197213764894006
      cmi3: 8.876078418153545e-05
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
        - [0.7993059086892009, 5.3431991107296515, 5.3748030929485795]
        - [5.84064434307121, 2.1483311672171936, 2.1311060498756214]
      displacements:
        - [-0.0074120031367505, 0.0038620669936468843, 0.003940481141183644]
        - [0.0004545480745200281, -9.988462911392215e-05, -9.36455532912217e-05]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.5494610827020256
      worst_disk: 0.0010989221654040514
      cmi6: 0.8968612148741352
      cmi3: 0.0038787595489415887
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
        - [0.3022533020029207, 4.953826957539953, 4.953659744516925]
        - [3.631112431206126, 0.03022651423250865, 0.030196239461673356]
      displacements:
        - [-0.007525688725143004, 0.003964517356591923, 0.003964104310978461]
        - [0.00047107342100213834, -0.00010102979146167645, -0.0001012745566992268]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.18719285789683315
      worst_disk: 0.00037438571579366634
      cmi6: 1.0409993341891792
      cmi3: 0.004286364532532804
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
        - [6.45256472621617, 4.6155103342900405, 4.619369506564469]
        - [8.316696321308682e-17, 4.577436426401555, 4.6180861210101245]
      displacements:
        - [0.003732818991634662, -0.0018246337326213724, -0.001812958973526596]
        - [0.003732918395637691, -0.0018245267127159903, -0.001812851925585418]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.043289148305073
      worst_disk: 0.016086578296610147
      cmi6: 3.232932324034819e-14
      cmi3: 3.28301240500879e-05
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
        - [3.05242043196654, 1.2444538458684713, 1.2494130239387435]
        - [8.0, 1.4416215452485717, 1.2484246455502164]
      displacements:
        - [0.003701255357335509, -0.0018112752512969565, -0.0017961546063048062]
        - [0.0037014571990810208, -0.0018110599429206342, -0.001795936010712068]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.086363167502402
      worst_disk: 0.016172726335004804
      cmi6: 1.3891961779132714e-10
      cmi3: 3.094931419814891e-05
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
        - [3.7474618675479547, 2.0370519656658583, 1.9790029983573798]
        - [7.73885201220284, 2.0358433553636712, 2.518116477719476]
      displacements:
        - [0.003578242078459193, -0.0016563941848343755, -0.00183405056356864]
        - [0.003579219673097822, -0.001655339115114951, -0.001833017307593221]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.119850084280115
      worst_disk: 0.01623970016856023
      cmi6: 6.912881825922611e-07
      cmi3: 0.000596050777484702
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
        - [1.814421463640558, 2.026023180630226e-14, 1.9644916661280845e-14]
      displacements:
        - [0.0037249966558581815, -0.0018149547198932081, -0.0018149547198932081]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.143699047774685
      worst_disk: 0.016287398095549372
      cmi6: 650.4834628039885
      cmi3: 0.05517256675130006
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
        - [5.84064434307121, 2.1483311672171936, 2.1311060498756214]
        - [0.7993059086892009, 5.3431991107296515, 5.3748030929485795]
      displacements:
        - [0.006596608287591316, -0.003129937294118451, -0.0031753128841601197]
        - [0.0020136971308782337, -0.0008747874855483673, -0.0008778978982000585]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 18.001770228423577
      worst_disk: 0.03600354045684716
      cmi6: 1.0969320893763108
      cmi3: 0.00016122525488965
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
        - [1.4548601740521572, 7.603371850978069, 7.611834578262866]
        - [4.749051543787835, 1.6680484360237968, 1.6661553037673944]
      displacements:
        - [-0.00900711385496833, 0.004781892927565395, 0.004800871927697542]
        - [-0.0009436274129898115, 0.0006051474120723765, 0.0006108789175204021]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 19.734246196948458
      worst_disk: 0.039468492393896916
      cmi6: 1.1830297330518251
      cmi3: 0.0037353034322840342
      free_length: 0.12
      whole_backbone_locked: false
      found_for: ["min_cmi"]
      optimizer: ""
