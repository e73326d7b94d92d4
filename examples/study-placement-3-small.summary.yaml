---
tool: "lockplan study 0.1.0"
study: "placement-3-small"
file: "configs/studies/placement-3-small.yaml"
results: "examples/study-placement-3-small.csv"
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
    range_median: 6405.39121881956
    range_quantiles: [1819.6138629570132, 6405.39121881956, 8604.078742547006]
    time_median_s: 0.745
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
    range_median: 6276.1991590556145
    range_quantiles: [798.7378007377722, 6276.1991590556145, 8955.93450582965]
    time_median_s: 1.216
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
    range_median: 5384.7587845775215
    range_quantiles: [2250.257498805185, 5384.7587845775215, 7419.49450652963]
    time_median_s: 0.793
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
    range_median: 3235.1283032403926
    range_quantiles: [200.80110620660957, 3235.1283032403926, 5588.951468316101]
    time_median_s: 0.711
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
    range_median: 3137.4634176856944
    range_quantiles: [172.7475942285361, 3137.4634176856944, 6221.021870828638]
    time_median_s: 1.12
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
    range_median: 2992.499454139728
    range_quantiles: [953.5533511347729, 2992.499454139728, 5486.783623685678]
    time_median_s: 0.698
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
    range_median: 2879.9349734806515
    range_quantiles: [1116.4411732657572, 2879.9349734806515, 4763.245275446663]
    time_median_s: 1.375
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
    range_median: 2173.92149601786
    range_quantiles: [1168.2690549841134, 2173.92149601786, 2526.707702362754]
    time_median_s: 1.111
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
    range_median: 1423.8257303787625
    range_quantiles: [677.8518104978901, 1423.8257303787625, 3145.5908714229095]
    time_median_s: 0.777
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
    range_median: 1251.7259079361738
    range_quantiles: [257.64843673541196, 1251.7259079361738, 2307.1803916614454]
    time_median_s: 1.483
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
    range_median: 158.57415002032897
    range_quantiles: [61.99563937513415, 158.57415002032897, 249.53147728459817]
    time_median_s: 0.479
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
    range_median: 3137.4634176856944
    range_quantiles: [172.7475942285361, 3137.4634176856944, 6221.021870828638]
    time_median_s: 1.12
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
    range_median: 46.33685822964497
    range_quantiles: [35.23807469390184, 46.33685822964497, 68.80769313290497]
    time_median_s: 2.347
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
    range_median: 150.76726058675962
    range_quantiles: [23.3677173322594, 150.76726058675962, 236.34798413073415]
    time_median_s: 1.368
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
    range_median: 294.9947591071599
    range_quantiles: [50.63381423386339, 294.9947591071599, 413.2583109162038]
    time_median_s: 1.08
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
    range_median: 526.7233735914765
    range_quantiles: [6.316297702493916, 526.7233735914765, 1013.4949715516432]
    time_median_s: 1.205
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
    range_median: 1016.6245447375321
    range_quantiles: [190.28139063502516, 1016.6245447375321, 2120.033526202261]
    time_median_s: 1.595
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
    range_median: 1251.7259079361738
    range_quantiles: [257.64843673541196, 1251.7259079361738, 2307.1803916614454]
    time_median_s: 1.483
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
    range_median: 27.31368509354373
    range_quantiles: [5.121016074776169, 27.31368509354373, 39.18920927768647]
    time_median_s: 0.428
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
    range_median: 115.88204220920136
    range_quantiles: [5.288855115850767, 115.88204220920136, 161.34099695932642]
    time_median_s: 0.573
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
    range_median: 406.6759503486066
    range_quantiles: [18.413880513528348, 406.6759503486066, 594.4481947020441]
    time_median_s: 0.911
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
    range_median: 1175.777664815844
    range_quantiles: [73.52234805279149, 1175.777664815844, 2172.905621642073]
    time_median_s: 0.943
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
    range_median: 3137.4634176856944
    range_quantiles: [172.7475942285361, 3137.4634176856944, 6221.021870828638]
    time_median_s: 1.12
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
    range_median: 3235.1283032403926
    range_quantiles: [200.80110620660957, 3235.1283032403926, 5588.951468316101]
    time_median_s: 0.711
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
    range_median: 27.771208115816226
    range_quantiles: [2.795154718372548, 27.771208115816226, 41.526418821723425]
    time_median_s: 0.508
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
    range_median: 195.69912844422547
    range_quantiles: [4.5740302665150745, 195.69912844422547, 267.57581916668954]
    time_median_s: 0.549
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
    range_median: 776.383588439558
    range_quantiles: [20.26319935166411, 776.383588439558, 1306.011797489324]
    time_median_s: 0.506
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
    range_median: 2992.499454139728
    range_quantiles: [953.5533511347729, 2992.499454139728, 5486.783623685678]
    time_median_s: 0.698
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
    range_median: 6276.1991590556145
    range_quantiles: [798.7378007377722, 6276.1991590556145, 8955.93450582965]
    time_median_s: 1.216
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
    range_median: 86.86053292470525
    range_quantiles: [14.747230327720304, 86.86053292470525, 117.1448110276543]
    time_median_s: 0.764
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
    range_median: 583.2749291251405
    range_quantiles: [317.34042840818927, 583.2749291251405, 1013.2971790148802]
    time_median_s: 1.04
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
    range_median: 2879.9349734806515
    range_quantiles: [1116.4411732657572, 2879.9349734806515, 4763.245275446663]
    time_median_s: 1.375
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
    range_median: 6405.39121881956
    range_quantiles: [1819.6138629570132, 6405.39121881956, 8604.078742547006]
    time_median_s: 0.745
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
    range_median: 158.57415002032897
    range_quantiles: [61.99563937513415, 158.57415002032897, 249.53147728459817]
    time_median_s: 0.479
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
    range_median: 1423.8257303787625
    range_quantiles: [677.8518104978901, 1423.8257303787625, 3145.5908714229095]
    time_median_s: 0.777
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
    range_median: 5384.7587845775215
    range_quantiles: [2250.257498805185, 5384.7587845775215, 7419.49450652963]
    time_median_s: 0.793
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
    range_median: 350.9383356864788
    range_quantiles: [173.30329458234283, 350.9383356864788, 554.4185682893595]
    time_median_s: 0.337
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
    range_median: 2173.92149601786
    range_quantiles: [1168.2690549841134, 2173.92149601786, 2526.707702362754]
    time_median_s: 1.111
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
    range_median: 573.3931287302198
    range_quantiles: [325.12031936534925, 573.3931287302198, 992.9466129469413]
    time_median_s: 0.733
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
    range_median: 562.9436536168301
    range_quantiles: [335.16053033718146, 562.9436536168301, 696.541234168624]
    time_median_s: 0.566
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
    range_median: 5.933188680956874
    range_quantiles: [2.4601807408602, 5.933188680956874, 6.636425856982575]
    time_median_s: 1.527
  - design: 29
    locks: [2, 4, 8]
    rank: 61
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.172423197391607
    range_quantiles: [6.035158999899247, 9.172423197391607, 13.301160027784315]
    time_median_s: 1.094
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
    range_median: 20.06958947210705
    range_quantiles: [11.128370765943595, 20.06958947210705, 28.895175659160287]
    time_median_s: 0.704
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
    range_median: 52.725386771716686
    range_quantiles: [30.774033184945935, 52.725386771716686, 93.69262545506996]
    time_median_s: 1.384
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
    range_median: 107.45184757216538
    range_quantiles: [45.64131887444485, 107.45184757216538, 156.1821982069745]
    time_median_s: 0.744
  - design: 33
    locks: [2, 4, 16]
    rank: 40
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.691247279588715
    range_quantiles: [21.860808494861605, 49.691247279588715, 69.83779812785754]
    time_median_s: 1.603
  - design: 34
    locks: [2, 6, 8]
    rank: 59
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 10.791862242697794
    range_quantiles: [1.1022667738802048, 10.791862242697794, 13.652154397976256]
    time_median_s: 2.674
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
    range_median: 19.713835628343908
    range_quantiles: [1.3708565591439452, 19.713835628343908, 37.23328921996347]
    time_median_s: 1.803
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
    range_median: 72.00094439842367
    range_quantiles: [17.127552703827426, 72.00094439842367, 109.61815062138989]
    time_median_s: 1.818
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
    range_median: 148.12874290824996
    range_quantiles: [22.056176840037626, 148.12874290824996, 199.76873128417427]
    time_median_s: 1.543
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
    range_median: 78.43681587864981
    range_quantiles: [12.753359429953289, 78.43681587864981, 111.19108573690382]
    time_median_s: 1.816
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
    range_median: 23.932328648977578
    range_quantiles: [16.779242626162294, 23.932328648977578, 56.2246986066533]
    time_median_s: 0.79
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
    range_median: 66.00408394540234
    range_quantiles: [34.41472263113689, 66.00408394540234, 124.1145432783583]
    time_median_s: 0.693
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
    range_median: 130.51301642574154
    range_quantiles: [49.72547219029179, 130.51301642574154, 182.93801397862342]
    time_median_s: 0.663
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
    range_median: 87.61086496277615
    range_quantiles: [35.8021047147194, 87.61086496277615, 129.07414984448084]
    time_median_s: 0.61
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
    range_median: 57.83730367205098
    range_quantiles: [37.70204946460169, 57.83730367205098, 108.94931844871323]
    time_median_s: 0.713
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
    range_median: 135.33278670982452
    range_quantiles: [85.5857332437662, 135.33278670982452, 212.79264455222778]
    time_median_s: 0.679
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
    range_median: 111.06181921596333
    range_quantiles: [66.70145887509038, 111.06181921596333, 166.33460013620353]
    time_median_s: 0.879
  - design: 46
    locks: [2, 12, 14]
    rank: 24
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 155.69214866968832
    range_quantiles: [84.1640816850744, 155.69214866968832, 206.04153915878803]
    time_median_s: 0.7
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
    range_median: 145.86881781816695
    range_quantiles: [95.98126806267099, 145.86881781816695, 222.41005676313287]
    time_median_s: 0.726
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
    range_median: 170.5959014726484
    range_quantiles: [99.92553672295072, 170.5959014726484, 222.44732207053522]
    time_median_s: 0.724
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
    range_median: 3.6244385316171863
    range_quantiles: [1.0389623731265918, 3.6244385316171863, 5.616983774862464]
    time_median_s: 1.085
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
    range_median: 6.454508268778574
    range_quantiles: [1.1157798438262208, 6.454508268778574, 8.805025079936629]
    time_median_s: 0.62
  - design: 51
    locks: [4, 6, 12]
    rank: 57
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 16.79630901664586
    range_quantiles: [3.9101825174093956, 16.79630901664586, 27.004021608263184]
    time_median_s: 0.506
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
    range_median: 29.55882826002214
    range_quantiles: [4.534361754301813, 29.55882826002214, 41.27075522191497]
    time_median_s: 0.447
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
    range_median: 20.362643374608073
    range_quantiles: [3.6886997487298054, 20.362643374608073, 27.047792213557198]
    time_median_s: 0.366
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
    range_median: 7.761954176341857
    range_quantiles: [4.136870861785836, 7.761954176341857, 14.552650668668132]
    time_median_s: 0.537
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
    range_median: 16.688255177315803
    range_quantiles: [8.783334803445713, 16.688255177315803, 27.33945150494208]
    time_median_s: 0.699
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
    range_median: 32.66021743781403
    range_quantiles: [11.659863173917222, 32.66021743781403, 47.46613949178574]
    time_median_s: 0.613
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
    range_median: 24.176302906559485
    range_quantiles: [10.097597495571154, 24.176302906559485, 34.3597735149476]
    time_median_s: 0.419
  - design: 58
    locks: [4, 10, 12]
    rank: 56
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 17.897085316854916
    range_quantiles: [11.521612025639849, 17.897085316854916, 29.9025563324526]
    time_median_s: 0.507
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
    range_median: 34.77067827568634
    range_quantiles: [22.303549377279516, 34.77067827568634, 46.7028690834802]
    time_median_s: 0.421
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
    range_median: 30.035563891513874
    range_quantiles: [20.102318622674307, 30.035563891513874, 42.31221626877028]
    time_median_s: 0.42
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
    range_median: 36.77918180808126
    range_quantiles: [25.65975511325339, 36.77918180808126, 48.40118982331946]
    time_median_s: 0.586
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
    range_median: 40.24140725379768
    range_quantiles: [30.35016384641066, 40.24140725379768, 54.268630814954044]
    time_median_s: 0.5
  - design: 63
    locks: [4, 14, 16]
    rank: 41
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.17922155879976
    range_quantiles: [26.125036821532426, 49.17922155879976, 52.904699284109824]
    time_median_s: 0.51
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
    range_median: 3.5503656275941666
    range_quantiles: [2.2831325552344994, 3.5503656275941666, 5.132668339813557]
    time_median_s: 0.553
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
    range_median: 5.401153986309932
    range_quantiles: [2.399950410415951, 5.401153986309932, 7.127514098743117]
    time_median_s: 0.544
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
    range_median: 7.455109035078597
    range_quantiles: [2.8304074230080163, 7.455109035078597, 10.125806243623671]
    time_median_s: 0.508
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
    range_median: 7.044210347892549
    range_quantiles: [2.786076172816836, 7.044210347892549, 8.971579849851889]
    time_median_s: 0.484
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
    range_median: 5.514591433694931
    range_quantiles: [4.194778415068576, 5.514591433694931, 8.313008141571578]
    time_median_s: 0.538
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
    range_median: 7.975956870220217
    range_quantiles: [4.949775922624399, 7.975956870220217, 10.401236872615103]
    time_median_s: 0.508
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
    range_median: 7.90818476506711
    range_quantiles: [5.507217705433441, 7.90818476506711, 9.820014736089698]
    time_median_s: 0.474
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
    range_median: 8.207266759708261
    range_quantiles: [6.688066163296796, 8.207266759708261, 10.573246325595946]
    time_median_s: 0.559
  - design: 72
    locks: [6, 12, 16]
    rank: 62
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.792151460825202
    range_quantiles: [6.993496138978223, 8.792151460825202, 12.058607085225235]
    time_median_s: 0.448
  - design: 73
    locks: [6, 14, 16]
    rank: 60
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.873801209421272
    range_quantiles: [6.526621137277985, 9.873801209421272, 10.857627923000674]
    time_median_s: 0.594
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
    range_median: 2.3065087216240996
    range_quantiles: [2.095263727610118, 2.3065087216240996, 3.2039835033986277]
    time_median_s: 0.734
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
    range_median: 2.801573244141758
    range_quantiles: [2.048489291550643, 2.801573244141758, 3.8667937999142152]
    time_median_s: 0.578
  - design: 76
    locks: [8, 10, 16]
    rank: 77
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.9535980120219487
    range_quantiles: [2.08792887657788, 2.9535980120219487, 3.9076540807497944]
    time_median_s: 0.656
  - design: 77
    locks: [8, 12, 14]
    rank: 78
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.888457310930639
    range_quantiles: [2.5552973279317936, 2.888457310930639, 4.191376006342443]
    time_median_s: 0.647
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
    range_median: 3.1484197423109497
    range_quantiles: [2.725671128613047, 3.1484197423109497, 4.396649941845214]
    time_median_s: 0.572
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
    range_median: 3.7320437500884136
    range_quantiles: [2.887694532741436, 3.7320437500884136, 4.386548589907367]
    time_median_s: 0.689
  - design: 80
    locks: [10, 12, 14]
    rank: 82
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.874391545434345
    range_quantiles: [1.4300184478934632, 1.874391545434345, 2.2924746642769303]
    time_median_s: 0.611
  - design: 81
    locks: [10, 12, 16]
    rank: 83
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.8333333333333334
    failed: 0
    targets_with_range: 5
    range_median: 1.7146887364736167
    range_quantiles: [1.415351055417286, 1.7146887364736167, 2.3664064638683127]
    time_median_s: 2.604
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
    range_median: 1.9073819052911802
    range_quantiles: [1.4471336963576413, 1.9073819052911802, 2.3407129129248614]
    time_median_s: 4.234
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
    range_median: 1.6298890654194413
    range_quantiles: [1.301504454044726, 1.6298890654194413, 2.19278875378458]
    time_median_s: 2.619
