name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 5 lanelets, seed 1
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
road:
  highway:
    lanes: 5
    lane_width: 3.749988462932999
    segments:
    - length: 40.10007515469365
      curvature: 0.0006651081816401553
    - length: 20.049896301856684
      curvature: 0.0006647369861116501
    - length: 20.0501998747689
      curvature: 0.0006655345007654234
    - length: 20.049591854883904
      curvature: 0.0006639377906535807
    - length: 20.050547894414606
      curvature: 0.0006664454147289766
    - length: 20.049432271410897
      curvature: 0.0006635178668147616
    - length: 20.05065802927915
      curvature: 0.0006667347129974955
    - length: 20.049306646481746
      curvature: 0.0006631898475297289
    - length: 20.050713231987725
      curvature: 0.0006668809755433424
    - length: 20.049179362865168
      curvature: 0.0006628571141451985
    - length: 20.05075892623357
      curvature: 0.0006670004749780591
    - length: 20.049419305886122
      curvature: 0.0006634857219359069
    - length: 20.050436436437824
      curvature: 0.0006661555550485353
    - length: 20.049543362846105
      curvature: 0.0006638112250184028
    - length: 20.05052933700312
      curvature: 0.0006663973020131528
    - length: 20.049485632961574
      curvature: 0.0006636588466147769
    - length: 20.050559171274415
      curvature: 0.0006664760594702557
    - length: 20.0491805555088
      curvature: 0.0006628592259524462
    - length: 20.05108670727989
      curvature: 0.0006678598263507322
    - length: 20.04890742236489
      curvature: 0.0006621431224451924
    - length: 20.051023282710535
      curvature: 0.000667695162771882
    - length: 20.048881880776747
      curvature: 0.0006620758807817189
    - length: 20.05124169470972
      curvature: 0.0006682673575259028
    - length: 20.04868539851229
      curvature: 0.0006615605677760077
    - length: 20.051131497377067
      curvature: 0.0006679772005458383
    - length: 20.04917537531469
      curvature: 0.0006628442777577327
    - length: 20.050609815297985
      curvature: 0.0006666082145297319
    - length: 20.049496876609837
      curvature: 0.0006636884203912345
    - length: 20.050522295407667
      curvature: 0.0006663798022128617
    - length: 20.049406274903916
      curvature: 0.0006634512032147937
    - length: 20.050679443033943
      curvature: 0.0006667915491413161
    - length: 20.04927017037034
      curvature: 0.0006630946988305658
    - length: 20.05064972689332
      curvature: 0.0006667131710723493
    - length: 20.049319007668082
      curvature: 0.0006632224245536663
    origin:
      x: 199.90644542920748
      "y": 9.596970892572585
      heading: 0.13333085391409366
vehicles:
- id: 0
  lane: 4
  route: null
  s: 205.54412919389003
  speed: 26.66666666666667
  desired_speed: 33.333333333333336
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 507.33355531854806
  speed: 19.846848626834145
  desired_speed: 22.052054029815718
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 42.215045588714766
  speed: 27.45277796205823
  desired_speed: 30.503086624509145
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 96.96689135334512
  speed: 27.79266659595906
  desired_speed: 30.88074066217673
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 487.0120811422878
  speed: 26.08824221444604
  desired_speed: 28.986935793828934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 584.4795477881202
  speed: 31.90053658203198
  desired_speed: 35.445040646702196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 651.1530254475949
  speed: 29.914859445101662
  desired_speed: 33.23873271677962
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 12.752642380129267
  speed: 32.26846855815251
  desired_speed: 35.85385395350279
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 218.8753212446914
  speed: 26.944098022912332
  desired_speed: 29.937886692124813
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 358.6298915154878
  speed: 31.576077905081156
  desired_speed: 35.08453100564573
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 437.9928438438739
  speed: 31.007183906481355
  desired_speed: 34.45242656275706
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 496.37226246441344
  speed: 28.54000134360899
  desired_speed: 31.711112604009987
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 619.177562483199
  speed: 27.85375472768603
  desired_speed: 30.94861636409559
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 689.9540909092893
  speed: 25.978414562432327
  desired_speed: 28.864905069369254
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 4
  route: null
  s: 12.743421781664711
  speed: 32.607762834331936
  desired_speed: 36.23084759370215
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 4
  route: null
  s: 142.80122637532688
  speed: 27.016959515900794
  desired_speed: 30.018843906556437
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 339.8301638340717
  speed: 30.819792855203488
  desired_speed: 34.24421428355943
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 458.57998680076406
  speed: 31.885904899043197
  desired_speed: 35.42878322115911
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 565.3411774487726
  speed: 32.99100470983862
  desired_speed: 36.65667189982069
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 693.1615577695613
  speed: 26.09778750476919
  desired_speed: 28.997541671965767
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 5
  route: null
  s: 14.71474802899624
  speed: 27.7728580596422
  desired_speed: 30.85873117738022
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 5
  route: null
  s: 136.3122823418321
  speed: 25.867519162387687
  desired_speed: 28.74168795820854
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 5
  route: null
  s: 186.14754669619603
  speed: 30.472011986112935
  desired_speed: 33.85779109568104
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 5
  route: null
  s: 336.6076121020696
  speed: 28.23466027516175
  desired_speed: 31.371844750179722
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 5
  route: null
  s: 521.0034816851928
  speed: 28.679287303621265
  desired_speed: 31.865874781801406
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 5
  route: null
  s: 605.9697618953529
  speed: 27.27905496521256
  desired_speed: 30.3100610724584
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 679.4157110904139
  speed: 27.41879183903592
  desired_speed: 30.465324265595466
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
