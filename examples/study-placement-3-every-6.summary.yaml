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
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 5258.000724724845
    range_quantiles: [1729.457656919363, 5258.000724724845, 6083.904355970458]
    time_median_s: 0.37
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
    range_median: 4076.0461888154687
    range_quantiles: [1490.1330453078217, 4076.0461888154687, 4536.0163651384255]
    time_median_s: 0.359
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
    range_median: 3864.058028506123
    range_quantiles: [497.92760272994076, 3864.058028506123, 8029.8859811435195]
    time_median_s: 0.225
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
    range_median: 3671.269009897834
    range_quantiles: [1157.5891468219145, 3671.269009897834, 6892.401750870516]
    time_median_s: 0.345
  - design: 71
    locks: [0, 6, 13]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3559.97654195246
    range_quantiles: [870.0564920115534, 3559.97654195246, 7675.130965253966]
    time_median_s: 0.226
  - design: 107
    locks: [0, 11, 14]
    rank: 6
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3559.754569065389
    range_quantiles: [1026.7775502005618, 3559.754569065389, 4089.8874927794227]
    time_median_s: 0.434
  - design: 96
    locks: [0, 9, 14]
    rank: 7
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3370.118569652158
    range_quantiles: [1858.1313093851195, 3370.118569652158, 6721.856706161492]
    time_median_s: 0.361
  - design: 50
    locks: [0, 4, 13]
    rank: 8
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3359.9733284308427
    range_quantiles: [252.56676646877628, 3359.9733284308427, 6966.151973065126]
    time_median_s: 0.292
  - design: 108
    locks: [0, 11, 15]
    rank: 9
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3255.944611558974
    range_quantiles: [1386.9403212548757, 3255.944611558974, 3630.6516177151657]
    time_median_s: 0.426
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
    range_median: 3215.349417767328
    range_quantiles: [718.202041295512, 3215.349417767328, 6765.634683353708]
    time_median_s: 0.244
marked:
  - design: 91
    locks: [0, 8, 16]
    rank: 179
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 90.04904471157826
    range_quantiles: [50.03830779988029, 90.04904471157826, 161.61050863906576]
    time_median_s: 0.2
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
    range_median: 2676.5761762599914
    range_quantiles: [133.57633426676495, 2676.5761762599914, 5459.540962443865]
    time_median_s: 0.295
designs:
  - design: 0
    locks: [0, 1, 2]
    rank: 445
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 8.87185054034713
    range_quantiles: [3.442461465471026, 8.87185054034713, 10.823087871125882]
    time_median_s: 0.43
  - design: 1
    locks: [0, 1, 3]
    rank: 366
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 17.18685864023458
    range_quantiles: [5.152781587018941, 17.18685864023458, 35.33930232246471]
    time_median_s: 0.334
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
    range_median: 37.55334714191399
    range_quantiles: [6.48890789072975, 37.55334714191399, 55.17062820724989]
    time_median_s: 0.286
  - design: 3
    locks: [0, 1, 5]
    rank: 223
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.20966536996398
    range_quantiles: [10.40823023371288, 58.20966536996398, 99.61755090917168]
    time_median_s: 0.271
  - design: 4
    locks: [0, 1, 6]
    rank: 181
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 88.49074438474022
    range_quantiles: [9.707939091540988, 88.49074438474022, 134.55473333502775]
    time_median_s: 0.239
  - design: 5
    locks: [0, 1, 7]
    rank: 153
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.35073647618574
    range_quantiles: [2.0409438513292097, 118.35073647618574, 175.59127052752956]
    time_median_s: 0.244
  - design: 6
    locks: [0, 1, 8]
    rank: 132
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 150.01273625984982
    range_quantiles: [2.0836145377868527, 150.01273625984982, 240.11439023292306]
    time_median_s: 0.301
  - design: 7
    locks: [0, 1, 9]
    rank: 108
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 201.83567012400505
    range_quantiles: [2.1989674674643944, 201.83567012400505, 346.39650934074166]
    time_median_s: 0.205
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
    range_median: 259.05076070080526
    range_quantiles: [1.4410690084052764, 259.05076070080526, 707.0618697453081]
    time_median_s: 0.202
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
    range_median: 359.65997942147334
    range_quantiles: [1.2421249324156947, 359.65997942147334, 771.5141418138253]
    time_median_s: 0.204
  - design: 10
    locks: [0, 1, 12]
    rank: 72
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 447.11312458530756
    range_quantiles: [1.1483336266938489, 447.11312458530756, 1003.4741428556088]
    time_median_s: 0.241
  - design: 11
    locks: [0, 1, 13]
    rank: 67
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 504.7568547754091
    range_quantiles: [1.411203599271634, 504.7568547754091, 1167.6518186531994]
    time_median_s: 0.35
  - design: 12
    locks: [0, 1, 14]
    rank: 52
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 893.8716389592958
    range_quantiles: [1.0926871147002402, 893.8716389592958, 1003.7522553048512]
    time_median_s: 0.447
  - design: 13
    locks: [0, 1, 15]
    rank: 64
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 570.9719863158175
    range_quantiles: [289.33966211531276, 570.9719863158175, 609.6062029674314]
    time_median_s: 0.722
  - design: 14
    locks: [0, 1, 16]
    rank: 227
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 56.15287260262668
    range_quantiles: [34.57579832699685, 56.15287260262668, 59.88327785476685]
    time_median_s: 0.538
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
    range_median: 17.648180239138476
    range_quantiles: [1.2273886904626992, 17.648180239138476, 33.817838011857695]
    time_median_s: 0.311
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
    range_median: 43.864302982866526
    range_quantiles: [16.677439366641075, 43.864302982866526, 62.76676684518794]
    time_median_s: 0.286
  - design: 17
    locks: [0, 2, 5]
    rank: 180
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 89.37810404504106
    range_quantiles: [1.94250658432082, 89.37810404504106, 144.23942925583447]
    time_median_s: 0.251
  - design: 18
    locks: [0, 2, 6]
    rank: 139
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 136.6346880063067
    range_quantiles: [2.344772310420015, 136.6346880063067, 221.8373472714213]
    time_median_s: 0.234
  - design: 19
    locks: [0, 2, 7]
    rank: 109
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 200.5279126545896
    range_quantiles: [3.304330635266003, 200.5279126545896, 330.8020984965455]
    time_median_s: 0.216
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
    range_median: 265.14468181438787
    range_quantiles: [3.6503055809370957, 265.14468181438787, 427.35661429623315]
    time_median_s: 0.278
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
    range_median: 357.9264241178623
    range_quantiles: [2.967723441863637, 357.9264241178623, 708.2058183205222]
    time_median_s: 0.222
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
    range_median: 498.57469604448596
    range_quantiles: [1.4513584776664203, 498.57469604448596, 1295.6938578130591]
    time_median_s: 0.221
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
    range_median: 718.0719973488951
    range_quantiles: [1.315236900291933, 718.0719973488951, 1758.5986551949939]
    time_median_s: 0.228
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
    range_median: 958.9165512709411
    range_quantiles: [1.6705833797471998, 958.9165512709411, 2089.441291834681]
    time_median_s: 0.268
  - design: 25
    locks: [0, 2, 13]
    rank: 44
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1202.2715308566696
    range_quantiles: [1.4714914650449018, 1202.2715308566696, 3567.2826542801954]
    time_median_s: 0.312
  - design: 26
    locks: [0, 2, 14]
    rank: 27
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2116.021138639021
    range_quantiles: [1.4317012482051388, 2116.021138639021, 2304.408630085475]
    time_median_s: 0.443
  - design: 27
    locks: [0, 2, 15]
    rank: 41
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1297.6803221787302
    range_quantiles: [664.3463388078671, 1297.6803221787302, 1371.6306103836062]
    time_median_s: 0.655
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
    range_median: 37.85065314144331
    range_quantiles: [1.003837626954904, 37.85065314144331, 40.98708162260343]
    time_median_s: 0.418
  - design: 29
    locks: [0, 3, 4]
    rank: 277
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 37.07257988872559
    range_quantiles: [1.7829066425767282, 37.07257988872559, 58.33751003365585]
    time_median_s: 0.301
  - design: 30
    locks: [0, 3, 5]
    rank: 182
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 87.08650527898577
    range_quantiles: [2.2856213852348826, 87.08650527898577, 117.27080837703254]
    time_median_s: 0.253
  - design: 31
    locks: [0, 3, 6]
    rank: 128
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 162.16400796526585
    range_quantiles: [4.614095151700369, 162.16400796526585, 238.37924914993215]
    time_median_s: 0.269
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
    range_median: 271.9170248136816
    range_quantiles: [6.5113349674488905, 271.9170248136816, 407.29603384336525]
    time_median_s: 0.218
  - design: 33
    locks: [0, 3, 8]
    rank: 74
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 375.46839857535645
    range_quantiles: [7.588463586638155, 375.46839857535645, 629.0714365928679]
    time_median_s: 0.252
  - design: 34
    locks: [0, 3, 9]
    rank: 65
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 565.9127977104138
    range_quantiles: [7.3395911963875236, 565.9127977104138, 1006.1813115888503]
    time_median_s: 0.166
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
    range_median: 846.6411826199908
    range_quantiles: [12.195140861491577, 846.6411826199908, 1780.2418966623707]
    time_median_s: 0.194
  - design: 36
    locks: [0, 3, 11]
    rank: 40
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1328.5059354338814
    range_quantiles: [14.123761241143931, 1328.5059354338814, 2693.7445068230245]
    time_median_s: 0.221
  - design: 37
    locks: [0, 3, 12]
    rank: 35
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1698.5007222927215
    range_quantiles: [15.918967251592868, 1698.5007222927215, 3772.6290629051323]
    time_median_s: 0.218
  - design: 38
    locks: [0, 3, 13]
    rank: 25
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2250.77776467838
    range_quantiles: [16.02396636793973, 2250.77776467838, 5861.01541877897]
    time_median_s: 0.342
  - design: 39
    locks: [0, 3, 14]
    rank: 29
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2083.6750839983624
    range_quantiles: [1.2859117575533354, 2083.6750839983624, 4459.531564328139]
    time_median_s: 0.332
  - design: 40
    locks: [0, 3, 15]
    rank: 43
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1233.9828948185564
    range_quantiles: [1.0117430356835406, 1233.9828948185564, 2620.3389714902137]
    time_median_s: 0.317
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
    range_median: 18.262445083804224
    range_quantiles: [1.0000629088378261, 18.262445083804224, 26.419461372516263]
    time_median_s: 0.153
  - design: 42
    locks: [0, 4, 5]
    rank: 221
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.68194493609964
    range_quantiles: [2.4702091718218906, 58.68194493609964, 86.41354953621547]
    time_median_s: 0.25
  - design: 43
    locks: [0, 4, 6]
    rank: 156
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 113.25891919058826
    range_quantiles: [5.562420435187358, 113.25891919058826, 173.2311572501208]
    time_median_s: 0.24
  - design: 44
    locks: [0, 4, 7]
    rank: 100
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 218.0215207408942
    range_quantiles: [10.750247665322194, 218.0215207408942, 307.2994623606229]
    time_median_s: 0.216
  - design: 45
    locks: [0, 4, 8]
    rank: 73
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 385.1450388335573
    range_quantiles: [19.74675874368127, 385.1450388335573, 696.9335654411477]
    time_median_s: 0.239
  - design: 46
    locks: [0, 4, 9]
    rank: 58
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 644.2813689785501
    range_quantiles: [30.934537011715168, 644.2813689785501, 1092.3546842210906]
    time_median_s: 0.194
  - design: 47
    locks: [0, 4, 10]
    rank: 45
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1058.2669777165236
    range_quantiles: [52.40437970368722, 1058.2669777165236, 2173.658043620739]
    time_median_s: 0.191
  - design: 48
    locks: [0, 4, 11]
    rank: 33
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1882.9331664521217
    range_quantiles: [87.06737447954129, 1882.9331664521217, 3666.2119567244526]
    time_median_s: 0.244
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
    range_median: 2676.5761762599914
    range_quantiles: [133.57633426676495, 2676.5761762599914, 5459.540962443865]
    time_median_s: 0.295
  - design: 50
    locks: [0, 4, 13]
    rank: 8
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3359.9733284308427
    range_quantiles: [252.56676646877628, 3359.9733284308427, 6966.151973065126]
    time_median_s: 0.292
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
    range_median: 2937.2936307464906
    range_quantiles: [194.94010666241908, 2937.2936307464906, 5717.283054677856]
    time_median_s: 0.265
  - design: 52
    locks: [0, 4, 15]
    rank: 32
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1884.7337079881283
    range_quantiles: [138.61207826170335, 1884.7337079881283, 3640.518145703998]
    time_median_s: 0.24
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
    range_median: 29.489949991521065
    range_quantiles: [1.9463992960911731, 29.489949991521065, 44.0747470200182]
    time_median_s: 0.133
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
    range_median: 76.25622993328795
    range_quantiles: [2.1926885901286646, 76.25622993328795, 108.77467405252324]
    time_median_s: 0.242
  - design: 55
    locks: [0, 5, 7]
    rank: 138
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 137.72685574729854
    range_quantiles: [4.263642721900135, 137.72685574729854, 236.6786511964099]
    time_median_s: 0.226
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
    range_median: 280.10193791183985
    range_quantiles: [8.769849384358556, 280.10193791183985, 394.2622994422377]
    time_median_s: 0.211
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
    range_median: 524.8006786132175
    range_quantiles: [17.17719634478355, 524.8006786132175, 795.3665825631734]
    time_median_s: 0.198
  - design: 58
    locks: [0, 5, 10]
    rank: 49
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 996.0428854850941
    range_quantiles: [28.752183579643763, 996.0428854850941, 1842.0770596708862]
    time_median_s: 0.21
  - design: 59
    locks: [0, 5, 11]
    rank: 34
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1798.6998826046477
    range_quantiles: [50.75101870181065, 1798.6998826046477, 3343.786420285826]
    time_median_s: 0.195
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
    range_median: 3023.8556813775813
    range_quantiles: [467.5744714227858, 3023.8556813775813, 6426.542508666974]
    time_median_s: 0.196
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
    range_median: 3864.058028506123
    range_quantiles: [497.92760272994076, 3864.058028506123, 8029.8859811435195]
    time_median_s: 0.225
  - design: 62
    locks: [0, 5, 14]
    rank: 12
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3178.028343282506
    range_quantiles: [394.26229910605997, 3178.028343282506, 6524.611465182123]
    time_median_s: 0.267
  - design: 63
    locks: [0, 5, 15]
    rank: 28
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2092.071715248166
    range_quantiles: [281.54510502047594, 2092.071715248166, 4015.1538472925927]
    time_median_s: 0.202
  - design: 64
    locks: [0, 5, 16]
    rank: 268
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 39.740287613228276
    range_quantiles: [5.366635524363039, 39.740287613228276, 61.4636831028146]
    time_median_s: 0.1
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
    range_median: 94.61516224121372
    range_quantiles: [2.128007898021745, 94.61516224121372, 147.0633341964979]
    time_median_s: 0.206
  - design: 66
    locks: [0, 6, 8]
    rank: 120
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 174.60439724795955
    range_quantiles: [4.477104673349442, 174.60439724795955, 277.6426476053866]
    time_median_s: 0.248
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
    range_median: 355.82091849217306
    range_quantiles: [8.450604899535797, 355.82091849217306, 604.6871086495902]
    time_median_s: 0.22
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
    range_median: 721.2100822392782
    range_quantiles: [19.520465921240472, 721.2100822392782, 1367.9998070255945]
    time_median_s: 0.26
  - design: 69
    locks: [0, 6, 11]
    rank: 37
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1454.6026651677366
    range_quantiles: [37.48977065457949, 1454.6026651677366, 2786.6210551268355]
    time_median_s: 0.197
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
    range_median: 2743.609492612756
    range_quantiles: [758.752585398989, 2743.609492612756, 5447.805935588131]
    time_median_s: 0.196
  - design: 71
    locks: [0, 6, 13]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3559.97654195246
    range_quantiles: [870.0564920115534, 3559.97654195246, 7675.130965253966]
    time_median_s: 0.226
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
    range_median: 3215.349417767328
    range_quantiles: [718.202041295512, 3215.349417767328, 6765.634683353708]
    time_median_s: 0.244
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
    range_median: 2366.151460405995
    range_quantiles: [517.3492898766541, 2366.151460405995, 4380.478649597907]
    time_median_s: 0.227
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
    range_median: 54.130480242880154
    range_quantiles: [12.602964502377551, 54.130480242880154, 87.44383323384744]
    time_median_s: 0.109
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
    range_median: 119.90468418294243
    range_quantiles: [2.270400224865927, 119.90468418294243, 195.45110548235863]
    time_median_s: 0.265
  - design: 76
    locks: [0, 7, 9]
    rank: 96
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 221.70811973804743
    range_quantiles: [4.227253290920395, 221.70811973804743, 396.8106204601211]
    time_median_s: 0.217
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
    range_median: 486.9684715204988
    range_quantiles: [10.170901969910396, 486.9684715204988, 905.9809250229328]
    time_median_s: 0.234
  - design: 78
    locks: [0, 7, 11]
    rank: 48
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1010.6204417935705
    range_quantiles: [472.83934002719303, 1010.6204417935705, 1968.4039736193613]
    time_median_s: 0.383
  - design: 79
    locks: [0, 7, 12]
    rank: 30
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2077.180850457036
    range_quantiles: [862.8930366213533, 2077.180850457036, 5044.377103057227]
    time_median_s: 0.403
  - design: 80
    locks: [0, 7, 13]
    rank: 11
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3179.3011335894566
    range_quantiles: [1225.0911973239286, 3179.3011335894566, 6632.969267537463]
    time_median_s: 0.431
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
    range_median: 3671.269009897834
    range_quantiles: [1157.5891468219145, 3671.269009897834, 6892.401750870516]
    time_median_s: 0.345
  - design: 82
    locks: [0, 7, 15]
    rank: 23
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2362.1041950565454
    range_quantiles: [839.3098508304186, 2362.1041950565454, 5067.440189752291]
    time_median_s: 0.334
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
    range_median: 69.92010472622127
    range_quantiles: [28.076154969398065, 69.92010472622127, 118.64587431637028]
    time_median_s: 0.153
  - design: 84
    locks: [0, 8, 9]
    rank: 131
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 153.21009415938323
    range_quantiles: [2.4233185139820415, 153.21009415938323, 292.24908222581223]
    time_median_s: 0.362
  - design: 85
    locks: [0, 8, 10]
    rank: 75
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 372.91772044434225
    range_quantiles: [269.41795706795665, 372.91772044434225, 631.6734970208115]
    time_median_s: 0.367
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
    range_median: 663.4575567176195
    range_quantiles: [430.49227954411975, 663.4575567176195, 1497.4458545617538]
    time_median_s: 0.365
  - design: 87
    locks: [0, 8, 12]
    rank: 39
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1366.4888313541023
    range_quantiles: [760.9652422771088, 1366.4888313541023, 3448.742588009327]
    time_median_s: 0.259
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
    range_median: 2467.2085960659806
    range_quantiles: [1849.0001497944113, 2467.2085960659806, 6352.841825944756]
    time_median_s: 0.358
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
    range_median: 3076.2972084606877
    range_quantiles: [1582.496918892317, 3076.2972084606877, 6967.407884416742]
    time_median_s: 0.444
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
    range_median: 2125.049352611074
    range_quantiles: [1218.8433531367327, 2125.049352611074, 5369.581471290117]
    time_median_s: 0.311
  - design: 91
    locks: [0, 8, 16]
    rank: 179
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 90.04904471157826
    range_quantiles: [50.03830779988029, 90.04904471157826, 161.61050863906576]
    time_median_s: 0.2
  - design: 92
    locks: [0, 9, 10]
    rank: 98
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 219.37827315137784
    range_quantiles: [2.3850511072352365, 219.37827315137784, 501.2883460641208]
    time_median_s: 0.289
  - design: 93
    locks: [0, 9, 11]
    rank: 60
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 615.6048260363029
    range_quantiles: [456.17597733339977, 615.6048260363029, 1001.5571182113399]
    time_median_s: 0.317
  - design: 94
    locks: [0, 9, 12]
    rank: 42
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1254.4493142097624
    range_quantiles: [949.8116873763388, 1254.4493142097624, 2224.813063527519]
    time_median_s: 0.461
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
    range_median: 2755.4114265839858
    range_quantiles: [1914.5896725198488, 2755.4114265839858, 6616.154784943513]
    time_median_s: 0.312
  - design: 96
    locks: [0, 9, 14]
    rank: 7
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3370.118569652158
    range_quantiles: [1858.1313093851195, 3370.118569652158, 6721.856706161492]
    time_median_s: 0.361
  - design: 97
    locks: [0, 9, 15]
    rank: 21
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2388.3504756745588
    range_quantiles: [1548.3147051066055, 2388.3504756745588, 4874.049984927505]
    time_median_s: 0.329
  - design: 98
    locks: [0, 9, 16]
    rank: 134
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 147.26445690883403
    range_quantiles: [88.96393522215898, 147.26445690883403, 244.26857686661003]
    time_median_s: 0.208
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
    range_median: 303.5139494168725
    range_quantiles: [1.6009574597866167, 303.5139494168725, 682.0462465987686]
    time_median_s: 0.565
  - design: 100
    locks: [0, 10, 12]
    rank: 47
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1018.5403279909774
    range_quantiles: [605.0371595547994, 1018.5403279909774, 1452.445209986845]
    time_median_s: 0.398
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
    range_median: 2521.099717778355
    range_quantiles: [1270.7082861887434, 2521.099717778355, 4828.244738305544]
    time_median_s: 0.419
  - design: 102
    locks: [0, 10, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 5258.000724724845
    range_quantiles: [1729.457656919363, 5258.000724724845, 6083.904355970458]
    time_median_s: 0.37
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
    range_median: 4076.0461888154687
    range_quantiles: [1490.1330453078217, 4076.0461888154687, 4536.0163651384255]
    time_median_s: 0.359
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
    range_median: 359.76962256262783
    range_quantiles: [172.53072315091075, 359.76962256262783, 388.6560810901818]
    time_median_s: 0.188
  - design: 105
    locks: [0, 11, 12]
    rank: 51
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 909.3638285943447
    range_quantiles: [2.8552504174778623, 909.3638285943447, 1227.3459412845457]
    time_median_s: 0.553
  - design: 106
    locks: [0, 11, 13]
    rank: 36
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1505.1872234357913
    range_quantiles: [1.4093529072571644, 1505.1872234357913, 2669.572605631447]
    time_median_s: 0.421
  - design: 107
    locks: [0, 11, 14]
    rank: 6
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3559.754569065389
    range_quantiles: [1026.7775502005618, 3559.754569065389, 4089.8874927794227]
    time_median_s: 0.434
  - design: 108
    locks: [0, 11, 15]
    rank: 9
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3255.944611558974
    range_quantiles: [1386.9403212548757, 3255.944611558974, 3630.6516177151657]
    time_median_s: 0.426
  - design: 109
    locks: [0, 11, 16]
    rank: 71
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 463.24212805977004
    range_quantiles: [217.4465604065011, 463.24212805977004, 502.5361120950748]
    time_median_s: 0.208
  - design: 110
    locks: [0, 12, 13]
    rank: 38
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1398.136870987556
    range_quantiles: [2.555103219353847, 1398.136870987556, 1628.0737016490343]
    time_median_s: 0.534
  - design: 111
    locks: [0, 12, 14]
    rank: 31
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2026.741979940766
    range_quantiles: [843.1393893848533, 2026.741979940766, 3246.947846838771]
    time_median_s: 0.308
  - design: 112
    locks: [0, 12, 15]
    rank: 24
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2281.093049585654
    range_quantiles: [829.6871162260986, 2281.093049585654, 2397.239327135974]
    time_median_s: 0.314
  - design: 113
    locks: [0, 12, 16]
    rank: 62
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 592.0003085312923
    range_quantiles: [267.3284914212976, 592.0003085312923, 725.8472499510839]
    time_median_s: 0.245
  - design: 114
    locks: [0, 13, 14]
    rank: 46
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1050.0837816255153
    range_quantiles: [1.252758866213207, 1050.0837816255153, 1071.7258400768987]
    time_median_s: 0.57
  - design: 115
    locks: [0, 13, 15]
    rank: 61
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 615.1180539831636
    range_quantiles: [1.0130526460328626, 615.1180539831636, 2143.837760338073]
    time_median_s: 0.509
  - design: 116
    locks: [0, 13, 16]
    rank: 57
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 644.3346741852505
    range_quantiles: [1.0108223588740288, 644.3346741852505, 655.9713170500614]
    time_median_s: 0.286
  - design: 117
    locks: [0, 14, 15]
    rank: 59
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 622.1022049399845
    range_quantiles: [1.2107926864249405, 622.1022049399845, 706.2468634258104]
    time_median_s: 0.921
  - design: 118
    locks: [0, 14, 16]
    rank: 63
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 573.8467220897245
    range_quantiles: [249.7665811644645, 573.8467220897245, 606.6359056332523]
    time_median_s: 0.575
  - design: 119
    locks: [0, 15, 16]
    rank: 70
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 474.6093581997423
    range_quantiles: [146.18523397912068, 474.6093581997423, 504.7968469555664]
    time_median_s: 0.644
  - design: 120
    locks: [1, 2, 3]
    rank: 546
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.8852016321345304
    range_quantiles: [1.0630980399264505, 3.8852016321345304, 4.48206116605619]
    time_median_s: 0.291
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
    range_median: 5.755597112489495
    range_quantiles: [2.366104918671845, 5.755597112489495, 7.580528702382845]
    time_median_s: 0.281
  - design: 122
    locks: [1, 2, 5]
    rank: 462
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.926280503602627
    range_quantiles: [1.344596836951012, 7.926280503602627, 10.784174288207158]
    time_median_s: 0.527
  - design: 123
    locks: [1, 2, 6]
    rank: 420
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.191817384307443
    range_quantiles: [1.410189140900709, 11.191817384307443, 17.913485890714863]
    time_median_s: 0.276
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
    range_median: 15.781815366516415
    range_quantiles: [1.625655284859574, 15.781815366516415, 22.46507071343386]
    time_median_s: 0.292
  - design: 125
    locks: [1, 2, 8]
    rank: 347
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.164826317509533
    range_quantiles: [1.4083167485419015, 20.164826317509533, 32.46787126027013]
    time_median_s: 0.401
  - design: 126
    locks: [1, 2, 9]
    rank: 307
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.274748489426333
    range_quantiles: [1.4778549628841617, 28.274748489426333, 54.81640678482288]
    time_median_s: 0.413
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
    range_median: 38.72763934159659
    range_quantiles: [1.6004335795299116, 38.72763934159659, 64.32488333972711]
    time_median_s: 0.439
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
    range_median: 57.01529571947997
    range_quantiles: [2.4135595971941437, 57.01529571947997, 99.47091487891666]
    time_median_s: 0.301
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
    range_median: 84.42047552038709
    range_quantiles: [1.3312883692396111, 84.42047552038709, 168.699002598943]
    time_median_s: 0.374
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
    range_median: 236.68401970145126
    range_quantiles: [67.31001585354205, 236.68401970145126, 255.98893801531756]
    time_median_s: 0.387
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
    range_median: 250.1771640128115
    range_quantiles: [97.29028466108296, 250.1771640128115, 271.973497467273]
    time_median_s: 0.489
  - design: 132
    locks: [1, 2, 15]
    rank: 115
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 190.89098081335257
    range_quantiles: [79.50125217090476, 190.89098081335257, 222.8635556838081]
    time_median_s: 0.696
  - design: 133
    locks: [1, 2, 16]
    rank: 158
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 5
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 109.23191944469626
    range_quantiles: [54.342707735593514, 109.23191944469626, 114.8380552916004]
    time_median_s: 0.44
  - design: 134
    locks: [1, 3, 4]
    rank: 491
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.942756518911444
    range_quantiles: [1.7574857265223454, 5.942756518911444, 7.191199947625812]
    time_median_s: 0.307
  - design: 135
    locks: [1, 3, 5]
    rank: 457
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.3150351224775
    range_quantiles: [2.71992514958061, 8.3150351224775, 11.92993353477629]
    time_median_s: 0.314
  - design: 136
    locks: [1, 3, 6]
    rank: 410
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.971155498526697
    range_quantiles: [4.171915866182661, 11.971155498526697, 16.968748817988946]
    time_median_s: 0.284
  - design: 137
    locks: [1, 3, 7]
    rank: 367
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.074032098653756
    range_quantiles: [6.012285381611027, 17.074032098653756, 24.432224951161185]
    time_median_s: 0.289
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
    range_median: 23.505247416507164
    range_quantiles: [7.97011341026422, 23.505247416507164, 34.419539807231764]
    time_median_s: 0.273
  - design: 139
    locks: [1, 3, 9]
    rank: 290
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.494534429413335
    range_quantiles: [11.790166103613418, 34.494534429413335, 66.47560297743894]
    time_median_s: 0.228
  - design: 140
    locks: [1, 3, 10]
    rank: 241
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.46912771771267
    range_quantiles: [15.738824305829365, 49.46912771771267, 79.87226011170961]
    time_median_s: 0.214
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
    range_median: 80.96439102042102
    range_quantiles: [19.925361940190474, 80.96439102042102, 130.30801577878816]
    time_median_s: 0.201
  - design: 142
    locks: [1, 3, 12]
    rank: 150
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 119.58672325767563
    range_quantiles: [30.303377384916597, 119.58672325767563, 213.07579990879745]
    time_median_s: 0.237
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
    range_median: 197.03187803555267
    range_quantiles: [45.69001314686961, 197.03187803555267, 436.21703712353866]
    time_median_s: 0.24
  - design: 144
    locks: [1, 3, 14]
    rank: 92
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 232.61372543130628
    range_quantiles: [77.11973740517588, 232.61372543130628, 383.378244059185]
    time_median_s: 0.276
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
    range_median: 170.5869244359421
    range_quantiles: [56.69419776245663, 170.5869244359421, 336.4781163950619]
    time_median_s: 0.325
  - design: 146
    locks: [1, 3, 16]
    rank: 168
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 102.4915992201325
    range_quantiles: [34.55278196833314, 102.4915992201325, 174.77381607473112]
    time_median_s: 0.348
  - design: 147
    locks: [1, 4, 5]
    rank: 459
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.295449929888894
    range_quantiles: [1.7013720997739326, 8.295449929888894, 12.515975956925734]
    time_median_s: 0.33
  - design: 148
    locks: [1, 4, 6]
    rank: 414
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.63749870299965
    range_quantiles: [2.5732508504037543, 11.63749870299965, 16.36162407910208]
    time_median_s: 0.291
  - design: 149
    locks: [1, 4, 7]
    rank: 364
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.386850453995486
    range_quantiles: [3.4998829849927215, 17.386850453995486, 28.777875722710636]
    time_median_s: 0.281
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
    range_median: 24.43899942525421
    range_quantiles: [5.229549485303813, 24.43899942525421, 38.68646453554634]
    time_median_s: 0.242
  - design: 151
    locks: [1, 4, 9]
    rank: 280
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.44500144105086
    range_quantiles: [7.502300859193124, 36.44500144105086, 61.02419995540208]
    time_median_s: 0.2
  - design: 152
    locks: [1, 4, 10]
    rank: 226
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 56.17793023154586
    range_quantiles: [11.93200620189436, 56.17793023154586, 98.47373368667124]
    time_median_s: 0.199
  - design: 153
    locks: [1, 4, 11]
    rank: 177
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 91.89792695521685
    range_quantiles: [17.886648865752477, 91.89792695521685, 179.5688488576708]
    time_median_s: 0.214
  - design: 154
    locks: [1, 4, 12]
    rank: 136
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 142.53677341491766
    range_quantiles: [28.657210576474117, 142.53677341491766, 259.36156298844037]
    time_median_s: 0.221
  - design: 155
    locks: [1, 4, 13]
    rank: 91
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 234.62530884468444
    range_quantiles: [48.97722190605577, 234.62530884468444, 388.9903196659197]
    time_median_s: 0.202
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
    range_median: 268.8962466725357
    range_quantiles: [57.364292455513805, 268.8962466725357, 425.82976811044307]
    time_median_s: 0.222
  - design: 157
    locks: [1, 4, 15]
    rank: 107
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 201.93903303632425
    range_quantiles: [48.74310305837829, 201.93903303632425, 336.87935637381406]
    time_median_s: 0.264
  - design: 158
    locks: [1, 4, 16]
    rank: 151
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.74306529555126
    range_quantiles: [25.244370600971546, 118.74306529555126, 190.09697700032459]
    time_median_s: 0.235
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
    range_median: 10.899457500758665
    range_quantiles: [1.8820781991964588, 10.899457500758665, 17.368191515918667]
    time_median_s: 0.336
  - design: 160
    locks: [1, 5, 7]
    rank: 374
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.720793984086193
    range_quantiles: [2.6468542919036797, 15.720793984086193, 29.707274434808724]
    time_median_s: 0.294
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
    range_median: 24.18620060316699
    range_quantiles: [4.336908710481376, 24.18620060316699, 36.9894080645348]
    time_median_s: 0.287
  - design: 162
    locks: [1, 5, 9]
    rank: 279
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.67301436070093
    range_quantiles: [5.436706366652575, 36.67301436070093, 67.27272483504909]
    time_median_s: 0.268
  - design: 163
    locks: [1, 5, 10]
    rank: 229
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 55.69566560680953
    range_quantiles: [8.022920395987148, 55.69566560680953, 84.52960804146251]
    time_median_s: 0.267
  - design: 164
    locks: [1, 5, 11]
    rank: 190
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 82.16085529424393
    range_quantiles: [13.370995965633782, 82.16085529424393, 151.32761038867824]
    time_median_s: 0.258
  - design: 165
    locks: [1, 5, 12]
    rank: 135
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 146.50867812351052
    range_quantiles: [25.136296099386925, 146.50867812351052, 233.3007650051454]
    time_median_s: 0.234
  - design: 166
    locks: [1, 5, 13]
    rank: 101
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 217.15481755985596
    range_quantiles: [26.248384851405024, 217.15481755985596, 399.31894564465233]
    time_median_s: 0.216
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
    range_median: 253.13952349620575
    range_quantiles: [28.239455268113876, 253.13952349620575, 406.5052176068884]
    time_median_s: 0.252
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
    range_median: 197.69859619758807
    range_quantiles: [25.424273270813764, 197.69859619758807, 330.4194856635162]
    time_median_s: 0.245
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
    range_median: 121.63919915822895
    range_quantiles: [18.707326757668238, 121.63919915822895, 202.32916765464822]
    time_median_s: 0.293
  - design: 170
    locks: [1, 6, 7]
    rank: 385
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.79462659812322
    range_quantiles: [1.7705597208045403, 13.79462659812322, 23.085427621657672]
    time_median_s: 0.349
  - design: 171
    locks: [1, 6, 8]
    rank: 342
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 21.63970700746529
    range_quantiles: [2.604620115952577, 21.63970700746529, 36.45457691713232]
    time_median_s: 0.255
  - design: 172
    locks: [1, 6, 9]
    rank: 291
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 33.9981197780023
    range_quantiles: [4.120786706677783, 33.9981197780023, 51.09051067997784]
    time_median_s: 0.286
  - design: 173
    locks: [1, 6, 10]
    rank: 232
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 54.766591398968295
    range_quantiles: [6.021818083545348, 54.766591398968295, 85.96303631484665]
    time_median_s: 0.309
  - design: 174
    locks: [1, 6, 11]
    rank: 191
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 81.13274533652721
    range_quantiles: [10.15060135337228, 81.13274533652721, 133.8739058976407]
    time_median_s: 0.293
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
    range_median: 133.33469373246123
    range_quantiles: [33.18362777073492, 133.33469373246123, 217.05627160546118]
    time_median_s: 0.28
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
    range_median: 196.04876111400853
    range_quantiles: [42.56382284233063, 196.04876111400853, 327.44795226348475]
    time_median_s: 0.242
  - design: 177
    locks: [1, 6, 14]
    rank: 94
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 227.83422507528167
    range_quantiles: [45.285678395438026, 227.83422507528167, 372.4907460446092]
    time_median_s: 0.246
  - design: 178
    locks: [1, 6, 15]
    rank: 117
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 185.11297534543016
    range_quantiles: [38.3928050429735, 185.11297534543016, 358.38640360188674]
    time_median_s: 0.215
  - design: 179
    locks: [1, 6, 16]
    rank: 149
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 119.81915424972979
    range_quantiles: [30.19494369941792, 119.81915424972979, 211.0357708614667]
    time_median_s: 0.244
  - design: 180
    locks: [1, 7, 8]
    rank: 356
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.04654610218938
    range_quantiles: [1.208393891154039, 19.04654610218938, 28.82444221434568]
    time_median_s: 0.257
  - design: 181
    locks: [1, 7, 9]
    rank: 306
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.698769214834325
    range_quantiles: [1.1727854327251654, 28.698769214834325, 44.08544480408408]
    time_median_s: 0.302
  - design: 182
    locks: [1, 7, 10]
    rank: 248
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.206045146368986
    range_quantiles: [1.4042449747051915, 47.206045146368986, 73.71454772756735]
    time_median_s: 0.271
  - design: 183
    locks: [1, 7, 11]
    rank: 198
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.78299563369073
    range_quantiles: [33.9723633127645, 78.78299563369073, 138.57740647421355]
    time_median_s: 0.263
  - design: 184
    locks: [1, 7, 12]
    rank: 146
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 121.315928071343
    range_quantiles: [49.68466245651991, 121.315928071343, 211.01096152745635]
    time_median_s: 0.263
  - design: 185
    locks: [1, 7, 13]
    rank: 119
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 174.8959160705754
    range_quantiles: [59.41413903765828, 174.8959160705754, 295.96965433305525]
    time_median_s: 0.215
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
    range_median: 208.4539167979577
    range_quantiles: [68.93546311989732, 208.4539167979577, 355.95035781300123]
    time_median_s: 0.242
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
    range_median: 173.20651954394586
    range_quantiles: [64.15168212564637, 173.20651954394586, 305.086638921552]
    time_median_s: 0.205
  - design: 188
    locks: [1, 7, 16]
    rank: 152
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 118.36452540717687
    range_quantiles: [48.95952741524565, 118.36452540717687, 213.3812399577131]
    time_median_s: 0.237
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
    range_median: 26.610026956188797
    range_quantiles: [1.2351546966586042, 26.610026956188797, 40.9061367259827]
    time_median_s: 0.338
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
    range_median: 39.62393209820442
    range_quantiles: [1.287943936645434, 39.62393209820442, 67.08183972738357]
    time_median_s: 0.224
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
    range_median: 65.54010502277215
    range_quantiles: [40.746068353604386, 65.54010502277215, 107.99639943425547]
    time_median_s: 0.27
  - design: 192
    locks: [1, 8, 12]
    rank: 162
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.36196069577277
    range_quantiles: [67.95301721291646, 105.36196069577277, 176.71953471857893]
    time_median_s: 0.225
  - design: 193
    locks: [1, 8, 13]
    rank: 129
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 155.66953133903115
    range_quantiles: [87.14636817853625, 155.66953133903115, 273.4892002224992]
    time_median_s: 0.219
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
    range_median: 191.85733689979534
    range_quantiles: [117.52410193743596, 191.85733689979534, 339.2656997646513]
    time_median_s: 0.257
  - design: 195
    locks: [1, 8, 15]
    rank: 121
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 173.75437852019115
    range_quantiles: [92.10883889827566, 173.75437852019115, 321.43067885715357]
    time_median_s: 0.248
  - design: 196
    locks: [1, 8, 16]
    rank: 154
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 115.60728413647827
    range_quantiles: [78.31450618013426, 115.60728413647827, 215.32643053388256]
    time_median_s: 0.275
  - design: 197
    locks: [1, 9, 10]
    rank: 284
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 35.848136254423665
    range_quantiles: [1.3407374070098286, 35.848136254423665, 71.63256568679441]
    time_median_s: 0.315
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
    range_median: 71.5487430724166
    range_quantiles: [55.953076152250084, 71.5487430724166, 122.86334986978218]
    time_median_s: 0.248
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
    range_median: 128.39343001055357
    range_quantiles: [78.59788478569752, 128.39343001055357, 160.31096327075792]
    time_median_s: 0.225
  - design: 200
    locks: [1, 9, 13]
    rank: 123
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 171.2720548520049
    range_quantiles: [108.34998225703086, 171.2720548520049, 270.6080224851285]
    time_median_s: 0.241
  - design: 201
    locks: [1, 9, 14]
    rank: 118
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 177.66608197758435
    range_quantiles: [125.91874300366688, 177.66608197758435, 318.8763095815042]
    time_median_s: 0.22
  - design: 202
    locks: [1, 9, 15]
    rank: 126
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 170.41662357855944
    range_quantiles: [117.27144783875964, 170.41662357855944, 336.8621088231952]
    time_median_s: 0.234
  - design: 203
    locks: [1, 9, 16]
    rank: 140
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 135.55429114222378
    range_quantiles: [106.27135013403289, 135.55429114222378, 262.6669186154219]
    time_median_s: 0.229
  - design: 204
    locks: [1, 10, 11]
    rank: 196
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 79.4710162709372
    range_quantiles: [1.3821440389446293, 79.4710162709372, 83.18672941418032]
    time_median_s: 0.217
  - design: 205
    locks: [1, 10, 12]
    rank: 133
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 147.61365254436367
    range_quantiles: [82.09230298947959, 147.61365254436367, 191.4511765176745]
    time_median_s: 0.263
  - design: 206
    locks: [1, 10, 13]
    rank: 116
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 185.6711111227695
    range_quantiles: [127.58047249946114, 185.6711111227695, 242.45217832865265]
    time_median_s: 0.209
  - design: 207
    locks: [1, 10, 14]
    rank: 97
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 220.87863039033363
    range_quantiles: [1.1582558107031597, 220.87863039033363, 399.4177691367562]
    time_median_s: 0.216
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
    range_median: 241.30191041437593
    range_quantiles: [1.1221136989111427, 241.30191041437593, 367.9168610378463]
    time_median_s: 0.211
  - design: 209
    locks: [1, 10, 16]
    rank: 127
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 165.592059926195
    range_quantiles: [1.0303003056154962, 165.592059926195, 261.9292568350109]
    time_median_s: 0.216
  - design: 210
    locks: [1, 11, 12]
    rank: 195
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 79.69762680983654
    range_quantiles: [1.2047709780314315, 79.69762680983654, 143.50436450256913]
    time_median_s: 0.263
  - design: 211
    locks: [1, 11, 13]
    rank: 110
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 199.8584067129537
    range_quantiles: [2.183815159618572, 199.8584067129537, 218.80286280936895]
    time_median_s: 0.243
  - design: 212
    locks: [1, 11, 14]
    rank: 95
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 225.0116825453476
    range_quantiles: [1.3007636006012404, 225.0116825453476, 389.00320574772627]
    time_median_s: 0.249
  - design: 213
    locks: [1, 11, 15]
    rank: 103
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 213.92167008185496
    range_quantiles: [1.1606954245785983, 213.92167008185496, 350.82106784543896]
    time_median_s: 0.271
  - design: 214
    locks: [1, 11, 16]
    rank: 102
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 215.5756594806257
    range_quantiles: [1.0396954209647866, 215.5756594806257, 307.85024554607065]
    time_median_s: 0.268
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
    range_median: 120.42972356921837
    range_quantiles: [1.349911163640681, 120.42972356921837, 239.54219347949945]
    time_median_s: 0.287
  - design: 216
    locks: [1, 12, 14]
    rank: 104
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 211.82487921747952
    range_quantiles: [1.27505606194662, 211.82487921747952, 312.24093564032484]
    time_median_s: 0.266
  - design: 217
    locks: [1, 12, 15]
    rank: 105
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 210.6641101426878
    range_quantiles: [1.3659747808046478, 210.6641101426878, 336.33185890674594]
    time_median_s: 0.248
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
    range_median: 243.1484279478855
    range_quantiles: [1.171051459076238, 243.1484279478855, 312.8196961582924]
    time_median_s: 0.265
  - design: 219
    locks: [1, 13, 14]
    rank: 157
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 112.63393228803697
    range_quantiles: [1.11290762573305, 112.63393228803697, 298.3245525059074]
    time_median_s: 0.258
  - design: 220
    locks: [1, 13, 15]
    rank: 124
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 171.2632258234414
    range_quantiles: [1.1405759992002942, 171.2632258234414, 489.1487279917254]
    time_median_s: 0.289
  - design: 221
    locks: [1, 13, 16]
    rank: 130
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 154.41847076048646
    range_quantiles: [1.1310178346674817, 154.41847076048646, 311.22766437572983]
    time_median_s: 0.346
  - design: 222
    locks: [1, 14, 15]
    rank: 99
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 218.03690454398102
    range_quantiles: [1.023853472176643, 218.03690454398102, 255.80452856790313]
    time_median_s: 0.367
  - design: 223
    locks: [1, 14, 16]
    rank: 93
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 229.28767406993492
    range_quantiles: [1.0717103773636207, 229.28767406993492, 244.89129253717402]
    time_median_s: 0.3
  - design: 224
    locks: [1, 15, 16]
    rank: 137
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 141.44665052803367
    range_quantiles: [80.61769203893762, 141.44665052803367, 188.8136458072877]
    time_median_s: 0.863
  - design: 225
    locks: [2, 3, 4]
    rank: 591
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.7546291442213877
    range_quantiles: [1.3620730742743685, 2.7546291442213877, 3.135194545272499]
    time_median_s: 0.309
  - design: 226
    locks: [2, 3, 5]
    rank: 570
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.4579085149556334
    range_quantiles: [1.153290859966356, 3.4579085149556334, 5.0613235256924884]
    time_median_s: 0.27
  - design: 227
    locks: [2, 3, 6]
    rank: 513
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.096732722208126
    range_quantiles: [1.0587734676307157, 5.096732722208126, 6.3050773011958166]
    time_median_s: 0.283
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
    range_median: 6.445422193250856
    range_quantiles: [1.040912241728559, 6.445422193250856, 9.328639255841475]
    time_median_s: 0.273
  - design: 229
    locks: [2, 3, 8]
    rank: 448
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.688862093593189
    range_quantiles: [1.057725565837465, 8.688862093593189, 15.912124244730352]
    time_median_s: 0.268
  - design: 230
    locks: [2, 3, 9]
    rank: 412
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 11.779665858879936
    range_quantiles: [1.0403194142901304, 11.779665858879936, 19.119035842301596]
    time_median_s: 0.278
  - design: 231
    locks: [2, 3, 10]
    rank: 310
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 27.771399665232227
    range_quantiles: [12.706032836247784, 27.771399665232227, 36.4419707450885]
    time_median_s: 0.247
  - design: 232
    locks: [2, 3, 11]
    rank: 245
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 48.10886412733338
    range_quantiles: [18.77204985835978, 48.10886412733338, 72.8196056224574]
    time_median_s: 0.246
  - design: 233
    locks: [2, 3, 12]
    rank: 155
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 113.65905530086853
    range_quantiles: [28.43013625914174, 113.65905530086853, 120.24199654765629]
    time_median_s: 0.233
  - design: 234
    locks: [2, 3, 13]
    rank: 213
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 65.38803712661316
    range_quantiles: [1.050765305340515, 65.38803712661316, 135.0902595691211]
    time_median_s: 0.331
  - design: 235
    locks: [2, 3, 14]
    rank: 199
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 78.15289726099388
    range_quantiles: [1.12521184461044, 78.15289726099388, 135.49176495862227]
    time_median_s: 0.317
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
    range_median: 69.49643999714242
    range_quantiles: [2.2238272730890603, 69.49643999714242, 100.3160690812163]
    time_median_s: 0.297
  - design: 237
    locks: [2, 3, 16]
    rank: 269
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 39.71624578792307
    range_quantiles: [2.0785470544241833, 39.71624578792307, 59.311252654290705]
    time_median_s: 0.288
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
    range_median: 3.718754010864889
    range_quantiles: [1.5664546167601687, 3.718754010864889, 4.925466780272421]
    time_median_s: 0.307
  - design: 239
    locks: [2, 4, 6]
    rank: 518
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.999357416520909
    range_quantiles: [2.3040663307586007, 4.999357416520909, 6.7007529963450665]
    time_median_s: 0.32
  - design: 240
    locks: [2, 4, 7]
    rank: 481
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.4938654446189314
    range_quantiles: [3.5091508544592758, 6.4938654446189314, 9.40433312629893]
    time_median_s: 0.322
  - design: 241
    locks: [2, 4, 8]
    rank: 439
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.412727724457259
    range_quantiles: [5.1314123420329425, 9.412727724457259, 15.387771856426491]
    time_median_s: 0.349
  - design: 242
    locks: [2, 4, 9]
    rank: 396
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.979547006053547
    range_quantiles: [7.080128475856871, 12.979547006053547, 25.086583249257806]
    time_median_s: 0.319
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
    range_median: 20.066268649678616
    range_quantiles: [8.99692360637855, 20.066268649678616, 38.816254453499866]
    time_median_s: 0.273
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
    range_median: 31.73742652228517
    range_quantiles: [12.719578001891593, 31.73742652228517, 90.09678519290175]
    time_median_s: 0.26
  - design: 245
    locks: [2, 4, 12]
    rank: 251
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.47289671267874
    range_quantiles: [25.68470648773391, 46.47289671267874, 129.43530341683214]
    time_median_s: 0.276
  - design: 246
    locks: [2, 4, 13]
    rank: 194
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.08751762830015
    range_quantiles: [30.865033456676397, 80.08751762830015, 151.2364704636365]
    time_median_s: 0.218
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
    range_median: 100.81818073396116
    range_quantiles: [29.129957783830932, 100.81818073396116, 155.08525289939323]
    time_median_s: 0.204
  - design: 248
    locks: [2, 4, 15]
    rank: 193
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 80.90770260692504
    range_quantiles: [22.143326348012746, 80.90770260692504, 131.38397278952843]
    time_median_s: 0.3
  - design: 249
    locks: [2, 4, 16]
    rank: 250
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.749803802477466
    range_quantiles: [15.060256492656729, 46.749803802477466, 70.74433504085914]
    time_median_s: 0.321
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
    range_median: 4.655110803209488
    range_quantiles: [1.0473074503215754, 4.655110803209488, 7.232290169976506]
    time_median_s: 0.254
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
    range_median: 6.9633174177242845
    range_quantiles: [1.041351401941343, 6.9633174177242845, 9.129909596439107]
    time_median_s: 0.246
  - design: 252
    locks: [2, 5, 8]
    rank: 440
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.35351352784209
    range_quantiles: [1.121797552362781, 9.35351352784209, 17.136978132115487]
    time_median_s: 0.283
  - design: 253
    locks: [2, 5, 9]
    rank: 386
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.767524889017476
    range_quantiles: [1.0476018062744459, 13.767524889017476, 19.01294384595674]
    time_median_s: 0.287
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
    range_median: 19.844121058589938
    range_quantiles: [1.0932493652103132, 19.844121058589938, 31.18124219514787]
    time_median_s: 0.268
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
    range_median: 31.169388484954087
    range_quantiles: [1.1255074220546915, 31.169388484954087, 61.08229885305983]
    time_median_s: 0.289
  - design: 256
    locks: [2, 5, 12]
    rank: 244
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 48.72014275484743
    range_quantiles: [6.820400162806901, 48.72014275484743, 95.90669286374734]
    time_median_s: 0.24
  - design: 257
    locks: [2, 5, 13]
    rank: 188
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 83.17752708772748
    range_quantiles: [8.494788119905913, 83.17752708772748, 131.05481396998397]
    time_median_s: 0.242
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
    range_median: 104.7754876059202
    range_quantiles: [10.3553641757971, 104.7754876059202, 163.62609488624344]
    time_median_s: 0.306
  - design: 259
    locks: [2, 5, 15]
    rank: 186
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 84.33122869247653
    range_quantiles: [9.912780942730203, 84.33122869247653, 132.74411365358563]
    time_median_s: 0.287
  - design: 260
    locks: [2, 5, 16]
    rank: 239
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.67162406261486
    range_quantiles: [7.8729890891676195, 49.67162406261486, 78.7757249403523]
    time_median_s: 0.312
  - design: 261
    locks: [2, 6, 7]
    rank: 492
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 5.883536803730771
    range_quantiles: [1.05460472567893, 5.883536803730771, 9.439102721278859]
    time_median_s: 0.305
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
    range_median: 8.352808353588928
    range_quantiles: [1.052455910522941, 8.352808353588928, 13.370943108460871]
    time_median_s: 0.307
  - design: 263
    locks: [2, 6, 9]
    rank: 395
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.1268846917079
    range_quantiles: [1.0885022312942758, 13.1268846917079, 18.90542894016288]
    time_median_s: 0.229
  - design: 264
    locks: [2, 6, 10]
    rank: 351
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.900553839626262
    range_quantiles: [1.0452152781660649, 19.900553839626262, 28.922112145300314]
    time_median_s: 0.328
  - design: 265
    locks: [2, 6, 11]
    rank: 298
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.534938800492977
    range_quantiles: [1.1396470857566603, 30.534938800492977, 49.87051621436447]
    time_median_s: 0.229
  - design: 266
    locks: [2, 6, 12]
    rank: 240
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.67040541774454
    range_quantiles: [11.535393049042602, 49.67040541774454, 76.47274446806293]
    time_median_s: 0.266
  - design: 267
    locks: [2, 6, 13]
    rank: 201
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 76.7820003418722
    range_quantiles: [13.972779183077707, 76.7820003418722, 116.90083443432144]
    time_median_s: 0.241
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
    range_median: 98.34270562127534
    range_quantiles: [18.595709953673794, 98.34270562127534, 153.2700510254446]
    time_median_s: 0.26
  - design: 269
    locks: [2, 6, 15]
    rank: 197
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.8133270189897
    range_quantiles: [15.192288287229877, 78.8133270189897, 135.99892911458963]
    time_median_s: 0.272
  - design: 270
    locks: [2, 6, 16]
    rank: 238
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 51.11474123408196
    range_quantiles: [11.962817600854137, 51.11474123408196, 82.02307350578752]
    time_median_s: 0.303
  - design: 271
    locks: [2, 7, 8]
    rank: 454
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.359947091718798
    range_quantiles: [0.9782660573741855, 8.359947091718798, 12.809721820941753]
    time_median_s: 0.425
  - design: 272
    locks: [2, 7, 9]
    rank: 399
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.85790408750108
    range_quantiles: [1.1015646024586203, 12.85790408750108, 20.163566675071447]
    time_median_s: 0.225
  - design: 273
    locks: [2, 7, 10]
    rank: 358
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 18.421356614442335
    range_quantiles: [1.1076243835117416, 18.421356614442335, 40.75743113895091]
    time_median_s: 0.261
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
    range_median: 29.17731873123604
    range_quantiles: [14.07355613351856, 29.17731873123604, 43.40676169814548]
    time_median_s: 0.216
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
    range_median: 43.075136644210325
    range_quantiles: [16.023053334352504, 43.075136644210325, 73.98942422928505]
    time_median_s: 0.239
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
    range_median: 70.63350578547696
    range_quantiles: [19.845299231467944, 70.63350578547696, 122.82569053793567]
    time_median_s: 0.237
  - design: 277
    locks: [2, 7, 14]
    rank: 183
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 87.00312770181142
    range_quantiles: [30.394168258598345, 87.00312770181142, 138.73015709096515]
    time_median_s: 0.247
  - design: 278
    locks: [2, 7, 15]
    rank: 200
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 78.09774642283917
    range_quantiles: [26.750065341936306, 78.09774642283917, 123.31857728356869]
    time_median_s: 0.265
  - design: 279
    locks: [2, 7, 16]
    rank: 236
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 52.65465700117658
    range_quantiles: [19.097359556662365, 52.65465700117658, 91.45276643282328]
    time_median_s: 0.26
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
    range_median: 17.729249121659798
    range_quantiles: [1.1764701050493436, 17.729249121659798, 20.092205851863266]
    time_median_s: 0.227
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
    range_median: 16.849460945887433
    range_quantiles: [10.510840697845438, 16.849460945887433, 25.605636767214694]
    time_median_s: 0.227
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
    range_median: 25.735826583644343
    range_quantiles: [15.060919130155625, 25.735826583644343, 49.73373495387816]
    time_median_s: 0.204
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
    range_median: 43.05557060089209
    range_quantiles: [21.80058141882897, 43.05557060089209, 74.77656739680873]
    time_median_s: 0.194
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
    range_median: 61.03248999646462
    range_quantiles: [31.18195077288799, 61.03248999646462, 106.39799601914729]
    time_median_s: 0.23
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
    range_median: 83.33123640409319
    range_quantiles: [40.26509501716912, 83.33123640409319, 134.72851877516246]
    time_median_s: 0.266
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
    range_median: 75.89818854472439
    range_quantiles: [34.80693657582659, 75.89818854472439, 126.67846569098798]
    time_median_s: 0.281
  - design: 287
    locks: [2, 8, 16]
    rank: 234
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 53.16254921801438
    range_quantiles: [31.274668029724257, 53.16254921801438, 91.4907722701986]
    time_median_s: 0.319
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
    range_median: 15.785681079848837
    range_quantiles: [1.0885053124358506, 15.785681079848837, 31.947708138748467]
    time_median_s: 0.289
  - design: 289
    locks: [2, 9, 11]
    rank: 283
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.95958295644017
    range_quantiles: [21.952512542120388, 35.95958295644017, 39.99275914818943]
    time_median_s: 0.258
  - design: 290
    locks: [2, 9, 12]
    rank: 231
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 55.11624534229013
    range_quantiles: [39.17320710331747, 55.11624534229013, 66.04871410385783]
    time_median_s: 0.206
  - design: 291
    locks: [2, 9, 13]
    rank: 207
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 71.13426566174462
    range_quantiles: [38.551993657158064, 71.13426566174462, 104.48654739767996]
    time_median_s: 0.203
  - design: 292
    locks: [2, 9, 14]
    rank: 189
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 82.61146119665948
    range_quantiles: [57.22255603615843, 82.61146119665948, 160.850132299793]
    time_median_s: 0.2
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
    range_median: 76.31391753790865
    range_quantiles: [49.98669735061788, 76.31391753790865, 154.15800769755134]
    time_median_s: 0.2
  - design: 294
    locks: [2, 9, 16]
    rank: 217
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 61.20525573329674
    range_quantiles: [38.93903906207722, 61.20525573329674, 97.7554354484144]
    time_median_s: 0.244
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
    range_median: 24.294748267632762
    range_quantiles: [1.5555130995671818, 24.294748267632762, 49.50573199804685]
    time_median_s: 0.307
  - design: 296
    locks: [2, 10, 12]
    rank: 215
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 62.534818895663555
    range_quantiles: [35.2716882699458, 62.534818895663555, 74.49471298814034]
    time_median_s: 0.242
  - design: 297
    locks: [2, 10, 13]
    rank: 173
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 98.4260257373712
    range_quantiles: [57.9404247982531, 98.4260257373712, 103.80659208114595]
    time_median_s: 0.213
  - design: 298
    locks: [2, 10, 14]
    rank: 160
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.62601001639058
    range_quantiles: [1.2100218757629377, 105.62601001639058, 138.7292139050973]
    time_median_s: 0.189
  - design: 299
    locks: [2, 10, 15]
    rank: 163
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.30267628078894
    range_quantiles: [1.7251157577220968, 105.30267628078894, 149.27589035807807]
    time_median_s: 0.236
  - design: 300
    locks: [2, 10, 16]
    rank: 176
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 94.0130448140602
    range_quantiles: [2.3604136353404916, 94.0130448140602, 122.46117830039184]
    time_median_s: 0.243
  - design: 301
    locks: [2, 11, 12]
    rank: 274
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 37.44884099750614
    range_quantiles: [1.4046358077929593, 37.44884099750614, 73.79087607601684]
    time_median_s: 0.259
  - design: 302
    locks: [2, 11, 13]
    rank: 169
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 101.06078996889832
    range_quantiles: [1.45377407401223, 101.06078996889832, 118.03264887932754]
    time_median_s: 0.213
  - design: 303
    locks: [2, 11, 14]
    rank: 172
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 98.84409970383967
    range_quantiles: [1.5367850900052153, 98.84409970383967, 169.48338728759617]
    time_median_s: 0.211
  - design: 304
    locks: [2, 11, 15]
    rank: 144
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 123.04482753330203
    range_quantiles: [1.463505587493711, 123.04482753330203, 165.81014289329113]
    time_median_s: 0.219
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
    range_median: 109.05439871006334
    range_quantiles: [2.7608033027972914, 109.05439871006334, 138.3409951342958]
    time_median_s: 0.27
  - design: 306
    locks: [2, 12, 13]
    rank: 237
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 52.05081882549694
    range_quantiles: [1.1161014831379716, 52.05081882549694, 97.70867481498412]
    time_median_s: 0.263
  - design: 307
    locks: [2, 12, 14]
    rank: 161
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 105.54093483377183
    range_quantiles: [1.7464728897203494, 105.54093483377183, 142.24960781271758]
    time_median_s: 0.235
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
    range_median: 105.28529148184853
    range_quantiles: [1.7864551559559447, 105.28529148184853, 187.11699825093888]
    time_median_s: 0.23
  - design: 309
    locks: [2, 12, 16]
    rank: 166
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 103.19816084614342
    range_quantiles: [2.7681156985344546, 103.19816084614342, 150.31079090718268]
    time_median_s: 0.268
  - design: 310
    locks: [2, 13, 14]
    rank: 178
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 91.72387609452102
    range_quantiles: [1.1213208439499576, 91.72387609452102, 144.54953765693537]
    time_median_s: 0.311
  - design: 311
    locks: [2, 13, 15]
    rank: 167
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 102.75743263071287
    range_quantiles: [1.0993008738231098, 102.75743263071287, 163.55187764625396]
    time_median_s: 0.306
  - design: 312
    locks: [2, 13, 16]
    rank: 143
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 123.47623767251098
    range_quantiles: [2.991458152732911, 123.47623767251098, 165.39171669854866]
    time_median_s: 0.291
  - design: 313
    locks: [2, 14, 15]
    rank: 184
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 84.47556377921852
    range_quantiles: [1.110401858610128, 84.47556377921852, 139.0427553631608]
    time_median_s: 0.393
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
    range_median: 69.07086630510074
    range_quantiles: [1.0108262614417793, 69.07086630510074, 267.9574649026595]
    time_median_s: 0.367
  - design: 315
    locks: [2, 15, 16]
    rank: 171
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 100.68098486873602
    range_quantiles: [2.090697923987887, 100.68098486873602, 182.2162798735097]
    time_median_s: 0.647
  - design: 316
    locks: [3, 4, 5]
    rank: 599
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.6469763011186536
    range_quantiles: [2.348503542162114, 2.6469763011186536, 2.895517277850343]
    time_median_s: 0.654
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
    range_median: 3.757642890263603
    range_quantiles: [3.1128671074623675, 3.757642890263603, 3.8021709312620944]
    time_median_s: 0.675
  - design: 318
    locks: [3, 4, 7]
    rank: 503
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 5.558423358879102
    range_quantiles: [3.7491915307087895, 5.558423358879102, 5.623872718139874]
    time_median_s: 0.299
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
    range_median: 10.341978149993325
    range_quantiles: [5.090531802186549, 10.341978149993325, 10.519718262760918]
    time_median_s: 0.287
  - design: 320
    locks: [3, 4, 9]
    rank: 415
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 11.560293765668366
    range_quantiles: [6.96245441539127, 11.560293765668366, 15.396034413457125]
    time_median_s: 0.28
  - design: 321
    locks: [3, 4, 10]
    rank: 401
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 12.820299911015047
    range_quantiles: [1.000897624945628, 12.820299911015047, 17.66252223562998]
    time_median_s: 0.284
  - design: 322
    locks: [3, 4, 11]
    rank: 300
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 30.19708738100595
    range_quantiles: [1.471166500774442, 30.19708738100595, 32.36120373448584]
    time_median_s: 0.277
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
    range_median: 44.06920027694284
    range_quantiles: [1.4326009503829766, 44.06920027694284, 44.4091133941422]
    time_median_s: 0.298
  - design: 324
    locks: [3, 4, 13]
    rank: 289
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 34.85633829868146
    range_quantiles: [2.3520933566502205, 34.85633829868146, 56.323159026692]
    time_median_s: 0.397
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
    range_median: 43.34106139407482
    range_quantiles: [2.305543939129305, 43.34106139407482, 63.90128550481957]
    time_median_s: 0.356
  - design: 326
    locks: [3, 4, 15]
    rank: 278
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.75780933585175
    range_quantiles: [2.1851768728950782, 36.75780933585175, 54.77707463018674]
    time_median_s: 0.287
  - design: 327
    locks: [3, 4, 16]
    rank: 337
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 22.967210241494797
    range_quantiles: [1.9702306146902957, 22.967210241494797, 35.2876063669392]
    time_median_s: 0.292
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
    range_median: 3.7160803743384636
    range_quantiles: [1.4119250679877948, 3.7160803743384636, 4.122152773593413]
    time_median_s: 0.575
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
    range_median: 3.5550853141040295
    range_quantiles: [1.0000191227910455, 3.5550853141040295, 5.549035055191688]
    time_median_s: 0.253
  - design: 330
    locks: [3, 5, 8]
    rank: 517
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.016494475664924
    range_quantiles: [0.9349046601404394, 5.016494475664924, 9.839128188529259]
    time_median_s: 0.364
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
    range_median: 7.580173785994485
    range_quantiles: [1.0300553821484306, 7.580173785994485, 10.327705302552575]
    time_median_s: 0.25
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
    range_median: 10.454482185051521
    range_quantiles: [1.003041831441952, 10.454482185051521, 15.820832740371674]
    time_median_s: 0.296
  - design: 333
    locks: [3, 5, 11]
    rank: 375
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 15.576944686086012
    range_quantiles: [1.028935683300947, 15.576944686086012, 23.709658512316533]
    time_median_s: 0.283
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
    range_median: 22.725410250606185
    range_quantiles: [2.9628663042658623, 22.725410250606185, 38.49191191572034]
    time_median_s: 0.31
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
    range_median: 36.03224278551985
    range_quantiles: [4.325274004090568, 36.03224278551985, 56.84821257270053]
    time_median_s: 0.199
  - design: 336
    locks: [3, 5, 14]
    rank: 243
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 48.839274279964286
    range_quantiles: [4.643062349222285, 48.839274279964286, 70.0614900152803]
    time_median_s: 0.331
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
    range_median: 41.141515960376886
    range_quantiles: [4.4368282848936875, 41.141515960376886, 63.39734085292038]
    time_median_s: 0.295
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
    range_median: 25.292217551973135
    range_quantiles: [3.632909484646302, 25.292217551973135, 38.27660093123513]
    time_median_s: 0.299
  - design: 339
    locks: [3, 6, 7]
    rank: 521
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4.861329026564264
    range_quantiles: [1.3504606392240803, 4.861329026564264, 4.970421855842237]
    time_median_s: 0.296
  - design: 340
    locks: [3, 6, 8]
    rank: 520
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.882049171467457
    range_quantiles: [1.0721748529494377, 4.882049171467457, 7.186039010216443]
    time_median_s: 0.253
  - design: 341
    locks: [3, 6, 9]
    rank: 477
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 6.586697676625433
    range_quantiles: [1.0044868455426756, 6.586697676625433, 10.061655885099306]
    time_median_s: 0.235
  - design: 342
    locks: [3, 6, 10]
    rank: 429
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 10.176495317740889
    range_quantiles: [1.0442003697100084, 10.176495317740889, 17.411046981927203]
    time_median_s: 0.269
  - design: 343
    locks: [3, 6, 11]
    rank: 377
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 15.432301602816025
    range_quantiles: [1.0625281142024956, 15.432301602816025, 22.694189170139175]
    time_median_s: 0.341
  - design: 344
    locks: [3, 6, 12]
    rank: 332
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.841191182545217
    range_quantiles: [5.139932331181688, 23.841191182545217, 34.73484989698756]
    time_median_s: 0.194
  - design: 345
    locks: [3, 6, 13]
    rank: 276
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 37.16487668262972
    range_quantiles: [8.833356458378464, 37.16487668262972, 55.94092156416136]
    time_median_s: 0.257
  - design: 346
    locks: [3, 6, 14]
    rank: 242
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.1446966474621
    range_quantiles: [8.948040452503585, 49.1446966474621, 69.71900922805625]
    time_median_s: 0.267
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
    range_median: 42.120910070911854
    range_quantiles: [8.4634503769711, 42.120910070911854, 61.649080940675375]
    time_median_s: 0.263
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
    range_median: 26.967824217921088
    range_quantiles: [6.2042287571755, 26.967824217921088, 40.96099881453867]
    time_median_s: 0.256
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
    range_median: 7.093482823703205
    range_quantiles: [1.8784956970499946, 7.093482823703205, 7.550584604362675]
    time_median_s: 0.328
  - design: 350
    locks: [3, 7, 9]
    rank: 480
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 6.506195471744002
    range_quantiles: [1.0758462626044005, 6.506195471744002, 10.365447640755468]
    time_median_s: 0.299
  - design: 351
    locks: [3, 7, 10]
    rank: 435
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 9.618021626475082
    range_quantiles: [1.0079294723130534, 9.618021626475082, 13.80612157426581]
    time_median_s: 0.254
  - design: 352
    locks: [3, 7, 11]
    rank: 381
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.825941657671098
    range_quantiles: [6.231313529339975, 14.825941657671098, 25.958158102059958]
    time_median_s: 0.206
  - design: 353
    locks: [3, 7, 12]
    rank: 321
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.93032916819839
    range_quantiles: [7.818009631814856, 24.93032916819839, 32.6532942747519]
    time_median_s: 0.279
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
    range_median: 36.09325584960695
    range_quantiles: [11.510251478222083, 36.09325584960695, 55.53688721512939]
    time_median_s: 0.236
  - design: 355
    locks: [3, 7, 14]
    rank: 255
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.529318617055374
    range_quantiles: [14.419586195046683, 45.529318617055374, 69.98778578348679]
    time_median_s: 0.244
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
    range_median: 43.49742718846123
    range_quantiles: [12.59442433701932, 43.49742718846123, 65.18014814061222]
    time_median_s: 0.262
  - design: 357
    locks: [3, 7, 16]
    rank: 308
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.264883488058523
    range_quantiles: [10.495446723755876, 28.264883488058523, 43.68504225496612]
    time_median_s: 0.242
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
    range_median: 6.980426976227619
    range_quantiles: [1.0543294016805949, 6.980426976227619, 10.868074214795024]
    time_median_s: 0.256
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
    range_median: 9.47646428669443
    range_quantiles: [5.601050910334307, 9.47646428669443, 15.110018177085971]
    time_median_s: 0.219
  - design: 360
    locks: [3, 8, 11]
    rank: 388
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.542472789225918
    range_quantiles: [7.727958160696392, 13.542472789225918, 25.30635333258283]
    time_median_s: 0.239
  - design: 361
    locks: [3, 8, 12]
    rank: 341
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 22.01927051951136
    range_quantiles: [12.267201954353036, 22.01927051951136, 35.26076003520572]
    time_median_s: 0.245
  - design: 362
    locks: [3, 8, 13]
    rank: 286
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.20340077468605
    range_quantiles: [20.699063363752987, 35.20340077468605, 56.96763647196628]
    time_median_s: 0.246
  - design: 363
    locks: [3, 8, 14]
    rank: 253
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.81757272465376
    range_quantiles: [21.02240995260661, 45.81757272465376, 67.27287472497301]
    time_median_s: 0.258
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
    range_median: 42.12249443359261
    range_quantiles: [18.78830549945064, 42.12249443359261, 67.34610912868685]
    time_median_s: 0.281
  - design: 365
    locks: [3, 8, 16]
    rank: 304
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.348494500674274
    range_quantiles: [14.959695673772835, 29.348494500674274, 45.91743990604556]
    time_median_s: 0.276
  - design: 366
    locks: [3, 9, 10]
    rank: 442
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 9.210431959853596
    range_quantiles: [1.3820824426514333, 9.210431959853596, 17.115807612178983]
    time_median_s: 0.263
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
    range_median: 19.97953276590348
    range_quantiles: [13.27883599776144, 19.97953276590348, 20.621260785013558]
    time_median_s: 0.274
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
    range_median: 25.13102403582935
    range_quantiles: [15.36824876044971, 25.13102403582935, 36.29656251755939]
    time_median_s: 0.268
  - design: 369
    locks: [3, 9, 13]
    rank: 287
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.19960323784986
    range_quantiles: [27.99194240507973, 35.19960323784986, 51.62475251696564]
    time_median_s: 0.223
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
    range_median: 46.23157936228385
    range_quantiles: [30.569421981921412, 46.23157936228385, 71.00572338243501]
    time_median_s: 0.201
  - design: 371
    locks: [3, 9, 15]
    rank: 256
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.227136728591454
    range_quantiles: [27.21643953605604, 45.227136728591454, 70.49151606149147]
    time_median_s: 0.247
  - design: 372
    locks: [3, 9, 16]
    rank: 288
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.07860638275496
    range_quantiles: [20.21457125314019, 35.07860638275496, 54.0265054906384]
    time_median_s: 0.225
  - design: 373
    locks: [3, 10, 11]
    rank: 387
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.71816437598071
    range_quantiles: [1.3611834267246254, 13.71816437598071, 24.484763670776452]
    time_median_s: 0.221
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
    range_median: 37.191651010481
    range_quantiles: [19.04107319904923, 37.191651010481, 38.91066814468993]
    time_median_s: 0.242
  - design: 375
    locks: [3, 10, 13]
    rank: 254
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 45.73217835517111
    range_quantiles: [35.98773340954933, 45.73217835517111, 51.7181118063744]
    time_median_s: 0.217
  - design: 376
    locks: [3, 10, 14]
    rank: 246
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.98750418030456
    range_quantiles: [1.4444650221587558, 47.98750418030456, 74.8733246949414]
    time_median_s: 0.223
  - design: 377
    locks: [3, 10, 15]
    rank: 247
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 47.83120699477767
    range_quantiles: [1.7206156920512015, 47.83120699477767, 77.48237385889918]
    time_median_s: 0.246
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
    range_median: 43.74457543109522
    range_quantiles: [2.1123963669547474, 43.74457543109522, 60.9214212612323]
    time_median_s: 0.221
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
    range_median: 20.385860897202583
    range_quantiles: [1.6702492296708304, 20.385860897202583, 34.77746443475969]
    time_median_s: 0.271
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
    range_median: 44.115525000779975
    range_quantiles: [2.181008064950805, 44.115525000779975, 59.414541648228706]
    time_median_s: 0.217
  - design: 381
    locks: [3, 11, 14]
    rank: 219
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.98043373280709
    range_quantiles: [1.6938674986161533, 58.98043373280709, 80.59867941878481]
    time_median_s: 0.209
  - design: 382
    locks: [3, 11, 15]
    rank: 220
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.80945486415131
    range_quantiles: [2.1868824477428777, 58.80945486415131, 88.20306350074205]
    time_median_s: 0.273
  - design: 383
    locks: [3, 11, 16]
    rank: 224
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 57.301714810792376
    range_quantiles: [2.358183921830217, 57.301714810792376, 72.16395917778402]
    time_median_s: 0.246
  - design: 384
    locks: [3, 12, 13]
    rank: 293
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.810016518950736
    range_quantiles: [1.23074592146278, 31.810016518950736, 55.38642458605996]
    time_median_s: 0.302
  - design: 385
    locks: [3, 12, 14]
    rank: 249
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 46.95991768461054
    range_quantiles: [2.2757401289819175, 46.95991768461054, 81.7680886564762]
    time_median_s: 0.237
  - design: 386
    locks: [3, 12, 15]
    rank: 216
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 62.51048140514951
    range_quantiles: [2.0154521075404577, 62.51048140514951, 95.62923202455727]
    time_median_s: 0.276
  - design: 387
    locks: [3, 12, 16]
    rank: 230
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 55.67656524120928
    range_quantiles: [2.865455597991462, 55.67656524120928, 100.01698652706604]
    time_median_s: 0.291
  - design: 388
    locks: [3, 13, 14]
    rank: 235
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 52.82934946921591
    range_quantiles: [1.0927216320911535, 52.82934946921591, 73.15993826333377]
    time_median_s: 0.375
  - design: 389
    locks: [3, 13, 15]
    rank: 214
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 64.8874731622528
    range_quantiles: [1.9213561349306245, 64.8874731622528, 100.78612851986689]
    time_median_s: 0.34
  - design: 390
    locks: [3, 13, 16]
    rank: 205
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 73.64910627607306
    range_quantiles: [2.7972686984543853, 73.64910627607306, 145.65847435050622]
    time_median_s: 0.322
  - design: 391
    locks: [3, 14, 15]
    rank: 228
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 56.11021543966499
    range_quantiles: [1.5772594147223897, 56.11021543966499, 84.66023483914498]
    time_median_s: 0.34
  - design: 392
    locks: [3, 14, 16]
    rank: 222
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 58.51920172129776
    range_quantiles: [2.4899941183554413, 58.51920172129776, 161.11260561994087]
    time_median_s: 0.317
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
    range_median: 33.660899932978474
    range_quantiles: [1.7531548201535136, 33.660899932978474, 138.28861243000154]
    time_median_s: 0.29
  - design: 394
    locks: [4, 5, 6]
    rank: 618
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.2264851687177623
    range_quantiles: [1.807242082369161, 2.2264851687177623, 2.2883708600891177]
    time_median_s: 0.541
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
    range_median: 3.233785517622507
    range_quantiles: [2.3221797880621455, 3.233785517622507, 3.4700838006200803]
    time_median_s: 0.623
  - design: 396
    locks: [4, 5, 8]
    rank: 528
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 4.446998690038388
    range_quantiles: [3.235762682384378, 4.446998690038388, 4.765150049660315]
    time_median_s: 0.686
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
    range_median: 6.137887637218035
    range_quantiles: [1.1463983586150814, 6.137887637218035, 6.922530960789509]
    time_median_s: 0.285
  - design: 398
    locks: [4, 5, 10]
    rank: 430
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 10.165544580647234
    range_quantiles: [6.04119074944353, 10.165544580647234, 10.614510468308103]
    time_median_s: 0.249
  - design: 399
    locks: [4, 5, 11]
    rank: 444
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 8.89318566860607
    range_quantiles: [1.0809041336118237, 8.89318566860607, 13.723843660439078]
    time_median_s: 0.38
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
    range_median: 13.154471138918215
    range_quantiles: [1.6358876615933442, 13.154471138918215, 18.801220391254766]
    time_median_s: 0.407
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
    range_median: 17.978308483403463
    range_quantiles: [2.233934868906377, 17.978308483403463, 24.819482135826664]
    time_median_s: 0.299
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
    range_median: 22.037457819683834
    range_quantiles: [2.385993947138137, 22.037457819683834, 31.505708120848578]
    time_median_s: 0.275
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
    range_median: 20.263917307875026
    range_quantiles: [2.2909746195960476, 20.263917307875026, 28.838283876066047]
    time_median_s: 0.264
  - design: 404
    locks: [4, 5, 16]
    rank: 384
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.816668958292153
    range_quantiles: [2.0424831405636708, 13.816668958292153, 19.13059743446532]
    time_median_s: 0.251
  - design: 405
    locks: [4, 6, 7]
    rank: 566
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 3.5093601441193223
    range_quantiles: [1.8782593106250993, 3.5093601441193223, 3.6583351254250873]
    time_median_s: 0.288
  - design: 406
    locks: [4, 6, 8]
    rank: 580
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 3.0211993348545
    range_quantiles: [1.0063153865323928, 3.0211993348545, 4.709917570157959]
    time_median_s: 0.296
  - design: 407
    locks: [4, 6, 9]
    rank: 532
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 4.282363964838061
    range_quantiles: [1.0, 4.282363964838061, 6.4586355599165755]
    time_median_s: 0.327
  - design: 408
    locks: [4, 6, 10]
    rank: 493
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.874332060343213
    range_quantiles: [1.0497536540723365, 5.874332060343213, 9.19736306949731]
    time_median_s: 0.249
  - design: 409
    locks: [4, 6, 11]
    rank: 443
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 9.174419881391415
    range_quantiles: [1.0534624714578704, 9.174419881391415, 14.062768619876913]
    time_median_s: 0.341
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
    range_median: 13.208200213545005
    range_quantiles: [2.958543486816696, 13.208200213545005, 18.999922947559202]
    time_median_s: 0.231
  - design: 411
    locks: [4, 6, 13]
    rank: 355
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.189356072596343
    range_quantiles: [4.28461086372834, 19.189356072596343, 25.34618159662093]
    time_median_s: 0.279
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
    range_median: 23.44907829780335
    range_quantiles: [4.554674953023041, 23.44907829780335, 31.33693940907285]
    time_median_s: 0.278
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
    range_median: 20.71241818764397
    range_quantiles: [4.177376401489552, 20.71241818764397, 31.079817483381273]
    time_median_s: 0.285
  - design: 414
    locks: [4, 6, 16]
    rank: 378
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.42352905185001
    range_quantiles: [3.540836380246769, 15.42352905185001, 21.235515704014883]
    time_median_s: 0.254
  - design: 415
    locks: [4, 7, 8]
    rank: 527
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 4.4512919379597315
    range_quantiles: [1.7659265328634421, 4.4512919379597315, 4.560610084014732]
    time_median_s: 0.293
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
    range_median: 4.113755370617486
    range_quantiles: [1.1294301192291607, 4.113755370617486, 5.872576600871821]
    time_median_s: 0.278
  - design: 417
    locks: [4, 7, 10]
    rank: 496
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.809455311399022
    range_quantiles: [1.110344916207982, 5.809455311399022, 8.61567244346027]
    time_median_s: 0.252
  - design: 418
    locks: [4, 7, 11]
    rank: 456
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.321594897808842
    range_quantiles: [3.627946779624756, 8.321594897808842, 13.800641413270919]
    time_median_s: 0.336
  - design: 419
    locks: [4, 7, 12]
    rank: 398
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.881324044847583
    range_quantiles: [4.724228419368815, 12.881324044847583, 19.53711228745875]
    time_median_s: 0.303
  - design: 420
    locks: [4, 7, 13]
    rank: 354
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.26372243106652
    range_quantiles: [6.04237895084643, 19.26372243106652, 25.962459930401796]
    time_median_s: 0.228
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
    range_median: 23.35888272928571
    range_quantiles: [7.414085599221151, 23.35888272928571, 32.63781213066497]
    time_median_s: 0.259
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
    range_median: 23.92812017312772
    range_quantiles: [6.75576530025859, 23.92812017312772, 31.627875947462503]
    time_median_s: 0.233
  - design: 423
    locks: [4, 7, 16]
    rank: 365
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.192967001248896
    range_quantiles: [5.934974369008103, 17.192967001248896, 22.89286040375619]
    time_median_s: 0.219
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
    range_median: 4.232355736221174
    range_quantiles: [1.0001663159678604, 4.232355736221174, 6.025280004998761]
    time_median_s: 0.251
  - design: 425
    locks: [4, 8, 10]
    rank: 490
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.949291960111516
    range_quantiles: [3.5751349316961236, 5.949291960111516, 11.684917049319992]
    time_median_s: 0.208
  - design: 426
    locks: [4, 8, 11]
    rank: 449
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.571628739671878
    range_quantiles: [4.750131375198706, 8.571628739671878, 11.78864360922009]
    time_median_s: 0.27
  - design: 427
    locks: [4, 8, 12]
    rank: 404
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.60648903046161
    range_quantiles: [6.467096026215435, 12.60648903046161, 18.21868421843418]
    time_median_s: 0.236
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
    range_median: 19.280995767093515
    range_quantiles: [9.465621277519665, 19.280995767093515, 27.593910950190793]
    time_median_s: 0.231
  - design: 429
    locks: [4, 8, 14]
    rank: 329
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.12181241106844
    range_quantiles: [10.84354584664785, 24.12181241106844, 33.03550231556108]
    time_median_s: 0.248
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
    range_median: 22.55329060402232
    range_quantiles: [9.880703158497774, 22.55329060402232, 32.01367674182832]
    time_median_s: 0.25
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
    range_median: 16.318013556769632
    range_quantiles: [8.693936025094434, 16.318013556769632, 26.3453991082327]
    time_median_s: 0.255
  - design: 432
    locks: [4, 9, 10]
    rank: 505
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.481747717870099
    range_quantiles: [1.059641050046954, 5.481747717870099, 9.796744822099674]
    time_median_s: 0.293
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
    range_median: 10.191533101366458
    range_quantiles: [7.836454214843464, 10.191533101366458, 14.602858533615237]
    time_median_s: 0.274
  - design: 434
    locks: [4, 9, 12]
    rank: 389
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.51521859912022
    range_quantiles: [11.922895327747932, 13.51521859912022, 19.946496658573594]
    time_median_s: 0.283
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
    range_median: 18.354311974718748
    range_quantiles: [12.439230614011842, 18.354311974718748, 26.883125360423833]
    time_median_s: 0.215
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
    range_median: 24.32898736584227
    range_quantiles: [14.637218755869364, 24.32898736584227, 33.53375651835482]
    time_median_s: 0.233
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
    range_median: 24.138955766903308
    range_quantiles: [13.759771447820116, 24.138955766903308, 34.36939660265738]
    time_median_s: 0.276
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
    range_median: 18.604069579602825
    range_quantiles: [12.302032064404859, 18.604069579602825, 28.352356128303153]
    time_median_s: 0.255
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
    range_median: 8.53868803776276
    range_quantiles: [1.2283207299062706, 8.53868803776276, 13.871261674907037]
    time_median_s: 0.256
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
    range_median: 16.40850341341099
    range_quantiles: [12.649885236803563, 16.40850341341099, 19.63536574558861]
    time_median_s: 0.255
  - design: 441
    locks: [4, 10, 13]
    rank: 336
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 23.195719086644612
    range_quantiles: [17.275947941656046, 23.195719086644612, 28.925019073130656]
    time_median_s: 0.223
  - design: 442
    locks: [4, 10, 14]
    rank: 323
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 24.56456215840785
    range_quantiles: [1.5251684864543595, 24.56456215840785, 34.19534916978228]
    time_median_s: 0.25
  - design: 443
    locks: [4, 10, 15]
    rank: 320
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.02960966610382
    range_quantiles: [1.6149058915752486, 25.02960966610382, 37.26163359729824]
    time_median_s: 0.29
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
    range_median: 20.745296455837725
    range_quantiles: [1.8115065180352488, 20.745296455837725, 31.87101469738983]
    time_median_s: 0.29
  - design: 445
    locks: [4, 11, 12]
    rank: 390
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 13.384510426080409
    range_quantiles: [1.3391246138996689, 13.384510426080409, 19.766235817093932]
    time_median_s: 0.286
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
    range_median: 23.94995355511256
    range_quantiles: [1.9774506373446714, 23.94995355511256, 31.362300448872094]
    time_median_s: 0.271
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
    range_median: 24.606296640817497
    range_quantiles: [1.7704912421713306, 24.606296640817497, 39.76163855648462]
    time_median_s: 0.243
  - design: 448
    locks: [4, 11, 15]
    rank: 309
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.826087958000453
    range_quantiles: [1.7819302786343845, 27.826087958000453, 40.67149780578785]
    time_median_s: 0.291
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
    range_median: 25.310750775946733
    range_quantiles: [2.1126498382327608, 25.310750775946733, 35.10455335703064]
    time_median_s: 0.305
  - design: 450
    locks: [4, 12, 13]
    rank: 348
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 20.144630475015397
    range_quantiles: [1.1857780826183777, 20.144630475015397, 29.198154754534936]
    time_median_s: 0.332
  - design: 451
    locks: [4, 12, 14]
    rank: 319
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 25.10426355300814
    range_quantiles: [1.9967124454498018, 25.10426355300814, 37.60453306676147]
    time_median_s: 0.304
  - design: 452
    locks: [4, 12, 15]
    rank: 301
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 29.516672272632697
    range_quantiles: [1.8298480603583784, 29.516672272632697, 44.825480183186606]
    time_median_s: 0.311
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
    range_median: 29.498440251498344
    range_quantiles: [2.3274084594191082, 29.498440251498344, 57.83670549510027]
    time_median_s: 0.332
  - design: 454
    locks: [4, 13, 14]
    rank: 299
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.365144961600055
    range_quantiles: [1.5695415115981899, 30.365144961600055, 44.36739899842014]
    time_median_s: 0.3
  - design: 455
    locks: [4, 13, 15]
    rank: 285
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.29117136041892
    range_quantiles: [1.7521717001506019, 35.29117136041892, 54.79522684631401]
    time_median_s: 0.341
  - design: 456
    locks: [4, 13, 16]
    rank: 311
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.502126627516336
    range_quantiles: [2.2222024083784877, 27.502126627516336, 47.446382561757524]
    time_median_s: 0.321
  - design: 457
    locks: [4, 14, 15]
    rank: 294
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 31.765649100429755
    range_quantiles: [1.3827677828635503, 31.765649100429755, 44.08537473801605]
    time_median_s: 0.325
  - design: 458
    locks: [4, 14, 16]
    rank: 297
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.935172712718632
    range_quantiles: [2.002351346824043, 30.935172712718632, 77.39083919956236]
    time_median_s: 0.34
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
    range_median: 25.833725530692256
    range_quantiles: [1.5513224222846467, 25.833725530692256, 40.55704819589744]
    time_median_s: 0.309
  - design: 460
    locks: [5, 6, 7]
    rank: 631
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 2.0501456095382657
    range_quantiles: [1.7561871313821014, 2.0501456095382657, 2.223931749082369]
    time_median_s: 0.801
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
    range_median: 2.668807486414144
    range_quantiles: [2.1619411299221083, 2.668807486414144, 2.95214098361523]
    time_median_s: 0.841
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
    range_median: 3.8690118329036975
    range_quantiles: [2.906347176633961, 3.8690118329036975, 3.9379545843060844]
    time_median_s: 0.238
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
    range_median: 3.873745839377975
    range_quantiles: [1.0014167632416309, 3.873745839377975, 6.012204327137432]
    time_median_s: 0.384
  - design: 464
    locks: [5, 6, 11]
    rank: 504
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 5.501705230959352
    range_quantiles: [1.145667183587572, 5.501705230959352, 7.560789542789115]
    time_median_s: 0.357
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
    range_median: 7.337256543837167
    range_quantiles: [1.871152743752297, 7.337256543837167, 9.723819035040593]
    time_median_s: 0.375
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
    range_median: 9.576137816174981
    range_quantiles: [2.092900623821795, 9.576137816174981, 13.110484843529719]
    time_median_s: 0.293
  - design: 467
    locks: [5, 6, 14]
    rank: 405
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.593578251680714
    range_quantiles: [2.0524673397541635, 12.593578251680714, 15.244740990057517]
    time_median_s: 0.262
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
    range_median: 11.431694168062915
    range_quantiles: [2.1359358745021164, 11.431694168062915, 15.074112252606007]
    time_median_s: 0.241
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
    range_median: 8.74188295232878
    range_quantiles: [1.9315634821869028, 8.74188295232878, 11.666878477526586]
    time_median_s: 0.231
  - design: 470
    locks: [5, 7, 8]
    rank: 603
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 2.574492969395418
    range_quantiles: [2.362582715788877, 2.574492969395418, 2.7728730871349927]
    time_median_s: 0.814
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
    range_median: 2.933676114096215
    range_quantiles: [1.0448794247218554, 2.933676114096215, 4.60275246990523]
    time_median_s: 0.284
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
    range_median: 3.8810906844321766
    range_quantiles: [1.1081760825074458, 3.8810906844321766, 6.503383337451182]
    time_median_s: 0.298
  - design: 473
    locks: [5, 7, 11]
    rank: 510
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.388230766500374
    range_quantiles: [2.240481947930745, 5.388230766500374, 7.799741492537287]
    time_median_s: 0.237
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
    range_median: 7.375128795290165
    range_quantiles: [2.704400215109048, 7.375128795290165, 10.213616462587536]
    time_median_s: 0.283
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
    range_median: 11.071200761674099
    range_quantiles: [3.58723667627087, 11.071200761674099, 12.74645833284696]
    time_median_s: 0.24
  - design: 476
    locks: [5, 7, 14]
    rank: 419
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.221456922682435
    range_quantiles: [3.8019756165592127, 11.221456922682435, 16.854268516929245]
    time_median_s: 0.259
  - design: 477
    locks: [5, 7, 15]
    rank: 418
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.326641536138185
    range_quantiles: [3.4930695207114697, 11.326641536138185, 17.00335391311444]
    time_median_s: 0.226
  - design: 478
    locks: [5, 7, 16]
    rank: 441
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.218464317869739
    range_quantiles: [3.1079045534254894, 9.218464317869739, 12.811962272100132]
    time_median_s: 0.235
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
    range_median: 3.8164398234663435
    range_quantiles: [2.840779490334751, 3.8164398234663435, 4.100161139153688]
    time_median_s: 0.255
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
    range_median: 3.8481189764767336
    range_quantiles: [2.5928033542407696, 3.8481189764767336, 5.539426877525326]
    time_median_s: 0.237
  - design: 481
    locks: [5, 8, 11]
    rank: 509
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.45442451100779
    range_quantiles: [3.2080582113702527, 5.45442451100779, 7.813789707485953]
    time_median_s: 0.248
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
    range_median: 7.027197953996614
    range_quantiles: [4.324312800582953, 7.027197953996614, 10.7569988528999]
    time_median_s: 0.24
  - design: 483
    locks: [5, 8, 13]
    rank: 433
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.818111279193538
    range_quantiles: [5.13383891599379, 9.818111279193538, 13.683328685704707]
    time_median_s: 0.232
  - design: 484
    locks: [5, 8, 14]
    rank: 413
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.726823769828059
    range_quantiles: [5.262581390017078, 11.726823769828059, 16.191762485773403]
    time_median_s: 0.264
  - design: 485
    locks: [5, 8, 15]
    rank: 407
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.259868902201578
    range_quantiles: [5.394217510266311, 12.259868902201578, 16.194641058943596]
    time_median_s: 0.243
  - design: 486
    locks: [5, 8, 16]
    rank: 434
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.670597344697006
    range_quantiles: [4.667426629865349, 9.670597344697006, 14.121400885665562]
    time_median_s: 0.247
  - design: 487
    locks: [5, 9, 10]
    rank: 542
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.98362125917279
    range_quantiles: [1.13331298009983, 3.98362125917279, 6.428699696625292]
    time_median_s: 0.266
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
    range_median: 5.471283877968556
    range_quantiles: [5.111840182386591, 5.471283877968556, 7.847263542217474]
    time_median_s: 0.265
  - design: 489
    locks: [5, 9, 12]
    rank: 463
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.887885396952184
    range_quantiles: [5.616700576911443, 7.887885396952184, 10.437442851094907]
    time_median_s: 0.243
  - design: 490
    locks: [5, 9, 13]
    rank: 432
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.055678806947201
    range_quantiles: [7.053685659211518, 10.055678806947201, 14.350288653333841]
    time_median_s: 0.26
  - design: 491
    locks: [5, 9, 14]
    rank: 417
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 11.348213918216478
    range_quantiles: [6.635974561171183, 11.348213918216478, 15.623185703369609]
    time_median_s: 0.278
  - design: 492
    locks: [5, 9, 15]
    rank: 409
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.103961619282012
    range_quantiles: [6.401719984526323, 12.103961619282012, 18.183069073855453]
    time_median_s: 0.239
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
    range_median: 11.045450663662121
    range_quantiles: [6.4987838704147025, 11.045450663662121, 14.696908083211254]
    time_median_s: 0.247
  - design: 494
    locks: [5, 10, 11]
    rank: 501
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.684598992076309
    range_quantiles: [1.1348111932092124, 5.684598992076309, 7.933693701125746]
    time_median_s: 0.302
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
    range_median: 10.196559925955794
    range_quantiles: [6.709499806819723, 10.196559925955794, 12.37073080320684]
    time_median_s: 0.247
  - design: 496
    locks: [5, 10, 13]
    rank: 403
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.707441107451046
    range_quantiles: [7.515721274207387, 12.707441107451046, 13.666140069362598]
    time_median_s: 0.236
  - design: 497
    locks: [5, 10, 14]
    rank: 408
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.237098113150914
    range_quantiles: [1.4864398454514807, 12.237098113150914, 17.531810951429833]
    time_median_s: 0.268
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
    range_median: 12.29316378713562
    range_quantiles: [1.554982298524155, 12.29316378713562, 18.029369479314145]
    time_median_s: 0.285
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
    range_median: 10.754526216638386
    range_quantiles: [1.6965577463879993, 10.754526216638386, 15.002448246759485]
    time_median_s: 0.261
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
    range_median: 8.486841264630858
    range_quantiles: [1.8378369268970909, 8.486841264630858, 10.388066426213022]
    time_median_s: 0.3
  - design: 501
    locks: [5, 11, 13]
    rank: 431
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.089063220329457
    range_quantiles: [1.64255675839571, 10.089063220329457, 14.685688774210599]
    time_median_s: 0.244
  - design: 502
    locks: [5, 11, 14]
    rank: 402
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.80007989136794
    range_quantiles: [1.5720264020592254, 12.80007989136794, 18.843108660876354]
    time_median_s: 0.278
  - design: 503
    locks: [5, 11, 15]
    rank: 391
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.359981088433674
    range_quantiles: [1.645792990565995, 13.359981088433674, 18.856460033432548]
    time_median_s: 0.274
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
    range_median: 11.870176247372761
    range_quantiles: [1.8326194128552509, 11.870176247372761, 18.045857359314436]
    time_median_s: 0.25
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
    range_median: 9.561706761806015
    range_quantiles: [1.5147545620899607, 9.561706761806015, 14.208345189236764]
    time_median_s: 0.289
  - design: 506
    locks: [5, 12, 14]
    rank: 397
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 12.883582037916046
    range_quantiles: [1.8861327723133734, 12.883582037916046, 17.938474296425323]
    time_median_s: 0.304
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
    range_median: 16.093786999475302
    range_quantiles: [2.3074416562266613, 16.093786999475302, 19.290498813161822]
    time_median_s: 0.265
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
    range_median: 14.345688912578344
    range_quantiles: [2.086344256061947, 14.345688912578344, 19.39843906582835]
    time_median_s: 0.253
  - design: 509
    locks: [5, 13, 14]
    rank: 380
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 14.848435503961658
    range_quantiles: [1.3992300087316283, 14.848435503961658, 16.864760839283957]
    time_median_s: 0.281
  - design: 510
    locks: [5, 13, 15]
    rank: 376
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.57300381793433
    range_quantiles: [1.515688196064287, 15.57300381793433, 20.15622515780753]
    time_median_s: 0.281
  - design: 511
    locks: [5, 13, 16]
    rank: 379
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 15.029342377603674
    range_quantiles: [2.2104829960233743, 15.029342377603674, 19.915847006091976]
    time_median_s: 0.28
  - design: 512
    locks: [5, 14, 15]
    rank: 383
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.923928476500693
    range_quantiles: [1.3411616819844616, 13.923928476500693, 19.157152487871617]
    time_median_s: 0.23
  - design: 513
    locks: [5, 14, 16]
    rank: 392
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 13.309168504115528
    range_quantiles: [1.8409155403768993, 13.309168504115528, 28.154412277944207]
    time_median_s: 0.241
  - design: 514
    locks: [5, 15, 16]
    rank: 400
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 12.83636915175429
    range_quantiles: [1.437800205858807, 12.83636915175429, 20.01809269715082]
    time_median_s: 0.24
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
    range_median: 1.9441832067494542
    range_quantiles: [1.67929434452199, 1.9441832067494542, 2.126632919965055]
    time_median_s: 0.977
  - design: 516
    locks: [6, 7, 9]
    rank: 624
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.137871961019774
    range_quantiles: [1.0165587498017243, 2.137871961019774, 2.675161186928289]
    time_median_s: 0.952
  - design: 517
    locks: [6, 7, 10]
    rank: 595
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.7095875962941536
    range_quantiles: [1.0219756543901946, 2.7095875962941536, 3.431971653403739]
    time_median_s: 0.44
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
    range_median: 3.5440374197284252
    range_quantiles: [1.472928881862185, 3.5440374197284252, 4.75225198612021]
    time_median_s: 0.616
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
    range_median: 4.215242943611971
    range_quantiles: [1.8158570997078598, 4.215242943611971, 6.218131983800424]
    time_median_s: 0.323
  - design: 520
    locks: [6, 7, 13]
    rank: 511
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.333898627620322
    range_quantiles: [1.9337843395689842, 5.333898627620322, 6.705506685023051]
    time_median_s: 0.3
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
    range_median: 6.201175753485802
    range_quantiles: [1.9628115608242407, 6.201175753485802, 8.261990795018916]
    time_median_s: 0.259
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
    range_median: 5.854710624678814
    range_quantiles: [2.024511766413136, 5.854710624678814, 8.524205917707032]
    time_median_s: 0.265
  - design: 523
    locks: [6, 7, 16]
    rank: 519
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.901929071856249
    range_quantiles: [1.8124555646967775, 4.901929071856249, 8.172179997815604]
    time_median_s: 0.255
  - design: 524
    locks: [6, 8, 9]
    rank: 606
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 2.538900282070034
    range_quantiles: [2.0937430678245477, 2.538900282070034, 2.910433650611299]
    time_median_s: 0.322
  - design: 525
    locks: [6, 8, 10]
    rank: 590
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.7554873714346884
    range_quantiles: [1.8786006454891127, 2.7554873714346884, 4.256172052670537]
    time_median_s: 0.231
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
    range_median: 3.47805975161163
    range_quantiles: [2.507835694689245, 3.47805975161163, 4.6068651124890945]
    time_median_s: 0.336
  - design: 527
    locks: [6, 8, 12]
    rank: 531
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.351036499911145
    range_quantiles: [2.7082812247153942, 4.351036499911145, 5.663129069685215]
    time_median_s: 0.311
  - design: 528
    locks: [6, 8, 13]
    rank: 502
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.63287254921947
    range_quantiles: [2.8397536647639927, 5.63287254921947, 7.2595281822259725]
    time_median_s: 0.269
  - design: 529
    locks: [6, 8, 14]
    rank: 494
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.874218183199299
    range_quantiles: [2.740702744712034, 5.874218183199299, 8.442903617732014]
    time_median_s: 0.277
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
    range_median: 6.215955439490284
    range_quantiles: [2.91234699670913, 6.215955439490284, 8.590901359921679]
    time_median_s: 0.255
  - design: 531
    locks: [6, 8, 16]
    rank: 512
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.114073310757074
    range_quantiles: [2.6972225357148916, 5.114073310757074, 7.270644162153846]
    time_median_s: 0.261
  - design: 532
    locks: [6, 9, 10]
    rank: 598
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 2.66867492076559
    range_quantiles: [1.008088770525757, 2.66867492076559, 4.184595590712731]
    time_median_s: 0.219
  - design: 533
    locks: [6, 9, 11]
    rank: 529
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.359362827496855
    range_quantiles: [2.630495675787997, 4.359362827496855, 4.529194780890869]
    time_median_s: 0.33
  - design: 534
    locks: [6, 9, 12]
    rank: 522
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.788267241331686
    range_quantiles: [3.320481783773308, 4.788267241331686, 5.766164893430706]
    time_median_s: 0.234
  - design: 535
    locks: [6, 9, 13]
    rank: 506
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.47177321118198
    range_quantiles: [3.2647448250414017, 5.47177321118198, 6.988770466133193]
    time_median_s: 0.289
  - design: 536
    locks: [6, 9, 14]
    rank: 478
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.542241358298397
    range_quantiles: [3.570832480878607, 6.542241358298397, 8.907410015532202]
    time_median_s: 0.263
  - design: 537
    locks: [6, 9, 15]
    rank: 479
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.507435546907588
    range_quantiles: [3.6169457367425424, 6.507435546907588, 9.349243363946874]
    time_median_s: 0.273
  - design: 538
    locks: [6, 9, 16]
    rank: 508
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.462891775025211
    range_quantiles: [3.518755045308272, 5.462891775025211, 7.954394185997602]
    time_median_s: 0.272
  - design: 539
    locks: [6, 10, 11]
    rank: 551
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 3.8556077043636003
    range_quantiles: [1.0220162992581094, 3.8556077043636003, 4.688406677758905]
    time_median_s: 0.295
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
    range_median: 5.782734095298069
    range_quantiles: [4.355731589386265, 5.782734095298069, 6.937867250627759]
    time_median_s: 0.26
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
    range_median: 6.985931385332352
    range_quantiles: [4.518618226254055, 6.985931385332352, 7.247352926716135]
    time_median_s: 0.29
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
    range_median: 6.389783370285106
    range_quantiles: [1.3393534578380755, 6.389783370285106, 8.478376393432558]
    time_median_s: 0.286
  - design: 543
    locks: [6, 10, 15]
    rank: 476
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.597164439263974
    range_quantiles: [1.5300412738155889, 6.597164439263974, 10.264806375723351]
    time_median_s: 0.263
  - design: 544
    locks: [6, 10, 16]
    rank: 500
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.699735914915937
    range_quantiles: [1.5101824835758502, 5.699735914915937, 8.523372819540018]
    time_median_s: 0.266
  - design: 545
    locks: [6, 11, 12]
    rank: 514
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.043244865341734
    range_quantiles: [1.324865277412652, 5.043244865341734, 5.712003668732554]
    time_median_s: 0.325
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
    range_median: 6.184010311435887
    range_quantiles: [1.3468300054319626, 6.184010311435887, 7.323148111001108]
    time_median_s: 0.338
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
    range_median: 6.473012380146419
    range_quantiles: [2.283378307743935, 6.473012380146419, 8.566857063513913]
    time_median_s: 0.293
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
    range_median: 6.8040249830627895
    range_quantiles: [1.4077056183407481, 6.8040249830627895, 9.354018311352904]
    time_median_s: 0.242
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
    range_median: 6.394548394452625
    range_quantiles: [1.7410395802938679, 6.394548394452625, 10.03000225509934]
    time_median_s: 0.275
  - design: 550
    locks: [6, 12, 13]
    rank: 497
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.804468658603192
    range_quantiles: [1.4407642861689305, 5.804468658603192, 7.19081309876596]
    time_median_s: 0.308
  - design: 551
    locks: [6, 12, 14]
    rank: 453
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.450391158566193
    range_quantiles: [2.0203549162557026, 8.450391158566193, 9.2585136902681]
    time_median_s: 0.27
  - design: 552
    locks: [6, 12, 15]
    rank: 461
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.01150970054621
    range_quantiles: [2.353427264562802, 8.01150970054621, 9.837365298328658]
    time_median_s: 0.234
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
    range_median: 7.43293124434339
    range_quantiles: [1.9942478358421252, 7.43293124434339, 9.250519256133813]
    time_median_s: 0.262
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
    range_median: 7.463620756909293
    range_quantiles: [1.299057581262188, 7.463620756909293, 9.076408194954187]
    time_median_s: 0.273
  - design: 555
    locks: [6, 13, 15]
    rank: 446
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.82231852613131
    range_quantiles: [1.423417835163932, 8.82231852613131, 9.73241232411249]
    time_median_s: 0.239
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
    range_median: 8.525999921663036
    range_quantiles: [1.748347866157113, 8.525999921663036, 9.662466966881732]
    time_median_s: 0.297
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
    range_median: 6.939968605641709
    range_quantiles: [1.4134519246124562, 6.939968605641709, 9.76567448377772]
    time_median_s: 0.253
  - design: 558
    locks: [6, 14, 16]
    rank: 460
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.18320013071644
    range_quantiles: [1.7134846817931584, 8.18320013071644, 14.612568436656028]
    time_median_s: 0.264
  - design: 559
    locks: [6, 15, 16]
    rank: 458
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.29667305648169
    range_quantiles: [1.4752145528744127, 8.29667305648169, 11.049957067658607]
    time_median_s: 0.273
  - design: 560
    locks: [7, 8, 9]
    rank: 652
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 3
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 1.7364006019462817
    range_quantiles: [1.579735867154779, 1.7364006019462817, 1.8249689965965168]
    time_median_s: 0.234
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
    range_median: 1.9844974425056325
    range_quantiles: [1.4988485294073182, 1.9844974425056325, 2.3723809936793794]
    time_median_s: 0.246
  - design: 562
    locks: [7, 8, 11]
    rank: 610
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.3841804349669578
    range_quantiles: [1.644411280648293, 2.3841804349669578, 2.781441628228499]
    time_median_s: 0.3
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
    range_median: 2.9037910787388115
    range_quantiles: [1.7191927780880363, 2.9037910787388115, 4.0382773240779315]
    time_median_s: 0.328
  - design: 564
    locks: [7, 8, 13]
    rank: 574
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.3053616046415883
    range_quantiles: [1.6033735233781328, 3.3053616046415883, 4.388974926994292]
    time_median_s: 0.255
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
    range_median: 3.664470319858148
    range_quantiles: [1.7722013383187711, 3.664470319858148, 4.690214177286377]
    time_median_s: 0.259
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
    range_median: 3.7993798893573105
    range_quantiles: [1.7490353828767777, 3.7993798893573105, 4.9143078611452715]
    time_median_s: 0.248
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
    range_median: 3.6226344815494658
    range_quantiles: [1.8341546211115163, 3.6226344815494658, 4.479231130368188]
    time_median_s: 0.24
  - design: 568
    locks: [7, 9, 10]
    rank: 615
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 4
    reach_rate: 0.75
    failed: 0
    targets_with_range: 4
    range_median: 2.2547280252526645
    range_quantiles: [1.046431128252875, 2.2547280252526645, 2.648676558555335]
    time_median_s: 0.221
  - design: 569
    locks: [7, 9, 11]
    rank: 593
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.7368038463791664
    range_quantiles: [1.5866065594987107, 2.7368038463791664, 2.9870434766101295]
    time_median_s: 0.33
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
    range_median: 2.9172578135775207
    range_quantiles: [2.2642003120719654, 2.9172578135775207, 3.628292811705476]
    time_median_s: 0.31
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
    range_median: 3.2162822602639776
    range_quantiles: [2.028639088065912, 3.2162822602639776, 4.364421773531474]
    time_median_s: 0.232
  - design: 572
    locks: [7, 9, 14]
    rank: 550
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.8565723732136155
    range_quantiles: [2.264511238429127, 3.8565723732136155, 5.111987511118032]
    time_median_s: 0.229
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
    range_median: 4.0296738987845675
    range_quantiles: [2.2688220922355256, 4.0296738987845675, 5.498714398598032]
    time_median_s: 0.253
  - design: 574
    locks: [7, 9, 16]
    rank: 569
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.459327964429428
    range_quantiles: [2.206935328976209, 3.459327964429428, 4.6607090464323]
    time_median_s: 0.252
  - design: 575
    locks: [7, 10, 11]
    rank: 602
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.6001812649707245
    range_quantiles: [1.327442174082859, 2.6001812649707245, 2.8035528555626104]
    time_median_s: 0.306
  - design: 576
    locks: [7, 10, 12]
    rank: 567
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.4966058386009813
    range_quantiles: [2.095442129883956, 3.4966058386009813, 4.357484203780593]
    time_median_s: 0.311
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
    range_median: 4.095483945509053
    range_quantiles: [2.91638848964909, 4.095483945509053, 4.136887140967111]
    time_median_s: 0.263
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
    range_median: 4.162831121569084
    range_quantiles: [1.2772442500513987, 4.162831121569084, 5.0993420891974655]
    time_median_s: 0.262
  - design: 579
    locks: [7, 10, 15]
    rank: 541
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.9909362279261256
    range_quantiles: [1.3558900916992334, 3.9909362279261256, 5.894381628337814]
    time_median_s: 0.282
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
    range_median: 3.6501419636848884
    range_quantiles: [1.376955682016548, 3.6501419636848884, 5.209573897540423]
    time_median_s: 0.274
  - design: 581
    locks: [7, 11, 12]
    rank: 571
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.4508724852016033
    range_quantiles: [1.3675014590798136, 3.4508724852016033, 3.81275074690035]
    time_median_s: 0.33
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
    range_median: 3.6155669731350404
    range_quantiles: [2.033481365336594, 3.6155669731350404, 4.2115403541795935]
    time_median_s: 0.285
  - design: 583
    locks: [7, 11, 14]
    rank: 539
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.035209804325169
    range_quantiles: [2.1684442957291266, 4.035209804325169, 4.97026651400114]
    time_median_s: 0.241
  - design: 584
    locks: [7, 11, 15]
    rank: 544
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.972139973846286
    range_quantiles: [2.213428516048403, 3.972139973846286, 5.918299693208753]
    time_median_s: 0.241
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
    range_median: 3.797676669894634
    range_quantiles: [1.9980386617669574, 3.797676669894634, 4.974704969154882]
    time_median_s: 0.244
  - design: 586
    locks: [7, 12, 13]
    rank: 543
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.977907478194023
    range_quantiles: [1.58866635259434, 3.977907478194023, 4.30693983024085]
    time_median_s: 0.246
  - design: 587
    locks: [7, 12, 14]
    rank: 530
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.3524420402567925
    range_quantiles: [1.9894179785839774, 4.3524420402567925, 5.581358740326126]
    time_median_s: 0.269
  - design: 588
    locks: [7, 12, 15]
    rank: 524
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.632260145901678
    range_quantiles: [2.1964698841808024, 4.632260145901678, 5.681726808561724]
    time_median_s: 0.269
  - design: 589
    locks: [7, 12, 16]
    rank: 545
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.890598417224027
    range_quantiles: [2.325930100737699, 3.890598417224027, 5.144678841477103]
    time_median_s: 0.279
  - design: 590
    locks: [7, 13, 14]
    rank: 526
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.518575870475009
    range_quantiles: [1.4519831122899658, 4.518575870475009, 4.775914611933897]
    time_median_s: 0.264
  - design: 591
    locks: [7, 13, 15]
    rank: 515
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.041644536079775
    range_quantiles: [1.3405469228902, 5.041644536079775, 5.558734953085292]
    time_median_s: 0.297
  - design: 592
    locks: [7, 13, 16]
    rank: 538
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.039140746388446
    range_quantiles: [1.436144531303994, 4.039140746388446, 5.30531604810906]
    time_median_s: 0.247
  - design: 593
    locks: [7, 14, 15]
    rank: 525
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.60474958678511
    range_quantiles: [1.174749781673693, 4.60474958678511, 5.831367571987331]
    time_median_s: 0.27
  - design: 594
    locks: [7, 14, 16]
    rank: 516
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.016577822067235
    range_quantiles: [1.414951232888964, 5.016577822067235, 7.030040874421386]
    time_median_s: 0.273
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
    range_median: 3.710646870973077
    range_quantiles: [1.3991449666221827, 3.710646870973077, 6.289592570412528]
    time_median_s: 0.264
  - design: 596
    locks: [8, 9, 10]
    rank: 668
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.5258215414840883
    range_quantiles: [1.1857394062643218, 1.5258215414840883, 2.3071402342018743]
    time_median_s: 0.353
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
    range_median: 1.9853392881066367
    range_quantiles: [1.2375460958918687, 1.9853392881066367, 2.010774658077965]
    time_median_s: 0.329
  - design: 598
    locks: [8, 9, 12]
    rank: 625
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.130685695813493
    range_quantiles: [1.395863145236495, 2.130685695813493, 2.4588281431745185]
    time_median_s: 0.264
  - design: 599
    locks: [8, 9, 13]
    rank: 611
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.363899839710798
    range_quantiles: [1.6865299756494674, 2.363899839710798, 2.7925938004764435]
    time_median_s: 0.279
  - design: 600
    locks: [8, 9, 14]
    rank: 592
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.746400455978208
    range_quantiles: [1.55994412608348, 2.746400455978208, 3.441120032836571]
    time_median_s: 0.294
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
    range_median: 2.775155421086961
    range_quantiles: [1.5660420349280113, 2.775155421086961, 3.29934133745254]
    time_median_s: 0.265
  - design: 602
    locks: [8, 9, 16]
    rank: 608
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.4457951076532516
    range_quantiles: [1.5430676877560106, 2.4457951076532516, 3.4362371982143447]
    time_median_s: 0.32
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
    range_median: 1.9608567619370763
    range_quantiles: [1.1821409604706221, 1.9608567619370763, 2.016143541434205]
    time_median_s: 0.348
  - design: 604
    locks: [8, 10, 12]
    rank: 614
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.254828705464309
    range_quantiles: [1.7209258893953947, 2.254828705464309, 2.4072608263647446]
    time_median_s: 0.224
  - design: 605
    locks: [8, 10, 13]
    rank: 604
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.562149887491576
    range_quantiles: [1.9581067918387813, 2.562149887491576, 2.791303910023845]
    time_median_s: 0.256
  - design: 606
    locks: [8, 10, 14]
    rank: 601
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.600680736440686
    range_quantiles: [2.110044965045065, 2.600680736440686, 3.038851821113104]
    time_median_s: 0.279
  - design: 607
    locks: [8, 10, 15]
    rank: 578
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.1183005859211774
    range_quantiles: [2.168479541544118, 3.1183005859211774, 3.5481518100670266]
    time_median_s: 0.263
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
    range_median: 2.5070190935759475
    range_quantiles: [2.334520870327809, 2.5070190935759475, 3.463410209624557]
    time_median_s: 0.272
  - design: 609
    locks: [8, 11, 12]
    rank: 626
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.1077781190423086
    range_quantiles: [1.352525913867877, 2.1077781190423086, 3.0683671474015224]
    time_median_s: 0.257
  - design: 610
    locks: [8, 11, 13]
    rank: 612
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.3345434633556685
    range_quantiles: [1.9002189346842044, 2.3345434633556685, 2.79916410259767]
    time_median_s: 0.257
  - design: 611
    locks: [8, 11, 14]
    rank: 594
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.720694770340299
    range_quantiles: [2.0699120163432285, 2.720694770340299, 3.3250019811765226]
    time_median_s: 0.325
  - design: 612
    locks: [8, 11, 15]
    rank: 582
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.988392901776131
    range_quantiles: [2.44003189588346, 2.988392901776131, 3.514643099901384]
    time_median_s: 0.299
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
    range_median: 2.803366661011217
    range_quantiles: [2.109412099726122, 2.803366661011217, 3.1634483002774862]
    time_median_s: 0.301
  - design: 614
    locks: [8, 12, 13]
    rank: 609
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.384376204178535
    range_quantiles: [1.3825861151719228, 2.384376204178535, 2.813913064134358]
    time_median_s: 0.257
  - design: 615
    locks: [8, 12, 14]
    rank: 581
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.013167147106724
    range_quantiles: [1.8101905917082828, 3.013167147106724, 3.269617600697134]
    time_median_s: 0.284
  - design: 616
    locks: [8, 12, 15]
    rank: 579
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.053476089727295
    range_quantiles: [1.9649341811102479, 3.053476089727295, 3.8079194693015075]
    time_median_s: 0.312
  - design: 617
    locks: [8, 12, 16]
    rank: 600
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.6346823589667943
    range_quantiles: [2.0414492274887412, 2.6346823589667943, 4.482412534438803]
    time_median_s: 0.305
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
    range_median: 2.9609096437876024
    range_quantiles: [1.3175826566311168, 2.9609096437876024, 3.168821820904321]
    time_median_s: 0.288
  - design: 619
    locks: [8, 13, 15]
    rank: 573
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3.3127646605865033
    range_quantiles: [1.3074729346312877, 3.3127646605865033, 3.5408469451591045]
    time_median_s: 0.312
  - design: 620
    locks: [8, 13, 16]
    rank: 583
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.966169323164495
    range_quantiles: [1.3880284152858133, 2.966169323164495, 3.839847380067408]
    time_median_s: 0.298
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
    range_median: 3.2007180384083385
    range_quantiles: [1.4362108332054264, 3.2007180384083385, 3.54316851512475]
    time_median_s: 0.32
  - design: 622
    locks: [8, 14, 16]
    rank: 596
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.707818096016821
    range_quantiles: [1.3752542204002434, 2.707818096016821, 4.602670837727515]
    time_median_s: 0.342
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
    range_median: 3.327238263936217
    range_quantiles: [1.3586107562376153, 3.327238263936217, 4.283281715513368]
    time_median_s: 0.279
  - design: 624
    locks: [9, 10, 11]
    rank: 667
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.546046388770642
    range_quantiles: [1.1885238822071975, 1.546046388770642, 1.8740541219005555]
    time_median_s: 0.346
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
    range_median: 1.7908198346495996
    range_quantiles: [1.5361062028914072, 1.7908198346495996, 1.8348315184929926]
    time_median_s: 0.349
  - design: 626
    locks: [9, 10, 13]
    rank: 641
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.919014437579144
    range_quantiles: [1.518723523227328, 1.919014437579144, 2.0139383312124854]
    time_median_s: 0.278
  - design: 627
    locks: [9, 10, 14]
    rank: 630
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.063207793782925
    range_quantiles: [1.2833624853607168, 2.063207793782925, 2.133934472759036]
    time_median_s: 0.291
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
    range_median: 1.9595358379190555
    range_quantiles: [1.2015697997516372, 1.9595358379190555, 2.4519477706463935]
    time_median_s: 0.247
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
    range_median: 1.9677238229814211
    range_quantiles: [1.3336167783990527, 1.9677238229814211, 2.1329013527558662]
    time_median_s: 0.268
  - design: 630
    locks: [9, 11, 12]
    rank: 665
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.5772948871368673
    range_quantiles: [1.4271151322551547, 1.5772948871368673, 2.150753202695924]
    time_median_s: 0.323
  - design: 631
    locks: [9, 11, 13]
    rank: 651
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1.7380313759073431
    range_quantiles: [1.255943208722412, 1.7380313759073431, 2.22103616066068]
    time_median_s: 0.339
  - design: 632
    locks: [9, 11, 14]
    rank: 623
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 6
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 2.151800747739811
    range_quantiles: [1.8375600704742128, 2.151800747739811, 2.5427900493198115]
    time_median_s: 0.315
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
    range_median: 1.8666209755310206
    range_quantiles: [1.3741391753929157, 1.8666209755310206, 3.7488443579637614]
    time_median_s: 0.304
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
    range_median: 1.9826948195680458
    range_quantiles: [1.2847662521939176, 1.9826948195680458, 2.574993444573199]
    time_median_s: 0.278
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
    range_median: 1.7295582740219386
    range_quantiles: [1.3170575883723494, 1.7295582740219386, 2.104801748931779]
    time_median_s: 0.32
  - design: 636
    locks: [9, 12, 14]
    rank: 632
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.0175014183028086
    range_quantiles: [1.800578181903377, 2.0175014183028086, 2.482678535909104]
    time_median_s: 0.295
  - design: 637
    locks: [9, 12, 15]
    rank: 617
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.2488501622822543
    range_quantiles: [2.129611696898809, 2.2488501622822543, 2.3031412655494607]
    time_median_s: 0.261
  - design: 638
    locks: [9, 12, 16]
    rank: 622
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.153580157925567
    range_quantiles: [2.020361214392242, 2.153580157925567, 2.7368042463725937]
    time_median_s: 0.323
  - design: 639
    locks: [9, 13, 14]
    rank: 640
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 1.9203548707146019
    range_quantiles: [1.478245148846067, 1.9203548707146019, 2.696450980432286]
    time_median_s: 0.335
  - design: 640
    locks: [9, 13, 15]
    rank: 619
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.208692700173277
    range_quantiles: [1.2422028520281896, 2.208692700173277, 2.3884309001831596]
    time_median_s: 0.293
  - design: 641
    locks: [9, 13, 16]
    rank: 605
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 5
    reach_rate: 0.9166666666666666
    failed: 0
    targets_with_range: 5
    range_median: 2.5590129688202805
    range_quantiles: [1.2819639399911222, 2.5590129688202805, 3.2656033289914754]
    time_median_s: 0.307
  - design: 642
    locks: [9, 14, 15]
    rank: 613
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.2620003725692928
    range_quantiles: [1.343752780175057, 2.2620003725692928, 3.3146311210304793]
    time_median_s: 0.323
  - design: 643
    locks: [9, 14, 16]
    rank: 628
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.083921273764659
    range_quantiles: [1.4089283480551131, 2.083921273764659, 2.4940837887880747]
    time_median_s: 0.302
  - design: 644
    locks: [9, 15, 16]
    rank: 627
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 2.093137413926114
    range_quantiles: [1.2038474547117877, 2.093137413926114, 2.4763871380816638]
    time_median_s: 0.254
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
    range_median: 1.4140584520614503
    range_quantiles: [1.3485025391117613, 1.4140584520614503, 1.9532339928126798]
    time_median_s: 0.375
  - design: 646
    locks: [10, 11, 13]
    rank: 664
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.583350291153797
    range_quantiles: [1.4303986946550669, 1.583350291153797, 1.7239591791345392]
    time_median_s: 0.342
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
    range_median: 1.6268777325896124
    range_quantiles: [1.363377680989879, 1.6268777325896124, 2.1640404510207936]
    time_median_s: 0.308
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
    range_median: 1.6844017090196048
    range_quantiles: [1.1651486162801215, 1.6844017090196048, 1.7331202929291145]
    time_median_s: 0.273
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
    range_median: 1.6003949350510085
    range_quantiles: [1.46007944793886, 1.6003949350510085, 1.654385587710465]
    time_median_s: 0.289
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
    range_median: 1.6498431500699953
    range_quantiles: [1.339311962143544, 1.6498431500699953, 1.779898917051205]
    time_median_s: 0.328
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
    range_median: 1.834466659047452
    range_quantiles: [1.3764560701491437, 1.834466659047452, 2.182182824793413]
    time_median_s: 0.306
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
    range_median: 1.7030384035392991
    range_quantiles: [1.5841480205124199, 1.7030384035392991, 1.8641224959402305]
    time_median_s: 0.341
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
    range_median: 1.7909050935829094
    range_quantiles: [1.656759974328134, 1.7909050935829094, 2.1328404550613853]
    time_median_s: 0.396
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
    range_median: 1.8179321548789653
    range_quantiles: [1.4525934778307235, 1.8179321548789653, 2.0622046175096775]
    time_median_s: 0.288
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
    range_median: 1.7151788435183586
    range_quantiles: [1.452622308509949, 1.7151788435183586, 2.206554459507192]
    time_median_s: 0.279
  - design: 656
    locks: [10, 13, 16]
    rank: 670
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.47722631293894
    range_quantiles: [1.2847964334771467, 1.47722631293894, 2.0830599339305085]
    time_median_s: 0.29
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
    range_median: 1.7122981513447937
    range_quantiles: [1.5790002697022247, 1.7122981513447937, 1.955407205782675]
    time_median_s: 0.269
  - design: 658
    locks: [10, 14, 16]
    rank: 616
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.2540022529869863
    range_quantiles: [1.1702835271636236, 2.2540022529869863, 2.5122728148682003]
    time_median_s: 0.298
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
    range_median: 1.8572602253645942
    range_quantiles: [1.5104017131325713, 1.8572602253645942, 1.8958306728853713]
    time_median_s: 0.287
  - design: 660
    locks: [11, 12, 13]
    rank: 672
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.4538568842299198
    range_quantiles: [1.3445650746496378, 1.4538568842299198, 2.236139328119586]
    time_median_s: 0.357
  - design: 661
    locks: [11, 12, 14]
    rank: 661
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.609388601235942
    range_quantiles: [1.3283266890585856, 1.609388601235942, 1.788838461352287]
    time_median_s: 0.337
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
    range_median: 1.3916435728484808
    range_quantiles: [1.2704013445523497, 1.3916435728484808, 1.4460182639444765]
    time_median_s: 0.353
  - design: 663
    locks: [11, 12, 16]
    rank: 673
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.43768463889692
    range_quantiles: [1.3140726239386813, 1.43768463889692, 1.495315639574734]
    time_median_s: 0.376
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
    range_median: 1.623120144818739
    range_quantiles: [1.4284316198256906, 1.623120144818739, 1.6839614810542078]
    time_median_s: 0.344
  - design: 665
    locks: [11, 13, 15]
    rank: 678
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.3685440408357605
    range_quantiles: [1.24809463542414, 1.3685440408357605, 1.9270626648955733]
    time_median_s: 0.391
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
    range_median: 1.6011184866927326
    range_quantiles: [1.2495398454057653, 1.6011184866927326, 1.751465115284109]
    time_median_s: 0.358
  - design: 667
    locks: [11, 14, 15]
    rank: 620
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.1963116214799325
    range_quantiles: [1.5087798090017726, 2.1963116214799325, 2.5172556484698365]
    time_median_s: 0.41
  - design: 668
    locks: [11, 14, 16]
    rank: 629
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.073414877216985
    range_quantiles: [1.331413462008147, 2.073414877216985, 2.5696730854887253]
    time_median_s: 0.363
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
    range_median: 1.8496220953771731
    range_quantiles: [1.3189584376275945, 1.8496220953771731, 2.8498001682837506]
    time_median_s: 0.37
  - design: 670
    locks: [12, 13, 14]
    rank: 679
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.3597181664836986
    range_quantiles: [1.152727420598191, 1.3597181664836986, 1.4056320043963502]
    time_median_s: 0.352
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
    range_median: 1.4056425252278957
    range_quantiles: [1.3024403994075398, 1.4056425252278957, 1.701034740975183]
    time_median_s: 0.4
  - design: 672
    locks: [12, 13, 16]
    rank: 671
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.473319862737442
    range_quantiles: [1.220100488138951, 1.473319862737442, 1.5676552816800815]
    time_median_s: 0.422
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
    range_median: 1.8426324342012717
    range_quantiles: [1.4669613574350742, 1.8426324342012717, 1.9548499108121382]
    time_median_s: 0.362
  - design: 674
    locks: [12, 14, 16]
    rank: 666
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 1.5650738703116136
    range_quantiles: [1.3196573330270591, 1.5650738703116136, 1.9536781667943732]
    time_median_s: 0.38
  - design: 675
    locks: [12, 15, 16]
    rank: 621
    plans: 12
    reached:
      min_cmi: 4
      max_cmi: 4
    reach_rate: 0.6666666666666666
    failed: 0
    targets_with_range: 4
    range_median: 2.1812370190227517
    range_quantiles: [1.5017653494719418, 2.1812370190227517, 2.2315542828905954]
    time_median_s: 0.427
  - design: 676
    locks: [13, 14, 15]
    rank: 680
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1.2795220410738344
    range_quantiles: [1.2289614627838799, 1.2795220410738344, 1.680377629556214]
    time_median_s: 0.404
  - design: 677
    locks: [13, 14, 16]
    rank: 669
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 3
    reach_rate: 0.5
    failed: 0
    targets_with_range: 3
    range_median: 1.4911065461505328
    range_quantiles: [1.2890416017876738, 1.4911065461505328, 1.5923056766728951]
    time_median_s: 0.391
  - design: 678
    locks: [13, 15, 16]
    rank: 674
    plans: 12
    reached:
      min_cmi: 3
      max_cmi: 4
    reach_rate: 0.5833333333333334
    failed: 0
    targets_with_range: 3
    range_median: 1.4199190706191906
    range_quantiles: [1.3164303755898499, 1.4199190706191906, 2.5387750514631153]
    time_median_s: 0.713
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
    range_median: 1.856266329970585
    range_quantiles: [1.3736488997898495, 1.856266329970585, 2.7464181978436026]
    time_median_s: 0.661
