---
name: "plan for s-shape-stiff"
description: "S-shape on paper-a, minimum translational CMI, two steps"
robot: "../configs/robots/paper-a.yaml"
gravity: [0.0, 0.0, -9.81]
steps:
  - lock: [0]
    tension: [5.111373521755096, 2.034796198459881, 2.0134960528597814]
  - lock: [0, 8]
    tension: [1.4661689112769365, 7.559317756954596, 7.672078477780877]
plan:
  tool: "lockplan 0.1.0"
  goal: "configs/goals/s-shape-stiff.yaml"
  reached: true
  structure: "{0} -> {0,8}"
  origin: "search"
  pair_rank: 11
  units:
    length: "m"
    force: "N"
    angle: "deg where a key ends in _deg, else rad"
    time: "s"
    cmi6: "rad^3/N^6"
    cmi3: "m^3/N^3"
  shape_error:
    within_tolerance: true
    worst_ratio: 0.8999771168059044
    worst_disk: 0.0017999542336118088
    worst_disk_pct_length: 0.749980930671587
    terms:
      - term: "disk"
        disk: 4
        target: [0.0127, 0.0, 0.0582]
        position: [0.01250451619214566, 6.982587048631387e-05, 0.05822181005459441]
        error: 0.00020872290196290066
        error_pct_length: 0.08696787581787528
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 8
        target: [0.0476, 0.0, 0.1065]
        position: [0.0474815269957186, 0.00027299519780999456, 0.10648352947193032]
        error: 0.00029804950774271256
        error_pct_length: 0.1241872948927969
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 12
        target: [0.0834, 0.0, 0.1542]
        position: [0.08376990330297082, 0.0003515486139477441, 0.15389531716439706]
        error: 0.0005943454482271698
        error_pct_length: 0.24764393676132077
        tolerance: 0.002
        within: true
      - term: "disk"
        disk: 16
        target: [0.0998, 0.0, 0.2116]
        position: [0.10145597571976411, 6.741822055466317e-05, 0.21089783588657207]
        error: 0.0017999542336118088
        error_pct_length: 0.749980930671587
        tolerance: 0.002
        within: true
  cmi:
    cmi6: 0.43208390486562065
    cmi6_unit: "rad^3/N^6"
    cmi6_mm: 0.432083904865623
    cmi6_mm_unit: "rad^3/N^6 (mm, N, N*mm, rad)"
    cmi3: 8.13782702783968e-05
    cmi3_unit: "m^3/N^3"
    cmi3_mm: 81378.2702783968
    cmi3_mm_unit: "mm^3/N^3"
    log10_cmi6: -0.36443191086589133
    log10_cmi3: -4.089491545455099
    cmi6_below_floor: false
    cmi6_floor: 0.43208390486562065
    cmi3_below_floor: false
    cmi3_floor: 8.13782702783968e-05
  objective:
    kind: "min_cmi"
    measure: "cmi3"
    value: 8.13782702783968e-05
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
    stiffest_value: 8.13782702783968e-05
    stiffest_below_floor: false
    compliant_rank: 6
    compliant_structure: "{16} -> {8,16}"
    compliant_value: 0.00427535639547772
    ratio: 52.53683054274363
    ratio_is_lower_bound: false
  tip: [0.10145597571976411, 6.741822055466317e-05, 0.21089783588657207]
  solves: 1145
  time_s: 0.4325112780006748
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
      pair_rank: 11
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [5.111373521755096, 2.034796198459881, 2.0134960528597814]
        - [1.4661689112769365, 7.559317756954596, 7.672078477780877]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999771168059044
      worst_disk: 0.0017999542336118088
      cmi6: 0.43208390486562065
      cmi3: 8.13782702783968e-05
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 2
      structure: "{0} -> {0,8}"
      origin: "search"
      pair_rank: 6
      locks:
        - [0]
        - [0, 8]
      tensions:
        - [4.241200702851098, 1.1671474040957193, 1.1853564658420077]
        - [1.22597958798681, 7.343409037919738, 7.263325900050963]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.8999923190752114
      worst_disk: 0.0017999846381504228
      cmi6: 0.43483664960778307
      cmi3: 8.142367737267112e-05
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
        - [4.241200702851098, 1.1671474040957193, 1.1853564658420077]
        - [0.8286171731625076, 7.123299309135864, 6.990420463449768]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.11907114912387383
      worst_disk: 0.00023814229824774765
      cmi6: 0.42219039086077703
      cmi3: 8.764997027282548e-05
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
        - [0.799378701499828, 5.343216213497892, 5.374857620525809]
        - [5.8407457010264885, 2.1484463538969463, 2.131198642864405]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.5495819095937411
      worst_disk: 0.0010991638191874822
      cmi6: 0.8968537524794207
      cmi3: 0.0038787511719587256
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
        - [1.5794091465283278, 6.233383882669494, 6.264201349098471]
        - [3.7219706283666647, 0.12408717251832663, 0.1156417708580822]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.2218645577400482
      worst_disk: 0.0004437291154800964
      cmi6: 1.0307520554397782
      cmi3: 0.004238013329330948
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "none"
      optimizer: "reach: FORCED_STOP (within tolerance)"
    - rank: 6
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 2
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.9934886073073992, 6.702506578845379, 6.647276365758981]
        - [3.7254809023805744, 0.10072141591352163, 0.11433841849563647]
      status: "success"
      reached: true
      shape_within_tolerance: true
      worst_ratio: 0.22046187703202866
      worst_disk: 0.0004409237540640573
      cmi6: 1.0399774905194155
      cmi3: 0.00427535639547772
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: "reach: FORCED_STOP (within tolerance); cmi: FTOL_REACHED"
    - rank: 7
      structure: "{0} -> {0,8,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 8, 16]
      tensions:
        - [3.05242050261426, 1.2444539174837173, 1.2494130970212902]
        - [8.0, 1.4416214597351324, 1.248424647299359]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.08636319941202
      worst_disk: 0.016172726398824038
      cmi6: 1.3891967921486877e-10
      cmi3: 3.094931406208485e-05
      free_length: 0.0
      whole_backbone_locked: true
      found_for: "min_cmi"
      optimizer: "reach: MAXEVAL_REACHED"
    - rank: 8
      structure: "{0} -> {0,16}"
      origin: "search"
      pair_rank: null
      locks:
        - [0]
        - [0, 16]
      tensions:
        - [3.7474618831133117, 2.037051997369274, 1.9790030316752192]
        - [7.738851813456937, 2.035842755096564, 2.518117016933426]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 8.119850564737668
      worst_disk: 0.016239701129475335
      cmi6: 6.912878763576644e-07
      cmi3: 0.0005960507823840833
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
        - [5.8407457010264885, 2.1484463538969463, 2.131198642864405]
        - [0.799378701499828, 5.343216213497892, 5.374857620525809]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 18.001890986714926
      worst_disk: 0.036003781973429856
      cmi6: 1.0969431860551304
      cmi3: 0.0001612280000037614
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: ""
    - rank: 11
      structure: "{16} -> {8,16}"
      origin: "counterpart"
      pair_rank: 1
      locks:
        - [16]
        - [8, 16]
      tensions:
        - [1.4661689112769365, 7.559317756954596, 7.672078477780877]
        - [5.111373521755096, 2.034796198459881, 2.0134960528597814]
      status: "success"
      reached: false
      shape_within_tolerance: false
      worst_ratio: 20.009103125484124
      worst_disk: 0.04001820625096825
      cmi6: 1.1682994174138799
      cmi3: 0.003720229314759785
      free_length: 0.12
      whole_backbone_locked: false
      found_for: "min_cmi"
      optimizer: ""
