---
tool: "lockplan study 0.1.0"
study: "placement-3-small"
file: "configs/studies/placement-3-small.yaml"
results: "build/study/placement-3-small.csv"
plans: 1008
designs_run: 84
targets: 6
measure: "cmi3"
range_unit: "ratio (1) of cmi3 (m^3/N^3): most compliant / stiffest plan"
quantiles: [0.1, 0.5, 0.9]
widest_range:
  - design: 20
    locks: [0, 8, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6691.307463475501
    range_quantiles: [1816.2899159004194, 6691.307463475501, 8460.038783078715]
    time_median_s: 0.288
  - design: 16
    locks: [0, 6, 14]
    rank: 2
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6386.956589214754
    range_quantiles: [798.5280446112399, 6386.956589214754, 8321.325216384266]
    time_median_s: 0.298
  - design: 23
    locks: [0, 10, 14]
    rank: 3
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5452.1474377375
    range_quantiles: [2336.6507986820616, 5452.1474377375, 6675.591050186752]
    time_median_s: 0.273
  - design: 11
    locks: [0, 4, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3235.039612380996
    range_quantiles: [200.81594075928783, 3235.039612380996, 5626.560018918771]
    time_median_s: 0.296
  - design: 19
    locks: [0, 8, 12]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3180.3895544068705
    range_quantiles: [1131.818672663928, 3180.3895544068705, 4678.449532983072]
    time_median_s: 0.342
  - design: 10
    locks: [0, 4, 12]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449942465589
    range_quantiles: [278.90607109440185, 3137.449942465589, 6280.810737677172]
    time_median_s: 0.266
  - design: 15
    locks: [0, 6, 12]
    rank: 7
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2992.7355271228225
    range_quantiles: [944.3789736247556, 2992.7355271228225, 5509.67556651489]
    time_median_s: 0.267
  - design: 25
    locks: [0, 12, 14]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2183.5554351134647
    range_quantiles: [918.0853323227497, 2183.5554351134647, 2384.1477359090036]
    time_median_s: 0.368
  - design: 22
    locks: [0, 10, 12]
    rank: 9
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1337.4309211429113
    range_quantiles: [679.6749080583538, 1337.4309211429113, 3143.4178025742544]
    time_median_s: 0.309
  - design: 5
    locks: [0, 2, 14]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1251.7136965995937
    range_quantiles: [257.70320571876357, 1251.7136965995937, 2366.429488075812]
    time_median_s: 0.345
marked:
  - design: 21
    locks: [0, 8, 16]
    rank: 23
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 158.57099193892796
    range_quantiles: [60.5520975527501, 158.57099193892796, 249.48987436515893]
    time_median_s: 0.158
  - design: 10
    locks: [0, 4, 12]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449942465589
    range_quantiles: [278.90607109440185, 3137.449942465589, 6280.810737677172]
    time_median_s: 0.266
designs:
  - design: 0
    locks: [0, 2, 4]
    rank: 42
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.38617151551813
    range_quantiles: [36.90519795196793, 47.38617151551813, 68.79341224685211]
    time_median_s: 0.283
  - design: 1
    locks: [0, 2, 6]
    rank: 24
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 150.7672602464631
    range_quantiles: [24.166127996609077, 150.7672602464631, 236.2835882881912]
    time_median_s: 0.315
  - design: 2
    locks: [0, 2, 8]
    rank: 20
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 275.9424518537057
    range_quantiles: [53.56706929843377, 275.9424518537057, 413.05510359957157]
    time_median_s: 0.247
  - design: 3
    locks: [0, 2, 10]
    rank: 17
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 526.7234208260768
    range_quantiles: [98.82720609286413, 526.7234208260768, 1013.4732732883592]
    time_median_s: 0.228
  - design: 4
    locks: [0, 2, 12]
    rank: 12
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1062.7624999305533
    range_quantiles: [189.79732819938346, 1062.7624999305533, 2884.3952376818593]
    time_median_s: 0.302
  - design: 5
    locks: [0, 2, 14]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1251.7136965995937
    range_quantiles: [257.70320571876357, 1251.7136965995937, 2366.429488075812]
    time_median_s: 0.345
  - design: 6
    locks: [0, 2, 16]
    rank: 50
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.31369805414311
    range_quantiles: [4.821342473504108, 27.31369805414311, 39.1863785545]
    time_median_s: 0.18
  - design: 7
    locks: [0, 4, 6]
    rank: 30
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 125.45649016419203
    range_quantiles: [5.173324714605042, 125.45649016419203, 166.8185424108871]
    time_median_s: 0.361
  - design: 8
    locks: [0, 4, 8]
    rank: 18
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 428.00578477375916
    range_quantiles: [18.84674135512871, 428.00578477375916, 578.7573765802242]
    time_median_s: 0.34
  - design: 9
    locks: [0, 4, 10]
    rank: 11
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1227.5876677399463
    range_quantiles: [77.10641814226092, 1227.5876677399463, 2172.7843956318043]
    time_median_s: 0.274
  - design: 10
    locks: [0, 4, 12]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449942465589
    range_quantiles: [278.90607109440185, 3137.449942465589, 6280.810737677172]
    time_median_s: 0.266
  - design: 11
    locks: [0, 4, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3235.039612380996
    range_quantiles: [200.81594075928783, 3235.039612380996, 5626.560018918771]
    time_median_s: 0.296
  - design: 12
    locks: [0, 4, 16]
    rank: 49
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.771704400432746
    range_quantiles: [2.734333410313376, 27.771704400432746, 41.525955208261614]
    time_median_s: 0.147
  - design: 13
    locks: [0, 6, 8]
    rank: 21
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 194.40738704590942
    range_quantiles: [4.606562363753119, 194.40738704590942, 280.63393381930547]
    time_median_s: 0.241
  - design: 14
    locks: [0, 6, 10]
    rank: 13
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 776.378802225504
    range_quantiles: [21.231805856926915, 776.378802225504, 1259.8426607498186]
    time_median_s: 0.249
  - design: 15
    locks: [0, 6, 12]
    rank: 7
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2992.7355271228225
    range_quantiles: [944.3789736247556, 2992.7355271228225, 5509.67556651489]
    time_median_s: 0.267
  - design: 16
    locks: [0, 6, 14]
    rank: 2
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6386.956589214754
    range_quantiles: [798.5280446112399, 6386.956589214754, 8321.325216384266]
    time_median_s: 0.298
  - design: 17
    locks: [0, 6, 16]
    rank: 34
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 85.62092419902051
    range_quantiles: [14.747308120421911, 85.62092419902051, 117.14478637333536]
    time_median_s: 0.178
  - design: 18
    locks: [0, 8, 10]
    rank: 15
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 574.1913601249076
    range_quantiles: [310.2760896074808, 574.1913601249076, 1013.2588191781116]
    time_median_s: 0.249
  - design: 19
    locks: [0, 8, 12]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3180.3895544068705
    range_quantiles: [1131.818672663928, 3180.3895544068705, 4678.449532983072]
    time_median_s: 0.342
  - design: 20
    locks: [0, 8, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6691.307463475501
    range_quantiles: [1816.2899159004194, 6691.307463475501, 8460.038783078715]
    time_median_s: 0.288
  - design: 21
    locks: [0, 8, 16]
    rank: 23
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 158.57099193892796
    range_quantiles: [60.5520975527501, 158.57099193892796, 249.48987436515893]
    time_median_s: 0.158
  - design: 22
    locks: [0, 10, 12]
    rank: 9
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1337.4309211429113
    range_quantiles: [679.6749080583538, 1337.4309211429113, 3143.4178025742544]
    time_median_s: 0.309
  - design: 23
    locks: [0, 10, 14]
    rank: 3
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5452.1474377375
    range_quantiles: [2336.6507986820616, 5452.1474377375, 6675.591050186752]
    time_median_s: 0.273
  - design: 24
    locks: [0, 10, 16]
    rank: 19
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 362.2479791830246
    range_quantiles: [174.84356492258127, 362.2479791830246, 554.4231765283602]
    time_median_s: 0.166
  - design: 25
    locks: [0, 12, 14]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2183.5554351134647
    range_quantiles: [918.0853323227497, 2183.5554351134647, 2384.1477359090036]
    time_median_s: 0.368
  - design: 26
    locks: [0, 12, 16]
    rank: 14
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 576.6737741575674
    range_quantiles: [324.69640220449355, 576.6737741575674, 992.9414797641011]
    time_median_s: 0.158
  - design: 27
    locks: [0, 14, 16]
    rank: 16
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 562.9173445691997
    range_quantiles: [322.2731778463019, 562.9173445691997, 696.4763902771662]
    time_median_s: 0.194
  - design: 28
    locks: [2, 4, 6]
    rank: 70
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.951053995969947
    range_quantiles: [2.6865340858949285, 5.951053995969947, 6.636468183116303]
    time_median_s: 0.394
  - design: 29
    locks: [2, 4, 8]
    rank: 62
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.172420007897651
    range_quantiles: [5.637166618681167, 9.172420007897651, 13.301186240397003]
    time_median_s: 0.315
  - design: 30
    locks: [2, 4, 10]
    rank: 54
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.96317594562964
    range_quantiles: [11.108029180759114, 19.96317594562964, 28.895195189843424]
    time_median_s: 0.329
  - design: 31
    locks: [2, 4, 12]
    rank: 39
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 54.09142153165084
    range_quantiles: [31.28052102687247, 54.09142153165084, 115.03360425703845]
    time_median_s: 0.313
  - design: 32
    locks: [2, 4, 14]
    rank: 32
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 107.66837172893135
    range_quantiles: [45.641626656730026, 107.66837172893135, 156.9467699594444]
    time_median_s: 0.283
  - design: 33
    locks: [2, 4, 16]
    rank: 41
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.69169374288991
    range_quantiles: [21.834339927144367, 49.69169374288991, 70.61451996562874]
    time_median_s: 0.308
  - design: 34
    locks: [2, 6, 8]
    rank: 60
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.339519376184233
    range_quantiles: [1.077063282402487, 9.339519376184233, 13.652161355528197]
    time_median_s: 0.292
  - design: 35
    locks: [2, 6, 10]
    rank: 55
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.746069532995772
    range_quantiles: [1.2471599920857936, 19.746069532995772, 31.622599781190626]
    time_median_s: 0.288
  - design: 36
    locks: [2, 6, 12]
    rank: 36
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 72.00090794347557
    range_quantiles: [17.225615900887856, 72.00090794347557, 109.61838323894341]
    time_median_s: 0.313
  - design: 37
    locks: [2, 6, 14]
    rank: 25
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 149.46029131424316
    range_quantiles: [22.05575789336648, 149.46029131424316, 199.75502350546643]
    time_median_s: 0.297
  - design: 38
    locks: [2, 6, 16]
    rank: 35
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 79.3953995754335
    range_quantiles: [12.919312285854444, 79.3953995754335, 111.19061814530657]
    time_median_s: 0.271
  - design: 39
    locks: [2, 8, 10]
    rank: 52
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.932367874233513
    range_quantiles: [17.12523169590697, 23.932367874233513, 56.224699214290204]
    time_median_s: 0.258
  - design: 40
    locks: [2, 8, 12]
    rank: 37
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 66.47219261332764
    range_quantiles: [37.67744039561936, 66.47219261332764, 109.28172074712428]
    time_median_s: 0.297
  - design: 41
    locks: [2, 8, 14]
    rank: 29
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 131.69326661406262
    range_quantiles: [49.72549859437477, 131.69326661406262, 188.5604651264563]
    time_median_s: 0.263
  - design: 42
    locks: [2, 8, 16]
    rank: 33
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 87.74926248242575
    range_quantiles: [35.80232405010562, 87.74926248242575, 129.0734831274792]
    time_median_s: 0.295
  - design: 43
    locks: [2, 10, 12]
    rank: 38
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 57.871618549419374
    range_quantiles: [38.01037995881274, 57.871618549419374, 111.96401308720121]
    time_median_s: 0.244
  - design: 44
    locks: [2, 10, 14]
    rank: 28
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 135.76903117272053
    range_quantiles: [85.5854702735048, 135.76903117272053, 221.72969398999933]
    time_median_s: 0.3
  - design: 45
    locks: [2, 10, 16]
    rank: 31
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 110.37598664249172
    range_quantiles: [66.70123519119032, 110.37598664249172, 164.75694586697833]
    time_median_s: 0.325
  - design: 46
    locks: [2, 12, 14]
    rank: 26
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 147.42880351472257
    range_quantiles: [84.38129442763537, 147.42880351472257, 210.66960890018302]
    time_median_s: 0.271
  - design: 47
    locks: [2, 12, 16]
    rank: 27
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 146.39766262526234
    range_quantiles: [100.86211741117856, 146.39766262526234, 222.43558832920763]
    time_median_s: 0.243
  - design: 48
    locks: [2, 14, 16]
    rank: 22
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 170.59575184397872
    range_quantiles: [2.8258437887984917, 170.59575184397872, 203.21632259597487]
    time_median_s: 0.256
  - design: 49
    locks: [4, 6, 8]
    rank: 74
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.005773787050668
    range_quantiles: [1.0497530195727753, 4.005773787050668, 5.6170512682233795]
    time_median_s: 0.319
  - design: 50
    locks: [4, 6, 10]
    rank: 69
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.455285839296778
    range_quantiles: [1.1114102115034026, 6.455285839296778, 8.701911107474869]
    time_median_s: 0.326
  - design: 51
    locks: [4, 6, 12]
    rank: 56
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.21467887473939
    range_quantiles: [3.9101493486745307, 18.21467887473939, 27.004018576739558]
    time_median_s: 0.339
  - design: 52
    locks: [4, 6, 14]
    rank: 48
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.558825703201183
    range_quantiles: [4.5344083458007765, 29.558825703201183, 41.27068004633066]
    time_median_s: 0.266
  - design: 53
    locks: [4, 6, 16]
    rank: 53
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 21.25476180789725
    range_quantiles: [3.6887017637039237, 21.25476180789725, 27.047792774683664]
    time_median_s: 0.251
  - design: 54
    locks: [4, 8, 10]
    rank: 65
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.05830346092365
    range_quantiles: [5.664896586923122, 8.05830346092365, 14.55265255356083]
    time_median_s: 0.305
  - design: 55
    locks: [4, 8, 12]
    rank: 58
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.688255189790826
    range_quantiles: [8.737124475051788, 16.688255189790826, 27.337719832025233]
    time_median_s: 0.354
  - design: 56
    locks: [4, 8, 14]
    rank: 46
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.789242221682272
    range_quantiles: [11.659864372779461, 31.789242221682272, 47.46298027441062]
    time_median_s: 0.314
  - design: 57
    locks: [4, 8, 16]
    rank: 51
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.176336492514807
    range_quantiles: [10.097580669062932, 24.176336492514807, 34.35974936437705]
    time_median_s: 0.292
  - design: 58
    locks: [4, 10, 12]
    rank: 57
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.89642014094896
    range_quantiles: [12.48838540630179, 17.89642014094896, 29.640008493780876]
    time_median_s: 0.324
  - design: 59
    locks: [4, 10, 14]
    rank: 45
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.7706514865388
    range_quantiles: [22.30310283950617, 34.7706514865388, 46.71946596215488]
    time_median_s: 0.28
  - design: 60
    locks: [4, 10, 16]
    rank: 47
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.035646104867254
    range_quantiles: [20.40200953056314, 30.035646104867254, 47.8938101027786]
    time_median_s: 0.247
  - design: 61
    locks: [4, 12, 14]
    rank: 44
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.39098517563393
    range_quantiles: [25.870924628556203, 36.39098517563393, 48.40118929330505]
    time_median_s: 0.26
  - design: 62
    locks: [4, 12, 16]
    rank: 43
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 39.87538055268679
    range_quantiles: [30.702124585599428, 39.87538055268679, 54.2635327164888]
    time_median_s: 0.308
  - design: 63
    locks: [4, 14, 16]
    rank: 40
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.44158855529512
    range_quantiles: [2.2223185293401295, 51.44158855529512, 54.51277815375415]
    time_median_s: 0.262
  - design: 64
    locks: [6, 8, 10]
    rank: 75
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.550446813298121
    range_quantiles: [2.3089142841133428, 3.550446813298121, 4.310967937765127]
    time_median_s: 0.329
  - design: 65
    locks: [6, 8, 12]
    rank: 72
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.40116000782812
    range_quantiles: [2.4337483126434094, 5.40116000782812, 7.142572138630332]
    time_median_s: 0.316
  - design: 66
    locks: [6, 8, 14]
    rank: 67
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.522189075851558
    range_quantiles: [2.8307754331365835, 7.522189075851558, 11.33265060396338]
    time_median_s: 0.317
  - design: 67
    locks: [6, 8, 16]
    rank: 68
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.044214597644189
    range_quantiles: [2.8089691821520897, 7.044214597644189, 8.971561049381577]
    time_median_s: 0.332
  - design: 68
    locks: [6, 10, 12]
    rank: 71
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.592644883060845
    range_quantiles: [4.4929754112626155, 5.592644883060845, 8.235869297235569]
    time_median_s: 0.306
  - design: 69
    locks: [6, 10, 14]
    rank: 64
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.147294373187405
    range_quantiles: [4.949795843916002, 8.147294373187405, 10.40115481885271]
    time_median_s: 0.302
  - design: 70
    locks: [6, 10, 16]
    rank: 66
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.834329610247065
    range_quantiles: [5.506765032177994, 7.834329610247065, 10.0324929116237]
    time_median_s: 0.283
  - design: 71
    locks: [6, 12, 14]
    rank: 63
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.195621541698602
    range_quantiles: [6.9341640736464, 8.195621541698602, 10.833114060483437]
    time_median_s: 0.321
  - design: 72
    locks: [6, 12, 16]
    rank: 61
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.296915071022303
    range_quantiles: [7.170354826712714, 9.296915071022303, 12.058636840534069]
    time_median_s: 0.257
  - design: 73
    locks: [6, 14, 16]
    rank: 59
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.616383078580057
    range_quantiles: [7.585149624170249, 10.616383078580057, 10.989487623099443]
    time_median_s: 0.268
  - design: 74
    locks: [8, 10, 12]
    rank: 80
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.311295177607407
    range_quantiles: [1.9927641368855038, 2.311295177607407, 3.20398436974148]
    time_median_s: 0.274
  - design: 75
    locks: [8, 10, 14]
    rank: 79
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.8016276757083225
    range_quantiles: [2.145786036003029, 2.8016276757083225, 3.8666668759204166]
    time_median_s: 0.263
  - design: 76
    locks: [8, 10, 16]
    rank: 78
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.9535973810283345
    range_quantiles: [2.087922204258582, 2.9535973810283345, 4.382844633868212]
    time_median_s: 0.313
  - design: 77
    locks: [8, 12, 14]
    rank: 77
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.0635875460569184
    range_quantiles: [2.7642022099101298, 3.0635875460569184, 4.1915402947784255]
    time_median_s: 0.235
  - design: 78
    locks: [8, 12, 16]
    rank: 76
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.118381448416565
    range_quantiles: [2.8342893425396785, 3.118381448416565, 4.396644285181661]
    time_median_s: 0.282
  - design: 79
    locks: [8, 14, 16]
    rank: 73
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.43714494143491
    range_quantiles: [2.8878325121137753, 4.43714494143491, 5.4644820992904855]
    time_median_s: 0.283
  - design: 80
    locks: [10, 12, 14]
    rank: 83
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.6351656555717229
    range_quantiles: [1.560975455851335, 1.6351656555717229, 2.765632869043632]
    time_median_s: 0.273
  - design: 81
    locks: [10, 12, 16]
    rank: 82
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.7146944378273992
    range_quantiles: [1.4494023458234, 1.7146944378273992, 2.3966624767259193]
    time_median_s: 0.301
  - design: 82
    locks: [10, 14, 16]
    rank: 81
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.9370709775045543
    range_quantiles: [1.3651333329863937, 1.9370709775045543, 2.3407127668897307]
    time_median_s: 0.318
  - design: 83
    locks: [12, 14, 16]
    rank: 84
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.4165896722752522
    range_quantiles: [1.3371791150664003, 1.4165896722752522, 1.8205544896511539]
    time_median_s: 0.337
