name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 4 lanelets, seed 1
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 1
ego: 0
solver: pfo
game:
  horizon:
    dt: 0.5
    steps: 8
    substeps: 5
  bicycle:
    lf: 1.5
    lr: 1.5
    max_steer: 0.3490658503988659
  steering:
    lane_change_steer: 0.015707963267948967
    centring_gain: 0.5
    arrive_tolerance: 0.05
  off_road_penalty: 1000.0
  tie_break: 1.0e-6
  tie_break_seed: 0
  saturate_at_desired: true
  return_after_box: false
tanh_box:
  dxc: 7.0
  dyc: 4.5
  beta: 1000.0
  footprints: true
  margin_x: 2.5
  margin_y: 2.0
  swept: true
inverse_distance:
  delta: 0.01
  clearance: 2.5
  body: null
actions:
  kind: finite
  accelerations:
  - -3.0
  - -2.0
  - -1.0
  - 0.0
  - 1.0
  - 2.0
  - 3.0
  accel_min: -3.0
  accel_max: 3.0
  lane_changes: true
idm:
  max_accel: 1.0
  comfort_decel: 1.5
  time_headway: 1.5
  min_gap: 2.0
  exponent: 4.0
  max_brake: 3.0
  threat_distance: 20.0
  yield_brake: 3.0
  yield_accel: 2.0
idm_mobil:
  idm:
    max_accel: 0.73
    comfort_decel: 1.67
    time_headway: 1.6
    min_gap: 2.0
    exponent: 4.0
  mobil:
    politeness: 0.2
    threshold: 0.1
    safe_decel: 4.0
  max_brake: 9.0
weights:
  speed: 1.0
  off_road: 1.0
  pair: 4.0
vehicle_size:
  length: 4.5
  width: 2.0
planning_range: 100.0
non_strategic:
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
- 10
- 11
- 12
road:
  highway:
    lanes: 1
    lane_width: 4.0
    segments:
    - length: 224.71465304317883
      curvature: 0.0
    - length: 2.4903380216456243
      curvature: -0.0006451944766910254
    - length: 1.0757330105497882
      curvature: -0.3305234404950847
    - length: 1.402590245909358
      curvature: -0.1942423432785606
    - length: 0.939963940906652
      curvature: -0.41549380064085967
    - length: 1.941779440721222
      curvature: -0.07071014113132292
    - length: 0.8887096620823
      curvature: -0.4550020982221787
    - length: 2.580375021698941
      curvature: 0.008225980275034449
    - length: 2.2603778426101298
      curvature: -0.02619211735659104
    - length: 2.734010496401053
      curvature: 0.02165466511623945
    - length: 2.2603778426103265
      curvature: -0.026192117356568522
    - length: 2.7340104964010674
      curvature: 0.021654665116239334
    - length: 2.2603778426102057
      curvature: -0.026192117356580138
    - length: 2.7340104964011136
      curvature: 0.021654665116243196
    - length: 2.260377842610234
      curvature: -0.026192117356579808
    - length: 2.7340104964011136
      curvature: 0.021654665116243196
    - length: 2.2603778426102483
      curvature: -0.02619211735657964
    - length: 2.7340104964011136
      curvature: 0.021654665116243196
    - length: 2.2603778426102235
      curvature: -0.026192117356574823
    - length: 2.7340104964010217
      curvature: 0.02165466511623548
    - length: 2.2603778426103265
      curvature: -0.026192117356568522
    - length: 2.7340104964010217
      curvature: 0.02165466511623548
    - length: 2.2603778426103265
      curvature: -0.026192117356568522
    - length: 2.7340104964010354
      curvature: 0.02165466511623537
    - length: 2.260377842610312
      curvature: -0.02619211735656869
    - length: 2.734010496401082
      curvature: 0.021654665116239227
    - length: 2.260377842610234
      curvature: -0.026192117356579808
    - length: 2.7340104964010568
      curvature: 0.021654665116243647
    - length: 2.260377842610234
      curvature: -0.026192117356579808
    - length: 2.734010496401085
      curvature: 0.02165466511624342
    - length: 2.260377842610266
      curvature: -0.026192117356574326
    - length: 2.7340104964010283
      curvature: 0.021654665116235428
    - length: 2.2603778426103265
      curvature: -0.026192117356568522
    - length: 2.7340104964009226
      curvature: 0.021654665116227975
    - length: 2.2603778426104575
      curvature: -0.02619211735654697
    - length: 2.7340104964008396
      curvature: 0.021654665116220353
    - length: 2.2603778426105
      curvature: -0.026192117356546474
    - length: 2.73401049640093
      curvature: 0.021654665116227916
    - length: 2.2603778426103047
      curvature: -0.026192117356568772
    - length: 2.7340104964010217
      curvature: 0.02165466511623548
    - length: 2.2603778426103336
      curvature: -0.026192117356568442
    - length: 2.7340104964010674
      curvature: 0.021654665116239334
    - length: 2.260377842610234
      curvature: -0.026192117356579808
    - length: 2.7340104964010603
      curvature: 0.02165466511624362
    - length: 2.2603778426102377
      curvature: -0.026192117356579767
    - length: 2.7340104964011136
      curvature: 0.021654665116243196
    - length: 2.2603778426102377
      curvature: -0.026192117356579767
    - length: 2.7340104964011136
      curvature: 0.021654665116243196
    - length: 2.260377842610284
      curvature: -0.026192117356574125
    - length: 2.7340104964010217
      curvature: 0.02165466511623548
    - length: 2.260377842610271
      curvature: -0.026192117356569164
    - length: 2.7340104964010177
      curvature: 0.02165466511623551
    - length: 2.260377842610279
      curvature: -0.026192117356574184
    - length: 3.2320256707753363
      curvature: 0.0570745003841951
    - length: 4.183250148737578
      curvature: 0.10048130812683298
    - length: 3.4584266312913927
      curvature: 0.07014484318141949
    - length: 4.215047872484078
      curvature: 0.10156458511215516
    - length: 3.400646970817079
      curvature: 0.06700594537410057
    - length: 3.2444573997020427
      curvature: 0.05734241741113388
    - length: 1.7894649746567413
      curvature: -0.09928264792620696
    - length: 3.210767543097798
      curvature: 0.055333442446508264
    - length: 1.7894649746568336
      curvature: -0.09928264792619886
    - length: 3.210767543097798
      curvature: 0.055333442446508264
    - length: 1.7894649746568476
      curvature: -0.09928264792619806
    - length: 3.210767543097798
      curvature: 0.055333442446508264
    - length: 1.7894649746568336
      curvature: -0.09928264792619886
    - length: 3.210767543097741
      curvature: 0.05533344244650926
    - length: 1.7894649746568407
      curvature: -0.09928264792619847
    - length: 3.2107675430977913
      curvature: 0.05533344244650839
    - length: 1.7894649746568476
      curvature: -0.09928264792619806
    - length: 3.2107675430977913
      curvature: 0.05533344244650839
    - length: 1.7894649746568476
      curvature: -0.09928264792619806
    - length: 3.2107675430977913
      curvature: 0.05533344244650839
    - length: 1.7894649746568476
      curvature: -0.09928264792619806
    - length: 3.2107675430977913
      curvature: 0.05533344244650839
    - length: 1.789464974656784
      curvature: -0.09928264792620162
    - length: 3.210767543097798
      curvature: 0.055333442446508264
    - length: 1.7894649746568407
      curvature: -0.09928264792619847
    - length: 3.210767543097795
      curvature: 0.05533344244650833
    - length: 1.7894649746568407
      curvature: -0.09928264792619847
    - length: 3.210767543097795
      curvature: 0.05533344244650833
    - length: 1.7894649746568407
      curvature: -0.09928264792619847
    - length: 3.210767543097741
      curvature: 0.05533344244650926
    - length: 1.7894649746568443
      curvature: -0.09928264792619826
    - length: 3.2107675430977913
      curvature: 0.05533344244650839
    - length: 1.7894649746568476
      curvature: -0.09928264792619806
    - length: 3.210767543097684
      curvature: 0.05533344244650139
    - length: 1.9762114443108296
      curvature: -0.06586271923050266
    - length: 4.614669395541359
      curvature: 0.11358978809215703
    - length: 2.4993459296924767
      curvature: 0.0009933561469940495
    - length: 4.534964158475761
      curvature: 0.11141002173282134
    - length: 2.9386114050584062
      curvature: 0.038371823603834405
    - length: 4.410339428417095
      curvature: 0.10773521427587794
    - length: 2.358977943561573
      curvature: -0.014588689990622515
    - length: 2.705235941098973
      curvature: 0.01923351585800162
    - length: 2.2889863541168687
      curvature: -0.022731109025260047
    - length: 2.7052359410989713
      curvature: 0.019233515858001635
    - length: 2.2889863541168687
      curvature: -0.022731109025260047
    - length: 2.7052359410989166
      curvature: 0.01923351585800203
    - length: 2.2889863541168687
      curvature: -0.022731109025260047
    - length: 2.705235941098973
      curvature: 0.01923351585800162
    - length: 2.2889863541168687
      curvature: -0.022731109025260047
    - length: 2.7052359410989766
      curvature: 0.019233515858001596
    - length: 2.288986354116865
      curvature: -0.022731109025260078
    - length: 2.7052359410989766
      curvature: 0.019233515858001596
    - length: 2.288986354116865
      curvature: -0.022731109025260078
    - length: 2.7052359410989766
      curvature: 0.019233515858001596
    - length: 2.2889863541168083
      curvature: -0.022731109025260644
    - length: 2.7052359410989695
      curvature: 0.01923351585800165
    - length: 2.2889863541168722
      curvature: -0.02273110902526001
    - length: 2.7052359410989695
      curvature: 0.01923351585800165
    - length: 2.2889863541168722
      curvature: -0.02273110902526001
    - length: 2.7052359410989695
      curvature: 0.01923351585800165
    - length: 2.2889863541168722
      curvature: -0.02273110902526001
    - length: 2.7052359410989126
      curvature: 0.01923351585800205
    - length: 2.288986354116844
      curvature: -0.022731109025260297
    - length: 2.7052359410989553
      curvature: 0.019233515858001753
    - length: 2.2889863541169078
      curvature: -0.02273110902525966
    - length: 2.7052359410989126
      curvature: 0.01923351585800205
    - length: 2.2889863541168225
      curvature: -0.022731109025260505
    - length: 2.7052359410990263
      curvature: 0.019233515858001243
    - length: 2.2889863541168083
      curvature: -0.022731109025260644
    - length: 2.7052359410990405
      curvature: 0.019233515858001145
    - length: 2.2889863541168083
      curvature: -0.022731109025260644
    - length: 2.7055463971658744
      curvature: 0.019259919723250956
    - length: 2.2954505864142147
      curvature: -0.021961187020614815
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669097075
      curvature: -0.021980051683743312
    - length: 2.698896820237161
      curvature: 0.018693056839984203
    - length: 2.2952917669097075
      curvature: -0.021980051683743312
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669097075
      curvature: -0.021980051683743312
    - length: 2.698896820237161
      curvature: 0.018693056839984203
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.698896820237161
      curvature: 0.018693056839984203
    - length: 2.295291766909594
      curvature: -0.0219800516837444
    - length: 2.6988968202372745
      curvature: 0.018693056839983416
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.6988968202372745
      curvature: 0.018693056839983416
    - length: 2.295291766909622
      curvature: -0.021980051683744128
    - length: 2.69889682023726
      curvature: 0.018693056839983513
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202371466
      curvature: 0.018693056839984304
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.295291766909693
      curvature: -0.021980051683743448
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.69889682023726
      curvature: 0.018693056839983513
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371466
      curvature: 0.018693056839984304
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371466
      curvature: 0.018693056839984304
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.295291766909693
      curvature: -0.021980051683743448
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.69889682023726
      curvature: 0.018693056839983513
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669096085
      curvature: -0.021980051683744263
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371466
      curvature: 0.018693056839984304
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371466
      curvature: 0.018693056839984304
    - length: 2.2952917669097217
      curvature: -0.021980051683743177
    - length: 2.6988968202371755
      curvature: 0.018693056839984106
    - length: 2.2952917669095796
      curvature: -0.021980051683744537
    - length: 2.6988968202372887
      curvature: 0.01869305683998332
    - length: 2.2952917669095934
      curvature: -0.021980051683742858
    - length: 2.695362583028395
      curvature: 0.01839062072140037
    - length: 2.2971140326799815
      curvature: -0.0217637744951413
    - length: 2.697065007055069
      curvature: 0.018536398516942006
    - length: 2.29711403268001
      curvature: -0.021763774495141032
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.2971140326801236
      curvature: -0.021763774495139953
    - length: 2.697065007054984
      curvature: 0.01853639851694259
    - length: 2.297114032680095
      curvature: -0.021763774495140224
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.297114032680095
      curvature: -0.021763774495140224
    - length: 2.6970650070550124
      curvature: 0.01853639851694239
    - length: 2.297114032680095
      curvature: -0.021763774495140224
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.2971140326799815
      curvature: -0.0217637744951413
    - length: 2.697065007055069
      curvature: 0.018536398516942006
    - length: 2.2971140326800383
      curvature: -0.02176377449514076
    - length: 2.697065007055069
      curvature: 0.018536398516942006
    - length: 2.2971140326800383
      curvature: -0.02176377449514076
    - length: 2.697065007055069
      curvature: 0.018536398516942006
    - length: 2.2971140326799815
      curvature: -0.0217637744951413
    - length: 2.697065007055069
      curvature: 0.018536398516942006
    - length: 2.2971140326799815
      curvature: -0.0217637744951413
    - length: 2.6970650070550124
      curvature: 0.01853639851694239
    - length: 2.297114032680095
      curvature: -0.021763774495140224
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.297114032680095
      curvature: -0.021763774495140224
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.297114032680152
      curvature: -0.021763774495139682
    - length: 2.6970650070549556
      curvature: 0.018536398516942783
    - length: 2.2971140326800383
      curvature: -0.02176377449514076
    - length: 2.6970650070550124
      curvature: 0.01853639851694239
    origin:
      x: 325.64176064805514
      "y": -127.51508546382411
      heading: 3.141145859908254
vehicles:
- id: 0
  lane: 1
  route: null
  s: 350.7563258436479
  speed: 11.120000000000001
  desired_speed: 13.9
  weights: null
  behaviour: ne
  size: null
  assumed_others_speed_weight: null
  envelope:
    response_time: 0.5
    ego_brake: 6.0
    ego_max_accel: 3.0
    others_max_accel: 2.0
    others_accel_time: 60.0
    players_accel_time: 0.5
    others_max_brake: 6.0
    others_min_brake: 4.0
    margin: 1.0
    lateral_margin: 0.5
    lateral_motion: 0.5
    route_hypotheses: false
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 36.09804035935256
  speed: 10.029506223096902
  desired_speed: 11.143895803441003
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 72.09452319381792
  speed: 8.755613689679668
  desired_speed: 9.72845965519963
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 172.06217473482377
  speed: 10.695098971559048
  desired_speed: 11.883443301732276
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 202.87416530043413
  speed: 9.351801772939426
  desired_speed: 10.390890858821585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 235.2648805875415
  speed: 13.137493968581435
  desired_speed: 14.597215520646039
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 273.9586257218255
  speed: 10.851909242384243
  desired_speed: 12.057676935982492
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 415.6090280141906
  speed: 10.904058664096752
  desired_speed: 12.11562073788528
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 493.72599312462387
  speed: 9.590483989460607
  desired_speed: 10.656093321622896
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 518.7532961591759
  speed: 9.541099728556803
  desired_speed: 10.60122192061867
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 646.6393118391884
  speed: 9.115984989511084
  desired_speed: 10.12887221056787
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 670.8761918470188
  speed: 9.394205865071509
  desired_speed: 10.438006516746121
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 757.170811094266
  speed: 10.69806872589255
  desired_speed: 11.8867430287695
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
