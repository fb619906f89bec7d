name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 5 lanelets, seed 3
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 3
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
  s: 529.6342084291634
  speed: 21.66946126044161
  desired_speed: 24.077179178268455
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 22.199861952482404
  speed: 25.700540274499442
  desired_speed: 28.556155860554934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 126.09264317665446
  speed: 27.33656612029621
  desired_speed: 30.37396235588468
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 446.5534751150233
  speed: 31.390167988117792
  desired_speed: 34.87796443124199
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 520.2890985219126
  speed: 31.877087728361296
  desired_speed: 35.418986364845885
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 632.8097428561429
  speed: 25.73453560226204
  desired_speed: 28.59392844695782
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 697.6854936598187
  speed: 31.885653637448968
  desired_speed: 35.42850404160996
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 17.029694370344565
  speed: 29.412519075904626
  desired_speed: 32.68057675100514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 90.74019360143724
  speed: 31.88393929906757
  desired_speed: 35.42659922118619
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 148.49081720899355
  speed: 31.29538019601552
  desired_speed: 34.772644662239465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 336.35095400228124
  speed: 25.794764350006933
  desired_speed: 28.66084927778548
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 477.0295969757362
  speed: 30.67904468036381
  desired_speed: 34.087827422626454
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 4
  route: null
  s: 18.143040802227564
  speed: 30.040869904404545
  desired_speed: 33.37874433822727
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 4
  route: null
  s: 80.07920378941083
  speed: 27.452288999614982
  desired_speed: 30.502543332905535
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 4
  route: null
  s: 129.24859867015377
  speed: 28.838495814138188
  desired_speed: 32.04277312682021
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 277.80619366797634
  speed: 30.461739627650232
  desired_speed: 33.84637736405581
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 330.80644129247924
  speed: 25.918864877780297
  desired_speed: 28.798738753089218
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 404.49911673119703
  speed: 30.238764703264316
  desired_speed: 33.59862744807146
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 456.8287735168554
  speed: 27.345345975680356
  desired_speed: 30.38371775075595
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 556.0678291386464
  speed: 26.91009542621271
  desired_speed: 29.900106029125233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 646.5938865742324
  speed: 31.104312899615717
  desired_speed: 34.560347666239686
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 5
  route: null
  s: 3.8568187588020972
  speed: 27.887441890550797
  desired_speed: 30.98604654505644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 5
  route: null
  s: 70.35846174444316
  speed: 26.335995633033274
  desired_speed: 29.26221737003697
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 5
  route: null
  s: 117.67386305392392
  speed: 30.88129076828716
  desired_speed: 34.31254529809684
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 5
  route: null
  s: 214.79656461946072
  speed: 25.91653215132951
  desired_speed: 28.796146834810564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 327.7110342208473
  speed: 29.901008235422555
  desired_speed: 33.22334248380284
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 390.93588597399
  speed: 31.98761424668298
  desired_speed: 35.54179360742553
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 467.2378952439369
  speed: 32.03357268764027
  desired_speed: 35.59285854182252
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
