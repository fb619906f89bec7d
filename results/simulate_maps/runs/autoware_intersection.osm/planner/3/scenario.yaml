name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 3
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
- 13
- 14
- 15
- 16
- 17
- 18
- 19
road:
  highway:
    lanes: 3
    lane_width: 4.082722549047521
    segments:
    - length: 296.95872850474035
      curvature: 0.0
    - length: 30.332322362558493
      curvature: 0.037198560336717534
    - length: 31.309654171086862
      curvature: 0.028293017259380628
    - length: 9.609708177532026
      curvature: -0.0921822566806917
    - length: 31.309654171086766
      curvature: 0.028293017259380774
    - length: 9.609708177532106
      curvature: -0.09218225668069129
    - length: 31.309654171086812
      curvature: 0.02829301725938084
    - length: 9.609708177531948
      curvature: -0.09218225668069319
    - length: 31.309654171086954
      curvature: 0.028293017259380767
    - length: 9.609708177531948
      curvature: -0.09218225668069319
    - length: 31.309654171086954
      curvature: 0.028293017259380767
    - length: 9.609708177531948
      curvature: -0.09218225668069319
    - length: 31.309654171086954
      curvature: 0.028293017259380767
    - length: 9.609708177531948
      curvature: -0.09218225668069319
    - length: 31.309654171086954
      curvature: 0.028293017259380767
    - length: 9.60970817753185
      curvature: -0.09218225668069392
    - length: 31.309654171086912
      curvature: 0.0282930172593807
    origin:
      x: 932.3159633310676
      "y": 750.5247353742809
      heading: 1.5985130308673823
    lane_extents:
    - lane: 0
      from: 323.5056203384921
      to: .inf
    - lane: 1
      from: 323.5056203384921
      to: .inf
vehicles:
- id: 0
  lane: 3
  route: null
  s: 330.1223872964072
  speed: 13.333333333333336
  desired_speed: 16.666666666666668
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
  s: 328.283546595295
  speed: 15.355381985744344
  desired_speed: 17.061535539715937
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 373.3481321616484
  speed: 15.226301439801535
  desired_speed: 16.918112710890593
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 405.46120328975894
  speed: 16.118927480171862
  desired_speed: 17.90991942241318
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 459.43974088108985
  speed: 13.266835424213792
  desired_speed: 14.740928249126435
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 565.1926827058904
  speed: 16.329462778904254
  desired_speed: 18.14384753211584
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 613.488453132853
  speed: 15.746276191495216
  desired_speed: 17.495862434994685
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 345.29872551007094
  speed: 13.934204097646308
  desired_speed: 15.482448997384786
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 431.8047987619266
  speed: 13.863902259921748
  desired_speed: 15.404335844357497
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 460.2745833372552
  speed: 15.66769535734054
  desired_speed: 17.408550397045044
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 524.5371875212446
  speed: 15.544916685038785
  desired_speed: 17.272129650043095
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 583.5346363989403
  speed: 15.51778678818523
  desired_speed: 17.24198532020581
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 6.086238389658916
  speed: 13.991399250933837
  desired_speed: 15.545999167704263
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 63.016524792587624
  speed: 13.750700737401559
  desired_speed: 15.27855637489062
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 92.54880780546856
  speed: 16.074165869624093
  desired_speed: 17.860184299582325
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 172.51313012497945
  speed: 15.110906464528542
  desired_speed: 16.78989607169838
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 284.5683577738051
  speed: 15.978315468239014
  desired_speed: 17.753683853598904
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 503.8620691808526
  speed: 15.806477487564838
  desired_speed: 17.56275276396093
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 588.4908941124431
  speed: 13.980027869191114
  desired_speed: 15.533364299101237
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 632.6687269922934
  speed: 14.9994093611519
  desired_speed: 16.666010401279888
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
