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
    range_median: 6571.04980633397
    range_quantiles: [1815.9160873163576, 6571.04980633397, 8460.038166007795]
    time_median_s: 0.249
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
    range_median: 6386.955166044031
    range_quantiles: [798.5289776573279, 6386.955166044031, 8246.986155162951]
    time_median_s: 0.235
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
    range_median: 5452.147861426093
    range_quantiles: [2336.653038923758, 5452.147861426093, 6675.591040739499]
    time_median_s: 0.232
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
    range_median: 3318.38354761196
    range_quantiles: [200.81597740820766, 3318.38354761196, 5626.560112927613]
    time_median_s: 0.242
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
    range_median: 3175.870310456818
    range_quantiles: [269.47824359168925, 3175.870310456818, 6280.88833123761]
    time_median_s: 0.223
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
    range_median: 3011.9815658257244
    range_quantiles: [944.3777922762137, 3011.9815658257244, 5509.628005646776]
    time_median_s: 0.214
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
    range_median: 2979.412659672645
    range_quantiles: [1131.7055430089144, 2979.412659672645, 4678.449914016681]
    time_median_s: 0.204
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
    range_median: 2183.5558282339216
    range_quantiles: [899.1014939342989, 2183.5558282339216, 2383.2999750715403]
    time_median_s: 0.267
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
    range_median: 1280.7801446359765
    range_quantiles: [77.0904322309532, 1280.7801446359765, 2172.835852714514]
    time_median_s: 0.182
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
    range_median: 1265.0638020885171
    range_quantiles: [698.4851265579715, 1265.0638020885171, 2683.9839665137506]
    time_median_s: 0.207
marked:
  - design: 21
    locks: [0, 8, 16]
    rank: 24
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 158.5571494228012
    range_quantiles: [60.55210304304081, 158.5571494228012, 249.5314787087441]
    time_median_s: 0.103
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
    range_median: 3175.870310456818
    range_quantiles: [269.47824359168925, 3175.870310456818, 6280.88833123761]
    time_median_s: 0.223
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
    range_median: 47.35429891554079
    range_quantiles: [36.903941520363276, 47.35429891554079, 68.8001666621302]
    time_median_s: 0.27
  - design: 1
    locks: [0, 2, 6]
    rank: 25
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 150.7672604976923
    range_quantiles: [24.166128500008096, 150.7672604976923, 236.22323266096555]
    time_median_s: 0.245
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
    range_median: 275.9424470571854
    range_quantiles: [53.56706966608124, 275.9424470571854, 413.05513021077235]
    time_median_s: 0.212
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
    range_median: 526.7233456566762
    range_quantiles: [98.79314953967356, 526.7233456566762, 1010.6569159141059]
    time_median_s: 0.202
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
    range_median: 1076.3953891713006
    range_quantiles: [194.86577323233118, 1076.3953891713006, 2122.9271798107534]
    time_median_s: 0.225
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
    range_median: 1251.7136608808619
    range_quantiles: [257.6496909085462, 1251.7136608808619, 2366.429965384742]
    time_median_s: 0.279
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
    range_median: 27.31369872031121
    range_quantiles: [4.820556286851153, 27.31369872031121, 39.18614340580002]
    time_median_s: 0.136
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
    range_median: 113.23009949173588
    range_quantiles: [5.375347536382807, 113.23009949173588, 169.52132064008893]
    time_median_s: 0.235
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
    range_median: 422.5065532988885
    range_quantiles: [18.846740043568968, 422.5065532988885, 594.4463049829828]
    time_median_s: 0.202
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
    range_median: 1280.7801446359765
    range_quantiles: [77.0904322309532, 1280.7801446359765, 2172.835852714514]
    time_median_s: 0.182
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
    range_median: 3175.870310456818
    range_quantiles: [269.47824359168925, 3175.870310456818, 6280.88833123761]
    time_median_s: 0.223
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
    range_median: 3318.38354761196
    range_quantiles: [200.81597740820766, 3318.38354761196, 5626.560112927613]
    time_median_s: 0.242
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
    range_median: 27.771704253522998
    range_quantiles: [2.734332705965955, 27.771704253522998, 41.5261254122063]
    time_median_s: 0.096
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
    range_median: 194.18998583421524
    range_quantiles: [4.644603907774721, 194.18998583421524, 284.3509210533593]
    time_median_s: 0.195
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
    range_median: 776.3788096333939
    range_quantiles: [20.26321828298438, 776.3788096333939, 1305.993420221774]
    time_median_s: 0.198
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
    range_median: 3011.9815658257244
    range_quantiles: [944.3777922762137, 3011.9815658257244, 5509.628005646776]
    time_median_s: 0.214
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
    range_median: 6386.955166044031
    range_quantiles: [798.5289776573279, 6386.955166044031, 8246.986155162951]
    time_median_s: 0.235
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
    range_median: 85.62091976766473
    range_quantiles: [14.728544038041754, 85.62091976766473, 117.14479350584013]
    time_median_s: 0.118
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
    range_median: 574.1908945381745
    range_quantiles: [302.7325977878123, 574.1908945381745, 1015.6984674146602]
    time_median_s: 0.18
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
    range_median: 2979.412659672645
    range_quantiles: [1131.7055430089144, 2979.412659672645, 4678.449914016681]
    time_median_s: 0.204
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
    range_median: 6571.04980633397
    range_quantiles: [1815.9160873163576, 6571.04980633397, 8460.038166007795]
    time_median_s: 0.249
  - design: 21
    locks: [0, 8, 16]
    rank: 24
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 158.5571494228012
    range_quantiles: [60.55210304304081, 158.5571494228012, 249.5314787087441]
    time_median_s: 0.103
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
    range_median: 1265.0638020885171
    range_quantiles: [698.4851265579715, 1265.0638020885171, 2683.9839665137506]
    time_median_s: 0.207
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
    range_median: 5452.147861426093
    range_quantiles: [2336.653038923758, 5452.147861426093, 6675.591040739499]
    time_median_s: 0.232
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
    range_median: 350.9359959186394
    range_quantiles: [173.30477403783925, 350.9359959186394, 636.2634821832818]
    time_median_s: 0.115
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
    range_median: 2183.5558282339216
    range_quantiles: [899.1014939342989, 2183.5558282339216, 2383.2999750715403]
    time_median_s: 0.267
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
    range_median: 576.6737751903081
    range_quantiles: [340.1520325456429, 576.6737751903081, 991.4988045543738]
    time_median_s: 0.148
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
    range_median: 562.917443386123
    range_quantiles: [1.1704728769613775, 562.917443386123, 696.4765063702519]
    time_median_s: 0.176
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
    range_median: 5.951062055927339
    range_quantiles: [2.4605848094106615, 5.951062055927339, 6.636414265858063]
    time_median_s: 0.271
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
    range_median: 9.172420115479804
    range_quantiles: [5.997751766674771, 9.172420115479804, 13.301156031992344]
    time_median_s: 0.31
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
    range_median: 19.473260421009208
    range_quantiles: [11.10802563198426, 19.473260421009208, 28.895196326852275]
    time_median_s: 0.251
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
    range_median: 52.73428066044338
    range_quantiles: [30.757974677165333, 52.73428066044338, 93.51343060800956]
    time_median_s: 0.25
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
    range_median: 107.6683720724482
    range_quantiles: [45.64162083516823, 107.6683720724482, 156.94995925906724]
    time_median_s: 0.222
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
    range_median: 49.69169188922113
    range_quantiles: [21.830817763779027, 49.69169188922113, 70.6145641315782]
    time_median_s: 0.227
  - design: 34
    locks: [2, 6, 8]
    rank: 61
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.18252154538542
    range_quantiles: [1.0748225685280834, 9.18252154538542, 13.652160697257665]
    time_median_s: 0.266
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
    range_median: 19.68197762164913
    range_quantiles: [1.2404311239765489, 19.68197762164913, 31.62261544440277]
    time_median_s: 0.224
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
    range_median: 72.00090666567962
    range_quantiles: [17.19560426991442, 72.00090666567962, 109.61838279971934]
    time_median_s: 0.238
  - design: 37
    locks: [2, 6, 14]
    rank: 26
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 150.31932100553448
    range_quantiles: [22.055762009088962, 150.31932100553448, 200.0371330654715]
    time_median_s: 0.211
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
    range_median: 78.56189303046482
    range_quantiles: [12.918406733356, 78.56189303046482, 111.19055477281186]
    time_median_s: 0.185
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
    range_median: 24.297178508277508
    range_quantiles: [17.125232390530222, 24.297178508277508, 56.224700601420125]
    time_median_s: 0.274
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
    range_median: 66.47219540925326
    range_quantiles: [37.677564746625166, 66.47219540925326, 132.79996513287287]
    time_median_s: 0.236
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
    range_median: 131.72368719152405
    range_quantiles: [49.25326369212001, 131.72368719152405, 188.56040615202653]
    time_median_s: 0.191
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
    range_median: 87.76316357782535
    range_quantiles: [36.22106723152381, 87.76316357782535, 131.6796246633611]
    time_median_s: 0.23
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
    range_median: 58.57982461534324
    range_quantiles: [37.965997287365354, 58.57982461534324, 105.7164985922314]
    time_median_s: 0.214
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
    range_median: 135.76593307755851
    range_quantiles: [85.58550161170098, 135.76593307755851, 212.7995568983622]
    time_median_s: 0.212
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
    range_median: 110.37620591889363
    range_quantiles: [66.78276980216293, 110.37620591889363, 164.9529438861042]
    time_median_s: 0.194
  - design: 46
    locks: [2, 12, 14]
    rank: 23
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 160.71794901881103
    range_quantiles: [84.3794531803374, 160.71794901881103, 205.9936770141717]
    time_median_s: 0.219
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
    range_median: 145.8619547278646
    range_quantiles: [100.33184804314058, 145.8619547278646, 222.4097281510298]
    time_median_s: 0.197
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
    range_median: 170.5957712443097
    range_quantiles: [2.825843537176838, 170.5957712443097, 222.0161294268964]
    time_median_s: 0.232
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
    range_median: 3.559432215900785
    range_quantiles: [1.0497591577312397, 3.559432215900785, 5.616985275182967]
    time_median_s: 0.263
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
    range_median: 6.4552860354948844
    range_quantiles: [1.111410176067843, 6.4552860354948844, 8.804857920634149]
    time_median_s: 0.222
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
    range_median: 18.21459912817627
    range_quantiles: [3.9101496660581114, 18.21459912817627, 24.24637892167643]
    time_median_s: 0.235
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
    range_median: 29.558825881522473
    range_quantiles: [4.534407897528616, 29.558825881522473, 41.27067908899817]
    time_median_s: 0.238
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
    range_median: 21.254747520097634
    range_quantiles: [3.688699745917618, 21.254747520097634, 27.047793655334218]
    time_median_s: 0.194
  - design: 54
    locks: [4, 8, 10]
    rank: 66
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.7622533749829765
    range_quantiles: [5.6648951666312275, 7.7622533749829765, 14.552654275744878]
    time_median_s: 0.262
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
    range_median: 16.688256743609276
    range_quantiles: [8.840769437081136, 16.688256743609276, 27.337539529247486]
    time_median_s: 0.259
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
    range_median: 31.967157864640317
    range_quantiles: [11.65986422260988, 31.967157864640317, 47.431128319852206]
    time_median_s: 0.209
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
    range_median: 24.17632879057875
    range_quantiles: [10.097580517468975, 24.17632879057875, 34.35971747244806]
    time_median_s: 0.21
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
    range_median: 17.89641770494778
    range_quantiles: [12.70141016730141, 17.89641770494778, 29.64001260428001]
    time_median_s: 0.205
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
    range_median: 34.77065100599366
    range_quantiles: [22.903490697676933, 34.77065100599366, 46.71946515690313]
    time_median_s: 0.2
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
    range_median: 30.03555597275224
    range_quantiles: [20.41149746319751, 30.03555597275224, 47.20261029436085]
    time_median_s: 0.21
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
    range_median: 36.70700410085536
    range_quantiles: [25.870922471009557, 36.70700410085536, 48.40119450726514]
    time_median_s: 0.234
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
    range_median: 40.33654335802567
    range_quantiles: [30.701900958436603, 40.33654335802567, 54.26353018053813]
    time_median_s: 0.204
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
    range_median: 51.43907481602114
    range_quantiles: [2.222587688292426, 51.43907481602114, 54.51277219921264]
    time_median_s: 0.202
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
    range_median: 3.5504476888769103
    range_quantiles: [2.308913773434688, 3.5504476888769103, 4.31096938537489]
    time_median_s: 0.259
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
    range_median: 5.401160850544966
    range_quantiles: [2.433821476591127, 5.401160850544966, 7.192010914089019]
    time_median_s: 0.24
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
    range_median: 7.522186993173593
    range_quantiles: [2.830406095260557, 7.522186993173593, 11.332653652580374]
    time_median_s: 0.2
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
    range_median: 7.044213411230549
    range_quantiles: [2.78607873876578, 7.044213411230549, 8.97155989423995]
    time_median_s: 0.227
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
    range_median: 5.747111539989554
    range_quantiles: [4.49152979457326, 5.747111539989554, 8.256335938065481]
    time_median_s: 0.215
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
    range_median: 8.147295161430783
    range_quantiles: [4.949795831192539, 8.147295161430783, 10.401269928270043]
    time_median_s: 0.208
  - design: 70
    locks: [6, 10, 16]
    rank: 65
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.834331247942504
    range_quantiles: [5.507202270522721, 7.834331247942504, 10.475939734947536]
    time_median_s: 0.223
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
    range_median: 8.208378879853296
    range_quantiles: [6.934164314594625, 8.208378879853296, 10.832755681575714]
    time_median_s: 0.257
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
    range_median: 9.299603556836516
    range_quantiles: [6.993003033425776, 9.299603556836516, 12.058634968170383]
    time_median_s: 0.219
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
    range_median: 10.62633699613953
    range_quantiles: [7.44347715330104, 10.62633699613953, 11.060997428460123]
    time_median_s: 0.24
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
    range_median: 2.3112951922149167
    range_quantiles: [1.9931088916741853, 2.3112951922149167, 3.2039844344408164]
    time_median_s: 0.214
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
    range_median: 2.801603126771768
    range_quantiles: [2.0769981754695332, 2.801603126771768, 3.866665784071486]
    time_median_s: 0.23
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
    range_median: 2.9535975828799232
    range_quantiles: [2.087917342419676, 2.9535975828799232, 4.382841954652985]
    time_median_s: 0.238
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
    range_median: 3.0635281474087326
    range_quantiles: [2.7641183200947883, 3.0635281474087326, 4.191375865354045]
    time_median_s: 0.226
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
    range_median: 3.267308739674081
    range_quantiles: [2.8342871425371974, 3.267308739674081, 4.396660630368795]
    time_median_s: 0.23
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
    range_median: 4.433524793707065
    range_quantiles: [2.8874791852272916, 4.433524793707065, 5.464439546920175]
    time_median_s: 0.241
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
    range_median: 1.6038959125965422
    range_quantiles: [1.4111811681691455, 1.6038959125965422, 2.7656332349239383]
    time_median_s: 0.246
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
    range_median: 1.7146945040752044
    range_quantiles: [1.4493959562163314, 1.7146945040752044, 2.38940902218962]
    time_median_s: 0.289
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
    range_median: 1.9370710449778248
    range_quantiles: [1.6995963428327887, 1.9370710449778248, 2.3437180738295025]
    time_median_s: 0.268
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
    range_median: 1.4209869622119073
    range_quantiles: [1.3371791725170235, 1.4209869622119073, 1.971983751910728]
    time_median_s: 0.3
