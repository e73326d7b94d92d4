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
quantiles: [0.10000000000000001, 0.5, 0.90000000000000002]
widest_range:
  - design: 16
    locks: [0, 6, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6082.1536781854556
    range_quantiles: [690.25400284437831, 6082.1536781854556, 6618.7751568259782]
    time_median_s: 1.5149999999999999
  - design: 20
    locks: [0, 8, 14]
    rank: 2
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 5807.4944522448113
    range_quantiles: [1511.0128936133249, 5807.4944522448113, 6273.4715533229428]
    time_median_s: 3.6680000000000001
  - design: 15
    locks: [0, 6, 12]
    rank: 3
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4838.6305944552605
    range_quantiles: [914.64539593479253, 4838.6305944552605, 7606.1882133939434]
    time_median_s: 1.0329999999999999
  - design: 23
    locks: [0, 10, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 4338.4775547727659
    range_quantiles: [1677.4322732781322, 4338.4775547727659, 5299.8315017658997]
    time_median_s: 6.9850000000000003
  - design: 11
    locks: [0, 4, 14]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3327.6948146073428
    range_quantiles: [169.57712715166232, 3327.6948146073428, 5152.9907811918438]
    time_median_s: 3.153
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
    range_median: 2982.7387953359403
    range_quantiles: [171.6551039417127, 2982.7387953359403, 5284.1818027043591]
    time_median_s: 3.875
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
    range_median: 2690.1236372877333
    range_quantiles: [1205.2593022475553, 2690.1236372877333, 4558.9640618917965]
    time_median_s: 2.8719999999999999
  - design: 21
    locks: [0, 8, 16]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 2230.1510173394636
    range_quantiles: [736.37187583014304, 2230.1510173394636, 3068.4391306550069]
    time_median_s: 6.2229999999999999
  - design: 24
    locks: [0, 10, 16]
    rank: 9
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 2208.8848872813683
    range_quantiles: [1106.5418364922155, 2208.8848872813683, 3170.0990106977338]
    time_median_s: 3.823
  - design: 17
    locks: [0, 6, 16]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2023.6289677250822
    range_quantiles: [323.79036454030177, 2023.6289677250822, 2772.0805053766771]
    time_median_s: 1.1970000000000001
marked:
  - design: 21
    locks: [0, 8, 16]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 2230.1510173394636
    range_quantiles: [736.37187583014304, 2230.1510173394636, 3068.4391306550069]
    time_median_s: 6.2229999999999999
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
    range_median: 2982.7387953359403
    range_quantiles: [171.6551039417127, 2982.7387953359403, 5284.1818027043591]
    time_median_s: 3.875
designs:
  - design: 0
    locks: [0, 2, 4]
    rank: 44
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 36.582702423129007
    range_quantiles: [25.705916206768844, 36.582702423129007, 62.150668383573596]
    time_median_s: 2.7429999999999999
  - design: 1
    locks: [0, 2, 6]
    rank: 29
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 137.32102471216524
    range_quantiles: [22.094577497398415, 137.32102471216524, 224.57362279479693]
    time_median_s: 1.9159999999999999
  - design: 2
    locks: [0, 2, 8]
    rank: 24
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 277.82198542711922
    range_quantiles: [53.23096321410511, 277.82198542711922, 403.65567685789171]
    time_median_s: 1.5740000000000001
  - design: 3
    locks: [0, 2, 10]
    rank: 21
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 534.7556794723896
    range_quantiles: [5.8687716323828027, 534.7556794723896, 999.58273771865265]
    time_median_s: 1.5900000000000001
  - design: 4
    locks: [0, 2, 12]
    rank: 16
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1059.0848865745991
    range_quantiles: [180.9107775488277, 1059.0848865745991, 1792.7207913337002]
    time_median_s: 1.891
  - design: 5
    locks: [0, 2, 14]
    rank: 14
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1185.2652436775738
    range_quantiles: [189.66372472539646, 1185.2652436775738, 1896.6640537988342]
    time_median_s: 2.3769999999999998
  - design: 6
    locks: [0, 2, 16]
    rank: 23
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 361.95936033724121
    range_quantiles: [65.001630303986232, 361.95936033724121, 559.26454109954796]
    time_median_s: 2.206
  - design: 7
    locks: [0, 4, 6]
    rank: 34
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 110.49004218846905
    range_quantiles: [5.1586863728598003, 110.49004218846905, 169.93956645345222]
    time_median_s: 5.609
  - design: 8
    locks: [0, 4, 8]
    rank: 22
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 400.77819546531947
    range_quantiles: [17.467744901590272, 400.77819546531947, 540.02029640427304]
    time_median_s: 4.0800000000000001
  - design: 9
    locks: [0, 4, 10]
    rank: 15
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1183.3663922495791
    range_quantiles: [57.47553778547384, 1183.3663922495791, 1991.765125092471]
    time_median_s: 5.4880000000000004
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
    range_median: 2982.7387953359403
    range_quantiles: [171.6551039417127, 2982.7387953359403, 5284.1818027043591]
    time_median_s: 3.875
  - design: 11
    locks: [0, 4, 14]
    rank: 5
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 3327.6948146073428
    range_quantiles: [169.57712715166232, 3327.6948146073428, 5152.9907811918438]
    time_median_s: 3.153
  - design: 12
    locks: [0, 4, 16]
    rank: 17
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 1040.7406782028308
    range_quantiles: [96.562064371809967, 1040.7406782028308, 1616.8836034544206]
    time_median_s: 2.2749999999999999
  - design: 13
    locks: [0, 6, 8]
    rank: 25
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 185.44586103139915
    range_quantiles: [3.9009871453796219, 185.44586103139915, 252.48065597179692]
    time_median_s: 0.57699999999999996
  - design: 14
    locks: [0, 6, 10]
    rank: 18
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 772.76449908467544
    range_quantiles: [17.061171283441293, 772.76449908467544, 1223.950016931338]
    time_median_s: 0.35599999999999998
  - design: 15
    locks: [0, 6, 12]
    rank: 3
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4838.6305944552605
    range_quantiles: [914.64539593479253, 4838.6305944552605, 7606.1882133939434]
    time_median_s: 1.0329999999999999
  - design: 16
    locks: [0, 6, 14]
    rank: 1
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6082.1536781854556
    range_quantiles: [690.25400284437831, 6082.1536781854556, 6618.7751568259782]
    time_median_s: 1.5149999999999999
  - design: 17
    locks: [0, 6, 16]
    rank: 10
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2023.6289677250822
    range_quantiles: [323.79036454030177, 2023.6289677250822, 2772.0805053766771]
    time_median_s: 1.1970000000000001
  - design: 18
    locks: [0, 8, 10]
    rank: 20
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 578.64427250258393
    range_quantiles: [305.87808064315783, 578.64427250258393, 775.90822511618114]
    time_median_s: 1.48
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
    range_median: 2690.1236372877333
    range_quantiles: [1205.2593022475553, 2690.1236372877333, 4558.9640618917965]
    time_median_s: 2.8719999999999999
  - design: 20
    locks: [0, 8, 14]
    rank: 2
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 5807.4944522448113
    range_quantiles: [1511.0128936133249, 5807.4944522448113, 6273.4715533229428]
    time_median_s: 3.6680000000000001
  - design: 21
    locks: [0, 8, 16]
    rank: 8
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 2230.1510173394636
    range_quantiles: [736.37187583014304, 2230.1510173394636, 3068.4391306550069]
    time_median_s: 6.2229999999999999
  - design: 22
    locks: [0, 10, 12]
    rank: 13
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1365.8071961031769
    range_quantiles: [695.76493558760717, 1365.8071961031769, 2293.9656813682695]
    time_median_s: 3.7869999999999999
  - design: 23
    locks: [0, 10, 14]
    rank: 4
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 4338.4775547727659
    range_quantiles: [1677.4322732781322, 4338.4775547727659, 5299.8315017658997]
    time_median_s: 6.9850000000000003
  - design: 24
    locks: [0, 10, 16]
    rank: 9
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 2208.8848872813683
    range_quantiles: [1106.5418364922155, 2208.8848872813683, 3170.0990106977338]
    time_median_s: 3.823
  - design: 25
    locks: [0, 12, 14]
    rank: 11
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1632.3336215024869
    range_quantiles: [781.77620232442098, 1632.3336215024869, 1842.1826996194739]
    time_median_s: 5.0359999999999996
  - design: 26
    locks: [0, 12, 16]
    rank: 12
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1530.937847504767
    range_quantiles: [758.222236584504, 1530.937847504767, 1809.9072675216685]
    time_median_s: 4.54
  - design: 27
    locks: [0, 14, 16]
    rank: 19
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 581.44610113878696
    range_quantiles: [237.63979149995717, 581.44610113878696, 694.20568626900479]
    time_median_s: 4.1699999999999999
  - design: 28
    locks: [2, 4, 6]
    rank: 72
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 4.6377251785401219
    range_quantiles: [2.5384308741443253, 4.6377251785401219, 6.3953115081673406]
    time_median_s: 4.1639999999999997
  - design: 29
    locks: [2, 4, 8]
    rank: 60
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 9.1301648334366572
    range_quantiles: [5.0873428022153604, 9.1301648334366572, 12.37142284847328]
    time_median_s: 3.2650000000000001
  - design: 30
    locks: [2, 4, 10]
    rank: 56
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.163215477937634
    range_quantiles: [11.509043041481048, 19.163215477937634, 25.083705183611986]
    time_median_s: 2.9060000000000001
  - design: 31
    locks: [2, 4, 12]
    rank: 41
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 50.621561711290546
    range_quantiles: [26.107460129336879, 50.621561711290546, 110.00235155082071]
    time_median_s: 4.6639999999999997
  - design: 32
    locks: [2, 4, 14]
    rank: 33
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 111.55569824152865
    range_quantiles: [45.908575664295817, 111.55569824152865, 152.22976464395214]
    time_median_s: 3.8370000000000002
  - design: 33
    locks: [2, 4, 16]
    rank: 42
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 49.755616218694513
    range_quantiles: [21.086155766954171, 49.755616218694513, 73.238135041927137]
    time_median_s: 3.2959999999999998
  - design: 34
    locks: [2, 6, 8]
    rank: 59
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 10.9929534742135
    range_quantiles: [1.0447824379014194, 10.9929534742135, 11.632293891450194]
    time_median_s: 3.839
  - design: 35
    locks: [2, 6, 10]
    rank: 53
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.306251020064906
    range_quantiles: [1.0328145654015473, 19.306251020064906, 29.423699915379753]
    time_median_s: 2.673
  - design: 36
    locks: [2, 6, 12]
    rank: 38
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 68.827291595662786
    range_quantiles: [15.762192975567789, 68.827291595662786, 98.740723609328626]
    time_median_s: 3.0659999999999998
  - design: 37
    locks: [2, 6, 14]
    rank: 27
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 142.48356064487402
    range_quantiles: [20.145410184754184, 142.48356064487402, 192.99238253870479]
    time_median_s: 3.5880000000000001
  - design: 38
    locks: [2, 6, 16]
    rank: 37
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 77.033022225919353
    range_quantiles: [13.543473831284869, 77.033022225919353, 106.19617499261912]
    time_median_s: 3.984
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
    range_median: 24.446812316641118
    range_quantiles: [17.904359094102581, 24.446812316641118, 38.890948822695229]
    time_median_s: 4.6420000000000003
  - design: 40
    locks: [2, 8, 12]
    rank: 40
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 65.17916323294132
    range_quantiles: [32.260805500975692, 65.17916323294132, 99.923178517356334]
    time_median_s: 3.6480000000000001
  - design: 41
    locks: [2, 8, 14]
    rank: 30
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 136.92041586625587
    range_quantiles: [46.607821387733644, 136.92041586625587, 182.07681773048714]
    time_median_s: 2.944
  - design: 42
    locks: [2, 8, 16]
    rank: 36
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 85.167256734326841
    range_quantiles: [33.754729193001161, 85.167256734326841, 129.89766934237352]
    time_median_s: 3.5230000000000001
  - design: 43
    locks: [2, 10, 12]
    rank: 39
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 66.496899935914954
    range_quantiles: [40.573928283862777, 66.496899935914954, 113.46617053549886]
    time_median_s: 2.6459999999999999
  - design: 44
    locks: [2, 10, 14]
    rank: 31
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 128.91868199376015
    range_quantiles: [89.660251700838955, 128.91868199376015, 238.92766583599916]
    time_median_s: 2.1949999999999998
  - design: 45
    locks: [2, 10, 16]
    rank: 35
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 110.32135393147905
    range_quantiles: [72.574147633677654, 110.32135393147905, 178.72468627146813]
    time_median_s: 2.1749999999999998
  - design: 46
    locks: [2, 12, 14]
    rank: 28
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 138.78031475137138
    range_quantiles: [90.72245538437231, 138.78031475137138, 201.2323134514848]
    time_median_s: 2.5979999999999999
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
    range_median: 150.05373975666484
    range_quantiles: [96.710025402969734, 150.05373975666484, 217.42631260479661]
    time_median_s: 2.0449999999999999
  - design: 48
    locks: [2, 14, 16]
    rank: 32
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 123.48420743369286
    range_quantiles: [86.290283122648745, 123.48420743369286, 180.74472790168576]
    time_median_s: 2.5859999999999999
  - design: 49
    locks: [4, 6, 8]
    rank: 73
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 3.8122661756561
    range_quantiles: [1.0218494467978043, 3.8122661756561, 4.4535646328547251]
    time_median_s: 4.2110000000000003
  - design: 50
    locks: [4, 6, 10]
    rank: 68
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 7.1629823285444392
    range_quantiles: [1.0599714835831373, 7.1629823285444392, 9.4684450891145993]
    time_median_s: 3.7650000000000001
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
    range_median: 16.792659713462655
    range_quantiles: [3.495696905369635, 16.792659713462655, 24.913660074654292]
    time_median_s: 3.2509999999999999
  - design: 52
    locks: [4, 6, 14]
    rank: 50
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 27.892599988909669
    range_quantiles: [4.4320880453810378, 27.892599988909669, 37.923646113132129]
    time_median_s: 2.8479999999999999
  - design: 53
    locks: [4, 6, 16]
    rank: 54
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.264855732105584
    range_quantiles: [3.5776387246844226, 19.264855732105584, 26.280511071401865]
    time_median_s: 2.6539999999999999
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
    range_median: 7.6613741664514556
    range_quantiles: [4.8403626436103346, 7.6613741664514556, 12.646864144749788]
    time_median_s: 4.3620000000000001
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
    range_median: 15.810403546911029
    range_quantiles: [7.7995486847220699, 15.810403546911029, 24.731756005641309]
    time_median_s: 3.7109999999999999
  - design: 56
    locks: [4, 8, 14]
    rank: 48
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 30.974615106089882
    range_quantiles: [10.617537809099149, 30.974615106089882, 40.408730917912287]
    time_median_s: 2.327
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
    range_median: 22.604490588139466
    range_quantiles: [9.0015116631323302, 22.604490588139466, 31.467702690212032]
    time_median_s: 2.657
  - design: 58
    locks: [4, 10, 12]
    rank: 55
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 19.244517114272057
    range_quantiles: [13.445650018057817, 19.244517114272057, 29.508703342865278]
    time_median_s: 2.5289999999999999
  - design: 59
    locks: [4, 10, 14]
    rank: 47
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 33.418981667588554
    range_quantiles: [19.462734956098753, 33.418981667588554, 45.322816979916112]
    time_median_s: 2.4359999999999999
  - design: 60
    locks: [4, 10, 16]
    rank: 49
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 28.055824782403743
    range_quantiles: [17.721088879677485, 28.055824782403743, 40.917258498776675]
    time_median_s: 2.3069999999999999
  - design: 61
    locks: [4, 12, 14]
    rank: 46
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 34.607628046999153
    range_quantiles: [26.636966162642704, 34.607628046999153, 46.649285298399349]
    time_median_s: 2.278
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
    range_median: 38.541007500237839
    range_quantiles: [27.707603864876283, 38.541007500237839, 51.953750562383803]
    time_median_s: 2.4159999999999999
  - design: 63
    locks: [4, 14, 16]
    rank: 45
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 35.907433282585181
    range_quantiles: [28.251505946153046, 35.907433282585181, 48.399529667833441]
    time_median_s: 2.5579999999999998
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
    range_median: 3.1125503923869862
    range_quantiles: [2.1297574062655062, 3.1125503923869862, 4.3491667959093894]
    time_median_s: 3.2189999999999999
  - design: 65
    locks: [6, 8, 12]
    rank: 71
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.3677811474884365
    range_quantiles: [2.3303305750691137, 5.3677811474884365, 7.0246149905616377]
    time_median_s: 2.7090000000000001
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
    range_median: 7.3714551547675145
    range_quantiles: [2.5841135164919828, 7.3714551547675145, 9.860164085617253]
    time_median_s: 2.4039999999999999
  - design: 67
    locks: [6, 8, 16]
    rank: 69
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 6.6274041364756
    range_quantiles: [2.541335953230262, 6.6274041364756, 8.8517921722798398]
    time_median_s: 2.1859999999999999
  - design: 68
    locks: [6, 10, 12]
    rank: 70
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 5.5701952137823456
    range_quantiles: [3.3371659108270091, 5.5701952137823456, 7.9756278362827349]
    time_median_s: 2.6560000000000001
  - design: 69
    locks: [6, 10, 14]
    rank: 63
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.1444677749557908
    range_quantiles: [4.4495897038183019, 8.1444677749557908, 9.9102364842018247]
    time_median_s: 2.6989999999999998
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
    range_median: 7.6217638673977239
    range_quantiles: [4.5703678501216753, 7.6217638673977239, 9.7828572222938615]
    time_median_s: 2.5310000000000001
  - design: 71
    locks: [6, 12, 14]
    rank: 64
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.1126990014802907
    range_quantiles: [5.2838963906203267, 8.1126990014802907, 10.122072214207327]
    time_median_s: 3.5569999999999999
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
    range_median: 8.9162362275541192
    range_quantiles: [5.7291325906260697, 8.9162362275541192, 11.496349333724424]
    time_median_s: 3.367
  - design: 73
    locks: [6, 14, 16]
    rank: 62
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 8.7747287658892557
    range_quantiles: [4.6818652873308251, 8.7747287658892557, 11.015331958771322]
    time_median_s: 3.1440000000000001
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
    range_median: 2.4141928343307506
    range_quantiles: [1.4674930450671622, 2.4141928343307506, 3.25875005310166]
    time_median_s: 3.0409999999999999
  - design: 75
    locks: [8, 10, 14]
    rank: 78
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.8192590901509318
    range_quantiles: [1.8353534610123032, 2.8192590901509318, 3.9113425128045929]
    time_median_s: 2.3250000000000002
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
    range_median: 2.8229228749238877
    range_quantiles: [1.7751477689548885, 2.8229228749238877, 3.9427450429707789]
    time_median_s: 2.6349999999999998
  - design: 77
    locks: [8, 12, 14]
    rank: 79
    plans: 12
    reached:
      min_cmi: 6
      max_cmi: 6
    reach_rate: 1.0
    failed: 0
    targets_with_range: 6
    range_median: 2.8150912384128883
    range_quantiles: [2.0035175540172205, 2.8150912384128883, 3.8791661581711216]
    time_median_s: 2.4049999999999998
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
    range_median: 3.0812528802520078
    range_quantiles: [2.294189925241013, 3.0812528802520078, 4.2067067775629425]
    time_median_s: 2.3799999999999999
  - design: 79
    locks: [8, 14, 16]
    rank: 74
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 3.2258820553929453
    range_quantiles: [2.6834462887964574, 3.2258820553929453, 4.2118235555094348]
    time_median_s: 1.3720000000000001
  - design: 80
    locks: [10, 12, 14]
    rank: 83
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1.7057024401068801
    range_quantiles: [1.33058366914354, 1.7057024401068801, 2.7827620313540735]
    time_median_s: 0.88800000000000001
  - design: 81
    locks: [10, 12, 16]
    rank: 81
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1.7336812062429792
    range_quantiles: [1.5009796386663625, 1.7336812062429792, 2.8912486209306105]
    time_median_s: 0.87
  - design: 82
    locks: [10, 14, 16]
    rank: 82
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1.7255019961745548
    range_quantiles: [1.5550677052444208, 1.7255019961745548, 2.2440296355022125]
    time_median_s: 0.67300000000000004
  - design: 83
    locks: [12, 14, 16]
    rank: 84
    plans: 12
    reached:
      min_cmi: 5
      max_cmi: 5
    reach_rate: 0.83333333333333337
    failed: 0
    targets_with_range: 5
    range_median: 1.4551989276751287
    range_quantiles: [1.1243674621924398, 1.4551989276751287, 1.991944101546216]
    time_median_s: 0.96299999999999997
