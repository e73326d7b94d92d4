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
    range_median: 6559.051042450046
    range_quantiles: [1819.9415044188056, 6559.051042450046, 8462.723832876394]
    time_median_s: 0.187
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
    range_median: 6494.660727281692
    range_quantiles: [810.6868232239798, 6494.660727281692, 8932.74404767577]
    time_median_s: 0.175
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
    range_median: 5452.150474505487
    range_quantiles: [2250.294792680439, 5452.150474505487, 6678.519205452618]
    time_median_s: 0.186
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
    range_median: 3318.388714158303
    range_quantiles: [196.71106855865156, 3318.388714158303, 5626.559248280226]
    time_median_s: 0.174
  - design: 10
    locks: [0, 4, 12]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449961674678
    range_quantiles: [278.9128825916667, 3137.449961674678, 6280.834842602059]
    time_median_s: 0.185
  - design: 15
    locks: [0, 6, 12]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2976.2876315101093
    range_quantiles: [946.4559139111252, 2976.2876315101093, 5509.694047182864]
    time_median_s: 0.184
  - design: 19
    locks: [0, 8, 12]
    rank: 7
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2879.852178666219
    range_quantiles: [1134.1212269251207, 2879.852178666219, 5466.261386555559]
    time_median_s: 0.176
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
    range_median: 2183.5550110876993
    range_quantiles: [929.2797575141116, 2183.5550110876993, 2383.3000040680004]
    time_median_s: 0.195
  - design: 9
    locks: [0, 4, 10]
    rank: 9
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1285.411130402131
    range_quantiles: [75.48197818982021, 1285.411130402131, 2172.836037247363]
    time_median_s: 0.141
  - design: 22
    locks: [0, 10, 12]
    rank: 10
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1279.4846993572612
    range_quantiles: [698.6604853449522, 1279.4846993572612, 2684.0441088994294]
    time_median_s: 0.169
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
    range_median: 158.57054077596226
    range_quantiles: [60.552106686790395, 158.57054077596226, 249.5322849357278]
    time_median_s: 0.089
  - design: 10
    locks: [0, 4, 12]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449961674678
    range_quantiles: [278.9128825916667, 3137.449961674678, 6280.834842602059]
    time_median_s: 0.185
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
    range_median: 47.38615212331793
    range_quantiles: [35.18723373707206, 47.38615212331793, 68.76167267304713]
    time_median_s: 0.21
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
    range_median: 150.76734305287295
    range_quantiles: [23.422626630355552, 150.76734305287295, 236.22833262156954]
    time_median_s: 0.188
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
    range_median: 275.94245879270574
    range_quantiles: [53.56140360877067, 275.94245879270574, 437.699053836821]
    time_median_s: 0.165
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
    range_median: 526.7232645901978
    range_quantiles: [99.02984127247507, 526.7232645901978, 1010.6558873913342]
    time_median_s: 0.162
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
    range_median: 1076.3777887269794
    range_quantiles: [189.7973405745177, 1076.3777887269794, 3126.5044147904473]
    time_median_s: 0.179
  - design: 5
    locks: [0, 2, 14]
    rank: 11
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1251.7076933276364
    range_quantiles: [257.67276235680197, 1251.7076933276364, 2307.240479508145]
    time_median_s: 0.199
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
    range_median: 27.313723959705026
    range_quantiles: [4.820547955183283, 27.313723959705026, 39.18638707252715]
    time_median_s: 0.104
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
    range_median: 124.9887019240831
    range_quantiles: [5.214222609382401, 124.9887019240831, 167.88893337470483]
    time_median_s: 0.183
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
    range_median: 433.42354672424034
    range_quantiles: [18.699234870500447, 433.42354672424034, 598.7761876657909]
    time_median_s: 0.159
  - design: 9
    locks: [0, 4, 10]
    rank: 9
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1285.411130402131
    range_quantiles: [75.48197818982021, 1285.411130402131, 2172.836037247363]
    time_median_s: 0.141
  - design: 10
    locks: [0, 4, 12]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3137.449961674678
    range_quantiles: [278.9128825916667, 3137.449961674678, 6280.834842602059]
    time_median_s: 0.185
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
    range_median: 3318.388714158303
    range_quantiles: [196.71106855865156, 3318.388714158303, 5626.559248280226]
    time_median_s: 0.174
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
    range_median: 27.771702527181876
    range_quantiles: [2.794267945753322, 27.771702527181876, 41.52616253987844]
    time_median_s: 0.083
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
    range_median: 196.0924377187965
    range_quantiles: [4.323894861292155, 196.0924377187965, 300.4654964652888]
    time_median_s: 0.162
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
    range_median: 771.1414943810523
    range_quantiles: [21.498270597592803, 771.1414943810523, 1306.18537077266]
    time_median_s: 0.159
  - design: 15
    locks: [0, 6, 12]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2976.2876315101093
    range_quantiles: [946.4559139111252, 2976.2876315101093, 5509.694047182864]
    time_median_s: 0.184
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
    range_median: 6494.660727281692
    range_quantiles: [810.6868232239798, 6494.660727281692, 8932.74404767577]
    time_median_s: 0.175
  - design: 17
    locks: [0, 6, 16]
    rank: 33
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 91.88203301707703
    range_quantiles: [14.747238397264192, 91.88203301707703, 117.14480485339111]
    time_median_s: 0.099
  - design: 18
    locks: [0, 8, 10]
    rank: 14
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 627.6393141563204
    range_quantiles: [299.414817956092, 627.6393141563204, 1013.2588456860692]
    time_median_s: 0.16
  - design: 19
    locks: [0, 8, 12]
    rank: 7
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2879.852178666219
    range_quantiles: [1134.1212269251207, 2879.852178666219, 5466.261386555559]
    time_median_s: 0.176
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
    range_median: 6559.051042450046
    range_quantiles: [1819.9415044188056, 6559.051042450046, 8462.723832876394]
    time_median_s: 0.187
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
    range_median: 158.57054077596226
    range_quantiles: [60.552106686790395, 158.57054077596226, 249.5322849357278]
    time_median_s: 0.089
  - design: 22
    locks: [0, 10, 12]
    rank: 10
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1279.4846993572612
    range_quantiles: [698.6604853449522, 1279.4846993572612, 2684.0441088994294]
    time_median_s: 0.169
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
    range_median: 5452.150474505487
    range_quantiles: [2250.294792680439, 5452.150474505487, 6678.519205452618]
    time_median_s: 0.186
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
    range_median: 353.0633240047728
    range_quantiles: [182.54452462256833, 353.0633240047728, 639.6734373652245]
    time_median_s: 0.092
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
    range_median: 2183.5550110876993
    range_quantiles: [929.2797575141116, 2183.5550110876993, 2383.3000040680004]
    time_median_s: 0.195
  - design: 26
    locks: [0, 12, 16]
    rank: 15
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 573.3847870570215
    range_quantiles: [324.6798189533944, 573.3847870570215, 1014.1811832379477]
    time_median_s: 0.105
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
    range_median: 562.9172298411543
    range_quantiles: [1.1879811146859893, 562.9172298411543, 703.1904126759746]
    time_median_s: 0.116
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
    range_median: 5.951032340152237
    range_quantiles: [2.459129020998306, 5.951032340152237, 6.698729294763793]
    time_median_s: 0.208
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
    range_median: 9.172605475022708
    range_quantiles: [5.952847556799385, 9.172605475022708, 13.551326082602133]
    time_median_s: 0.205
  - design: 30
    locks: [2, 4, 10]
    rank: 55
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.163403970246723
    range_quantiles: [11.108022614101545, 19.163403970246723, 28.895032275422544]
    time_median_s: 0.194
  - design: 31
    locks: [2, 4, 12]
    rank: 40
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 50.02069463474143
    range_quantiles: [30.75782497118137, 50.02069463474143, 96.21520179305594]
    time_median_s: 0.196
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
    range_median: 107.45183316598698
    range_quantiles: [45.641631375014335, 107.45183316598698, 156.18010966704253]
    time_median_s: 0.177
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
    range_median: 49.691694493365894
    range_quantiles: [21.83369470481493, 49.691694493365894, 70.61457350140994]
    time_median_s: 0.19
  - design: 34
    locks: [2, 6, 8]
    rank: 63
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.999362345237637
    range_quantiles: [1.1116291336741466, 8.999362345237637, 13.833011313044404]
    time_median_s: 0.197
  - design: 35
    locks: [2, 6, 10]
    rank: 54
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.762082072444393
    range_quantiles: [1.2403736477271388, 19.762082072444393, 31.624617044713307]
    time_median_s: 0.183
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
    range_median: 72.00090971214384
    range_quantiles: [17.2330407565107, 72.00090971214384, 109.61847900228787]
    time_median_s: 0.195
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
    range_median: 149.4176226683513
    range_quantiles: [22.055770705660418, 149.4176226683513, 199.75678143066898]
    time_median_s: 0.187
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
    range_median: 80.2528981411527
    range_quantiles: [12.898627765836533, 80.2528981411527, 111.1906346015883]
    time_median_s: 0.162
  - design: 39
    locks: [2, 8, 10]
    rank: 51
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.297222952989433
    range_quantiles: [17.124646805758008, 24.297222952989433, 56.22469978969699]
    time_median_s: 0.195
  - design: 40
    locks: [2, 8, 12]
    rank: 38
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 66.4722142376376
    range_quantiles: [37.677579465751734, 66.4722142376376, 109.28249419457704]
    time_median_s: 0.185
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
    range_median: 130.26357537437954
    range_quantiles: [49.72547889099372, 130.26357537437954, 188.5610871091561]
    time_median_s: 0.145
  - design: 42
    locks: [2, 8, 16]
    rank: 34
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 87.75986037862678
    range_quantiles: [35.80219235289532, 87.75986037862678, 128.8779933502867]
    time_median_s: 0.182
  - design: 43
    locks: [2, 10, 12]
    rank: 37
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 67.50406053428098
    range_quantiles: [38.01038242551311, 67.50406053428098, 105.71735548066017]
    time_median_s: 0.171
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
    range_median: 136.39555309651018
    range_quantiles: [85.5854771766586, 136.39555309651018, 221.73887685731668]
    time_median_s: 0.153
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
    range_median: 111.06108070321218
    range_quantiles: [66.782755524065, 111.06108070321218, 164.95268484729576]
    time_median_s: 0.178
  - design: 46
    locks: [2, 12, 14]
    rank: 27
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 139.38264690636674
    range_quantiles: [84.43015554155811, 139.38264690636674, 210.76344988480426]
    time_median_s: 0.17
  - design: 47
    locks: [2, 12, 16]
    rank: 26
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 146.39739421630696
    range_quantiles: [100.22429651748097, 146.39739421630696, 222.4095159175654]
    time_median_s: 0.193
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
    range_median: 170.5957531422719
    range_quantiles: [2.8258413787416514, 170.5957531422719, 222.7407500766135]
    time_median_s: 0.169
  - design: 49
    locks: [4, 6, 8]
    rank: 75
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.4787773435291354
    range_quantiles: [1.0506978541948127, 3.4787773435291354, 5.617053307628629]
    time_median_s: 0.179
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
    range_median: 6.455285628960268
    range_quantiles: [1.1114205364056038, 6.455285628960268, 8.7449395665194]
    time_median_s: 0.199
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
    range_median: 18.21460046747529
    range_quantiles: [3.9101838017556165, 18.21460046747529, 24.246229462496718]
    time_median_s: 0.186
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
    range_median: 29.557626693034468
    range_quantiles: [4.534409923834266, 29.557626693034468, 41.270686375826685]
    time_median_s: 0.195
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
    range_median: 21.2547615473566
    range_quantiles: [3.6887447180108937, 21.2547615473566, 27.047794771291507]
    time_median_s: 0.158
  - design: 54
    locks: [4, 8, 10]
    rank: 61
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.291991968216387
    range_quantiles: [5.664931114975726, 9.291991968216387, 14.5526657123224]
    time_median_s: 0.187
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
    range_median: 17.11020340357799
    range_quantiles: [8.73697009319214, 17.11020340357799, 27.337683791182915]
    time_median_s: 0.2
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
    range_median: 31.96713328211168
    range_quantiles: [11.650423232040106, 31.96713328211168, 47.47721900926969]
    time_median_s: 0.171
  - design: 57
    locks: [4, 8, 16]
    rank: 52
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.176336736320792
    range_quantiles: [10.16226423858104, 24.176336736320792, 34.35976232552001]
    time_median_s: 0.177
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
    range_median: 17.89645649867235
    range_quantiles: [12.488384622877957, 17.89645649867235, 29.640230277087404]
    time_median_s: 0.181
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
    range_median: 34.77065661569167
    range_quantiles: [22.3033776770782, 34.77065661569167, 47.90353797967831]
    time_median_s: 0.169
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
    range_median: 30.035559373345126
    range_quantiles: [20.399485926840807, 30.035559373345126, 47.2026115842315]
    time_median_s: 0.174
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
    range_median: 36.390985575038684
    range_quantiles: [25.870924281344458, 36.390985575038684, 48.401020015064155]
    time_median_s: 0.17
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
    range_median: 40.31866830667658
    range_quantiles: [30.702356013130895, 40.31866830667658, 54.22514656795419]
    time_median_s: 0.162
  - design: 63
    locks: [4, 14, 16]
    rank: 39
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.43769283582085
    range_quantiles: [2.222319044312709, 51.43769283582085, 54.51257665327989]
    time_median_s: 0.158
  - design: 64
    locks: [6, 8, 10]
    rank: 74
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.5504524823773727
    range_quantiles: [2.2741846760487157, 3.5504524823773727, 4.3032488976410574]
    time_median_s: 0.209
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
    range_median: 5.40116206578664
    range_quantiles: [2.4338203476482567, 5.40116206578664, 7.329494482095692]
    time_median_s: 0.212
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
    range_median: 7.5221917079532385
    range_quantiles: [2.830793799842114, 7.5221917079532385, 10.836166250423375]
    time_median_s: 0.166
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
    range_median: 7.106727089184325
    range_quantiles: [2.8089947082365043, 7.106727089184325, 8.971711787058387]
    time_median_s: 0.181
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
    range_median: 5.426892949262451
    range_quantiles: [4.491534026955917, 5.426892949262451, 8.31776558522734]
    time_median_s: 0.184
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
    range_median: 8.147292713907978
    range_quantiles: [4.949873060314367, 8.147292713907978, 10.40129066894656]
    time_median_s: 0.181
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
    range_median: 7.834323491626198
    range_quantiles: [5.181162013248347, 7.834323491626198, 9.866049874117968]
    time_median_s: 0.187
  - design: 71
    locks: [6, 12, 14]
    rank: 65
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.025723404596663
    range_quantiles: [6.934158677143693, 8.025723404596663, 10.811220297423414]
    time_median_s: 0.191
  - design: 72
    locks: [6, 12, 16]
    rank: 60
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.394148939452315
    range_quantiles: [6.997664978551869, 9.394148939452315, 12.031812366904916]
    time_median_s: 0.176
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
    range_median: 10.61638793615922
    range_quantiles: [7.613135299091503, 10.61638793615922, 10.98948345029699]
    time_median_s: 0.189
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
    range_median: 2.311295576277714
    range_quantiles: [1.9722224841406129, 2.311295576277714, 3.2039831647322523]
    time_median_s: 0.168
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
    range_median: 2.8322879066469153
    range_quantiles: [2.079728950114154, 2.8322879066469153, 3.8666719232188034]
    time_median_s: 0.172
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
    range_median: 2.9535985256971844
    range_quantiles: [2.0879228794432283, 2.9535985256971844, 4.382791000408563]
    time_median_s: 0.181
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
    range_median: 3.063585269909225
    range_quantiles: [2.7641742430565936, 3.063585269909225, 4.191534777646142]
    time_median_s: 0.17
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
    range_median: 3.118530841031511
    range_quantiles: [2.834261932914068, 3.118530841031511, 4.404323076603735]
    time_median_s: 0.164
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
    range_median: 4.4352008522636455
    range_quantiles: [2.8765186992592926, 4.4352008522636455, 5.464492465571907]
    time_median_s: 0.177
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
    range_median: 1.6426072645730945
    range_quantiles: [1.5602635554987063, 1.6426072645730945, 2.765633922685131]
    time_median_s: 0.169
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
    range_median: 1.7146945639942968
    range_quantiles: [1.4493618637333598, 1.7146945639942968, 2.3893384533342266]
    time_median_s: 0.194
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
    range_median: 1.9371559282671473
    range_quantiles: [1.702177897598333, 1.9371559282671473, 2.3408825836876375]
    time_median_s: 0.191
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
    range_median: 1.4166249733285419
    range_quantiles: [1.3085443591157182, 1.4166249733285419, 1.9782682999290115]
    time_median_s: 0.18
