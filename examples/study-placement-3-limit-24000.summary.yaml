---
tool: "lockplan study 0.1.0"
study: "placement-3"
file: "configs/studies/placement-3.yaml"
results: "build/study/placement-3-limit-24000.csv"
plans: 24000
designs_run: 120
targets: 100
measure: "cmi3"
range_unit: "ratio (1) of cmi3 (m^3/N^3): most compliant / stiffest plan"
quantiles: [0.1, 0.5, 0.9]
widest_range:
  - design: 71
    locks: [0, 6, 13]
    rank: 1
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 3753.361261562259
    range_quantiles: [575.6203861506991, 3753.361261562259, 7182.040839550691]
    time_median_s: 0.194
  - design: 61
    locks: [0, 5, 13]
    rank: 2
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 3749.2926969160962
    range_quantiles: [115.36498741477817, 3749.2926969160962, 7131.759326130074]
    time_median_s: 0.195
  - design: 72
    locks: [0, 6, 14]
    rank: 3
    plans: 200
    reached:
      min_cmi: 93
      max_cmi: 93
    reach_rate: 0.93
    failed: 0
    targets_with_range: 93
    range_median: 3495.3446516553854
    range_quantiles: [611.7567053301376, 3495.3446516553854, 6345.860872007376]
    time_median_s: 0.199
  - design: 81
    locks: [0, 7, 14]
    rank: 4
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 3490.9846085850863
    range_quantiles: [1074.5598440225906, 3490.9846085850863, 6471.395084604171]
    time_median_s: 0.192
  - design: 62
    locks: [0, 5, 14]
    rank: 5
    plans: 200
    reached:
      min_cmi: 95
      max_cmi: 95
    reach_rate: 0.95
    failed: 0
    targets_with_range: 95
    range_median: 3409.158540194409
    range_quantiles: [267.39391938247945, 3409.158540194409, 6058.099975591628]
    time_median_s: 0.196
  - design: 50
    locks: [0, 4, 13]
    rank: 6
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 3342.4221111544525
    range_quantiles: [26.83465725183003, 3342.4221111544525, 6781.274250881352]
    time_median_s: 0.21
  - design: 80
    locks: [0, 7, 13]
    rank: 7
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 3294.244344555438
    range_quantiles: [1225.0997241717207, 3294.244344555438, 6474.095831229451]
    time_median_s: 0.19
  - design: 89
    locks: [0, 8, 14]
    rank: 8
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 3190.0438758998553
    range_quantiles: [1539.9086096082387, 3190.0438758998553, 6422.154162644466]
    time_median_s: 0.194
  - design: 60
    locks: [0, 5, 12]
    rank: 9
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 3118.983964821946
    range_quantiles: [100.80728281664402, 3118.983964821946, 5908.542732453165]
    time_median_s: 0.178
  - design: 96
    locks: [0, 9, 14]
    rank: 10
    plans: 200
    reached:
      min_cmi: 84
      max_cmi: 84
    reach_rate: 0.84
    failed: 0
    targets_with_range: 84
    range_median: 3115.3052964254402
    range_quantiles: [1764.4352471217767, 3115.3052964254402, 5969.783517356772]
    time_median_s: 0.2
marked:
  - design: 91
    locks: [0, 8, 16]
    rank: 101
    plans: 200
    reached:
      min_cmi: 86
      max_cmi: 86
    reach_rate: 0.86
    failed: 0
    targets_with_range: 86
    range_median: 98.18724295779094
    range_quantiles: [53.99838669294781, 98.18724295779094, 157.63787722067838]
    time_median_s: 0.09
  - design: 49
    locks: [0, 4, 12]
    rank: 14
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 2710.7974842046065
    range_quantiles: [111.31280814360349, 2710.7974842046065, 5357.572447245037]
    time_median_s: 0.187
designs:
  - design: 0
    locks: [0, 1, 2]
    rank: 120
    plans: 200
    reached:
      min_cmi: 79
      max_cmi: 79
    reach_rate: 0.79
    failed: 0
    targets_with_range: 79
    range_median: 7.752106930192872
    range_quantiles: [1.9172623222498986, 7.752106930192872, 9.204809388958372]
    time_median_s: 0.237
  - design: 1
    locks: [0, 1, 3]
    rank: 118
    plans: 200
    reached:
      min_cmi: 96
      max_cmi: 96
    reach_rate: 0.96
    failed: 0
    targets_with_range: 96
    range_median: 18.0002655858941
    range_quantiles: [3.869786699163236, 18.0002655858941, 23.51702176450292]
    time_median_s: 0.222
  - design: 2
    locks: [0, 1, 4]
    rank: 113
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 37.36935339277315
    range_quantiles: [6.488907845313758, 37.36935339277315, 54.79575872866996]
    time_median_s: 0.368
  - design: 3
    locks: [0, 1, 5]
    rank: 107
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 62.95611134491844
    range_quantiles: [7.929401936799032, 62.95611134491844, 90.10475550469046]
    time_median_s: 0.337
  - design: 4
    locks: [0, 1, 6]
    rank: 102
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 99
    reach_rate: 0.985
    failed: 0
    targets_with_range: 98
    range_median: 87.82435197915102
    range_quantiles: [2.298391882692163, 87.82435197915102, 127.21647801670707]
    time_median_s: 0.211
  - design: 5
    locks: [0, 1, 7]
    rank: 99
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 116.01493172851175
    range_quantiles: [2.1770550529461676, 116.01493172851175, 169.48331850487835]
    time_median_s: 0.675
  - design: 6
    locks: [0, 1, 8]
    rank: 95
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 147.49882646239135
    range_quantiles: [2.083613865176185, 147.49882646239135, 226.72692442732398]
    time_median_s: 0.887
  - design: 7
    locks: [0, 1, 9]
    rank: 88
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 201.83567060137722
    range_quantiles: [1.96535015696404, 201.83567060137722, 328.0451013462322]
    time_median_s: 0.611
  - design: 8
    locks: [0, 1, 10]
    rank: 83
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 99
    reach_rate: 0.985
    failed: 0
    targets_with_range: 98
    range_median: 270.47811667706094
    range_quantiles: [1.4612401402126989, 270.47811667706094, 496.4136615521499]
    time_median_s: 0.17
  - design: 9
    locks: [0, 1, 11]
    rank: 75
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 367.7290200427178
    range_quantiles: [1.4176594639260152, 367.7290200427178, 685.7215775104511]
    time_median_s: 0.177
  - design: 10
    locks: [0, 1, 12]
    rank: 66
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 482.9845752258232
    range_quantiles: [1.4252999166334226, 482.9845752258232, 974.9295473278027]
    time_median_s: 0.201
  - design: 11
    locks: [0, 1, 13]
    rank: 60
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 95
    reach_rate: 0.945
    failed: 0
    targets_with_range: 94
    range_median: 553.6379491091941
    range_quantiles: [1.3811199137566974, 553.6379491091941, 1097.1311985114287]
    time_median_s: 0.213
  - design: 12
    locks: [0, 1, 14]
    rank: 63
    plans: 200
    reached:
      min_cmi: 84
      max_cmi: 84
    reach_rate: 0.84
    failed: 0
    targets_with_range: 84
    range_median: 518.5563315593952
    range_quantiles: [1.3594262868698166, 518.5563315593952, 898.2696697033975]
    time_median_s: 0.23
  - design: 13
    locks: [0, 1, 15]
    rank: 76
    plans: 200
    reached:
      min_cmi: 76
      max_cmi: 76
    reach_rate: 0.76
    failed: 0
    targets_with_range: 76
    range_median: 362.8202459868606
    range_quantiles: [107.61613148902487, 362.8202459868606, 596.1810458940921]
    time_median_s: 0.19
  - design: 14
    locks: [0, 1, 16]
    rank: 112
    plans: 200
    reached:
      min_cmi: 73
      max_cmi: 73
    reach_rate: 0.73
    failed: 0
    targets_with_range: 73
    range_median: 41.00699132165749
    range_quantiles: [17.83999497724126, 41.00699132165749, 56.972164187954526]
    time_median_s: 0.104
  - design: 15
    locks: [0, 2, 3]
    rank: 119
    plans: 200
    reached:
      min_cmi: 93
      max_cmi: 93
    reach_rate: 0.93
    failed: 0
    targets_with_range: 93
    range_median: 17.648173315173107
    range_quantiles: [1.32584657055671, 17.648173315173107, 24.787105503954635]
    time_median_s: 0.205
  - design: 16
    locks: [0, 2, 4]
    rank: 110
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 42.607194044185235
    range_quantiles: [4.729454478407984, 42.607194044185235, 59.66038756212042]
    time_median_s: 0.211
  - design: 17
    locks: [0, 2, 5]
    rank: 103
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 83.84556010738669
    range_quantiles: [2.3686015715588287, 83.84556010738669, 127.66319129649844]
    time_median_s: 0.209
  - design: 18
    locks: [0, 2, 6]
    rank: 96
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 136.63468545768634
    range_quantiles: [2.4582611053220376, 136.63468545768634, 212.26213796437742]
    time_median_s: 0.198
  - design: 19
    locks: [0, 2, 7]
    rank: 89
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 196.91562530710047
    range_quantiles: [3.3043310770729795, 196.91562530710047, 304.8233416338842]
    time_median_s: 0.185
  - design: 20
    locks: [0, 2, 8]
    rank: 82
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 271.13188405993645
    range_quantiles: [3.2019750282045765, 271.13188405993645, 412.1198320866794]
    time_median_s: 0.166
  - design: 21
    locks: [0, 2, 9]
    rank: 77
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 357.98222369898093
    range_quantiles: [3.633070039344948, 357.98222369898093, 601.3073924448541]
    time_median_s: 0.158
  - design: 22
    locks: [0, 2, 10]
    rank: 64
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 516.4207091364451
    range_quantiles: [1.529831354205831, 516.4207091364451, 960.6090364481739]
    time_median_s: 0.156
  - design: 23
    locks: [0, 2, 11]
    rank: 54
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 723.3681658840267
    range_quantiles: [1.5068215279417265, 723.3681658840267, 1476.4294184910502]
    time_median_s: 0.174
  - design: 24
    locks: [0, 2, 12]
    rank: 46
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 1006.3699176760939
    range_quantiles: [1.6705843870009294, 1006.3699176760939, 2012.518916075076]
    time_median_s: 0.197
  - design: 25
    locks: [0, 2, 13]
    rank: 41
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 1181.0525700761189
    range_quantiles: [1.424040950019509, 1181.0525700761189, 2614.4455925986754]
    time_median_s: 0.218
  - design: 26
    locks: [0, 2, 14]
    rank: 42
    plans: 200
    reached:
      min_cmi: 87
      max_cmi: 87
    reach_rate: 0.87
    failed: 0
    targets_with_range: 87
    range_median: 1176.5865302861137
    range_quantiles: [5.4563869228875355, 1176.5865302861137, 2122.932267268618]
    time_median_s: 0.231
  - design: 27
    locks: [0, 2, 15]
    rank: 51
    plans: 200
    reached:
      min_cmi: 78
      max_cmi: 78
    reach_rate: 0.78
    failed: 0
    targets_with_range: 78
    range_median: 795.2465350074984
    range_quantiles: [128.43430461680398, 795.2465350074984, 1330.464268283933]
    time_median_s: 0.189
  - design: 28
    locks: [0, 2, 16]
    rank: 115
    plans: 200
    reached:
      min_cmi: 76
      max_cmi: 76
    reach_rate: 0.76
    failed: 0
    targets_with_range: 76
    range_median: 28.81659386117963
    range_quantiles: [4.640139172795921, 28.81659386117963, 39.768812321574934]
    time_median_s: 0.103
  - design: 29
    locks: [0, 3, 4]
    rank: 114
    plans: 200
    reached:
      min_cmi: 96
      max_cmi: 96
    reach_rate: 0.96
    failed: 0
    targets_with_range: 96
    range_median: 36.59021904268233
    range_quantiles: [1.5816530134237377, 36.59021904268233, 52.105142802258825]
    time_median_s: 0.217
  - design: 30
    locks: [0, 3, 5]
    rank: 104
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 78.82744219696306
    range_quantiles: [2.497862531382233, 78.82744219696306, 113.01730836386044]
    time_median_s: 0.211
  - design: 31
    locks: [0, 3, 6]
    rank: 92
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 160.86014192957143
    range_quantiles: [3.2555169840198195, 160.86014192957143, 227.64423737702185]
    time_median_s: 0.206
  - design: 32
    locks: [0, 3, 7]
    rank: 84
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 259.9535679444876
    range_quantiles: [4.188042054109451, 259.9535679444876, 392.6195649932632]
    time_median_s: 0.188
  - design: 33
    locks: [0, 3, 8]
    rank: 72
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 395.1121585697055
    range_quantiles: [4.836794853060953, 395.1121585697055, 597.7634544802497]
    time_median_s: 0.171
  - design: 34
    locks: [0, 3, 9]
    rank: 59
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 604.0024536797681
    range_quantiles: [5.422547283791177, 604.0024536797681, 942.9683662650475]
    time_median_s: 0.161
  - design: 35
    locks: [0, 3, 10]
    rank: 48
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 891.0298527595149
    range_quantiles: [8.275302362530946, 891.0298527595149, 1640.56362425025]
    time_median_s: 0.165
  - design: 36
    locks: [0, 3, 11]
    rank: 38
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 1334.9872329167633
    range_quantiles: [2.304788955090816, 1334.9872329167633, 2638.7566060176036]
    time_median_s: 0.173
  - design: 37
    locks: [0, 3, 12]
    rank: 32
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 1833.0455597698224
    range_quantiles: [9.63054265440876, 1833.0455597698224, 3670.4365500842173]
    time_median_s: 0.178
  - design: 38
    locks: [0, 3, 13]
    rank: 22
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 2353.3225735652904
    range_quantiles: [1.8143878780154294, 2353.3225735652904, 4905.201926855035]
    time_median_s: 0.206
  - design: 39
    locks: [0, 3, 14]
    rank: 27
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 2169.548425584463
    range_quantiles: [1.5346659307740265, 2169.548425584463, 4009.8322924086433]
    time_median_s: 0.229
  - design: 40
    locks: [0, 3, 15]
    rank: 37
    plans: 200
    reached:
      min_cmi: 84
      max_cmi: 84
    reach_rate: 0.84
    failed: 0
    targets_with_range: 84
    range_median: 1468.0413326173575
    range_quantiles: [64.55125421170766, 1468.0413326173575, 2561.0625556630966]
    time_median_s: 0.199
  - design: 41
    locks: [0, 3, 16]
    rank: 117
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 20.113782822194963
    range_quantiles: [1.3128700250949226, 20.113782822194963, 25.801294501927234]
    time_median_s: 0.096
  - design: 42
    locks: [0, 4, 5]
    rank: 109
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 56.074813772874386
    range_quantiles: [2.3411299580031004, 56.074813772874386, 77.3020633516727]
    time_median_s: 0.202
  - design: 43
    locks: [0, 4, 6]
    rank: 98
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 117.53075955614145
    range_quantiles: [2.730764118815072, 117.53075955614145, 159.88478365401147]
    time_median_s: 0.203
  - design: 44
    locks: [0, 4, 7]
    rank: 87
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 218.02152090000095
    range_quantiles: [4.070123003217662, 218.02152090000095, 303.8615167292701]
    time_median_s: 0.182
  - design: 45
    locks: [0, 4, 8]
    rank: 71
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 403.6934794088098
    range_quantiles: [6.092957546086122, 403.6934794088098, 554.938001573664]
    time_median_s: 0.166
  - design: 46
    locks: [0, 4, 9]
    rank: 56
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 663.9167272511537
    range_quantiles: [7.861907379044866, 663.9167272511537, 1047.5361170668764]
    time_median_s: 0.161
  - design: 47
    locks: [0, 4, 10]
    rank: 43
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 1146.2342841850732
    range_quantiles: [10.905732273880405, 1146.2342841850732, 2032.578200338066]
    time_median_s: 0.16
  - design: 48
    locks: [0, 4, 11]
    rank: 30
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 1879.476945880338
    range_quantiles: [74.61937302968455, 1879.476945880338, 3372.349433239333]
    time_median_s: 0.172
  - design: 49
    locks: [0, 4, 12]
    rank: 14
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 2710.7974842046065
    range_quantiles: [111.31280814360349, 2710.7974842046065, 5357.572447245037]
    time_median_s: 0.187
  - design: 50
    locks: [0, 4, 13]
    rank: 6
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 3342.4221111544525
    range_quantiles: [26.83465725183003, 3342.4221111544525, 6781.274250881352]
    time_median_s: 0.21
  - design: 51
    locks: [0, 4, 14]
    rank: 11
    plans: 200
    reached:
      min_cmi: 96
      max_cmi: 96
    reach_rate: 0.96
    failed: 0
    targets_with_range: 96
    range_median: 2973.23630056804
    range_quantiles: [134.30730591446726, 2973.23630056804, 5432.624679960172]
    time_median_s: 0.216
  - design: 52
    locks: [0, 4, 15]
    rank: 29
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 2035.2868627027515
    range_quantiles: [126.31089193623457, 2035.2868627027515, 3441.0319036261803]
    time_median_s: 0.197
  - design: 53
    locks: [0, 4, 16]
    rank: 116
    plans: 200
    reached:
      min_cmi: 89
      max_cmi: 88
    reach_rate: 0.885
    failed: 0
    targets_with_range: 88
    range_median: 28.729650964441518
    range_quantiles: [2.0744937830325854, 28.729650964441518, 38.3793588012205]
    time_median_s: 0.098
  - design: 54
    locks: [0, 5, 6]
    rank: 105
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 99
    reach_rate: 0.99
    failed: 0
    targets_with_range: 99
    range_median: 76.25610959749024
    range_quantiles: [1.7593494893699975, 76.25610959749024, 102.76840315991022]
    time_median_s: 0.193
  - design: 55
    locks: [0, 5, 7]
    rank: 94
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 149.06706510238016
    range_quantiles: [3.019088677000354, 149.06706510238016, 198.8587181071337]
    time_median_s: 0.18
  - design: 56
    locks: [0, 5, 8]
    rank: 81
    plans: 200
    reached:
      min_cmi: 100
      max_cmi: 100
    reach_rate: 1.0
    failed: 0
    targets_with_range: 100
    range_median: 283.5294862083001
    range_quantiles: [7.230287817991459, 283.5294862083001, 400.1311448006085]
    time_median_s: 0.168
  - design: 57
    locks: [0, 5, 9]
    rank: 61
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 536.7260766415454
    range_quantiles: [15.956651283129641, 536.7260766415454, 812.9437526642913]
    time_median_s: 0.155
  - design: 58
    locks: [0, 5, 10]
    rank: 45
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 1024.7088232392234
    range_quantiles: [29.777240290250138, 1024.7088232392234, 1698.9315766672764]
    time_median_s: 0.162
  - design: 59
    locks: [0, 5, 11]
    rank: 31
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 97
    reach_rate: 0.975
    failed: 0
    targets_with_range: 97
    range_median: 1871.0210822610195
    range_quantiles: [60.648724169118346, 1871.0210822610195, 3206.527990873539]
    time_median_s: 0.163
  - design: 60
    locks: [0, 5, 12]
    rank: 9
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 3118.983964821946
    range_quantiles: [100.80728281664402, 3118.983964821946, 5908.542732453165]
    time_median_s: 0.178
  - design: 61
    locks: [0, 5, 13]
    rank: 2
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 97
    reach_rate: 0.97
    failed: 0
    targets_with_range: 97
    range_median: 3749.2926969160962
    range_quantiles: [115.36498741477817, 3749.2926969160962, 7131.759326130074]
    time_median_s: 0.195
  - design: 62
    locks: [0, 5, 14]
    rank: 5
    plans: 200
    reached:
      min_cmi: 95
      max_cmi: 95
    reach_rate: 0.95
    failed: 0
    targets_with_range: 95
    range_median: 3409.158540194409
    range_quantiles: [267.39391938247945, 3409.158540194409, 6058.099975591628]
    time_median_s: 0.196
  - design: 63
    locks: [0, 5, 15]
    rank: 23
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 2252.529111761996
    range_quantiles: [277.3857407075673, 2252.529111761996, 4005.536721577869]
    time_median_s: 0.185
  - design: 64
    locks: [0, 5, 16]
    rank: 111
    plans: 200
    reached:
      min_cmi: 89
      max_cmi: 89
    reach_rate: 0.89
    failed: 0
    targets_with_range: 89
    range_median: 42.47836795073833
    range_quantiles: [5.476910728367532, 42.47836795073833, 61.23372902919382]
    time_median_s: 0.093
  - design: 65
    locks: [0, 6, 7]
    rank: 100
    plans: 200
    reached:
      min_cmi: 98
      max_cmi: 98
    reach_rate: 0.98
    failed: 0
    targets_with_range: 98
    range_median: 99.1974791460139
    range_quantiles: [1.8654974647186777, 99.1974791460139, 134.2628200248371]
    time_median_s: 0.172
  - design: 66
    locks: [0, 6, 8]
    rank: 90
    plans: 200
    reached:
      min_cmi: 99
      max_cmi: 98
    reach_rate: 0.985
    failed: 0
    targets_with_range: 98
    range_median: 180.60204763560253
    range_quantiles: [4.049460834315735, 180.60204763560253, 262.0418290247474]
    time_median_s: 0.171
  - design: 67
    locks: [0, 6, 9]
    rank: 74
    plans: 200
    reached:
      min_cmi: 97
      max_cmi: 95
    reach_rate: 0.96
    failed: 0
    targets_with_range: 95
    range_median: 367.86346845091964
    range_quantiles: [8.36107405887204, 367.86346845091964, 562.1277405644653]
    time_median_s: 0.161
  - design: 68
    locks: [0, 6, 10]
    rank: 53
    plans: 200
    reached:
      min_cmi: 96
      max_cmi: 97
    reach_rate: 0.965
    failed: 0
    targets_with_range: 96
    range_median: 742.8751287008315
    range_quantiles: [18.036037960114086, 742.8751287008315, 1182.3791723854197]
    time_median_s: 0.159
  - design: 69
    locks: [0, 6, 11]
    rank: 36
    plans: 200
    reached:
      min_cmi: 96
      max_cmi: 95
    reach_rate: 0.955
    failed: 0
    targets_with_range: 95
    range_median: 1468.7288496099604
    range_quantiles: [38.313048805023826, 1468.7288496099604, 2522.0328334086857]
    time_median_s: 0.168
  - design: 70
    locks: [0, 6, 12]
    rank: 13
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 2758.4529368217754
    range_quantiles: [76.60727448621613, 2758.4529368217754, 5170.375244757029]
    time_median_s: 0.179
  - design: 71
    locks: [0, 6, 13]
    rank: 1
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 3753.361261562259
    range_quantiles: [575.6203861506991, 3753.361261562259, 7182.040839550691]
    time_median_s: 0.194
  - design: 72
    locks: [0, 6, 14]
    rank: 3
    plans: 200
    reached:
      min_cmi: 93
      max_cmi: 93
    reach_rate: 0.93
    failed: 0
    targets_with_range: 93
    range_median: 3495.3446516553854
    range_quantiles: [611.7567053301376, 3495.3446516553854, 6345.860872007376]
    time_median_s: 0.199
  - design: 73
    locks: [0, 6, 15]
    rank: 19
    plans: 200
    reached:
      min_cmi: 91
      max_cmi: 91
    reach_rate: 0.91
    failed: 0
    targets_with_range: 91
    range_median: 2406.110715531574
    range_quantiles: [470.7239131629656, 2406.110715531574, 4380.477598937953]
    time_median_s: 0.172
  - design: 74
    locks: [0, 6, 16]
    rank: 108
    plans: 200
    reached:
      min_cmi: 88
      max_cmi: 88
    reach_rate: 0.88
    failed: 0
    targets_with_range: 88
    range_median: 57.043404280061885
    range_quantiles: [13.241170726383459, 57.043404280061885, 85.11788703504799]
    time_median_s: 0.095
  - design: 75
    locks: [0, 7, 8]
    rank: 97
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 130.7510004801022
    range_quantiles: [2.159845650323894, 130.7510004801022, 183.57711888277177]
    time_median_s: 0.167
  - design: 76
    locks: [0, 7, 9]
    rank: 86
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 95
    reach_rate: 0.945
    failed: 0
    targets_with_range: 94
    range_median: 248.83100342664886
    range_quantiles: [4.434955786556489, 248.83100342664886, 392.01704777469735]
    time_median_s: 0.162
  - design: 77
    locks: [0, 7, 10]
    rank: 62
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 521.6507542667412
    range_quantiles: [9.646852581818019, 521.6507542667412, 833.2737944405305]
    time_median_s: 0.158
  - design: 78
    locks: [0, 7, 11]
    rank: 44
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 1072.5122552557436
    range_quantiles: [24.258938697814138, 1072.5122552557436, 1809.609463324993]
    time_median_s: 0.162
  - design: 79
    locks: [0, 7, 12]
    rank: 28
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 2134.18216355985
    range_quantiles: [592.365007685203, 2134.18216355985, 4061.5606141131952]
    time_median_s: 0.176
  - design: 80
    locks: [0, 7, 13]
    rank: 7
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 3294.244344555438
    range_quantiles: [1225.0997241717207, 3294.244344555438, 6474.095831229451]
    time_median_s: 0.19
  - design: 81
    locks: [0, 7, 14]
    rank: 4
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 3490.9846085850863
    range_quantiles: [1074.5598440225906, 3490.9846085850863, 6471.395084604171]
    time_median_s: 0.192
  - design: 82
    locks: [0, 7, 15]
    rank: 21
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 2388.5911096421155
    range_quantiles: [826.9702836793324, 2388.5911096421155, 4489.026404967785]
    time_median_s: 0.179
  - design: 83
    locks: [0, 7, 16]
    rank: 106
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 74.02521827527445
    range_quantiles: [26.549807863363917, 74.02521827527445, 112.10154227766157]
    time_median_s: 0.091
  - design: 84
    locks: [0, 8, 9]
    rank: 91
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 178.43826731111292
    range_quantiles: [2.1562822830276693, 178.43826731111292, 270.70758179448035]
    time_median_s: 0.162
  - design: 85
    locks: [0, 8, 10]
    rank: 73
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 94
    reach_rate: 0.94
    failed: 0
    targets_with_range: 94
    range_median: 372.8832765773479
    range_quantiles: [5.015004912599249, 372.8832765773479, 589.119146331675]
    time_median_s: 0.164
  - design: 86
    locks: [0, 8, 11]
    rank: 52
    plans: 200
    reached:
      min_cmi: 94
      max_cmi: 93
    reach_rate: 0.935
    failed: 0
    targets_with_range: 93
    range_median: 782.0304513063667
    range_quantiles: [329.6891861334505, 782.0304513063667, 1270.3287916349207]
    time_median_s: 0.173
  - design: 87
    locks: [0, 8, 12]
    rank: 33
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 1568.9423512721496
    range_quantiles: [760.9652238851003, 1568.9423512721496, 3048.9561640309385]
    time_median_s: 0.184
  - design: 88
    locks: [0, 8, 13]
    rank: 15
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 2686.7990298894856
    range_quantiles: [1348.455822539372, 2686.7990298894856, 6051.851760523265]
    time_median_s: 0.199
  - design: 89
    locks: [0, 8, 14]
    rank: 8
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 90
    reach_rate: 0.9
    failed: 0
    targets_with_range: 90
    range_median: 3190.0438758998553
    range_quantiles: [1539.9086096082387, 3190.0438758998553, 6422.154162644466]
    time_median_s: 0.194
  - design: 90
    locks: [0, 8, 15]
    rank: 18
    plans: 200
    reached:
      min_cmi: 87
      max_cmi: 87
    reach_rate: 0.87
    failed: 0
    targets_with_range: 87
    range_median: 2493.3043872654775
    range_quantiles: [1221.1254594456436, 2493.3043872654775, 4796.034934511209]
    time_median_s: 0.169
  - design: 91
    locks: [0, 8, 16]
    rank: 101
    plans: 200
    reached:
      min_cmi: 86
      max_cmi: 86
    reach_rate: 0.86
    failed: 0
    targets_with_range: 86
    range_median: 98.18724295779094
    range_quantiles: [53.99838669294781, 98.18724295779094, 157.63787722067838]
    time_median_s: 0.09
  - design: 92
    locks: [0, 9, 10]
    rank: 79
    plans: 200
    reached:
      min_cmi: 89
      max_cmi: 89
    reach_rate: 0.89
    failed: 0
    targets_with_range: 89
    range_median: 285.24948300741727
    range_quantiles: [2.446910431757014, 285.24948300741727, 423.0378495544679]
    time_median_s: 0.158
  - design: 93
    locks: [0, 9, 11]
    rank: 58
    plans: 200
    reached:
      min_cmi: 90
      max_cmi: 92
    reach_rate: 0.91
    failed: 0
    targets_with_range: 90
    range_median: 613.220405099499
    range_quantiles: [329.7366168679474, 613.220405099499, 865.1514773673038]
    time_median_s: 0.164
  - design: 94
    locks: [0, 9, 12]
    rank: 39
    plans: 200
    reached:
      min_cmi: 92
      max_cmi: 92
    reach_rate: 0.92
    failed: 0
    targets_with_range: 92
    range_median: 1254.449365338291
    range_quantiles: [724.2990490550903, 1254.449365338291, 2140.291757980564]
    time_median_s: 0.185
  - design: 95
    locks: [0, 9, 13]
    rank: 16
    plans: 200
    reached:
      min_cmi: 89
      max_cmi: 89
    reach_rate: 0.89
    failed: 0
    targets_with_range: 89
    range_median: 2572.6305129898333
    range_quantiles: [1506.6991767341258, 2572.6305129898333, 5604.926510263482]
    time_median_s: 0.21
  - design: 96
    locks: [0, 9, 14]
    rank: 10
    plans: 200
    reached:
      min_cmi: 84
      max_cmi: 84
    reach_rate: 0.84
    failed: 0
    targets_with_range: 84
    range_median: 3115.3052964254402
    range_quantiles: [1764.4352471217767, 3115.3052964254402, 5969.783517356772]
    time_median_s: 0.2
  - design: 97
    locks: [0, 9, 15]
    rank: 17
    plans: 200
    reached:
      min_cmi: 82
      max_cmi: 82
    reach_rate: 0.82
    failed: 0
    targets_with_range: 82
    range_median: 2543.131476190777
    range_quantiles: [1611.8701987336126, 2543.131476190777, 4857.615700861967]
    time_median_s: 0.173
  - design: 98
    locks: [0, 9, 16]
    rank: 93
    plans: 200
    reached:
      min_cmi: 82
      max_cmi: 82
    reach_rate: 0.82
    failed: 0
    targets_with_range: 82
    range_median: 149.20092295483022
    range_quantiles: [101.47622819265193, 149.20092295483022, 227.76307852640898]
    time_median_s: 0.085
  - design: 99
    locks: [0, 10, 11]
    rank: 69
    plans: 200
    reached:
      min_cmi: 84
      max_cmi: 84
    reach_rate: 0.84
    failed: 0
    targets_with_range: 84
    range_median: 425.27076179468537
    range_quantiles: [2.5355123030968687, 425.27076179468537, 622.7110970613315]
    time_median_s: 0.165
  - design: 100
    locks: [0, 10, 12]
    rank: 47
    plans: 200
    reached:
      min_cmi: 85
      max_cmi: 85
    reach_rate: 0.85
    failed: 0
    targets_with_range: 85
    range_median: 940.6974406444084
    range_quantiles: [555.6279085441855, 940.6974406444084, 1404.7544856720665]
    time_median_s: 0.184
  - design: 101
    locks: [0, 10, 13]
    rank: 25
    plans: 200
    reached:
      min_cmi: 83
      max_cmi: 83
    reach_rate: 0.83
    failed: 0
    targets_with_range: 83
    range_median: 2231.7619845239
    range_quantiles: [1144.6615078737032, 2231.7619845239, 4413.828299980087]
    time_median_s: 0.212
  - design: 102
    locks: [0, 10, 14]
    rank: 12
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 82
    reach_rate: 0.815
    failed: 0
    targets_with_range: 81
    range_median: 2814.595871135455
    range_quantiles: [1866.920818955767, 2814.595871135455, 5333.4909885596335]
    time_median_s: 0.21
  - design: 103
    locks: [0, 10, 15]
    rank: 20
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 2404.76185778379
    range_quantiles: [1646.5694384328356, 2404.76185778379, 4529.284641734]
    time_median_s: 0.178
  - design: 104
    locks: [0, 10, 16]
    rank: 85
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 251.77974551140557
    range_quantiles: [146.5575343718149, 251.77974551140557, 358.1548372431152]
    time_median_s: 0.087
  - design: 105
    locks: [0, 11, 12]
    rank: 57
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 650.9469728200756
    range_quantiles: [298.93393210085844, 650.9469728200756, 936.4967530194012]
    time_median_s: 0.188
  - design: 106
    locks: [0, 11, 13]
    rank: 34
    plans: 200
    reached:
      min_cmi: 82
      max_cmi: 82
    reach_rate: 0.82
    failed: 0
    targets_with_range: 82
    range_median: 1513.300543149203
    range_quantiles: [745.7348725411687, 1513.300543149203, 2512.2396797883184]
    time_median_s: 0.216
  - design: 107
    locks: [0, 11, 14]
    rank: 24
    plans: 200
    reached:
      min_cmi: 80
      max_cmi: 80
    reach_rate: 0.8
    failed: 0
    targets_with_range: 80
    range_median: 2250.8615553684012
    range_quantiles: [1342.3548366856373, 2250.8615553684012, 3780.460925789475]
    time_median_s: 0.22
  - design: 108
    locks: [0, 11, 15]
    rank: 26
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 80
    reach_rate: 0.805
    failed: 0
    targets_with_range: 80
    range_median: 2170.307891322291
    range_quantiles: [1309.050095025005, 2170.307891322291, 3472.889512751349]
    time_median_s: 0.196
  - design: 109
    locks: [0, 11, 16]
    rank: 78
    plans: 200
    reached:
      min_cmi: 79
      max_cmi: 79
    reach_rate: 0.79
    failed: 0
    targets_with_range: 79
    range_median: 342.2496218880246
    range_quantiles: [194.4330603251545, 342.2496218880246, 485.3707755998308]
    time_median_s: 0.1
  - design: 110
    locks: [0, 12, 13]
    rank: 50
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 80
    reach_rate: 0.805
    failed: 0
    targets_with_range: 80
    range_median: 821.4791687847271
    range_quantiles: [4.076564949912488, 821.4791687847271, 1205.5669735795843]
    time_median_s: 0.228
  - design: 111
    locks: [0, 12, 14]
    rank: 40
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 1231.7263330580133
    range_quantiles: [718.4608259405512, 1231.7263330580133, 2096.920240801198]
    time_median_s: 0.221
  - design: 112
    locks: [0, 12, 15]
    rank: 35
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 1475.4196413545342
    range_quantiles: [880.1095337448419, 1475.4196413545342, 2403.0370137282557]
    time_median_s: 0.205
  - design: 113
    locks: [0, 12, 16]
    rank: 65
    plans: 200
    reached:
      min_cmi: 77
      max_cmi: 77
    reach_rate: 0.77
    failed: 0
    targets_with_range: 77
    range_median: 486.9462188775333
    range_quantiles: [247.41723931754095, 486.9462188775333, 615.6954322316325]
    time_median_s: 0.107
  - design: 114
    locks: [0, 13, 14]
    rank: 55
    plans: 200
    reached:
      min_cmi: 78
      max_cmi: 78
    reach_rate: 0.78
    failed: 0
    targets_with_range: 78
    range_median: 667.8810648382951
    range_quantiles: [2.210902242316819, 667.8810648382951, 1081.3115213271242]
    time_median_s: 0.23
  - design: 115
    locks: [0, 13, 15]
    rank: 49
    plans: 200
    reached:
      min_cmi: 81
      max_cmi: 81
    reach_rate: 0.81
    failed: 0
    targets_with_range: 81
    range_median: 837.2948094824327
    range_quantiles: [356.56782821935036, 837.2948094824327, 1282.0745809164684]
    time_median_s: 0.213
  - design: 116
    locks: [0, 13, 16]
    rank: 67
    plans: 200
    reached:
      min_cmi: 73
      max_cmi: 74
    reach_rate: 0.735
    failed: 0
    targets_with_range: 73
    range_median: 480.271551576427
    range_quantiles: [245.28663320077732, 480.271551576427, 690.9590081065215]
    time_median_s: 0.121
  - design: 117
    locks: [0, 14, 15]
    rank: 68
    plans: 200
    reached:
      min_cmi: 74
      max_cmi: 74
    reach_rate: 0.74
    failed: 0
    targets_with_range: 74
    range_median: 448.07674659903205
    range_quantiles: [1.4160057751900694, 448.07674659903205, 787.930456193237]
    time_median_s: 0.222
  - design: 118
    locks: [0, 14, 16]
    rank: 70
    plans: 200
    reached:
      min_cmi: 68
      max_cmi: 69
    reach_rate: 0.685
    failed: 0
    targets_with_range: 67
    range_median: 418.3076164935267
    range_quantiles: [182.5648554101319, 418.3076164935267, 599.4968166481667]
    time_median_s: 0.123
  - design: 119
    locks: [0, 15, 16]
    rank: 80
    plans: 200
    reached:
      min_cmi: 64
      max_cmi: 63
    reach_rate: 0.635
    failed: 0
    targets_with_range: 62
    range_median: 285.05206099957724
    range_quantiles: [142.6305059694863, 285.05206099957724, 449.3897478128443]
    time_median_s: 0.128
