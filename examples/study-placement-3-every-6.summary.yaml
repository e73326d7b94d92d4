---
tool: "lockplan study 0.1.0"
study: "placement-3-every-6"
file: "configs/studies/placement-3-every-6.yaml"
results: "build/study/placement-3-every-6.csv"
plans: 8160
designs_run: 680
targets: 6
measure: "cmi3"
range_unit: "ratio (1) of cmi3 (m^3/N^3): most compliant / stiffest plan"
quantiles: [0.1, 0.5, 0.9]
widest_range:
  - design: 102
    locks: [0, 10, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 5
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 5258.000636574266
    range_quantiles: [1730.0619334692276, 5258.000636574266, 6084.047625286946]
    time_median_s: 0.297
  - design: 103
    locks: [0, 10, 15]
    rank: 2
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4529.284641734
    range_quantiles: [1490.133060001268, 4529.284641734, 4775.354346674616]
    time_median_s: 0.285
  - design: 61
    locks: [0, 5, 13]
    rank: 3
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3864.0689202389
    range_quantiles: [497.9276015554464, 3864.0689202389, 8447.644137601052]
    time_median_s: 0.269
  - design: 81
    locks: [0, 7, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3671.2689604360176
    range_quantiles: [1164.765043215698, 3671.2689604360176, 6892.166318184738]
    time_median_s: 0.3
  - design: 108
    locks: [0, 11, 15]
    rank: 5
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3630.6516566112095
    range_quantiles: [1292.0190305538988, 3630.6516566112095, 3728.04059582899]
    time_median_s: 0.368
  - design: 71
    locks: [0, 6, 13]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3560.011655601906
    range_quantiles: [870.1909195696417, 3560.011655601906, 7625.822574237157]
    time_median_s: 0.28
  - design: 107
    locks: [0, 11, 14]
    rank: 7
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3559.7559274737464
    range_quantiles: [1037.1105934415064, 3559.7559274737464, 4053.8087389420402]
    time_median_s: 0.385
  - design: 96
    locks: [0, 9, 14]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3557.911178221275
    range_quantiles: [1858.1313407097393, 3557.911178221275, 6721.8585804002305]
    time_median_s: 0.271
  - design: 50
    locks: [0, 4, 13]
    rank: 9
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3254.5905685485423
    range_quantiles: [231.5437290308414, 3254.5905685485423, 6966.1521656281575]
    time_median_s: 0.299
  - design: 72
    locks: [0, 6, 14]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3214.4954991250875
    range_quantiles: [714.6912792776745, 3214.4954991250875, 6963.169409748462]
    time_median_s: 0.308
marked:
  - design: 91
    locks: [0, 8, 16]
    rank: 178
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 90.05142153320547
    range_quantiles: [50.967168605373054, 90.05142153320547, 161.62174007454615]
    time_median_s: 0.16
  - design: 49
    locks: [0, 4, 12]
    rank: 18
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2676.656548614489
    range_quantiles: [140.23461973259631, 2676.656548614489, 5459.542272969278]
    time_median_s: 0.364
designs:
  - design: 0
    locks: [0, 1, 2]
    rank: 444
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 8.871854794212968
    range_quantiles: [3.442465697652083, 8.871854794212968, 10.8229006930261]
    time_median_s: 0.498
  - design: 1
    locks: [0, 1, 3]
    rank: 367
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 17.186858645952036
    range_quantiles: [5.156001189646921, 17.186858645952036, 35.33930290004697]
    time_median_s: 0.423
  - design: 2
    locks: [0, 1, 4]
    rank: 273
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 37.553351408076
    range_quantiles: [6.488907845313758, 37.553351408076, 55.170601305323174]
    time_median_s: 0.361
  - design: 3
    locks: [0, 1, 5]
    rank: 213
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 65.24869151863349
    range_quantiles: [10.408233006190851, 65.24869151863349, 99.61754759512921]
    time_median_s: 0.316
  - design: 4
    locks: [0, 1, 6]
    rank: 180
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 88.49074437413645
    range_quantiles: [9.707940591719094, 88.49074437413645, 134.5547345762774]
    time_median_s: 0.323
  - design: 5
    locks: [0, 1, 7]
    rank: 152
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.07918854139521
    range_quantiles: [2.142897325274508, 118.07918854139521, 191.65604017005]
    time_median_s: 0.332
  - design: 6
    locks: [0, 1, 8]
    rank: 134
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 150.01273956213836
    range_quantiles: [2.083613865176185, 150.01273956213836, 240.11440682680282]
    time_median_s: 0.32
  - design: 7
    locks: [0, 1, 9]
    rank: 109
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 201.83567060137722
    range_quantiles: [2.1989674070821703, 201.83567060137722, 346.39718465165515]
    time_median_s: 0.307
  - design: 8
    locks: [0, 1, 10]
    rank: 85
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 264.76604369866277
    range_quantiles: [1.4410695899497559, 264.76604369866277, 710.9320920392968]
    time_median_s: 0.245
  - design: 9
    locks: [0, 1, 11]
    rank: 77
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 359.66033434482085
    range_quantiles: [1.440924418033509, 359.66033434482085, 771.5184233698039]
    time_median_s: 0.283
  - design: 10
    locks: [0, 1, 12]
    rank: 71
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 447.03467745703233
    range_quantiles: [1.1174222496060633, 447.03467745703233, 996.6348401124809]
    time_median_s: 0.276
  - design: 11
    locks: [0, 1, 13]
    rank: 67
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 499.3981075156881
    range_quantiles: [1.4111733308457683, 499.3981075156881, 1166.2788132068213]
    time_median_s: 0.387
  - design: 12
    locks: [0, 1, 14]
    rank: 51
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 898.2696697033975
    range_quantiles: [1.1205258026745015, 898.2696697033975, 1003.8514109992582]
    time_median_s: 0.541
  - design: 13
    locks: [0, 1, 15]
    rank: 62
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 596.1810458940921
    range_quantiles: [288.294272602433, 596.1810458940921, 609.6062818892498]
    time_median_s: 0.774
  - design: 14
    locks: [0, 1, 16]
    rank: 228
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 56.15286707666443
    range_quantiles: [34.57579833766462, 56.15286707666443, 59.88329220227076]
    time_median_s: 0.577
  - design: 15
    locks: [0, 2, 3]
    rank: 363
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 17.648173315173107
    range_quantiles: [1.1641664631782096, 17.648173315173107, 29.311029166445515]
    time_median_s: 0.349
  - design: 16
    locks: [0, 2, 4]
    rank: 259
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 43.86430182925585
    range_quantiles: [16.677436419058356, 43.86430182925585, 62.766981448690814]
    time_median_s: 0.358
  - design: 17
    locks: [0, 2, 5]
    rank: 179
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 89.37810555534578
    range_quantiles: [1.9084545887338935, 89.37810555534578, 144.23944154874766]
    time_median_s: 0.303
  - design: 18
    locks: [0, 2, 6]
    rank: 140
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 136.63468545768634
    range_quantiles: [2.3479318251977936, 136.63468545768634, 221.83731853754813]
    time_median_s: 0.316
  - design: 19
    locks: [0, 2, 7]
    rank: 110
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 200.52791444508858
    range_quantiles: [3.3043310770729795, 200.52791444508858, 330.801996493216]
    time_median_s: 0.277
  - design: 20
    locks: [0, 2, 8]
    rank: 84
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 265.11793482501645
    range_quantiles: [3.634955836071173, 265.11793482501645, 433.3057349417832]
    time_median_s: 0.312
  - design: 21
    locks: [0, 2, 9]
    rank: 78
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 357.92642195280087
    range_quantiles: [2.9672023123543396, 357.92642195280087, 708.2166648709705]
    time_median_s: 0.33
  - design: 22
    locks: [0, 2, 10]
    rank: 68
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 498.5747189111028
    range_quantiles: [1.4430493920182499, 498.5747189111028, 1295.69408700291]
    time_median_s: 0.255
  - design: 23
    locks: [0, 2, 11]
    rank: 55
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 714.9494597114915
    range_quantiles: [1.2365238946821264, 714.9494597114915, 1758.3525407348338]
    time_median_s: 0.254
  - design: 24
    locks: [0, 2, 12]
    rank: 50
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 956.7592339379026
    range_quantiles: [1.6705843870009294, 956.7592339379026, 2666.5498447914606]
    time_median_s: 0.275
  - design: 25
    locks: [0, 2, 13]
    rank: 42
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1173.3239620759516
    range_quantiles: [1.471489622931552, 1173.3239620759516, 3309.9354494201493]
    time_median_s: 0.353
  - design: 26
    locks: [0, 2, 14]
    rank: 49
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 977.962842270154
    range_quantiles: [1.022153626650314, 977.962842270154, 2284.060725099468]
    time_median_s: 0.58
  - design: 27
    locks: [0, 2, 15]
    rank: 38
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1371.6308433217328
    range_quantiles: [664.8829322569406, 1371.6308433217328, 1381.8903014754978]
    time_median_s: 0.709
  - design: 28
    locks: [0, 2, 16]
    rank: 272
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 38.19236415130861
    range_quantiles: [1.0038355813773217, 38.19236415130861, 40.936965210127624]
    time_median_s: 0.523
  - design: 29
    locks: [0, 3, 4]
    rank: 276
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 37.06770004018315
    range_quantiles: [1.7829123373261513, 37.06770004018315, 58.337503428962656]
    time_median_s: 0.33
  - design: 30
    locks: [0, 3, 5]
    rank: 183
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 85.09004322478185
    range_quantiles: [2.3344250409878504, 85.09004322478185, 117.27078738136008]
    time_median_s: 0.32
  - design: 31
    locks: [0, 3, 6]
    rank: 129
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 162.16400811494734
    range_quantiles: [3.3374881469228455, 162.16400811494734, 238.37951798892485]
    time_median_s: 0.312
  - design: 32
    locks: [0, 3, 7]
    rank: 82
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 271.917023894247
    range_quantiles: [6.451206506396978, 271.917023894247, 414.08753727149474]
    time_median_s: 0.318
  - design: 33
    locks: [0, 3, 8]
    rank: 73
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 375.4683988871322
    range_quantiles: [7.588463799411867, 375.4683988871322, 633.5523232749089]
    time_median_s: 0.336
  - design: 34
    locks: [0, 3, 9]
    rank: 64
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 565.2388846743211
    range_quantiles: [7.339466594313571, 565.2388846743211, 1006.1812769493228]
    time_median_s: 0.263
  - design: 35
    locks: [0, 3, 10]
    rank: 53
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 844.2317800782656
    range_quantiles: [11.961034020449715, 844.2317800782656, 1780.3528916835585]
    time_median_s: 0.251
  - design: 36
    locks: [0, 3, 11]
    rank: 39
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1328.5057789693456
    range_quantiles: [14.123781592357675, 1328.5057789693456, 2681.5400947213852]
    time_median_s: 0.256
  - design: 37
    locks: [0, 3, 12]
    rank: 34
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1695.9708641245977
    range_quantiles: [15.973698023000324, 1695.9708641245977, 3772.625818230777]
    time_median_s: 0.291
  - design: 38
    locks: [0, 3, 13]
    rank: 24
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2248.5944838699766
    range_quantiles: [16.185725023891635, 2248.5944838699766, 5863.608042352293]
    time_median_s: 0.368
  - design: 39
    locks: [0, 3, 14]
    rank: 28
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2083.6747689930485
    range_quantiles: [1.094631634594983, 2083.6747689930485, 4450.116652511047]
    time_median_s: 0.415
  - design: 40
    locks: [0, 3, 15]
    rank: 40
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1283.4695108276549
    range_quantiles: [0.9862479534060586, 1283.4695108276549, 2647.5494960902683]
    time_median_s: 0.354
  - design: 41
    locks: [0, 3, 16]
    rank: 360
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 18.26311979131538
    range_quantiles: [0.9993919338811235, 18.26311979131538, 26.419689525587213]
    time_median_s: 0.206
  - design: 42
    locks: [0, 4, 5]
    rank: 223
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.96181103015111
    range_quantiles: [2.4256411720246938, 58.96181103015111, 86.41350969415112]
    time_median_s: 0.292
  - design: 43
    locks: [0, 4, 6]
    rank: 155
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 114.46451444098695
    range_quantiles: [5.428923462125272, 114.46451444098695, 173.19725287389187]
    time_median_s: 0.339
  - design: 44
    locks: [0, 4, 7]
    rank: 102
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 218.02152090000095
    range_quantiles: [10.754585193089882, 218.02152090000095, 307.2994486700711]
    time_median_s: 0.268
  - design: 45
    locks: [0, 4, 8]
    rank: 75
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 372.4930505632641
    range_quantiles: [19.839151423844715, 372.4930505632641, 610.1277610073299]
    time_median_s: 0.293
  - design: 46
    locks: [0, 4, 9]
    rank: 57
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 644.2813834157761
    range_quantiles: [31.115885803197777, 644.2813834157761, 1092.346302954402]
    time_median_s: 0.297
  - design: 47
    locks: [0, 4, 10]
    rank: 44
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1048.346077126393
    range_quantiles: [52.71764428414304, 1048.346077126393, 2173.617229362039]
    time_median_s: 0.222
  - design: 48
    locks: [0, 4, 11]
    rank: 32
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1842.1650995223165
    range_quantiles: [83.75581590304654, 1842.1650995223165, 3526.5966024487107]
    time_median_s: 0.315
  - design: 49
    locks: [0, 4, 12]
    rank: 18
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2676.656548614489
    range_quantiles: [140.23461973259631, 2676.656548614489, 5459.542272969278]
    time_median_s: 0.364
  - design: 50
    locks: [0, 4, 13]
    rank: 9
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3254.5905685485423
    range_quantiles: [231.5437290308414, 3254.5905685485423, 6966.1521656281575]
    time_median_s: 0.299
  - design: 51
    locks: [0, 4, 14]
    rank: 15
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2908.4909292963766
    range_quantiles: [194.94010340984045, 2908.4909292963766, 5758.50880092429]
    time_median_s: 0.347
  - design: 52
    locks: [0, 4, 15]
    rank: 31
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1878.7380108558762
    range_quantiles: [136.91230081559158, 1878.7380108558762, 3572.3830862506034]
    time_median_s: 0.27
  - design: 53
    locks: [0, 4, 16]
    rank: 303
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 29.47142912973662
    range_quantiles: [1.9463987050563492, 29.47142912973662, 44.07472976018685]
    time_median_s: 0.17
  - design: 54
    locks: [0, 5, 6]
    rank: 203
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 76.25610959749024
    range_quantiles: [2.19262715128451, 76.25610959749024, 111.77062908808354]
    time_median_s: 0.319
  - design: 55
    locks: [0, 5, 7]
    rank: 139
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 137.7268555350602
    range_quantiles: [4.263642761894543, 137.7268555350602, 236.67915094372336]
    time_median_s: 0.305
  - design: 56
    locks: [0, 5, 8]
    rank: 81
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 283.5294862083001
    range_quantiles: [9.305521079013355, 283.5294862083001, 410.75486707434425]
    time_median_s: 0.299
  - design: 57
    locks: [0, 5, 9]
    rank: 66
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 524.8002979960966
    range_quantiles: [17.17719606118403, 524.8002979960966, 817.7432080349777]
    time_median_s: 0.254
  - design: 58
    locks: [0, 5, 10]
    rank: 48
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 996.0428968120228
    range_quantiles: [29.734219008073907, 996.0428968120228, 1808.2096429609944]
    time_median_s: 0.222
  - design: 59
    locks: [0, 5, 11]
    rank: 33
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1799.081881495781
    range_quantiles: [50.00177117522897, 1799.081881495781, 3703.818564636751]
    time_median_s: 0.227
  - design: 60
    locks: [0, 5, 12]
    rank: 14
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3023.8557491653755
    range_quantiles: [467.57446955184105, 3023.8557491653755, 6116.309363160978]
    time_median_s: 0.273
  - design: 61
    locks: [0, 5, 13]
    rank: 3
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3864.0689202389
    range_quantiles: [497.9276015554464, 3864.0689202389, 8447.644137601052]
    time_median_s: 0.269
  - design: 62
    locks: [0, 5, 14]
    rank: 11
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3200.7921076999755
    range_quantiles: [394.34214054027797, 3200.7921076999755, 6301.336077725595]
    time_median_s: 0.296
  - design: 63
    locks: [0, 5, 15]
    rank: 27
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2092.0711407039253
    range_quantiles: [290.1658914697625, 2092.0711407039253, 4015.154211924736]
    time_median_s: 0.284
  - design: 64
    locks: [0, 5, 16]
    rank: 269
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 39.72035708542984
    range_quantiles: [5.366636356953364, 39.72035708542984, 63.95913193564606]
    time_median_s: 0.157
  - design: 65
    locks: [0, 6, 7]
    rank: 175
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 94.61516185656642
    range_quantiles: [2.1280096045022447, 94.61516185656642, 147.66982836372046]
    time_median_s: 0.25
  - design: 66
    locks: [0, 6, 8]
    rank: 119
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 175.2114618303701
    range_quantiles: [4.477104720594763, 175.2114618303701, 277.6426813271712]
    time_median_s: 0.293
  - design: 67
    locks: [0, 6, 9]
    rank: 79
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 355.820907973056
    range_quantiles: [8.485284373404241, 355.820907973056, 613.045109062512]
    time_median_s: 0.268
  - design: 68
    locks: [0, 6, 10]
    rank: 54
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 731.8210908643096
    range_quantiles: [19.52046603169035, 731.8210908643096, 1367.442471153349]
    time_median_s: 0.243
  - design: 69
    locks: [0, 6, 11]
    rank: 36
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1450.783047582287
    range_quantiles: [37.52674761747824, 1450.783047582287, 2790.327853915986]
    time_median_s: 0.3
  - design: 70
    locks: [0, 6, 12]
    rank: 17
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2743.6044706845523
    range_quantiles: [735.0457818406327, 2743.6044706845523, 5447.802112742654]
    time_median_s: 0.283
  - design: 71
    locks: [0, 6, 13]
    rank: 6
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3560.011655601906
    range_quantiles: [870.1909195696417, 3560.011655601906, 7625.822574237157]
    time_median_s: 0.28
  - design: 72
    locks: [0, 6, 14]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3214.4954991250875
    range_quantiles: [714.6912792776745, 3214.4954991250875, 6963.169409748462]
    time_median_s: 0.308
  - design: 73
    locks: [0, 6, 15]
    rank: 22
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2366.151503702501
    range_quantiles: [506.0341911128069, 2366.151503702501, 4380.477598937953]
    time_median_s: 0.219
  - design: 74
    locks: [0, 6, 16]
    rank: 233
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 54.13048058413288
    range_quantiles: [12.60295827044919, 54.13048058413288, 87.44391266822755]
    time_median_s: 0.146
  - design: 75
    locks: [0, 7, 8]
    rank: 148
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 119.90468446353283
    range_quantiles: [2.4320000531826533, 119.90468446353283, 195.45102155344958]
    time_median_s: 0.296
  - design: 76
    locks: [0, 7, 9]
    rank: 97
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 221.70797769759096
    range_quantiles: [4.2364985376476945, 221.70797769759096, 396.8089202803438]
    time_median_s: 0.242
  - design: 77
    locks: [0, 7, 10]
    rank: 69
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 481.8719074351401
    range_quantiles: [9.934265173369694, 481.8719074351401, 906.972008065338]
    time_median_s: 0.251
  - design: 78
    locks: [0, 7, 11]
    rank: 46
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1036.971697240211
    range_quantiles: [472.83741969034605, 1036.971697240211, 1968.4039984952901]
    time_median_s: 0.233
  - design: 79
    locks: [0, 7, 12]
    rank: 29
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2077.2291127961475
    range_quantiles: [831.4107933347726, 2077.2291127961475, 5046.013037510494]
    time_median_s: 0.287
  - design: 80
    locks: [0, 7, 13]
    rank: 12
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3179.30103551106
    range_quantiles: [1225.0997241717207, 3179.30103551106, 7201.334996610015]
    time_median_s: 0.307
  - design: 81
    locks: [0, 7, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3671.2689604360176
    range_quantiles: [1164.765043215698, 3671.2689604360176, 6892.166318184738]
    time_median_s: 0.3
  - design: 82
    locks: [0, 7, 15]
    rank: 21
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2373.6938972014837
    range_quantiles: [826.9702836793324, 2373.6938972014837, 4862.627224405885]
    time_median_s: 0.269
  - design: 83
    locks: [0, 7, 16]
    rank: 209
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 69.9201049966912
    range_quantiles: [28.062502852632957, 69.9201049966912, 118.6478453933872]
    time_median_s: 0.153
  - design: 84
    locks: [0, 8, 9]
    rank: 132
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 153.21009328550016
    range_quantiles: [2.3924780004696813, 153.21009328550016, 292.25442888401136]
    time_median_s: 0.244
  - design: 85
    locks: [0, 8, 10]
    rank: 74
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 372.8832765773479
    range_quantiles: [267.60117904885357, 372.8832765773479, 631.6733420024179]
    time_median_s: 0.299
  - design: 86
    locks: [0, 8, 11]
    rank: 56
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 674.1934226377867
    range_quantiles: [440.687552333979, 674.1934226377867, 1578.1157105057275]
    time_median_s: 0.272
  - design: 87
    locks: [0, 8, 12]
    rank: 37
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1373.3771180307576
    range_quantiles: [760.9652238851003, 1373.3771180307576, 3184.1107945940175]
    time_median_s: 0.296
  - design: 88
    locks: [0, 8, 13]
    rank: 20
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2467.2085354130577
    range_quantiles: [1859.6780905538262, 2467.2085354130577, 6404.96156062675]
    time_median_s: 0.322
  - design: 89
    locks: [0, 8, 14]
    rank: 13
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3076.3540772366705
    range_quantiles: [1579.9959781675625, 3076.3540772366705, 6967.407983099951]
    time_median_s: 0.286
  - design: 90
    locks: [0, 8, 15]
    rank: 26
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2125.0478774033254
    range_quantiles: [1221.1254594456436, 2125.0478774033254, 5369.636585357764]
    time_median_s: 0.287
  - design: 91
    locks: [0, 8, 16]
    rank: 178
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 90.05142153320547
    range_quantiles: [50.967168605373054, 90.05142153320547, 161.62174007454615]
    time_median_s: 0.16
  - design: 92
    locks: [0, 9, 10]
    rank: 100
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 219.03948683351555
    range_quantiles: [2.3680321054271545, 219.03948683351555, 500.7772373843412]
    time_median_s: 0.25
  - design: 93
    locks: [0, 9, 11]
    rank: 61
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 606.0514466356608
    range_quantiles: [455.8361459525515, 606.0514466356608, 1001.5745174164686]
    time_median_s: 0.235
  - design: 94
    locks: [0, 9, 12]
    rank: 41
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1268.6727631463975
    range_quantiles: [949.8117006276095, 1268.6727631463975, 2224.813400858661]
    time_median_s: 0.29
  - design: 95
    locks: [0, 9, 13]
    rank: 16
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2766.0417824008223
    range_quantiles: [1819.7992808379504, 2766.0417824008223, 6355.009521050515]
    time_median_s: 0.329
  - design: 96
    locks: [0, 9, 14]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3557.911178221275
    range_quantiles: [1858.1313407097393, 3557.911178221275, 6721.8585804002305]
    time_median_s: 0.271
  - design: 97
    locks: [0, 9, 15]
    rank: 23
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2280.720008488487
    range_quantiles: [1440.072274404211, 2280.720008488487, 4956.616099122239]
    time_median_s: 0.28
  - design: 98
    locks: [0, 9, 16]
    rank: 136
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 145.840420253527
    range_quantiles: [88.9715840072034, 145.840420253527, 269.2272582811363]
    time_median_s: 0.157
  - design: 99
    locks: [0, 10, 11]
    rank: 80
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 303.48720731989
    range_quantiles: [1.6009642342481851, 303.48720731989, 682.0462417812346]
    time_median_s: 0.275
  - design: 100
    locks: [0, 10, 12]
    rank: 45
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1037.3195891992114
    range_quantiles: [585.4615363565338, 1037.3195891992114, 1452.444753468356]
    time_median_s: 0.291
  - design: 101
    locks: [0, 10, 13]
    rank: 19
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2580.272492334607
    range_quantiles: [1458.9676454941716, 2580.272492334607, 5019.61332186546]
    time_median_s: 0.366
  - design: 102
    locks: [0, 10, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 5
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 5258.000636574266
    range_quantiles: [1730.0619334692276, 5258.000636574266, 6084.047625286946]
    time_median_s: 0.297
  - design: 103
    locks: [0, 10, 15]
    rank: 2
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4529.284641734
    range_quantiles: [1490.133060001268, 4529.284641734, 4775.354346674616]
    time_median_s: 0.285
  - design: 104
    locks: [0, 10, 16]
    rank: 76
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 359.77034854882834
    range_quantiles: [172.04386992460044, 359.77034854882834, 388.6561819855494]
    time_median_s: 0.156
  - design: 105
    locks: [0, 11, 12]
    rank: 52
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 892.8666269526835
    range_quantiles: [2.8541324007878455, 892.8666269526835, 1229.8005876575542]
    time_median_s: 0.281
  - design: 106
    locks: [0, 11, 13]
    rank: 35
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1505.211657001547
    range_quantiles: [1.4091894217422183, 1505.211657001547, 2669.5724580069477]
    time_median_s: 0.352
  - design: 107
    locks: [0, 11, 14]
    rank: 7
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3559.7559274737464
    range_quantiles: [1037.1105934415064, 3559.7559274737464, 4053.8087389420402]
    time_median_s: 0.385
  - design: 108
    locks: [0, 11, 15]
    rank: 5
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3630.6516566112095
    range_quantiles: [1292.0190305538988, 3630.6516566112095, 3728.04059582899]
    time_median_s: 0.368
  - design: 109
    locks: [0, 11, 16]
    rank: 70
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 463.24342018898574
    range_quantiles: [217.446561828221, 463.24342018898574, 502.4262481764388]
    time_median_s: 0.179
  - design: 110
    locks: [0, 12, 13]
    rank: 43
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1155.761193853841
    range_quantiles: [2.542250628438152, 1155.761193853841, 1398.1162715887915]
    time_median_s: 0.427
  - design: 111
    locks: [0, 12, 14]
    rank: 30
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2026.7268685388733
    range_quantiles: [843.1700624718239, 2026.7268685388733, 3246.9480128545206]
    time_median_s: 0.364
  - design: 112
    locks: [0, 12, 15]
    rank: 25
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2175.1713577864602
    range_quantiles: [829.7214563294847, 2175.1713577864602, 2397.2493209078484]
    time_median_s: 0.386
  - design: 113
    locks: [0, 12, 16]
    rank: 63
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 592.0005909721539
    range_quantiles: [267.328490874313, 592.0005909721539, 706.1460138960628]
    time_median_s: 0.183
  - design: 114
    locks: [0, 13, 14]
    rank: 47
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1003.347750583323
    range_quantiles: [1.2528769136630529, 1003.347750583323, 1068.549754549909]
    time_median_s: 0.407
  - design: 115
    locks: [0, 13, 15]
    rank: 58
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 615.1983245812893
    range_quantiles: [1.0130658628242193, 615.1983245812893, 2143.8403554369397]
    time_median_s: 0.313
  - design: 116
    locks: [0, 13, 16]
    rank: 59
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 614.1590030941276
    range_quantiles: [1.0108224794591403, 614.1590030941276, 655.9456270922595]
    time_median_s: 0.216
  - design: 117
    locks: [0, 14, 15]
    rank: 60
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 607.353566414174
    range_quantiles: [1.4602994716784274, 607.353566414174, 706.2472743813033]
    time_median_s: 0.388
  - design: 118
    locks: [0, 14, 16]
    rank: 65
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 561.8557990067825
    range_quantiles: [249.76642584308482, 561.8557990067825, 572.1390005076053]
    time_median_s: 0.312
  - design: 119
    locks: [0, 15, 16]
    rank: 72
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 409.1953661534878
    range_quantiles: [146.10748718784578, 409.1953661534878, 474.60934698069866]
    time_median_s: 0.366
  - design: 120
    locks: [1, 2, 3]
    rank: 542
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.00505208822256
    range_quantiles: [1.063096689718107, 4.00505208822256, 4.482021973229516]
    time_median_s: 0.364
  - design: 121
    locks: [1, 2, 4]
    rank: 499
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.75559710592682
    range_quantiles: [2.381260450427733, 5.75559710592682, 7.580529755361111]
    time_median_s: 0.349
  - design: 122
    locks: [1, 2, 5]
    rank: 463
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.926280614255405
    range_quantiles: [1.3445968268466104, 7.926280614255405, 10.784229264296863]
    time_median_s: 0.324
  - design: 123
    locks: [1, 2, 6]
    rank: 419
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.191822090127614
    range_quantiles: [1.4102131518397623, 11.191822090127614, 17.913483803196847]
    time_median_s: 0.318
  - design: 124
    locks: [1, 2, 7]
    rank: 373
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.781815354460432
    range_quantiles: [1.6256327380888507, 15.781815354460432, 22.46506418557819]
    time_median_s: 0.331
  - design: 125
    locks: [1, 2, 8]
    rank: 348
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.164825958672875
    range_quantiles: [1.4263024136831988, 20.164825958672875, 32.46787288777995]
    time_median_s: 0.32
  - design: 126
    locks: [1, 2, 9]
    rank: 308
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.27474632077096
    range_quantiles: [2.2858458650195614, 28.27474632077096, 53.15506689465426]
    time_median_s: 0.264
  - design: 127
    locks: [1, 2, 10]
    rank: 271
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 38.72763931753843
    range_quantiles: [1.6068558754590236, 38.72763931753843, 77.84237723801195]
    time_median_s: 0.286
  - design: 128
    locks: [1, 2, 11]
    rank: 225
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 58.076963476719484
    range_quantiles: [2.076637987971686, 58.076963476719484, 100.1079896434008]
    time_median_s: 0.28
  - design: 129
    locks: [1, 2, 12]
    rank: 185
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 84.42047495752504
    range_quantiles: [1.329749487263447, 84.42047495752504, 168.6987471531257]
    time_median_s: 0.27
  - design: 130
    locks: [1, 2, 13]
    rank: 90
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 236.68425664426076
    range_quantiles: [69.1685440495371, 236.68425664426076, 255.98645396525748]
    time_median_s: 0.353
  - design: 131
    locks: [1, 2, 14]
    rank: 87
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 250.17719604656028
    range_quantiles: [97.29028564235449, 250.17719604656028, 271.9750117442771]
    time_median_s: 0.474
  - design: 132
    locks: [1, 2, 15]
    rank: 117
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 181.95290908929155
    range_quantiles: [78.00651497707547, 181.95290908929155, 189.88181725634536]
    time_median_s: 0.587
  - design: 133
    locks: [1, 2, 16]
    rank: 160
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 5
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 109.23190271087711
    range_quantiles: [54.342707571926674, 109.23190271087711, 114.83808281154221]
    time_median_s: 0.516
  - design: 134
    locks: [1, 3, 4]
    rank: 493
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.942756630374961
    range_quantiles: [1.7574985035205362, 5.942756630374961, 7.191198044537559]
    time_median_s: 0.322
  - design: 135
    locks: [1, 3, 5]
    rank: 460
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.197009346204158
    range_quantiles: [2.719925259681616, 8.197009346204158, 11.929932246108661]
    time_median_s: 0.357
  - design: 136
    locks: [1, 3, 6]
    rank: 409
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.961943040222348
    range_quantiles: [4.171971867548712, 11.961943040222348, 16.968757355031396]
    time_median_s: 0.317
  - design: 137
    locks: [1, 3, 7]
    rank: 364
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.444703091527877
    range_quantiles: [6.012326430193473, 17.444703091527877, 24.43281908081009]
    time_median_s: 0.283
  - design: 138
    locks: [1, 3, 8]
    rank: 333
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.505248366624652
    range_quantiles: [8.01099667751898, 23.505248366624652, 34.41958912228179]
    time_median_s: 0.281
  - design: 139
    locks: [1, 3, 9]
    rank: 289
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.49453663105582
    range_quantiles: [11.592354216325031, 34.49453663105582, 55.65600501998856]
    time_median_s: 0.292
  - design: 140
    locks: [1, 3, 10]
    rank: 244
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.26052722173942
    range_quantiles: [15.735992492416965, 49.26052722173942, 79.87273243046018]
    time_median_s: 0.327
  - design: 141
    locks: [1, 3, 11]
    rank: 192
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.96439058672492
    range_quantiles: [19.92525230009697, 80.96439058672492, 130.11635026343606]
    time_median_s: 0.306
  - design: 142
    locks: [1, 3, 12]
    rank: 146
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 120.66422430978612
    range_quantiles: [28.867676468506797, 120.66422430978612, 211.15494255383442]
    time_median_s: 0.278
  - design: 143
    locks: [1, 3, 13]
    rank: 112
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 197.03188723262485
    range_quantiles: [51.16251608712018, 197.03188723262485, 436.21606826203396]
    time_median_s: 0.316
  - design: 144
    locks: [1, 3, 14]
    rank: 91
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 235.1102558768209
    range_quantiles: [77.12026855270179, 235.1102558768209, 383.37798564930335]
    time_median_s: 0.243
  - design: 145
    locks: [1, 3, 15]
    rank: 125
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 170.58701843707593
    range_quantiles: [55.490794627570985, 170.58701843707593, 324.5450309859707]
    time_median_s: 0.351
  - design: 146
    locks: [1, 3, 16]
    rank: 173
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 98.36611151634315
    range_quantiles: [34.55278417975438, 98.36611151634315, 177.53403619905018]
    time_median_s: 0.459
  - design: 147
    locks: [1, 4, 5]
    rank: 457
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.295449952145844
    range_quantiles: [1.7013729581317063, 8.295449952145844, 12.515977359338349]
    time_median_s: 0.361
  - design: 148
    locks: [1, 4, 6]
    rank: 413
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.637498620031932
    range_quantiles: [2.573250542985436, 11.637498620031932, 16.361620829640362]
    time_median_s: 0.378
  - design: 149
    locks: [1, 4, 7]
    rank: 365
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.386674595626694
    range_quantiles: [3.4942265844860185, 17.386674595626694, 28.777849466191878]
    time_median_s: 0.316
  - design: 150
    locks: [1, 4, 8]
    rank: 324
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.43899943809503
    range_quantiles: [5.229549908703024, 24.43899943809503, 38.6865428858871]
    time_median_s: 0.282
  - design: 151
    locks: [1, 4, 9]
    rank: 279
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.44500147454383
    range_quantiles: [7.759852096070471, 36.44500147454383, 61.024020038115275]
    time_median_s: 0.3
  - design: 152
    locks: [1, 4, 10]
    rank: 227
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 56.17792982365139
    range_quantiles: [12.42718135888071, 56.17792982365139, 98.47365667663414]
    time_median_s: 0.363
  - design: 153
    locks: [1, 4, 11]
    rank: 176
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 93.54903229967411
    range_quantiles: [17.916920964202944, 93.54903229967411, 179.3329552320784]
    time_median_s: 0.297
  - design: 154
    locks: [1, 4, 12]
    rank: 138
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 145.41585890396956
    range_quantiles: [28.657210336887847, 145.41585890396956, 259.36176724977946]
    time_median_s: 0.269
  - design: 155
    locks: [1, 4, 13]
    rank: 92
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 234.6254790534336
    range_quantiles: [48.20774741460944, 234.6254790534336, 388.9963117172042]
    time_median_s: 0.265
  - design: 156
    locks: [1, 4, 14]
    rank: 83
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 271.43331486938285
    range_quantiles: [54.58163531730703, 271.43331486938285, 432.84440686420777]
    time_median_s: 0.281
  - design: 157
    locks: [1, 4, 15]
    rank: 108
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 201.99690450824116
    range_quantiles: [46.24198105479746, 201.99690450824116, 337.09980565396495]
    time_median_s: 0.303
  - design: 158
    locks: [1, 4, 16]
    rank: 150
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.2550813686261
    range_quantiles: [25.332301883857355, 118.2550813686261, 189.94333095570002]
    time_median_s: 0.29
  - design: 159
    locks: [1, 5, 6]
    rank: 423
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.899455013434173
    range_quantiles: [1.9197658475926178, 10.899455013434173, 17.368185507790855]
    time_median_s: 0.37
  - design: 160
    locks: [1, 5, 7]
    rank: 375
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.720794051553469
    range_quantiles: [2.6468552236719125, 15.720794051553469, 29.70733792732389]
    time_median_s: 0.357
  - design: 161
    locks: [1, 5, 8]
    rank: 327
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.186200551584495
    range_quantiles: [4.336908667873825, 24.186200551584495, 35.44585078127925]
    time_median_s: 0.376
  - design: 162
    locks: [1, 5, 9]
    rank: 278
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.67301349804339
    range_quantiles: [5.457925738008722, 36.67301349804339, 55.138919007653634]
    time_median_s: 0.382
  - design: 163
    locks: [1, 5, 10]
    rank: 232
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 54.309678923555964
    range_quantiles: [8.022954381217621, 54.309678923555964, 101.84813247252549]
    time_median_s: 0.308
  - design: 164
    locks: [1, 5, 11]
    rank: 186
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 83.99330015543445
    range_quantiles: [13.636641717245913, 83.99330015543445, 151.3275300935303]
    time_median_s: 0.309
  - design: 165
    locks: [1, 5, 12]
    rank: 133
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 151.44104219211832
    range_quantiles: [24.953831855174933, 151.44104219211832, 229.787803178396]
    time_median_s: 0.32
  - design: 166
    locks: [1, 5, 13]
    rank: 99
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 219.43420884979523
    range_quantiles: [25.162040530360628, 219.43420884979523, 399.3192626992591]
    time_median_s: 0.284
  - design: 167
    locks: [1, 5, 14]
    rank: 86
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 253.13954971143104
    range_quantiles: [28.239454875789942, 253.13954971143104, 423.17047958123345]
    time_median_s: 0.281
  - design: 168
    locks: [1, 5, 15]
    rank: 111
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 197.6986088088398
    range_quantiles: [25.43090995329022, 197.6986088088398, 325.6381732674704]
    time_median_s: 0.27
  - design: 169
    locks: [1, 5, 16]
    rank: 145
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 121.63920172910147
    range_quantiles: [18.601003224762092, 121.63920172910147, 200.44360234066153]
    time_median_s: 0.279
  - design: 170
    locks: [1, 6, 7]
    rank: 387
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.794626556962502
    range_quantiles: [1.770559550622894, 13.794626556962502, 23.085440097166067]
    time_median_s: 0.405
  - design: 171
    locks: [1, 6, 8]
    rank: 341
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 22.006397336206614
    range_quantiles: [2.6046199769323946, 22.006397336206614, 36.454579475555256]
    time_median_s: 0.318
  - design: 172
    locks: [1, 6, 9]
    rank: 290
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 33.99929806372891
    range_quantiles: [4.019832945820515, 33.99929806372891, 51.09033194055515]
    time_median_s: 0.323
  - design: 173
    locks: [1, 6, 10]
    rank: 234
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 53.985870670226184
    range_quantiles: [6.158664352760736, 53.985870670226184, 85.96303023832708]
    time_median_s: 0.323
  - design: 174
    locks: [1, 6, 11]
    rank: 193
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.94721390947888
    range_quantiles: [10.150603219264262, 80.94721390947888, 125.5669849281265]
    time_median_s: 0.35
  - design: 175
    locks: [1, 6, 12]
    rank: 141
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 131.69400682276117
    range_quantiles: [33.18362661794895, 131.69400682276117, 223.85764737154776]
    time_median_s: 0.318
  - design: 176
    locks: [1, 6, 13]
    rank: 113
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 192.1122297685437
    range_quantiles: [42.56381714546404, 192.1122297685437, 327.44796879879755]
    time_median_s: 0.28
  - design: 177
    locks: [1, 6, 14]
    rank: 95
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 227.12612608758175
    range_quantiles: [44.32555744195878, 227.12612608758175, 378.29050500986284]
    time_median_s: 0.289
  - design: 178
    locks: [1, 6, 15]
    rank: 115
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 188.7209639169932
    range_quantiles: [39.93379584020073, 188.7209639169932, 314.46424934998817]
    time_median_s: 0.248
  - design: 179
    locks: [1, 6, 16]
    rank: 144
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 122.55293875021724
    range_quantiles: [31.140679753930833, 122.55293875021724, 211.7965296459857]
    time_median_s: 0.339
  - design: 180
    locks: [1, 7, 8]
    rank: 355
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.046546527186994
    range_quantiles: [1.2097003257610235, 19.046546527186994, 27.55350845996046]
    time_median_s: 0.349
  - design: 181
    locks: [1, 7, 9]
    rank: 304
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.371704312781713
    range_quantiles: [1.2124298320925535, 29.371704312781713, 44.28848345874032]
    time_median_s: 0.314
  - design: 182
    locks: [1, 7, 10]
    rank: 249
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.115777378619974
    range_quantiles: [1.4042453917402313, 47.115777378619974, 72.77177592943055]
    time_median_s: 0.329
  - design: 183
    locks: [1, 7, 11]
    rank: 199
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.7830609365915
    range_quantiles: [33.983017175238004, 78.7830609365915, 138.5775494077805]
    time_median_s: 0.314
  - design: 184
    locks: [1, 7, 12]
    rank: 153
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 117.71778534468721
    range_quantiles: [44.20692106564222, 117.71778534468721, 197.74308063704808]
    time_median_s: 0.308
  - design: 185
    locks: [1, 7, 13]
    rank: 121
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 173.4494229307934
    range_quantiles: [62.00256953557561, 173.4494229307934, 297.4923710031385]
    time_median_s: 0.279
  - design: 186
    locks: [1, 7, 14]
    rank: 106
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 208.45391882485188
    range_quantiles: [72.49511879275101, 208.45391882485188, 355.95031628650423]
    time_median_s: 0.237
  - design: 187
    locks: [1, 7, 15]
    rank: 122
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 173.2065081412497
    range_quantiles: [63.58243957351471, 173.2065081412497, 382.1036210862889]
    time_median_s: 0.27
  - design: 188
    locks: [1, 7, 16]
    rank: 149
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.3645266622687
    range_quantiles: [48.87474363976015, 118.3645266622687, 213.38483022483655]
    time_median_s: 0.253
  - design: 189
    locks: [1, 8, 9]
    rank: 313
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 26.152982299750857
    range_quantiles: [1.2350855747712635, 26.152982299750857, 39.31358111486697]
    time_median_s: 0.362
  - design: 190
    locks: [1, 8, 10]
    rank: 270
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 39.623989088539794
    range_quantiles: [1.2820816506663468, 39.623989088539794, 66.44823139930979]
    time_median_s: 0.291
  - design: 191
    locks: [1, 8, 11]
    rank: 212
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 65.54010215580037
    range_quantiles: [40.7460146352223, 65.54010215580037, 107.99321061868564]
    time_median_s: 0.23
  - design: 192
    locks: [1, 8, 12]
    rank: 163
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.45671583194813
    range_quantiles: [62.41095496384227, 105.45671583194813, 176.71952675719342]
    time_median_s: 0.209
  - design: 193
    locks: [1, 8, 13]
    rank: 130
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 155.66973496498528
    range_quantiles: [87.28968072433172, 155.66973496498528, 275.27515592050395]
    time_median_s: 0.266
  - design: 194
    locks: [1, 8, 14]
    rank: 114
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 191.95588800091906
    range_quantiles: [116.80156850888883, 191.95588800091906, 340.9984942574453]
    time_median_s: 0.25
  - design: 195
    locks: [1, 8, 15]
    rank: 120
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 173.75469742528492
    range_quantiles: [92.105754609127, 173.75469742528492, 316.42677843077524]
    time_median_s: 0.266
  - design: 196
    locks: [1, 8, 16]
    rank: 151
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.10262006917586
    range_quantiles: [74.33827169087756, 118.10262006917586, 215.77322779427143]
    time_median_s: 0.262
  - design: 197
    locks: [1, 9, 10]
    rank: 283
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 35.84814308871049
    range_quantiles: [1.084551724296659, 35.84814308871049, 66.74965954858254]
    time_median_s: 0.33
  - design: 198
    locks: [1, 9, 11]
    rank: 206
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 70.81552107151873
    range_quantiles: [55.953157313503475, 70.81552107151873, 122.86333491429069]
    time_median_s: 0.262
  - design: 199
    locks: [1, 9, 12]
    rank: 142
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 130.3235138033332
    range_quantiles: [83.00931582497068, 130.3235138033332, 163.4563041051351]
    time_median_s: 0.259
  - design: 200
    locks: [1, 9, 13]
    rank: 126
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 168.7250998358114
    range_quantiles: [117.72612461874537, 168.7250998358114, 298.58213430123243]
    time_median_s: 0.249
  - design: 201
    locks: [1, 9, 14]
    rank: 116
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 182.4823667750087
    range_quantiles: [125.91438130297932, 182.4823667750087, 378.5842051255508]
    time_median_s: 0.275
  - design: 202
    locks: [1, 9, 15]
    rank: 124
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 171.96775623805468
    range_quantiles: [116.78504086425825, 171.96775623805468, 376.312085137604]
    time_median_s: 0.233
  - design: 203
    locks: [1, 9, 16]
    rank: 137
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 145.82227572442181
    range_quantiles: [106.27111601138222, 145.82227572442181, 232.38282007987317]
    time_median_s: 0.412
  - design: 204
    locks: [1, 10, 11]
    rank: 189
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 82.08281721372909
    range_quantiles: [1.3821441383929365, 82.08281721372909, 90.64117200432763]
    time_median_s: 0.308
  - design: 205
    locks: [1, 10, 12]
    rank: 135
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 149.38949386087828
    range_quantiles: [81.96996503259369, 149.38949386087828, 191.4525717909065]
    time_median_s: 0.359
  - design: 206
    locks: [1, 10, 13]
    rank: 118
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 180.955111725464
    range_quantiles: [127.58046774160212, 180.955111725464, 242.41298859772013]
    time_median_s: 0.321
  - design: 207
    locks: [1, 10, 14]
    rank: 98
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 220.87991207658357
    range_quantiles: [1.1582558855271918, 220.87991207658357, 399.4165339318746]
    time_median_s: 0.336
  - design: 208
    locks: [1, 10, 15]
    rank: 89
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 241.66109831489376
    range_quantiles: [1.1221168320428931, 241.66109831489376, 367.91695318381494]
    time_median_s: 0.336
  - design: 209
    locks: [1, 10, 16]
    rank: 128
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 163.54437884850006
    range_quantiles: [1.1095232909842183, 163.54437884850006, 261.6758358115634]
    time_median_s: 0.313
  - design: 210
    locks: [1, 11, 12]
    rank: 197
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 79.69763121640554
    range_quantiles: [1.2039013815853097, 79.69763121640554, 143.50355234465087]
    time_median_s: 0.365
  - design: 211
    locks: [1, 11, 13]
    rank: 107
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 202.28337690601728
    range_quantiles: [2.117771815191551, 202.28337690601728, 218.80283922078334]
    time_median_s: 0.381
  - design: 212
    locks: [1, 11, 14]
    rank: 96
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 225.01077673482965
    range_quantiles: [1.3007633703581876, 225.01077673482965, 408.5895830536578]
    time_median_s: 0.356
  - design: 213
    locks: [1, 11, 15]
    rank: 93
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 233.63495629245568
    range_quantiles: [1.0842015193773133, 233.63495629245568, 349.1704215982052]
    time_median_s: 0.377
  - design: 214
    locks: [1, 11, 16]
    rank: 103
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 214.97115412090272
    range_quantiles: [1.0399887085201012, 214.97115412090272, 307.8508693046186]
    time_median_s: 0.367
  - design: 215
    locks: [1, 12, 13]
    rank: 147
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 120.42972389026428
    range_quantiles: [1.3499111173417397, 120.42972389026428, 218.21477615154507]
    time_median_s: 0.35
  - design: 216
    locks: [1, 12, 14]
    rank: 105
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 209.66903181413707
    range_quantiles: [1.3672158033916728, 209.66903181413707, 313.94532300109626]
    time_median_s: 0.36
  - design: 217
    locks: [1, 12, 15]
    rank: 104
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 211.9037445470185
    range_quantiles: [1.19149918223808, 211.9037445470185, 344.94628793310466]
    time_median_s: 0.352
  - design: 218
    locks: [1, 12, 16]
    rank: 88
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 241.83819367740622
    range_quantiles: [1.0561617391005846, 241.83819367740622, 309.93996286583405]
    time_median_s: 0.331
  - design: 219
    locks: [1, 13, 14]
    rank: 158
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 112.45825800855917
    range_quantiles: [1.1346620347141194, 112.45825800855917, 299.62073276076046]
    time_median_s: 0.351
  - design: 220
    locks: [1, 13, 15]
    rank: 123
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 172.85940123961743
    range_quantiles: [1.0844038470278965, 172.85940123961743, 489.1486161069629]
    time_median_s: 0.448
  - design: 221
    locks: [1, 13, 16]
    rank: 131
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 154.40129345247385
    range_quantiles: [1.1511394082391007, 154.40129345247385, 311.120809323276]
    time_median_s: 0.475
  - design: 222
    locks: [1, 14, 15]
    rank: 101
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 218.0369580824896
    range_quantiles: [1.0553676996614012, 218.0369580824896, 261.2093878302044]
    time_median_s: 0.571
  - design: 223
    locks: [1, 14, 16]
    rank: 94
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 229.28767925419476
    range_quantiles: [1.0750982329525958, 229.28767925419476, 244.91765600542533]
    time_median_s: 0.429
  - design: 224
    locks: [1, 15, 16]
    rank: 127
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 164.1029562648213
    range_quantiles: [80.43243960615763, 164.1029562648213, 181.4574780473177]
    time_median_s: 1.244
  - design: 225
    locks: [2, 3, 4]
    rank: 592
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.754628525261998
    range_quantiles: [1.3620731197818983, 2.754628525261998, 3.1351894649772696]
    time_median_s: 0.473
  - design: 226
    locks: [2, 3, 5]
    rank: 569
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.4733647134155525
    range_quantiles: [1.1646671145196879, 3.4733647134155525, 5.061322713495729]
    time_median_s: 0.431
  - design: 227
    locks: [2, 3, 6]
    rank: 515
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.087193777999108
    range_quantiles: [1.1289401330941269, 5.087193777999108, 6.305079406082558]
    time_median_s: 0.456
  - design: 228
    locks: [2, 3, 7]
    rank: 483
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6.427163416511704
    range_quantiles: [1.0409122983509527, 6.427163416511704, 9.328643091266107]
    time_median_s: 0.408
  - design: 229
    locks: [2, 3, 8]
    rank: 453
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.476903634921596
    range_quantiles: [1.0772811529051673, 8.476903634921596, 15.912052823625803]
    time_median_s: 0.401
  - design: 230
    locks: [2, 3, 9]
    rank: 405
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 12.345829234976607
    range_quantiles: [1.037193044590765, 12.345829234976607, 19.119108493637647]
    time_median_s: 0.417
  - design: 231
    locks: [2, 3, 10]
    rank: 311
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 27.771397020122652
    range_quantiles: [12.706028974118004, 27.771397020122652, 36.44189646681299]
    time_median_s: 0.283
  - design: 232
    locks: [2, 3, 11]
    rank: 247
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 48.1088687488151
    range_quantiles: [18.772037361101553, 48.1088687488151, 72.81983775550366]
    time_median_s: 0.372
  - design: 233
    locks: [2, 3, 12]
    rank: 156
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 113.65774999517879
    range_quantiles: [28.651573208512165, 113.65774999517879, 120.24204441435563]
    time_median_s: 0.337
  - design: 234
    locks: [2, 3, 13]
    rank: 214
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 65.14070961221948
    range_quantiles: [1.0038226526758016, 65.14070961221948, 135.0876601839236]
    time_median_s: 0.491
  - design: 235
    locks: [2, 3, 14]
    rank: 198
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 79.52763626530165
    range_quantiles: [1.1088303079580923, 79.52763626530165, 133.96390768121051]
    time_median_s: 0.521
  - design: 236
    locks: [2, 3, 15]
    rank: 210
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 69.4941792680417
    range_quantiles: [2.223850240648179, 69.4941792680417, 101.13202197823749]
    time_median_s: 0.455
  - design: 237
    locks: [2, 3, 16]
    rank: 268
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 39.73251740819411
    range_quantiles: [2.09330716817817, 39.73251740819411, 59.31132012264466]
    time_median_s: 0.448
  - design: 238
    locks: [2, 4, 5]
    rank: 557
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 3.7187436155371225
    range_quantiles: [1.5710926567329269, 3.7187436155371225, 4.9255131572900765]
    time_median_s: 0.454
  - design: 239
    locks: [2, 4, 6]
    rank: 520
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.9993575901695495
    range_quantiles: [2.310972726678683, 4.9993575901695495, 6.7007584731439485]
    time_median_s: 0.423
  - design: 240
    locks: [2, 4, 7]
    rank: 476
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.794273116547671
    range_quantiles: [3.558867450810197, 6.794273116547671, 9.40435836464181]
    time_median_s: 0.409
  - design: 241
    locks: [2, 4, 8]
    rank: 446
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.801788201885469
    range_quantiles: [5.1378744708028625, 8.801788201885469, 15.387899628975726]
    time_median_s: 0.438
  - design: 242
    locks: [2, 4, 9]
    rank: 395
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.979546897354249
    range_quantiles: [7.0801256883693515, 12.979546897354249, 25.086595216396304]
    time_median_s: 0.417
  - design: 243
    locks: [2, 4, 10]
    rank: 349
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.06626809326919
    range_quantiles: [8.9970977937684, 20.06626809326919, 38.81595272260605]
    time_median_s: 0.406
  - design: 244
    locks: [2, 4, 11]
    rank: 295
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.73741294041377
    range_quantiles: [14.918049097515865, 31.73741294041377, 90.09684295739812]
    time_median_s: 0.39
  - design: 245
    locks: [2, 4, 12]
    rank: 231
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 54.45893651667092
    range_quantiles: [25.684724488739146, 54.45893651667092, 129.43521628526122]
    time_median_s: 0.407
  - design: 246
    locks: [2, 4, 13]
    rank: 200
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.3388729384459
    range_quantiles: [30.865031368236878, 78.3388729384459, 151.23644281864074]
    time_median_s: 0.333
  - design: 247
    locks: [2, 4, 14]
    rank: 170
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 100.19319136527125
    range_quantiles: [29.042445883053613, 100.19319136527125, 155.0852558218837]
    time_median_s: 0.298
  - design: 248
    locks: [2, 4, 15]
    rank: 196
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 79.87414886146897
    range_quantiles: [23.002086313712617, 79.87414886146897, 131.38451310076448]
    time_median_s: 0.456
  - design: 249
    locks: [2, 4, 16]
    rank: 251
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.74971472524055
    range_quantiles: [15.060284964939166, 46.74971472524055, 70.74427852615987]
    time_median_s: 0.502
  - design: 250
    locks: [2, 5, 6]
    rank: 523
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.819957169749064
    range_quantiles: [1.0468102228954033, 4.819957169749064, 7.232292960392372]
    time_median_s: 0.395
  - design: 251
    locks: [2, 5, 7]
    rank: 473
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.9633174249618826
    range_quantiles: [1.0544662623792453, 6.9633174249618826, 9.129927082784041]
    time_median_s: 0.387
  - design: 252
    locks: [2, 5, 8]
    rank: 439
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.35351362030996
    range_quantiles: [1.0656482077301208, 9.35351362030996, 17.136989288822235]
    time_median_s: 0.417
  - design: 253
    locks: [2, 5, 9]
    rank: 389
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.576688962441166
    range_quantiles: [1.047601834146547, 13.576688962441166, 19.32275085814664]
    time_median_s: 0.4
  - design: 254
    locks: [2, 5, 10]
    rank: 352
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.632220021129516
    range_quantiles: [1.084665748216439, 19.632220021129516, 31.181229988647466]
    time_median_s: 0.393
  - design: 255
    locks: [2, 5, 11]
    rank: 296
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.695941911165676
    range_quantiles: [1.1270544656105577, 30.695941911165676, 61.082264646159736]
    time_median_s: 0.371
  - design: 256
    locks: [2, 5, 12]
    rank: 235
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 53.4768577661734
    range_quantiles: [6.879330380951375, 53.4768577661734, 104.19484034434593]
    time_median_s: 0.367
  - design: 257
    locks: [2, 5, 13]
    rank: 190
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 81.71579483250197
    range_quantiles: [8.4946851350326, 81.71579483250197, 131.05476366384406]
    time_median_s: 0.389
  - design: 258
    locks: [2, 5, 14]
    rank: 165
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 104.68538021714261
    range_quantiles: [10.355364051410792, 104.68538021714261, 163.6261145711857]
    time_median_s: 0.455
  - design: 259
    locks: [2, 5, 15]
    rank: 184
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 84.5189749102962
    range_quantiles: [9.913687319643502, 84.5189749102962, 132.74442877429766]
    time_median_s: 0.443
  - design: 260
    locks: [2, 5, 16]
    rank: 242
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.67162415161045
    range_quantiles: [7.872988914922594, 49.67162415161045, 78.77577870572512]
    time_median_s: 0.473
  - design: 261
    locks: [2, 6, 7]
    rank: 491
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 6.05307393977669
    range_quantiles: [1.0729450918778103, 6.05307393977669, 9.439088700040939]
    time_median_s: 0.444
  - design: 262
    locks: [2, 6, 8]
    rank: 455
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.352806810099828
    range_quantiles: [1.0524481454793764, 8.352806810099828, 13.37094331620008]
    time_median_s: 0.44
  - design: 263
    locks: [2, 6, 9]
    rank: 410
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 11.939520629670106
    range_quantiles: [1.0885022146703567, 11.939520629670106, 18.905434104605416]
    time_median_s: 0.385
  - design: 264
    locks: [2, 6, 10]
    rank: 351
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 19.90206683129276
    range_quantiles: [1.0567785601518513, 19.90206683129276, 28.92208527301366]
    time_median_s: 0.514
  - design: 265
    locks: [2, 6, 11]
    rank: 297
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.534938065856153
    range_quantiles: [1.186518896588038, 30.534938065856153, 48.446644991255994]
    time_median_s: 0.369
  - design: 266
    locks: [2, 6, 12]
    rank: 243
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.67040562556015
    range_quantiles: [9.947255683399543, 49.67040562556015, 76.4728450257731]
    time_median_s: 0.43
  - design: 267
    locks: [2, 6, 13]
    rank: 194
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.64408385231086
    range_quantiles: [13.972757189487819, 80.64408385231086, 123.13190930923962]
    time_median_s: 0.381
  - design: 268
    locks: [2, 6, 14]
    rank: 174
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 98.34262172840737
    range_quantiles: [18.889716159048927, 98.34262172840737, 154.0051603393318]
    time_median_s: 0.415
  - design: 269
    locks: [2, 6, 15]
    rank: 195
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.19108783576469
    range_quantiles: [15.339081907711586, 80.19108783576469, 126.61920554509977]
    time_median_s: 0.437
  - design: 270
    locks: [2, 6, 16]
    rank: 241
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.114736360623795
    range_quantiles: [12.516706706354775, 51.114736360623795, 81.04000893246015]
    time_median_s: 0.408
  - design: 271
    locks: [2, 7, 8]
    rank: 458
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.27566808767484
    range_quantiles: [1.0712131919054526, 8.27566808767484, 12.809681505187545]
    time_median_s: 0.62
  - design: 272
    locks: [2, 7, 9]
    rank: 398
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.857901457810243
    range_quantiles: [1.1015637099871771, 12.857901457810243, 20.163558039927278]
    time_median_s: 0.36
  - design: 273
    locks: [2, 7, 10]
    rank: 356
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.912399714445964
    range_quantiles: [1.1089402106599293, 18.912399714445964, 26.849893282417742]
    time_median_s: 0.412
  - design: 274
    locks: [2, 7, 11]
    rank: 305
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.160464166302763
    range_quantiles: [14.073555714819298, 29.160464166302763, 46.00609735110498]
    time_median_s: 0.37
  - design: 275
    locks: [2, 7, 12]
    rank: 263
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 43.00055644033768
    range_quantiles: [19.67826487900278, 43.00055644033768, 73.98941454409699]
    time_median_s: 0.4
  - design: 276
    locks: [2, 7, 13]
    rank: 208
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 70.17355706725002
    range_quantiles: [19.845299435517454, 70.17355706725002, 122.82562753296737]
    time_median_s: 0.352
  - design: 277
    locks: [2, 7, 14]
    rank: 182
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 86.69266510850896
    range_quantiles: [27.980266359063968, 86.69266510850896, 138.73016398364578]
    time_median_s: 0.44
  - design: 278
    locks: [2, 7, 15]
    rank: 201
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.0977447052347
    range_quantiles: [26.750066072477324, 78.0977447052347, 123.31865053435072]
    time_median_s: 0.436
  - design: 279
    locks: [2, 7, 16]
    rank: 237
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 52.686085701966206
    range_quantiles: [18.902826000208734, 52.686085701966206, 91.45276859715989]
    time_median_s: 0.368
  - design: 280
    locks: [2, 8, 9]
    rank: 362
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 17.729253918853516
    range_quantiles: [1.1764735242933329, 17.729253918853516, 20.092187980299308]
    time_median_s: 0.397
  - design: 281
    locks: [2, 8, 10]
    rank: 368
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.849460949082506
    range_quantiles: [10.496224034686204, 16.849460949082506, 25.285416441142914]
    time_median_s: 0.322
  - design: 282
    locks: [2, 8, 11]
    rank: 315
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.735826611995865
    range_quantiles: [15.060759597371865, 25.735826611995865, 47.66658936153762]
    time_median_s: 0.319
  - design: 283
    locks: [2, 8, 12]
    rank: 264
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 42.43444681246808
    range_quantiles: [21.800568844769767, 42.43444681246808, 64.8552616624986]
    time_median_s: 0.322
  - design: 284
    locks: [2, 8, 13]
    rank: 218
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 61.03034996495851
    range_quantiles: [31.181929711984527, 61.03034996495851, 106.39799561664802]
    time_median_s: 0.352
  - design: 285
    locks: [2, 8, 14]
    rank: 187
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 83.32894078119477
    range_quantiles: [40.26606466205449, 83.32894078119477, 134.56793141562073]
    time_median_s: 0.427
  - design: 286
    locks: [2, 8, 15]
    rank: 204
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 75.8981886540068
    range_quantiles: [36.283268440274256, 75.8981886540068, 126.68960396077006]
    time_median_s: 0.433
  - design: 287
    locks: [2, 8, 16]
    rank: 236
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 53.125130337933335
    range_quantiles: [27.835966650395456, 53.125130337933335, 91.49087234586192]
    time_median_s: 0.465
  - design: 288
    locks: [2, 9, 10]
    rank: 372
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 15.97015177341974
    range_quantiles: [1.0433295045484627, 15.97015177341974, 31.947720301486257]
    time_median_s: 0.431
  - design: 289
    locks: [2, 9, 11]
    rank: 280
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.184061987801705
    range_quantiles: [21.808141953236937, 36.184061987801705, 39.99219519619826]
    time_median_s: 0.361
  - design: 290
    locks: [2, 9, 12]
    rank: 230
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 55.11644426763526
    range_quantiles: [29.8916833378103, 55.11644426763526, 65.79671940369029]
    time_median_s: 0.328
  - design: 291
    locks: [2, 9, 13]
    rank: 205
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 71.13429759332662
    range_quantiles: [39.095292932821934, 71.13429759332662, 125.02775464439327]
    time_median_s: 0.349
  - design: 292
    locks: [2, 9, 14]
    rank: 188
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 82.48672989634233
    range_quantiles: [59.40358915039752, 82.48672989634233, 160.8466992771566]
    time_median_s: 0.325
  - design: 293
    locks: [2, 9, 15]
    rank: 202
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 76.31590680505596
    range_quantiles: [49.98681434650308, 76.31590680505596, 154.1575518686098]
    time_median_s: 0.349
  - design: 294
    locks: [2, 9, 16]
    rank: 219
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 59.547113720888
    range_quantiles: [39.62472359429355, 59.547113720888, 97.75545147052252]
    time_median_s: 0.38
  - design: 295
    locks: [2, 10, 11]
    rank: 326
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 24.306362086439513
    range_quantiles: [1.5555130755022115, 24.306362086439513, 49.50700183655017]
    time_median_s: 0.424
  - design: 296
    locks: [2, 10, 12]
    rank: 217
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 63.177116600401305
    range_quantiles: [35.2717093961982, 63.177116600401305, 74.49469326929497]
    time_median_s: 0.356
  - design: 297
    locks: [2, 10, 13]
    rank: 172
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 98.42599874596024
    range_quantiles: [57.95348688534872, 98.42599874596024, 103.80657751925564]
    time_median_s: 0.303
  - design: 298
    locks: [2, 10, 14]
    rank: 161
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.62406078786998
    range_quantiles: [1.2100219505747873, 105.62406078786998, 139.09989810258855]
    time_median_s: 0.299
  - design: 299
    locks: [2, 10, 15]
    rank: 169
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 100.52719985322221
    range_quantiles: [1.3134494605919145, 100.52719985322221, 149.27586862479603]
    time_median_s: 0.309
  - design: 300
    locks: [2, 10, 16]
    rank: 177
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 91.44997802100693
    range_quantiles: [2.3697939818530482, 91.44997802100693, 122.46130567747655]
    time_median_s: 0.376
  - design: 301
    locks: [2, 11, 12]
    rank: 286
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.9629744303979
    range_quantiles: [1.5964733005855538, 34.9629744303979, 73.78726719429756]
    time_median_s: 0.382
  - design: 302
    locks: [2, 11, 13]
    rank: 167
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 101.06058451313825
    range_quantiles: [1.4140982534206512, 101.06058451313825, 118.03259492478506]
    time_median_s: 0.306
  - design: 303
    locks: [2, 11, 14]
    rank: 171
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 98.84294185397476
    range_quantiles: [1.248497513107793, 98.84294185397476, 169.4832763095604]
    time_median_s: 0.297
  - design: 304
    locks: [2, 11, 15]
    rank: 143
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 123.04480638933238
    range_quantiles: [1.472124202488061, 123.04480638933238, 163.6596797084455]
    time_median_s: 0.335
  - design: 305
    locks: [2, 11, 16]
    rank: 159
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 110.02039790699936
    range_quantiles: [2.7607924766104226, 110.02039790699936, 138.13485146928608]
    time_median_s: 0.451
  - design: 306
    locks: [2, 12, 13]
    rank: 238
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 52.05272251654996
    range_quantiles: [1.291442744239941, 52.05272251654996, 97.70870202616223]
    time_median_s: 0.372
  - design: 307
    locks: [2, 12, 14]
    rank: 162
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.5410153194589
    range_quantiles: [1.7313823375556447, 105.5410153194589, 166.63405328813045]
    time_median_s: 0.358
  - design: 308
    locks: [2, 12, 15]
    rank: 164
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.22053750066745
    range_quantiles: [2.0843380050930143, 105.22053750066745, 185.1833026859042]
    time_median_s: 0.363
  - design: 309
    locks: [2, 12, 16]
    rank: 157
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 113.34948071186598
    range_quantiles: [2.920439546857706, 113.34948071186598, 149.66309442752825]
    time_median_s: 0.405
  - design: 310
    locks: [2, 13, 14]
    rank: 181
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 88.35562934265393
    range_quantiles: [1.1246196748432524, 88.35562934265393, 144.5494896120953]
    time_median_s: 0.432
  - design: 311
    locks: [2, 13, 15]
    rank: 166
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 102.66675022700987
    range_quantiles: [1.096909616649586, 102.66675022700987, 174.11446516862125]
    time_median_s: 0.466
  - design: 312
    locks: [2, 13, 16]
    rank: 154
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 114.67323866319757
    range_quantiles: [2.891698601921645, 114.67323866319757, 167.09373595114533]
    time_median_s: 0.41
  - design: 313
    locks: [2, 14, 15]
    rank: 191
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 81.27707695861467
    range_quantiles: [1.1338302723941018, 81.27707695861467, 139.05129872639648]
    time_median_s: 0.532
  - design: 314
    locks: [2, 14, 16]
    rank: 211
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 69.08845085617571
    range_quantiles: [1.0118918061316144, 69.08845085617571, 267.9681914168968]
    time_median_s: 0.493
  - design: 315
    locks: [2, 15, 16]
    rank: 168
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 100.68082634828212
    range_quantiles: [1.828028796240824, 100.68082634828212, 184.23562935241162]
    time_median_s: 0.986
  - design: 316
    locks: [3, 4, 5]
    rank: 598
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.6469760159040834
    range_quantiles: [2.348502753098956, 2.6469760159040834, 2.895517267040773]
    time_median_s: 0.949
  - design: 317
    locks: [3, 4, 6]
    rank: 556
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 3.757644634548608
    range_quantiles: [3.112867103975066, 3.757644634548608, 3.802159518086609]
    time_median_s: 0.959
  - design: 318
    locks: [3, 4, 7]
    rank: 504
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 5.537700327129789
    range_quantiles: [3.741642789163477, 5.537700327129789, 5.623872384702299]
    time_median_s: 0.445
  - design: 319
    locks: [3, 4, 8]
    rank: 426
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 10.342003506443225
    range_quantiles: [5.090522216745572, 10.342003506443225, 10.519717419290043]
    time_median_s: 0.473
  - design: 320
    locks: [3, 4, 9]
    rank: 414
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 11.5602942387385
    range_quantiles: [6.94940195397259, 11.5602942387385, 15.396029525184275]
    time_median_s: 0.437
  - design: 321
    locks: [3, 4, 10]
    rank: 400
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 12.820306230245073
    range_quantiles: [1.0008976603104758, 12.820306230245073, 17.662515816067515]
    time_median_s: 0.414
  - design: 322
    locks: [3, 4, 11]
    rank: 299
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 30.19708339938164
    range_quantiles: [1.4711599374890203, 30.19708339938164, 32.16757909577244]
    time_median_s: 0.394
  - design: 323
    locks: [3, 4, 12]
    rank: 258
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 44.069226560623854
    range_quantiles: [1.4326019952003983, 44.069226560623854, 44.40912115293325]
    time_median_s: 0.444
  - design: 324
    locks: [3, 4, 13]
    rank: 288
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 34.76044355530447
    range_quantiles: [2.3060927583886235, 34.76044355530447, 56.32315944215644]
    time_median_s: 0.614
  - design: 325
    locks: [3, 4, 14]
    rank: 262
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 43.34106146391931
    range_quantiles: [2.3055419107338264, 43.34106146391931, 63.90128611214575]
    time_median_s: 0.535
  - design: 326
    locks: [3, 4, 15]
    rank: 277
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.75780994052646
    range_quantiles: [2.1851772417882347, 36.75780994052646, 53.416954738492656]
    time_median_s: 0.458
  - design: 327
    locks: [3, 4, 16]
    rank: 336
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.207702684437052
    range_quantiles: [1.9702825966737725, 23.207702684437052, 35.287634327252434]
    time_median_s: 0.454
  - design: 328
    locks: [3, 5, 6]
    rank: 558
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3.7160803850359847
    range_quantiles: [1.2704505930597207, 3.7160803850359847, 4.122154328155676]
    time_median_s: 0.498
  - design: 329
    locks: [3, 5, 7]
    rank: 564
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.555085317978578
    range_quantiles: [1.000017366023952, 3.555085317978578, 5.5490369935407005]
    time_median_s: 0.41
  - design: 330
    locks: [3, 5, 8]
    rank: 519
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.016496564987415
    range_quantiles: [0.9329192231058886, 5.016496564987415, 9.83912912603208]
    time_median_s: 0.507
  - design: 331
    locks: [3, 5, 9]
    rank: 464
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 7.583071974734872
    range_quantiles: [1.0300550078076165, 7.583071974734872, 10.327704356968193]
    time_median_s: 0.347
  - design: 332
    locks: [3, 5, 10]
    rank: 425
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 10.454482335711553
    range_quantiles: [1.0175933486564206, 10.454482335711553, 15.820820966846997]
    time_median_s: 0.39
  - design: 333
    locks: [3, 5, 11]
    rank: 376
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 15.576943817099695
    range_quantiles: [1.0782365901031168, 15.576943817099695, 23.709637808821803]
    time_median_s: 0.31
  - design: 334
    locks: [3, 5, 12]
    rank: 338
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 22.725574647817982
    range_quantiles: [2.962865929429136, 22.725574647817982, 39.20194175294641]
    time_median_s: 0.26
  - design: 335
    locks: [3, 5, 13]
    rank: 282
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.0322211292451
    range_quantiles: [4.325274068208213, 36.0322211292451, 56.84819737622186]
    time_median_s: 0.273
  - design: 336
    locks: [3, 5, 14]
    rank: 246
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 48.84321132252729
    range_quantiles: [4.643062652146886, 48.84321132252729, 70.06210725510479]
    time_median_s: 0.33
  - design: 337
    locks: [3, 5, 15]
    rank: 267
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 41.14152854794761
    range_quantiles: [4.436846008152317, 41.14152854794761, 63.398296355949036]
    time_median_s: 0.273
  - design: 338
    locks: [3, 5, 16]
    rank: 317
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.292217732893516
    range_quantiles: [3.6329102221703446, 25.292217732893516, 38.27661765882819]
    time_median_s: 0.258
  - design: 339
    locks: [3, 6, 7]
    rank: 522
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4.861319610542357
    range_quantiles: [1.3504534472777139, 4.861319610542357, 4.970423986244293]
    time_median_s: 0.256
  - design: 340
    locks: [3, 6, 8]
    rank: 513
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.1411512411399665
    range_quantiles: [1.072178001301661, 5.1411512411399665, 7.186038263143123]
    time_median_s: 0.229
  - design: 341
    locks: [3, 6, 9]
    rank: 478
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6.586698255298914
    range_quantiles: [1.0043366280744372, 6.586698255298914, 10.061652110469655]
    time_median_s: 0.178
  - design: 342
    locks: [3, 6, 10]
    rank: 433
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.967821342234535
    range_quantiles: [1.044198334858949, 9.967821342234535, 17.4110469674816]
    time_median_s: 0.2
  - design: 343
    locks: [3, 6, 11]
    rank: 378
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 15.432313366839253
    range_quantiles: [1.0625263811547776, 15.432313366839253, 23.113416375719723]
    time_median_s: 0.253
  - design: 344
    locks: [3, 6, 12]
    rank: 329
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.007603346619618
    range_quantiles: [5.139928565059661, 24.007603346619618, 34.73479087674837]
    time_median_s: 0.163
  - design: 345
    locks: [3, 6, 13]
    rank: 274
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 37.27819826193488
    range_quantiles: [8.832906598275969, 37.27819826193488, 56.16385899080141]
    time_median_s: 0.198
  - design: 346
    locks: [3, 6, 14]
    rank: 245
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.14469347171256
    range_quantiles: [8.947993671026506, 49.14469347171256, 69.71901377380487]
    time_median_s: 0.198
  - design: 347
    locks: [3, 6, 15]
    rank: 266
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 42.12091151334407
    range_quantiles: [8.463450314605389, 42.12091151334407, 61.649080257879405]
    time_median_s: 0.203
  - design: 348
    locks: [3, 6, 16]
    rank: 312
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 26.967821462467843
    range_quantiles: [6.142001625973356, 26.967821462467843, 42.7657170355523]
    time_median_s: 0.207
  - design: 349
    locks: [3, 7, 8]
    rank: 469
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 7.093480707311954
    range_quantiles: [1.6224785906010537, 7.093480707311954, 7.550586494630557]
    time_median_s: 0.303
  - design: 350
    locks: [3, 7, 9]
    rank: 481
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6.50619389769923
    range_quantiles: [1.075917623214899, 6.50619389769923, 10.365422836398082]
    time_median_s: 0.21
  - design: 351
    locks: [3, 7, 10]
    rank: 432
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 10.04389341461273
    range_quantiles: [1.009501564257506, 10.04389341461273, 13.806121803934747]
    time_median_s: 0.212
  - design: 352
    locks: [3, 7, 11]
    rank: 374
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.722350880398311
    range_quantiles: [6.23131341126698, 15.722350880398311, 25.95815494723822]
    time_median_s: 0.209
  - design: 353
    locks: [3, 7, 12]
    rank: 323
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.505956645189976
    range_quantiles: [7.817997651801109, 24.505956645189976, 32.65329415696815]
    time_median_s: 0.218
  - design: 354
    locks: [3, 7, 13]
    rank: 281
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.09325577331845
    range_quantiles: [11.509724368875233, 36.09325577331845, 53.75928294540478]
    time_median_s: 0.194
  - design: 355
    locks: [3, 7, 14]
    rank: 256
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 44.676508408733774
    range_quantiles: [13.972218305085883, 44.676508408733774, 68.37454122272345]
    time_median_s: 0.197
  - design: 356
    locks: [3, 7, 15]
    rank: 261
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 43.497426742258234
    range_quantiles: [12.594418423513073, 43.497426742258234, 65.18014916764898]
    time_median_s: 0.207
  - design: 357
    locks: [3, 7, 16]
    rank: 309
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.26493506232512
    range_quantiles: [10.495446949612894, 28.26493506232512, 43.685085686487575]
    time_median_s: 0.204
  - design: 358
    locks: [3, 8, 9]
    rank: 472
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6.980427015712622
    range_quantiles: [1.0245358443489472, 6.980427015712622, 10.868079146151691]
    time_median_s: 0.233
  - design: 359
    locks: [3, 8, 10]
    rank: 438
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.476461116191452
    range_quantiles: [5.639603990525353, 9.476461116191452, 15.110008808892006]
    time_median_s: 0.16
  - design: 360
    locks: [3, 8, 11]
    rank: 384
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.139284302025066
    range_quantiles: [7.728036978999094, 14.139284302025066, 25.306266174712572]
    time_median_s: 0.18
  - design: 361
    locks: [3, 8, 12]
    rank: 342
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 21.75817976123723
    range_quantiles: [12.51441943534113, 21.75817976123723, 35.260748727081996]
    time_median_s: 0.182
  - design: 362
    locks: [3, 8, 13]
    rank: 287
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.83646641806692
    range_quantiles: [20.699069760483876, 34.83646641806692, 56.97007534097439]
    time_median_s: 0.274
  - design: 363
    locks: [3, 8, 14]
    rank: 254
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.817567922740004
    range_quantiles: [21.045201065470117, 45.817567922740004, 75.26542156671029]
    time_median_s: 0.199
  - design: 364
    locks: [3, 8, 15]
    rank: 265
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 42.122494511600586
    range_quantiles: [18.770706988934496, 42.122494511600586, 67.34610205908979]
    time_median_s: 0.244
  - design: 365
    locks: [3, 8, 16]
    rank: 301
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.53502074427808
    range_quantiles: [14.959814190108586, 29.53502074427808, 46.10594875227066]
    time_median_s: 0.215
  - design: 366
    locks: [3, 9, 10]
    rank: 441
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.210488969116474
    range_quantiles: [1.3820828782918806, 9.210488969116474, 17.11560200449385]
    time_median_s: 0.195
  - design: 367
    locks: [3, 9, 11]
    rank: 350
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.97953238087918
    range_quantiles: [13.27884012805889, 19.97953238087918, 20.621260673037487]
    time_median_s: 0.196
  - design: 368
    locks: [3, 9, 12]
    rank: 318
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.131025741140217
    range_quantiles: [14.657085902846765, 25.131025741140217, 36.296582394968404]
    time_median_s: 0.199
  - design: 369
    locks: [3, 9, 13]
    rank: 284
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.11075508567168
    range_quantiles: [28.04300724340287, 35.11075508567168, 51.624770457255266]
    time_median_s: 0.215
  - design: 370
    locks: [3, 9, 14]
    rank: 252
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.27140987670091
    range_quantiles: [28.452422075408027, 46.27140987670091, 71.0057226141293]
    time_median_s: 0.162
  - design: 371
    locks: [3, 9, 15]
    rank: 253
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.88606718874661
    range_quantiles: [27.21664142588053, 45.88606718874661, 71.6728341258755]
    time_median_s: 0.198
  - design: 372
    locks: [3, 9, 16]
    rank: 285
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.078750984561424
    range_quantiles: [19.731878878715793, 35.078750984561424, 54.026482973541746]
    time_median_s: 0.229
  - design: 373
    locks: [3, 10, 11]
    rank: 388
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.776089064690769
    range_quantiles: [1.3611833731318401, 13.776089064690769, 24.48477564136684]
    time_median_s: 0.175
  - design: 374
    locks: [3, 10, 12]
    rank: 275
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 37.19166125183435
    range_quantiles: [19.04107803855331, 37.19166125183435, 38.91062875545798]
    time_median_s: 0.231
  - design: 375
    locks: [3, 10, 13]
    rank: 255
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.731978354554705
    range_quantiles: [35.987731702392104, 45.731978354554705, 51.71809285387674]
    time_median_s: 0.177
  - design: 376
    locks: [3, 10, 14]
    rank: 248
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.61646341538531
    range_quantiles: [1.4444636556294403, 47.61646341538531, 74.8724033698449]
    time_median_s: 0.184
  - design: 377
    locks: [3, 10, 15]
    rank: 239
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.391715177146274
    range_quantiles: [1.7206555801928034, 51.391715177146274, 75.75657380955954]
    time_median_s: 0.203
  - design: 378
    locks: [3, 10, 16]
    rank: 260
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 43.74472139363112
    range_quantiles: [2.1121709529293504, 43.74472139363112, 63.650407322082835]
    time_median_s: 0.177
  - design: 379
    locks: [3, 11, 12]
    rank: 345
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.385887720592933
    range_quantiles: [1.6702492124731643, 20.385887720592933, 34.777463184507916]
    time_median_s: 0.196
  - design: 380
    locks: [3, 11, 13]
    rank: 257
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 44.11566224266075
    range_quantiles: [2.1810725673844704, 44.11566224266075, 59.41454281805458]
    time_median_s: 0.167
  - design: 381
    locks: [3, 11, 14]
    rank: 222
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.982857912866976
    range_quantiles: [1.6938726832892526, 58.982857912866976, 77.94414369514129]
    time_median_s: 0.162
  - design: 382
    locks: [3, 11, 15]
    rank: 221
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.9944828626734
    range_quantiles: [2.207128268437047, 58.9944828626734, 87.5041885277314]
    time_median_s: 0.195
  - design: 383
    locks: [3, 11, 16]
    rank: 226
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 57.30171444028729
    range_quantiles: [2.3581830314226218, 57.30171444028729, 75.36325302107146]
    time_median_s: 0.188
  - design: 384
    locks: [3, 12, 13]
    rank: 294
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.81002453684497
    range_quantiles: [1.2307307254108615, 31.81002453684497, 55.41254328831928]
    time_median_s: 0.208
  - design: 385
    locks: [3, 12, 14]
    rank: 250
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.9599177557052
    range_quantiles: [2.2756807321293, 46.9599177557052, 81.76809120910279]
    time_median_s: 0.186
  - design: 386
    locks: [3, 12, 15]
    rank: 215
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 65.08226382109298
    range_quantiles: [2.015452115875321, 65.08226382109298, 94.07269702760725]
    time_median_s: 0.196
  - design: 387
    locks: [3, 12, 16]
    rank: 220
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 59.45868246202635
    range_quantiles: [2.865292699791925, 59.45868246202635, 100.01698115942509]
    time_median_s: 0.21
  - design: 388
    locks: [3, 13, 14]
    rank: 240
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.256625544305166
    range_quantiles: [1.1067596269039144, 51.256625544305166, 73.15987862945117]
    time_median_s: 0.265
  - design: 389
    locks: [3, 13, 15]
    rank: 216
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 64.74005665786746
    range_quantiles: [1.9085289092308941, 64.74005665786746, 100.786151392924]
    time_median_s: 0.252
  - design: 390
    locks: [3, 13, 16]
    rank: 207
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 70.23773776404926
    range_quantiles: [2.7972687508752645, 70.23773776404926, 145.65849091042912]
    time_median_s: 0.243
  - design: 391
    locks: [3, 14, 15]
    rank: 229
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 55.41550601442929
    range_quantiles: [1.5363341730673907, 55.41550601442929, 84.66022861361495]
    time_median_s: 0.252
  - design: 392
    locks: [3, 14, 16]
    rank: 224
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.51920180759269
    range_quantiles: [2.439351809038935, 58.51920180759269, 161.11206673743126]
    time_median_s: 0.24
  - design: 393
    locks: [3, 15, 16]
    rank: 292
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 33.68427792052984
    range_quantiles: [1.75967133348525, 33.68427792052984, 138.24145010395966]
    time_median_s: 0.219
  - design: 394
    locks: [4, 5, 6]
    rank: 619
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.2264923400955436
    range_quantiles: [1.8072488245163676, 2.2264923400955436, 2.2883657148699847]
    time_median_s: 0.373
  - design: 395
    locks: [4, 5, 7]
    rank: 575
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 3.2337857032159585
    range_quantiles: [2.3252745985509566, 3.2337857032159585, 3.4700835741513365]
    time_median_s: 0.615
  - design: 396
    locks: [4, 5, 8]
    rank: 529
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 4.446998219907158
    range_quantiles: [3.235758963154619, 4.446998219907158, 4.7651498292789745]
    time_median_s: 0.492
  - design: 397
    locks: [4, 5, 9]
    rank: 489
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 6.137867541648766
    range_quantiles: [1.146398170358776, 6.137867541648766, 6.922498387336083]
    time_median_s: 0.305
  - design: 398
    locks: [4, 5, 10]
    rank: 429
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 10.165579519556589
    range_quantiles: [6.041190732628324, 10.165579519556589, 10.519551463169092]
    time_median_s: 0.36
  - design: 399
    locks: [4, 5, 11]
    rank: 443
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.89318581689509
    range_quantiles: [1.0724978187740781, 8.89318581689509, 13.723833518819774]
    time_median_s: 0.57
  - design: 400
    locks: [4, 5, 12]
    rank: 394
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 13.154470627228653
    range_quantiles: [1.6369262844176464, 13.154470627228653, 18.784712532034693]
    time_median_s: 0.449
  - design: 401
    locks: [4, 5, 13]
    rank: 361
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 17.978308325583047
    range_quantiles: [2.233934870946882, 17.978308325583047, 24.819551502154876]
    time_median_s: 0.279
  - design: 402
    locks: [4, 5, 14]
    rank: 340
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 22.037460293419315
    range_quantiles: [2.385993973889719, 22.037460293419315, 31.220517465226376]
    time_median_s: 0.292
  - design: 403
    locks: [4, 5, 15]
    rank: 346
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.263916743869622
    range_quantiles: [2.2909950210914936, 20.263916743869622, 28.80494502125516]
    time_median_s: 0.308
  - design: 404
    locks: [4, 5, 16]
    rank: 386
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.816668850387162
    range_quantiles: [2.0424822467686052, 13.816668850387162, 19.130598572331067]
    time_median_s: 0.293
  - design: 405
    locks: [4, 6, 7]
    rank: 567
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3.5093605743145413
    range_quantiles: [1.8782589274811736, 3.5093605743145413, 3.658335437321912]
    time_median_s: 0.492
  - design: 406
    locks: [4, 6, 8]
    rank: 581
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.0210372615958168
    range_quantiles: [1.0063154228917455, 3.0210372615958168, 4.70991720676708]
    time_median_s: 0.439
  - design: 407
    locks: [4, 6, 9]
    rank: 490
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 6.132878328079907
    range_quantiles: [1.1920068678354607, 6.132878328079907, 6.458639223212112]
    time_median_s: 0.361
  - design: 408
    locks: [4, 6, 10]
    rank: 494
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.874330225667338
    range_quantiles: [1.0497660974188, 5.874330225667338, 9.197361088498644]
    time_median_s: 0.317
  - design: 409
    locks: [4, 6, 11]
    rank: 442
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.174419995309963
    range_quantiles: [1.0638954401208078, 9.174419995309963, 13.66963934157969]
    time_median_s: 0.331
  - design: 410
    locks: [4, 6, 12]
    rank: 393
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.208200405541975
    range_quantiles: [2.9570173807802607, 13.208200405541975, 18.999327552326072]
    time_median_s: 0.364
  - design: 411
    locks: [4, 6, 13]
    rank: 354
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.18935612112644
    range_quantiles: [4.284659136912678, 19.18935612112644, 25.39010392022731]
    time_median_s: 0.304
  - design: 412
    locks: [4, 6, 14]
    rank: 334
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.44907886735795
    range_quantiles: [4.554674967279642, 23.44907886735795, 31.336933648651833]
    time_median_s: 0.27
  - design: 413
    locks: [4, 6, 15]
    rank: 344
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.71242019150932
    range_quantiles: [4.177376251300865, 20.71242019150932, 31.079739349239265]
    time_median_s: 0.372
  - design: 414
    locks: [4, 6, 16]
    rank: 379
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.075239344720124
    range_quantiles: [3.5434323469701536, 15.075239344720124, 21.23557726648771]
    time_median_s: 0.286
  - design: 415
    locks: [4, 7, 8]
    rank: 528
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4.4512385002128525
    range_quantiles: [1.765917826514962, 4.4512385002128525, 4.560608639812998]
    time_median_s: 0.375
  - design: 416
    locks: [4, 7, 9]
    rank: 536
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.113755471960624
    range_quantiles: [1.1294862025844188, 4.113755471960624, 5.872566482460717]
    time_median_s: 0.255
  - design: 417
    locks: [4, 7, 10]
    rank: 497
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.809455291902251
    range_quantiles: [1.1103449017918807, 5.809455291902251, 8.615509372144937]
    time_median_s: 0.316
  - design: 418
    locks: [4, 7, 11]
    rank: 448
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.729914170556146
    range_quantiles: [3.627036832180082, 8.729914170556146, 13.625094890165276]
    time_median_s: 0.334
  - design: 419
    locks: [4, 7, 12]
    rank: 397
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.881321272299434
    range_quantiles: [4.724244308513996, 12.881321272299434, 19.537111488741395]
    time_median_s: 0.361
  - design: 420
    locks: [4, 7, 13]
    rank: 358
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.476000143042157
    range_quantiles: [6.042379105272553, 18.476000143042157, 25.962463263960288]
    time_median_s: 0.269
  - design: 421
    locks: [4, 7, 14]
    rank: 335
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.35888280521736
    range_quantiles: [7.113454734396968, 23.35888280521736, 32.4355244290417]
    time_median_s: 0.254
  - design: 422
    locks: [4, 7, 15]
    rank: 331
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.92811652900311
    range_quantiles: [6.807027737972405, 23.92811652900311, 31.592426505173595]
    time_median_s: 0.295
  - design: 423
    locks: [4, 7, 16]
    rank: 366
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.191546118590136
    range_quantiles: [5.951516134557659, 17.191546118590136, 22.89285576493061]
    time_median_s: 0.223
  - design: 424
    locks: [4, 8, 9]
    rank: 533
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.232355740723245
    range_quantiles: [1.0001663180181541, 4.232355740723245, 6.0252793218365435]
    time_median_s: 0.184
  - design: 425
    locks: [4, 8, 10]
    rank: 492
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.949344447416834
    range_quantiles: [3.6294604523038316, 5.949344447416834, 11.684933289640203]
    time_median_s: 0.169
  - design: 426
    locks: [4, 8, 11]
    rank: 459
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.223133882157397
    range_quantiles: [4.7488915544013395, 8.223133882157397, 11.788645893628868]
    time_median_s: 0.213
  - design: 427
    locks: [4, 8, 12]
    rank: 403
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.606490545362602
    range_quantiles: [6.475154070335904, 12.606490545362602, 18.21869025794308]
    time_median_s: 0.178
  - design: 428
    locks: [4, 8, 13]
    rank: 353
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.28106440457105
    range_quantiles: [9.414353466621137, 19.28106440457105, 27.59391307211446]
    time_median_s: 0.208
  - design: 429
    locks: [4, 8, 14]
    rank: 332
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.68219944770751
    range_quantiles: [11.099564126274641, 23.68219944770751, 33.035523832572885]
    time_median_s: 0.19
  - design: 430
    locks: [4, 8, 15]
    rank: 339
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 22.553291380435372
    range_quantiles: [9.880705626450816, 22.553291380435372, 32.473705219420275]
    time_median_s: 0.191
  - design: 431
    locks: [4, 8, 16]
    rank: 370
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.318018104760615
    range_quantiles: [8.492288894188718, 16.318018104760615, 26.811647599186873]
    time_median_s: 0.19
  - design: 432
    locks: [4, 9, 10]
    rank: 506
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.4817477202310165
    range_quantiles: [1.059640918840438, 5.4817477202310165, 9.79675667545182]
    time_median_s: 0.227
  - design: 433
    locks: [4, 9, 11]
    rank: 428
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.191459006896272
    range_quantiles: [7.814765296335311, 10.191459006896272, 13.548044328363781]
    time_median_s: 0.201
  - design: 434
    locks: [4, 9, 12]
    rank: 383
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.301114611179395
    range_quantiles: [11.922895521797656, 14.301114611179395, 19.94650829643938]
    time_median_s: 0.209
  - design: 435
    locks: [4, 9, 13]
    rank: 359
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.3543119185891
    range_quantiles: [12.439247651353991, 18.3543119185891, 29.283610178994934]
    time_median_s: 0.177
  - design: 436
    locks: [4, 9, 14]
    rank: 325
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.328987367911957
    range_quantiles: [14.637218753745566, 24.328987367911957, 33.5396388204891]
    time_median_s: 0.183
  - design: 437
    locks: [4, 9, 15]
    rank: 328
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.138533120380657
    range_quantiles: [13.759321301358034, 24.138533120380657, 34.42965971471734]
    time_median_s: 0.205
  - design: 438
    locks: [4, 9, 16]
    rank: 357
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.687408912070143
    range_quantiles: [12.302032246116946, 18.687408912070143, 28.352315207315904]
    time_median_s: 0.195
  - design: 439
    locks: [4, 10, 11]
    rank: 450
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.53513930035016
    range_quantiles: [1.228446885720771, 8.53513930035016, 13.871262179773758]
    time_median_s: 0.186
  - design: 440
    locks: [4, 10, 12]
    rank: 369
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.408147942803627
    range_quantiles: [11.77516827232225, 16.408147942803627, 19.63531588424239]
    time_median_s: 0.193
  - design: 441
    locks: [4, 10, 13]
    rank: 337
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.192358811542377
    range_quantiles: [17.275945707483732, 23.192358811542377, 28.925022822774704]
    time_median_s: 0.174
  - design: 442
    locks: [4, 10, 14]
    rank: 321
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.561251276768353
    range_quantiles: [1.5226825176547858, 24.561251276768353, 34.19533129690009]
    time_median_s: 0.222
  - design: 443
    locks: [4, 10, 15]
    rank: 319
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.107962578399302
    range_quantiles: [1.6149037945936588, 25.107962578399302, 37.26163460967989]
    time_median_s: 0.225
  - design: 444
    locks: [4, 10, 16]
    rank: 343
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 21.418074252138545
    range_quantiles: [1.811503407087607, 21.418074252138545, 31.704731739263465]
    time_median_s: 0.225
  - design: 445
    locks: [4, 11, 12]
    rank: 392
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.287223958491905
    range_quantiles: [1.3391246473772644, 13.287223958491905, 19.76623743534009]
    time_median_s: 0.21
  - design: 446
    locks: [4, 11, 13]
    rank: 330
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.949948452185023
    range_quantiles: [2.289498351014146, 23.949948452185023, 32.079886660680906]
    time_median_s: 0.198
  - design: 447
    locks: [4, 11, 14]
    rank: 322
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.51116360694154
    range_quantiles: [1.6906823936858706, 24.51116360694154, 39.76160414660335]
    time_median_s: 0.192
  - design: 448
    locks: [4, 11, 15]
    rank: 310
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.93726156889308
    range_quantiles: [1.7819302776791208, 27.93726156889308, 40.70142951388151]
    time_median_s: 0.235
  - design: 449
    locks: [4, 11, 16]
    rank: 316
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.31074928267967
    range_quantiles: [2.06772505033558, 25.31074928267967, 35.246058208849156]
    time_median_s: 0.218
  - design: 450
    locks: [4, 12, 13]
    rank: 347
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.21946793943182
    range_quantiles: [1.2503501807778132, 20.21946793943182, 28.921671858344823]
    time_median_s: 0.248
  - design: 451
    locks: [4, 12, 14]
    rank: 320
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.104264376008754
    range_quantiles: [1.9967124172472135, 25.104264376008754, 37.604538465400694]
    time_median_s: 0.206
  - design: 452
    locks: [4, 12, 15]
    rank: 300
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.591024829944697
    range_quantiles: [1.8298480305142433, 29.591024829944697, 44.82548747179081]
    time_median_s: 0.223
  - design: 453
    locks: [4, 12, 16]
    rank: 302
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.498439604888606
    range_quantiles: [2.3274074574871193, 29.498439604888606, 51.9495634979808]
    time_median_s: 0.216
  - design: 454
    locks: [4, 13, 14]
    rank: 298
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.365531566712594
    range_quantiles: [1.5695415587443198, 30.365531566712594, 44.367389524897206]
    time_median_s: 0.226
  - design: 455
    locks: [4, 13, 15]
    rank: 291
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 33.980534624351584
    range_quantiles: [1.752096159319384, 33.980534624351584, 54.795927811438204]
    time_median_s: 0.25
  - design: 456
    locks: [4, 13, 16]
    rank: 307
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.399429031377394
    range_quantiles: [2.2222024067591533, 28.399429031377394, 47.44687401530468]
    time_median_s: 0.228
  - design: 457
    locks: [4, 14, 15]
    rank: 293
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.81551631189846
    range_quantiles: [1.38276775924549, 31.81551631189846, 44.21601232329319]
    time_median_s: 0.231
  - design: 458
    locks: [4, 14, 16]
    rank: 306
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.984016152305415
    range_quantiles: [2.0023524647778483, 28.984016152305415, 67.87242811147428]
    time_median_s: 0.24
  - design: 459
    locks: [4, 15, 16]
    rank: 314
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 25.83359541861137
    range_quantiles: [1.551330889543606, 25.83359541861137, 40.54943184504407]
    time_median_s: 0.227
  - design: 460
    locks: [5, 6, 7]
    rank: 632
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.050144736688398
    range_quantiles: [1.756187135066113, 2.050144736688398, 2.223931770456052]
    time_median_s: 0.567
  - design: 461
    locks: [5, 6, 8]
    rank: 597
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.6688261628848324
    range_quantiles: [2.161941961333687, 2.6688261628848324, 2.9521388891509917]
    time_median_s: 0.593
  - design: 462
    locks: [5, 6, 9]
    rank: 549
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 3.869011674102025
    range_quantiles: [2.9063471791150293, 3.869011674102025, 3.9379467933413554]
    time_median_s: 0.204
  - design: 463
    locks: [5, 6, 10]
    rank: 548
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.873745806383236
    range_quantiles: [1.001222696400645, 3.873745806383236, 6.012008579663742]
    time_median_s: 0.29
  - design: 464
    locks: [5, 6, 11]
    rank: 505
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.501705237131422
    range_quantiles: [1.1456670691508666, 5.501705237131422, 7.560796042681214]
    time_median_s: 0.258
  - design: 465
    locks: [5, 6, 12]
    rank: 468
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 7.337317203525353
    range_quantiles: [1.8711527117019422, 7.337317203525353, 9.723818607793884]
    time_median_s: 0.284
  - design: 466
    locks: [5, 6, 13]
    rank: 436
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.576138492103505
    range_quantiles: [2.092814101450531, 9.576138492103505, 13.110488288438335]
    time_median_s: 0.231
  - design: 467
    locks: [5, 6, 14]
    rank: 404
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.593570212168201
    range_quantiles: [2.052466633963038, 12.593570212168201, 15.244747084502574]
    time_median_s: 0.196
  - design: 468
    locks: [5, 6, 15]
    rank: 416
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.43169407265597
    range_quantiles: [2.135936064753148, 11.43169407265597, 16.088799128235447]
    time_median_s: 0.18
  - design: 469
    locks: [5, 6, 16]
    rank: 447
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.741882978041092
    range_quantiles: [1.931563558852352, 8.741882978041092, 11.66688191852491]
    time_median_s: 0.185
  - design: 470
    locks: [5, 7, 8]
    rank: 602
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 2.574494324781055
    range_quantiles: [2.3625788905896243, 2.574494324781055, 2.772836011948788]
    time_median_s: 0.527
  - design: 471
    locks: [5, 7, 9]
    rank: 585
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.9336761912248206
    range_quantiles: [1.0448795281934622, 2.9336761912248206, 4.602767617023256]
    time_median_s: 0.205
  - design: 472
    locks: [5, 7, 10]
    rank: 547
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.881200176737347
    range_quantiles: [1.1084468568356518, 3.881200176737347, 6.503380128264197]
    time_median_s: 0.206
  - design: 473
    locks: [5, 7, 11]
    rank: 511
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.388230797461139
    range_quantiles: [2.2404818020360895, 5.388230797461139, 7.799741857023915]
    time_median_s: 0.195
  - design: 474
    locks: [5, 7, 12]
    rank: 467
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.37512880792461
    range_quantiles: [2.725416470811985, 7.37512880792461, 10.21361748336514]
    time_median_s: 0.217
  - design: 475
    locks: [5, 7, 13]
    rank: 421
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.071201084507814
    range_quantiles: [3.5872367865679236, 11.071201084507814, 12.746458984949872]
    time_median_s: 0.201
  - design: 476
    locks: [5, 7, 14]
    rank: 418
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.221248957084052
    range_quantiles: [3.80197589412869, 11.221248957084052, 16.858050762564176]
    time_median_s: 0.205
  - design: 477
    locks: [5, 7, 15]
    rank: 417
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.326639157225394
    range_quantiles: [3.4930841500114007, 11.326639157225394, 17.003412618317338]
    time_median_s: 0.186
  - design: 478
    locks: [5, 7, 16]
    rank: 440
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.214469873608236
    range_quantiles: [3.2977271460402373, 9.214469873608236, 12.811950998389912]
    time_median_s: 0.195
  - design: 479
    locks: [5, 8, 9]
    rank: 553
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 3.816440073693643
    range_quantiles: [2.8480273753769545, 3.816440073693643, 4.10016177387731]
    time_median_s: 0.206
  - design: 480
    locks: [5, 8, 10]
    rank: 552
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.8481137432902393
    range_quantiles: [2.5927649313702874, 3.8481137432902393, 5.539426697346037]
    time_median_s: 0.188
  - design: 481
    locks: [5, 8, 11]
    rank: 510
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.454422994033824
    range_quantiles: [3.3890931198948326, 5.454422994033824, 7.81378870648486]
    time_median_s: 0.179
  - design: 482
    locks: [5, 8, 12]
    rank: 470
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.029734200435004
    range_quantiles: [4.32431287914282, 7.029734200435004, 10.757000146458038]
    time_median_s: 0.181
  - design: 483
    locks: [5, 8, 13]
    rank: 434
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.844760963032817
    range_quantiles: [5.133885181186589, 9.844760963032817, 13.683326517616761]
    time_median_s: 0.189
  - design: 484
    locks: [5, 8, 14]
    rank: 412
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.750987131622962
    range_quantiles: [5.262572043982535, 11.750987131622962, 16.19192100468509]
    time_median_s: 0.205
  - design: 485
    locks: [5, 8, 15]
    rank: 415
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.453883249375767
    range_quantiles: [5.3942179257347025, 11.453883249375767, 16.194640642266315]
    time_median_s: 0.187
  - design: 486
    locks: [5, 8, 16]
    rank: 435
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.670598333253402
    range_quantiles: [4.654102100422721, 9.670598333253402, 14.121413666027989]
    time_median_s: 0.19
  - design: 487
    locks: [5, 9, 10]
    rank: 545
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.9836219228238146
    range_quantiles: [1.1333120680556994, 3.9836219228238146, 6.428671753464807]
    time_median_s: 0.189
  - design: 488
    locks: [5, 9, 11]
    rank: 507
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.472128685885814
    range_quantiles: [5.136395568197029, 5.472128685885814, 7.8472622116651705]
    time_median_s: 0.195
  - design: 489
    locks: [5, 9, 12]
    rank: 449
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.623118530316457
    range_quantiles: [5.590178169904853, 8.623118530316457, 10.4374430563286]
    time_median_s: 0.19
  - design: 490
    locks: [5, 9, 13]
    rank: 431
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.055678630698297
    range_quantiles: [6.242954828834788, 10.055678630698297, 14.350289234058042]
    time_median_s: 0.194
  - design: 491
    locks: [5, 9, 14]
    rank: 420
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.101112618644766
    range_quantiles: [6.6368651316552665, 11.101112618644766, 15.62317983071913]
    time_median_s: 0.213
  - design: 492
    locks: [5, 9, 15]
    rank: 408
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.103204029961569
    range_quantiles: [6.401708871962476, 12.103204029961569, 18.18305990706742]
    time_median_s: 0.198
  - design: 493
    locks: [5, 9, 16]
    rank: 422
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.045450769547456
    range_quantiles: [6.850316850654555, 11.045450769547456, 14.709536657226144]
    time_median_s: 0.203
  - design: 494
    locks: [5, 10, 11]
    rank: 502
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.696007306899031
    range_quantiles: [1.3284549766479246, 5.696007306899031, 7.933697633255676]
    time_median_s: 0.219
  - design: 495
    locks: [5, 10, 12]
    rank: 427
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.196559196529941
    range_quantiles: [6.709499292391838, 10.196559196529941, 12.136413569251474]
    time_median_s: 0.178
  - design: 496
    locks: [5, 10, 13]
    rank: 402
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.709630883705794
    range_quantiles: [7.5170722577960944, 12.709630883705794, 13.666089811880195]
    time_median_s: 0.179
  - design: 497
    locks: [5, 10, 14]
    rank: 407
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.237085775229563
    range_quantiles: [1.4864400662248172, 12.237085775229563, 18.20846911459958]
    time_median_s: 0.213
  - design: 498
    locks: [5, 10, 15]
    rank: 406
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.293163842822384
    range_quantiles: [1.5549823187810636, 12.293163842822384, 18.029371555744508]
    time_median_s: 0.217
  - design: 499
    locks: [5, 10, 16]
    rank: 424
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.758780443829279
    range_quantiles: [1.6965532869234878, 10.758780443829279, 14.925048245918205]
    time_median_s: 0.197
  - design: 500
    locks: [5, 11, 12]
    rank: 452
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.490085723813577
    range_quantiles: [1.837792494712543, 8.490085723813577, 10.38819874736084]
    time_median_s: 0.209
  - design: 501
    locks: [5, 11, 13]
    rank: 430
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.089554008109795
    range_quantiles: [1.8159916756370764, 10.089554008109795, 14.685744619277566]
    time_median_s: 0.192
  - design: 502
    locks: [5, 11, 14]
    rank: 401
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.800079860350076
    range_quantiles: [1.4726726176025362, 12.800079860350076, 18.70659678850073]
    time_median_s: 0.216
  - design: 503
    locks: [5, 11, 15]
    rank: 390
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.359979276909629
    range_quantiles: [1.5861854343313972, 13.359979276909629, 20.07775817079378]
    time_median_s: 0.218
  - design: 504
    locks: [5, 11, 16]
    rank: 411
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.870176106299152
    range_quantiles: [1.8326188783958717, 11.870176106299152, 18.045843833140037]
    time_median_s: 0.197
  - design: 505
    locks: [5, 12, 13]
    rank: 437
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.561710868553412
    range_quantiles: [1.514754557563918, 9.561710868553412, 14.208346208477822]
    time_median_s: 0.208
  - design: 506
    locks: [5, 12, 14]
    rank: 396
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.88279863706211
    range_quantiles: [1.8861325045300281, 12.88279863706211, 18.227782923086043]
    time_median_s: 0.237
  - design: 507
    locks: [5, 12, 15]
    rank: 371
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.093904664224052
    range_quantiles: [2.307439385846547, 16.093904664224052, 19.26732323044683]
    time_median_s: 0.201
  - design: 508
    locks: [5, 12, 16]
    rank: 382
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.345690764602676
    range_quantiles: [2.086390823071263, 14.345690764602676, 18.73274028827074]
    time_median_s: 0.195
  - design: 509
    locks: [5, 13, 14]
    rank: 381
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.877640385954113
    range_quantiles: [1.3819349883621528, 14.877640385954113, 16.86476614636471]
    time_median_s: 0.212
  - design: 510
    locks: [5, 13, 15]
    rank: 377
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.57296514742171
    range_quantiles: [1.5156881078890543, 15.57296514742171, 20.15622514462071]
    time_median_s: 0.213
  - design: 511
    locks: [5, 13, 16]
    rank: 380
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.029293030831763
    range_quantiles: [2.2104831405735266, 15.029293030831763, 19.91583656153586]
    time_median_s: 0.202
  - design: 512
    locks: [5, 14, 15]
    rank: 385
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.923928317446492
    range_quantiles: [1.3410272156640572, 13.923928317446492, 19.157154282254098]
    time_median_s: 0.181
  - design: 513
    locks: [5, 14, 16]
    rank: 391
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.29839335914703
    range_quantiles: [1.8409155033598281, 13.29839335914703, 28.15442033037753]
    time_median_s: 0.182
  - design: 514
    locks: [5, 15, 16]
    rank: 399
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 12.836369475679119
    range_quantiles: [1.4540242266616366, 12.836369475679119, 20.018204862750775]
    time_median_s: 0.186
  - design: 515
    locks: [6, 7, 8]
    rank: 639
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1.9437210749894365
    range_quantiles: [1.6730369167749926, 1.9437210749894365, 2.1263987949450165]
    time_median_s: 0.546
  - design: 516
    locks: [6, 7, 9]
    rank: 608
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 2.4917249535568495
    range_quantiles: [1.0165528430530963, 2.4917249535568495, 2.6751539517188503]
    time_median_s: 0.555
  - design: 517
    locks: [6, 7, 10]
    rank: 596
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.709587546610938
    range_quantiles: [1.021975633982363, 2.709587546610938, 3.431970989121203]
    time_median_s: 0.28
  - design: 518
    locks: [6, 7, 11]
    rank: 565
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.5440302603278786
    range_quantiles: [1.4562178570706292, 3.5440302603278786, 4.7522521835621365]
    time_median_s: 0.301
  - design: 519
    locks: [6, 7, 12]
    rank: 534
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.215243202290473
    range_quantiles: [1.8964193557613462, 4.215243202290473, 6.218027976780805]
    time_median_s: 0.229
  - design: 520
    locks: [6, 7, 13]
    rank: 512
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.3338986382214735
    range_quantiles: [1.93231156698479, 5.3338986382214735, 6.705506424257378]
    time_median_s: 0.243
  - design: 521
    locks: [6, 7, 14]
    rank: 487
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.201173642541754
    range_quantiles: [1.963296400385028, 6.201173642541754, 8.261990413300236]
    time_median_s: 0.197
  - design: 522
    locks: [6, 7, 15]
    rank: 495
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.872713342842504
    range_quantiles: [2.024513378263325, 5.872713342842504, 8.524195559991664]
    time_median_s: 0.205
  - design: 523
    locks: [6, 7, 16]
    rank: 521
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.899361676280772
    range_quantiles: [1.8124555138799108, 4.899361676280772, 6.940127119918368]
    time_median_s: 0.202
  - design: 524
    locks: [6, 8, 9]
    rank: 605
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 2.538906652733166
    range_quantiles: [2.093743042009738, 2.538906652733166, 2.9122435559725544]
    time_median_s: 0.228
  - design: 525
    locks: [6, 8, 10]
    rank: 591
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.7554874486873038
    range_quantiles: [1.8635277241636274, 2.7554874486873038, 4.256172120131523]
    time_median_s: 0.178
  - design: 526
    locks: [6, 8, 11]
    rank: 568
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.478059924975294
    range_quantiles: [2.507964148970507, 3.478059924975294, 4.6068653777434285]
    time_median_s: 0.222
  - design: 527
    locks: [6, 8, 12]
    rank: 532
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.351019536472265
    range_quantiles: [2.708282357448966, 4.351019536472265, 5.663129062903454]
    time_median_s: 0.233
  - design: 528
    locks: [6, 8, 13]
    rank: 503
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.632872542236152
    range_quantiles: [2.839751360547869, 5.632872542236152, 7.259580747694472]
    time_median_s: 0.242
  - design: 529
    locks: [6, 8, 14]
    rank: 500
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.755385516516873
    range_quantiles: [2.740705962401874, 5.755385516516873, 9.133333624554862]
    time_median_s: 0.182
  - design: 530
    locks: [6, 8, 15]
    rank: 486
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.215955410349694
    range_quantiles: [2.9123464287783003, 6.215955410349694, 8.187024823231186]
    time_median_s: 0.206
  - design: 531
    locks: [6, 8, 16]
    rank: 514
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.121862606388966
    range_quantiles: [2.6972311668785363, 5.121862606388966, 7.270663859450698]
    time_median_s: 0.207
  - design: 532
    locks: [6, 9, 10]
    rank: 574
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 4
    range_median: 3.2719027249012154
    range_quantiles: [1.0080888617978347, 3.2719027249012154, 4.184584328158179]
    time_median_s: 0.274
  - design: 533
    locks: [6, 9, 11]
    rank: 530
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.359418464296945
    range_quantiles: [2.6304919702083707, 4.359418464296945, 4.529194747019028]
    time_median_s: 0.238
  - design: 534
    locks: [6, 9, 12]
    rank: 524
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.8022004192580665
    range_quantiles: [3.320479220075226, 4.8022004192580665, 5.766140444837294]
    time_median_s: 0.186
  - design: 535
    locks: [6, 9, 13]
    rank: 508
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.471772099575567
    range_quantiles: [3.450622059966967, 5.471772099575567, 6.988772763913803]
    time_median_s: 0.222
  - design: 536
    locks: [6, 9, 14]
    rank: 479
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.542240968179651
    range_quantiles: [3.5708327601685452, 6.542240968179651, 8.907404994236176]
    time_median_s: 0.212
  - design: 537
    locks: [6, 9, 15]
    rank: 480
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.507435545466668
    range_quantiles: [3.6169452732138234, 6.507435545466668, 9.349239221885863]
    time_median_s: 0.224
  - design: 538
    locks: [6, 9, 16]
    rank: 509
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.462891959646933
    range_quantiles: [3.5187377762086727, 5.462891959646933, 7.947982743165978]
    time_median_s: 0.221
  - design: 539
    locks: [6, 10, 11]
    rank: 550
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.8598206662831527
    range_quantiles: [1.0658227073981783, 3.8598206662831527, 4.688407642995843]
    time_median_s: 0.238
  - design: 540
    locks: [6, 10, 12]
    rank: 498
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.782739920199935
    range_quantiles: [4.356021773321299, 5.782739920199935, 6.826695014777155]
    time_median_s: 0.196
  - design: 541
    locks: [6, 10, 13]
    rank: 471
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.986011855537414
    range_quantiles: [4.518618054848306, 6.986011855537414, 7.247349910215806]
    time_median_s: 0.22
  - design: 542
    locks: [6, 10, 14]
    rank: 485
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.389783395832526
    range_quantiles: [1.3280552066912974, 6.389783395832526, 8.478375728951693]
    time_median_s: 0.219
  - design: 543
    locks: [6, 10, 15]
    rank: 477
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.59716445627247
    range_quantiles: [1.5300412734116895, 6.59716445627247, 10.264803278046577]
    time_median_s: 0.274
  - design: 544
    locks: [6, 10, 16]
    rank: 496
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.816732256400676
    range_quantiles: [1.5102130668962763, 5.816732256400676, 8.122944167584567]
    time_median_s: 0.231
  - design: 545
    locks: [6, 11, 12]
    rank: 516
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.043244318019584
    range_quantiles: [1.3248643362592856, 5.043244318019584, 5.708872706305885]
    time_median_s: 0.234
  - design: 546
    locks: [6, 11, 13]
    rank: 488
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.184050896715331
    range_quantiles: [1.3468305291876317, 6.184050896715331, 7.323154835851976]
    time_median_s: 0.257
  - design: 547
    locks: [6, 11, 14]
    rank: 482
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.473012404060895
    range_quantiles: [2.2829161962428635, 6.473012404060895, 8.566858056368451]
    time_median_s: 0.234
  - design: 548
    locks: [6, 11, 15]
    rank: 475
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.807923325411394
    range_quantiles: [1.4073054463653574, 6.807923325411394, 9.349734014086113]
    time_median_s: 0.265
  - design: 549
    locks: [6, 11, 16]
    rank: 484
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.394536230231418
    range_quantiles: [1.741569439475591, 6.394536230231418, 8.672952008144367]
    time_median_s: 0.212
  - design: 550
    locks: [6, 12, 13]
    rank: 501
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.702856483311881
    range_quantiles: [1.4407732949179772, 5.702856483311881, 7.190808037331571]
    time_median_s: 0.224
  - design: 551
    locks: [6, 12, 14]
    rank: 454
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.450391526616079
    range_quantiles: [2.020338850924332, 8.450391526616079, 9.258352998198863]
    time_median_s: 0.202
  - design: 552
    locks: [6, 12, 15]
    rank: 462
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.011412643851584
    range_quantiles: [2.3533939003244777, 8.011412643851584, 9.83736713405977]
    time_median_s: 0.197
  - design: 553
    locks: [6, 12, 16]
    rank: 466
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.432956158512841
    range_quantiles: [1.9942555397077146, 7.432956158512841, 9.250526372940506]
    time_median_s: 0.205
  - design: 554
    locks: [6, 13, 14]
    rank: 465
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.463620660765486
    range_quantiles: [1.2990581075584706, 7.463620660765486, 9.076422132557067]
    time_median_s: 0.208
  - design: 555
    locks: [6, 13, 15]
    rank: 445
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.822316440532465
    range_quantiles: [1.4234179122983284, 8.822316440532465, 9.613526930371362]
    time_median_s: 0.188
  - design: 556
    locks: [6, 13, 16]
    rank: 451
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.526217472043683
    range_quantiles: [1.7483498617196287, 8.526217472043683, 9.66246767193002]
    time_median_s: 0.223
  - design: 557
    locks: [6, 14, 15]
    rank: 474
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.939968473194001
    range_quantiles: [1.4135987119797007, 6.939968473194001, 9.765650474492492]
    time_median_s: 0.19
  - design: 558
    locks: [6, 14, 16]
    rank: 461
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.18306271049853
    range_quantiles: [1.7134847957859114, 8.18306271049853, 14.612595922802443]
    time_median_s: 0.191
  - design: 559
    locks: [6, 15, 16]
    rank: 456
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.29666799764134
    range_quantiles: [1.4752142169276627, 8.29666799764134, 11.049956180917595]
    time_median_s: 0.195
  - design: 560
    locks: [7, 8, 9]
    rank: 651
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 1.7551852770826257
    range_quantiles: [1.5806239983369206, 1.7551852770826257, 1.8249844784714704]
    time_median_s: 0.164
  - design: 561
    locks: [7, 8, 10]
    rank: 634
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.9844920897248994
    range_quantiles: [1.5028139860495666, 1.9844920897248994, 2.3691964725092642]
    time_median_s: 0.16
  - design: 562
    locks: [7, 8, 11]
    rank: 609
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.4807648454851066
    range_quantiles: [1.6444786201827926, 2.4807648454851066, 2.7814413976134524]
    time_median_s: 0.209
  - design: 563
    locks: [7, 8, 12]
    rank: 587
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.903791067413165
    range_quantiles: [1.718979180311184, 2.903791067413165, 3.6210118480970848]
    time_median_s: 0.233
  - design: 564
    locks: [7, 8, 13]
    rank: 573
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.305361899665019
    range_quantiles: [1.6033716167932905, 3.305361899665019, 5.049114012900047]
    time_median_s: 0.195
  - design: 565
    locks: [7, 8, 14]
    rank: 560
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.664470439690836
    range_quantiles: [1.7722013104155718, 3.664470439690836, 4.745366706842253]
    time_median_s: 0.198
  - design: 566
    locks: [7, 8, 15]
    rank: 554
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.7993798939101304
    range_quantiles: [1.7295005435211972, 3.7993798939101304, 4.873744235854504]
    time_median_s: 0.184
  - design: 567
    locks: [7, 8, 16]
    rank: 562
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.622633958546945
    range_quantiles: [1.796788567213983, 3.622633958546945, 4.47923484673157]
    time_median_s: 0.202
  - design: 568
    locks: [7, 9, 10]
    rank: 616
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 2.254738034140633
    range_quantiles: [1.0182376711363341, 2.254738034140633, 2.6486757951331312]
    time_median_s: 0.167
  - design: 569
    locks: [7, 9, 11]
    rank: 594
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.736804357263586
    range_quantiles: [1.5867164814646806, 2.736804357263586, 2.986798429632031]
    time_median_s: 0.227
  - design: 570
    locks: [7, 9, 12]
    rank: 586
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.9172575733575608
    range_quantiles: [2.2642002354203994, 2.9172575733575608, 3.6282928291655754]
    time_median_s: 0.218
  - design: 571
    locks: [7, 9, 13]
    rank: 576
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.2162822989835202
    range_quantiles: [2.0286602159883333, 3.2162822989835202, 4.364420703849343]
    time_median_s: 0.179
  - design: 572
    locks: [7, 9, 14]
    rank: 551
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.8573833213022453
    range_quantiles: [2.264521554245794, 3.8573833213022453, 5.111987345793044]
    time_median_s: 0.181
  - design: 573
    locks: [7, 9, 15]
    rank: 540
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.0296735802250705
    range_quantiles: [2.3178078807329174, 4.0296735802250705, 5.498656718507348]
    time_median_s: 0.208
  - design: 574
    locks: [7, 9, 16]
    rank: 571
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.459327886652643
    range_quantiles: [2.2069267264053867, 3.459327886652643, 4.660710300176636]
    time_median_s: 0.2
  - design: 575
    locks: [7, 10, 11]
    rank: 601
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.600181015094692
    range_quantiles: [1.247577653317436, 2.600181015094692, 2.8035392727491506]
    time_median_s: 0.196
  - design: 576
    locks: [7, 10, 12]
    rank: 566
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.5435597943328165
    range_quantiles: [2.095410127132937, 3.5435597943328165, 4.357488441367228]
    time_median_s: 0.231
  - design: 577
    locks: [7, 10, 13]
    rank: 537
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.104278392066443
    range_quantiles: [2.9163857057353906, 4.104278392066443, 4.136885406506597]
    time_median_s: 0.196
  - design: 578
    locks: [7, 10, 14]
    rank: 535
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.162829556879621
    range_quantiles: [1.2771561516697874, 4.162829556879621, 5.099342900847422]
    time_median_s: 0.202
  - design: 579
    locks: [7, 10, 15]
    rank: 543
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.9909330030705914
    range_quantiles: [1.3558891497632557, 3.9909330030705914, 5.89438306863079]
    time_median_s: 0.212
  - design: 580
    locks: [7, 10, 16]
    rank: 561
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.6501418225961135
    range_quantiles: [1.3769557368962728, 3.6501418225961135, 5.2095741838243566]
    time_median_s: 0.22
  - design: 581
    locks: [7, 11, 12]
    rank: 570
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.462417113226301
    range_quantiles: [1.3674290880971018, 3.462417113226301, 3.812712965993789]
    time_median_s: 0.238
  - design: 582
    locks: [7, 11, 13]
    rank: 563
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.615567007142652
    range_quantiles: [2.033456476625438, 3.615567007142652, 4.211541103445766]
    time_median_s: 0.209
  - design: 583
    locks: [7, 11, 14]
    rank: 538
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.035209830944204
    range_quantiles: [2.1687749331909894, 4.035209830944204, 4.966453706232934]
    time_median_s: 0.187
  - design: 584
    locks: [7, 11, 15]
    rank: 546
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.97213996215624
    range_quantiles: [2.213413544955256, 3.97213996215624, 5.91830061755985]
    time_median_s: 0.192
  - design: 585
    locks: [7, 11, 16]
    rank: 555
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.79767748419071
    range_quantiles: [1.9980446217520997, 3.79767748419071, 4.854123106753963]
    time_median_s: 0.184
  - design: 586
    locks: [7, 12, 13]
    rank: 544
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.988622247605492
    range_quantiles: [1.5886653676733544, 3.988622247605492, 4.3059779611547935]
    time_median_s: 0.196
  - design: 587
    locks: [7, 12, 14]
    rank: 531
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.352442048643553
    range_quantiles: [2.0708346503556343, 4.352442048643553, 5.581358571036348]
    time_median_s: 0.199
  - design: 588
    locks: [7, 12, 15]
    rank: 525
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.656787294851314
    range_quantiles: [2.1964685529079255, 4.656787294851314, 5.681997734412763]
    time_median_s: 0.198
  - design: 589
    locks: [7, 12, 16]
    rank: 541
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.018533240121896
    range_quantiles: [2.3261284490311303, 4.018533240121896, 5.151288196556412]
    time_median_s: 0.212
  - design: 590
    locks: [7, 13, 14]
    rank: 527
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.51857671863047
    range_quantiles: [1.44288690840638, 4.51857671863047, 4.775914595217573]
    time_median_s: 0.193
  - design: 591
    locks: [7, 13, 15]
    rank: 517
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.0414002244745255
    range_quantiles: [1.3405475414472259, 5.0414002244745255, 5.558734959931892]
    time_median_s: 0.214
  - design: 592
    locks: [7, 13, 16]
    rank: 539
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.034633552809136
    range_quantiles: [1.436231585609064, 4.034633552809136, 5.2805536274435045]
    time_median_s: 0.192
  - design: 593
    locks: [7, 14, 15]
    rank: 526
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.604748576204583
    range_quantiles: [1.1838205685717806, 4.604748576204583, 5.831367213152882]
    time_median_s: 0.19
  - design: 594
    locks: [7, 14, 16]
    rank: 518
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.016578020955443
    range_quantiles: [1.4149611280906063, 5.016578020955443, 7.796254549474824]
    time_median_s: 0.197
  - design: 595
    locks: [7, 15, 16]
    rank: 559
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.7065772149044673
    range_quantiles: [1.3991418444749135, 3.7065772149044673, 6.008307702279746]
    time_median_s: 0.191
  - design: 596
    locks: [8, 9, 10]
    rank: 670
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.5258205279557562
    range_quantiles: [1.146890177924247, 1.5258205279557562, 2.30713963984881]
    time_median_s: 0.212
  - design: 597
    locks: [8, 9, 11]
    rank: 633
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.992093895327226
    range_quantiles: [1.2624133917390383, 1.992093895327226, 2.014487539196627]
    time_median_s: 0.231
  - design: 598
    locks: [8, 9, 12]
    rank: 626
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.1306675119779923
    range_quantiles: [1.557875009827469, 2.1306675119779923, 2.458833884939426]
    time_median_s: 0.192
  - design: 599
    locks: [8, 9, 13]
    rank: 612
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.363705156079734
    range_quantiles: [1.686529057054322, 2.363705156079734, 2.792594171604889]
    time_median_s: 0.193
  - design: 600
    locks: [8, 9, 14]
    rank: 593
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.7481022068807004
    range_quantiles: [1.5599641852033326, 2.7481022068807004, 3.441119647600917]
    time_median_s: 0.205
  - design: 601
    locks: [8, 9, 15]
    rank: 589
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.775148002247762
    range_quantiles: [1.57024877448093, 2.775148002247762, 3.299337659809891]
    time_median_s: 0.217
  - design: 602
    locks: [8, 9, 16]
    rank: 610
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.445880773838537
    range_quantiles: [1.5430677061350762, 2.445880773838537, 3.4362374077783837]
    time_median_s: 0.219
  - design: 603
    locks: [8, 10, 11]
    rank: 637
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.960934854027162
    range_quantiles: [1.1496970228942982, 1.960934854027162, 2.3212722469003664]
    time_median_s: 0.223
  - design: 604
    locks: [8, 10, 12]
    rank: 617
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.2546039915855753
    range_quantiles: [1.7209277295373584, 2.2546039915855753, 2.4072531771823]
    time_median_s: 0.194
  - design: 605
    locks: [8, 10, 13]
    rank: 603
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.5623972121349152
    range_quantiles: [1.9581098672447876, 2.5623972121349152, 2.7912880782163225]
    time_median_s: 0.191
  - design: 606
    locks: [8, 10, 14]
    rank: 600
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.6006806126980413
    range_quantiles: [2.109666154187408, 2.6006806126980413, 3.0388542554990887]
    time_median_s: 0.206
  - design: 607
    locks: [8, 10, 15]
    rank: 579
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.1182933963019432
    range_quantiles: [2.168706943344594, 3.1182933963019432, 3.5481477112848157]
    time_median_s: 0.21
  - design: 608
    locks: [8, 10, 16]
    rank: 607
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.510628816009303
    range_quantiles: [2.379216365569047, 2.510628816009303, 3.463407258548002]
    time_median_s: 0.212
  - design: 609
    locks: [8, 11, 12]
    rank: 627
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.1077773884534863
    range_quantiles: [1.352369102937113, 2.1077773884534863, 3.0707173206190586]
    time_median_s: 0.213
  - design: 610
    locks: [8, 11, 13]
    rank: 613
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.33454257119384
    range_quantiles: [1.9001026328273731, 2.33454257119384, 2.799170395927865]
    time_median_s: 0.194
  - design: 611
    locks: [8, 11, 14]
    rank: 590
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.765293858714159
    range_quantiles: [2.0699069869416027, 2.765293858714159, 3.32500454400288]
    time_median_s: 0.197
  - design: 612
    locks: [8, 11, 15]
    rank: 583
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.9883943435799587
    range_quantiles: [2.440031343998027, 2.9883943435799587, 3.512945613952972]
    time_median_s: 0.222
  - design: 613
    locks: [8, 11, 16]
    rank: 588
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.8033466372985347
    range_quantiles: [2.1094173555751112, 2.8033466372985347, 3.1634477563303873]
    time_median_s: 0.21
  - design: 614
    locks: [8, 12, 13]
    rank: 611
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.3843763412666408
    range_quantiles: [1.3825851954467694, 2.3843763412666408, 2.8139165491944675]
    time_median_s: 0.196
  - design: 615
    locks: [8, 12, 14]
    rank: 582
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.0132415922234395
    range_quantiles: [1.7577331366501687, 3.0132415922234395, 3.269467322022504]
    time_median_s: 0.215
  - design: 616
    locks: [8, 12, 15]
    rank: 580
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.0534760999626074
    range_quantiles: [1.965106597790246, 3.0534760999626074, 3.807919482030448]
    time_median_s: 0.2
  - design: 617
    locks: [8, 12, 16]
    rank: 599
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.640121080644773
    range_quantiles: [2.0409565563341303, 2.640121080644773, 4.482412865848901]
    time_median_s: 0.215
  - design: 618
    locks: [8, 13, 14]
    rank: 584
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.96014690627329
    range_quantiles: [1.317574994150851, 2.96014690627329, 3.16881814802036]
    time_median_s: 0.21
  - design: 619
    locks: [8, 13, 15]
    rank: 578
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.194498586537997
    range_quantiles: [1.3058832186411122, 3.194498586537997, 3.540865018040267]
    time_median_s: 0.218
  - design: 620
    locks: [8, 13, 16]
    rank: 606
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.5388114790416743
    range_quantiles: [1.3880279564555775, 2.5388114790416743, 3.839949902037022]
    time_median_s: 0.215
  - design: 621
    locks: [8, 14, 15]
    rank: 577
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.2008791254542226
    range_quantiles: [1.4056242498046096, 3.2008791254542226, 3.544053140414142]
    time_median_s: 0.211
  - design: 622
    locks: [8, 14, 16]
    rank: 595
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.712633218941758
    range_quantiles: [1.3754756936920427, 2.712633218941758, 4.603507293201792]
    time_median_s: 0.226
  - design: 623
    locks: [8, 15, 16]
    rank: 572
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.327244755153102
    range_quantiles: [1.3605166989475628, 3.327244755153102, 4.278310191143185]
    time_median_s: 0.192
  - design: 624
    locks: [9, 10, 11]
    rank: 668
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.559937907210045
    range_quantiles: [1.1885238235049365, 1.559937907210045, 1.8740288253744721]
    time_median_s: 0.225
  - design: 625
    locks: [9, 10, 12]
    rank: 650
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.7908387180258931
    range_quantiles: [1.5360788863286507, 1.7908387180258931, 2.2168217363331]
    time_median_s: 0.227
  - design: 626
    locks: [9, 10, 13]
    rank: 640
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.9190125985118993
    range_quantiles: [1.5187397042481408, 1.9190125985118993, 2.0139388275888823]
    time_median_s: 0.193
  - design: 627
    locks: [9, 10, 14]
    rank: 631
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.0632079774763596
    range_quantiles: [1.3846069721122416, 2.0632079774763596, 2.133925422843091]
    time_median_s: 0.211
  - design: 628
    locks: [9, 10, 15]
    rank: 638
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.959415692976307
    range_quantiles: [1.2038075482587716, 1.959415692976307, 2.4519467570967066]
    time_median_s: 0.205
  - design: 629
    locks: [9, 10, 16]
    rank: 636
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.9677239455796145
    range_quantiles: [1.2884316124548587, 1.9677239455796145, 2.1780459795578886]
    time_median_s: 0.195
  - design: 630
    locks: [9, 11, 12]
    rank: 666
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.5805915967643498
    range_quantiles: [1.469842891260975, 1.5805915967643498, 2.1507536765556514]
    time_median_s: 0.215
  - design: 631
    locks: [9, 11, 13]
    rank: 652
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.7380598719403795
    range_quantiles: [1.2829323357204492, 1.7380598719403795, 2.2210362204374463]
    time_median_s: 0.219
  - design: 632
    locks: [9, 11, 14]
    rank: 625
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 2.1518109059184156
    range_quantiles: [1.8375950168171478, 2.1518109059184156, 2.5427894810024907]
    time_median_s: 0.211
  - design: 633
    locks: [9, 11, 15]
    rank: 642
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.8666193521450516
    range_quantiles: [1.3990113951765253, 1.8666193521450516, 3.7489923757104755]
    time_median_s: 0.224
  - design: 634
    locks: [9, 11, 16]
    rank: 635
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.9826947577442533
    range_quantiles: [1.2847792566536371, 1.9826947577442533, 2.574993398160835]
    time_median_s: 0.196
  - design: 635
    locks: [9, 12, 13]
    rank: 653
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.7295623073417112
    range_quantiles: [1.3170578972617966, 1.7295623073417112, 2.1347997631030746]
    time_median_s: 0.226
  - design: 636
    locks: [9, 12, 14]
    rank: 623
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.1673053254779
    range_quantiles: [1.7614800774528323, 2.1673053254779, 2.4826742659253203]
    time_median_s: 0.213
  - design: 637
    locks: [9, 12, 15]
    rank: 618
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.2489543527393265
    range_quantiles: [2.1376648976915087, 2.2489543527393265, 2.2968764685470724]
    time_median_s: 0.194
  - design: 638
    locks: [9, 12, 16]
    rank: 624
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.1535801114138087
    range_quantiles: [2.01658777579324, 2.1535801114138087, 2.683137660519862]
    time_median_s: 0.223
  - design: 639
    locks: [9, 13, 14]
    rank: 641
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.908992357521757
    range_quantiles: [1.431064529268375, 1.908992357521757, 2.7304555834097]
    time_median_s: 0.229
  - design: 640
    locks: [9, 13, 15]
    rank: 620
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.2086962001113957
    range_quantiles: [1.2422058158202411, 2.2086962001113957, 2.388430574220172]
    time_median_s: 0.2
  - design: 641
    locks: [9, 13, 16]
    rank: 604
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.553837881298403
    range_quantiles: [1.2753700663892296, 2.553837881298403, 3.265598394457883]
    time_median_s: 0.204
  - design: 642
    locks: [9, 14, 15]
    rank: 615
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.2620002308018816
    range_quantiles: [1.3407995011700535, 2.2620002308018816, 3.3146257463213513]
    time_median_s: 0.224
  - design: 643
    locks: [9, 14, 16]
    rank: 629
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.0777742615573773
    range_quantiles: [1.4088614142071127, 2.0777742615573773, 3.0474680267485272]
    time_median_s: 0.216
  - design: 644
    locks: [9, 15, 16]
    rank: 628
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.093137360308119
    range_quantiles: [1.2038953360521172, 2.093137360308119, 2.4765456974255606]
    time_median_s: 0.192
  - design: 645
    locks: [10, 11, 12]
    rank: 675
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.4140583913355367
    range_quantiles: [1.34849104790166, 1.4140583913355367, 1.9532347828514276]
    time_median_s: 0.23
  - design: 646
    locks: [10, 11, 13]
    rank: 665
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.5833471915246284
    range_quantiles: [1.414464260899309, 1.5833471915246284, 1.7239586875274224]
    time_median_s: 0.2
  - design: 647
    locks: [10, 11, 14]
    rank: 659
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.628366380291663
    range_quantiles: [1.3633967733651844, 1.628366380291663, 2.1637943084179296]
    time_median_s: 0.225
  - design: 648
    locks: [10, 11, 15]
    rank: 657
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.6783527661302717
    range_quantiles: [1.0042150321890504, 1.6783527661302717, 1.729443629346299]
    time_median_s: 0.19
  - design: 649
    locks: [10, 11, 16]
    rank: 663
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.598877497585204
    range_quantiles: [1.4598366873940585, 1.598877497585204, 1.6543860728335933]
    time_median_s: 0.257
  - design: 650
    locks: [10, 12, 13]
    rank: 658
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.6498423935614237
    range_quantiles: [1.3204053271297334, 1.6498423935614237, 1.7798980834927556]
    time_median_s: 0.215
  - design: 651
    locks: [10, 12, 14]
    rank: 647
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.834467500262499
    range_quantiles: [1.6586156271382995, 1.834467500262499, 2.1821880386718826]
    time_median_s: 0.195
  - design: 652
    locks: [10, 12, 15]
    rank: 656
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.685098938613922
    range_quantiles: [1.5865044595550084, 1.685098938613922, 1.926316341536768]
    time_median_s: 0.199
  - design: 653
    locks: [10, 12, 16]
    rank: 649
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.7909043060116923
    range_quantiles: [1.6456273017948297, 1.7909043060116923, 2.1328216138801097]
    time_median_s: 0.216
  - design: 654
    locks: [10, 13, 14]
    rank: 648
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.8159197961033735
    range_quantiles: [1.4562650449368795, 1.8159197961033735, 3.095959982213997]
    time_median_s: 0.192
  - design: 655
    locks: [10, 13, 15]
    rank: 654
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.7151785568776736
    range_quantiles: [1.4651694781082945, 1.7151785568776736, 2.1253753517603475]
    time_median_s: 0.18
  - design: 656
    locks: [10, 13, 16]
    rank: 672
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.4772262280505184
    range_quantiles: [1.284796801224076, 1.4772262280505184, 2.0830518029216103]
    time_median_s: 0.193
  - design: 657
    locks: [10, 14, 15]
    rank: 655
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 1.7122796128342386
    range_quantiles: [1.5789987644455288, 1.7122796128342386, 1.95538019004383]
    time_median_s: 0.194
  - design: 658
    locks: [10, 14, 16]
    rank: 614
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.2733104971726346
    range_quantiles: [1.1702839810402872, 2.2733104971726346, 2.512271356896218]
    time_median_s: 0.185
  - design: 659
    locks: [10, 15, 16]
    rank: 643
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.857263067767183
    range_quantiles: [1.505677398646588, 1.857263067767183, 1.8958306835910739]
    time_median_s: 0.195
  - design: 660
    locks: [11, 12, 13]
    rank: 661
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.6036087808814155
    range_quantiles: [1.3267566006199614, 1.6036087808814155, 2.2361445337110952]
    time_median_s: 0.217
  - design: 661
    locks: [11, 12, 14]
    rank: 664
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.596878929460031
    range_quantiles: [1.3283336202587144, 1.596878929460031, 1.7888404806401683]
    time_median_s: 0.217
  - design: 662
    locks: [11, 12, 15]
    rank: 677
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.3916434711353394
    range_quantiles: [1.2704013519863464, 1.3916434711353394, 1.4105366073024004]
    time_median_s: 0.252
  - design: 663
    locks: [11, 12, 16]
    rank: 674
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.444575900083183
    range_quantiles: [1.3140310508267614, 1.444575900083183, 1.4953145091240143]
    time_median_s: 0.241
  - design: 664
    locks: [11, 13, 14]
    rank: 660
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.6231232525038155
    range_quantiles: [1.4284308338954033, 1.6231232525038155, 1.6839632885956208]
    time_median_s: 0.221
  - design: 665
    locks: [11, 13, 15]
    rank: 669
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 1.5383329717455987
    range_quantiles: [1.3634555448016707, 1.5383329717455987, 1.9270479640281863]
    time_median_s: 0.265
  - design: 666
    locks: [11, 13, 16]
    rank: 662
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.601108888166966
    range_quantiles: [1.2498598350358197, 1.601108888166966, 1.7514521530373046]
    time_median_s: 0.228
  - design: 667
    locks: [11, 14, 15]
    rank: 621
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.1963115036581
    range_quantiles: [1.5087781100561244, 2.1963115036581, 2.5177659265663173]
    time_median_s: 0.27
  - design: 668
    locks: [11, 14, 16]
    rank: 630
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.071820467881655
    range_quantiles: [1.3274725890321182, 2.071820467881655, 2.5207703756087345]
    time_median_s: 0.257
  - design: 669
    locks: [11, 15, 16]
    rank: 645
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.8496221002613265
    range_quantiles: [1.3259882741010531, 1.8496221002613265, 2.849790387804844]
    time_median_s: 0.257
  - design: 670
    locks: [12, 13, 14]
    rank: 678
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.3487615370568948
    range_quantiles: [1.1526542974707528, 1.3487615370568948, 1.4056167876402221]
    time_median_s: 0.212
  - design: 671
    locks: [12, 13, 15]
    rank: 676
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.4033066953346334
    range_quantiles: [1.384784973309339, 1.4033066953346334, 1.701034263144185]
    time_median_s: 0.282
  - design: 672
    locks: [12, 13, 16]
    rank: 673
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.4660579846991344
    range_quantiles: [1.220100404828308, 1.4660579846991344, 1.5676552188923256]
    time_median_s: 0.269
  - design: 673
    locks: [12, 14, 15]
    rank: 646
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.8427166826332282
    range_quantiles: [1.2169835335751769, 1.8427166826332282, 1.9548496320144342]
    time_median_s: 0.249
  - design: 674
    locks: [12, 14, 16]
    rank: 667
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.5649217046332295
    range_quantiles: [1.4515545509264263, 1.5649217046332295, 1.9536778473223693]
    time_median_s: 0.237
  - design: 675
    locks: [12, 15, 16]
    rank: 622
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.181237071869929
    range_quantiles: [1.498769540177181, 2.181237071869929, 2.189233704279069]
    time_median_s: 0.243
  - design: 676
    locks: [13, 14, 15]
    rank: 680
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 1.2829076234467323
    range_quantiles: [1.2278828249373384, 1.2829076234467323, 1.6803786307104782]
    time_median_s: 0.274
  - design: 677
    locks: [13, 14, 16]
    rank: 671
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1.4911135392309631
    range_quantiles: [1.286230885236488, 1.4911135392309631, 1.577110743088475]
    time_median_s: 0.236
  - design: 678
    locks: [13, 15, 16]
    rank: 679
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 1.3164303835240752
    range_quantiles: [1.2894595124374986, 1.3164303835240752, 2.538874283071266]
    time_median_s: 0.255
  - design: 679
    locks: [14, 15, 16]
    rank: 644
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1.8560992974177033
    range_quantiles: [1.374811639478394, 1.8560992974177033, 2.9604393340295756]
    time_median_s: 0.358
