name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 2
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 2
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
    lanes: 3
    lane_width: 3.252263150334756
    segments:
    - length: 5.238623483184644
      curvature: 0.006065040210659343
    - length: 5.237120827042293
      curvature: 0.0060667804168199465
    - length: 4.922882396708768
      curvature: -0.00008838195050858747
    - length: 6.267220227455952
      curvature: 0.021842034854968665
    - length: 4.796073931268218
      curvature: -0.00281665502710153
    - length: 5.303213625326422
      curvature: 0.007272738065062778
    - length: 6.444527129241817
      curvature: 0.024147851954154552
    - length: 6.795934301411846
      curvature: 0.028240115161920785
    - length: 8.443566692817317
      curvature: 0.04281332235896225
    - length: 4.712256839596175
      curvature: -0.0040726022180187955
    - length: 8.72106915840045
      curvature: 0.044478447761951756
    - length: 4.113849579800037
      curvature: -0.02033977715132488
    - length: 7.972680414468335
      curvature: 0.03901257774948089
    - length: 6.488632425053738
      curvature: 0.02513423575387024
    - length: 10.205127592520071
      curvature: 0.05283019122340087
    - length: 1.7979274377247614
      curvature: -0.17970412065507535
    - length: 8.105259905490824
      curvature: 0.03989453973268816
    - length: 1.7954346311076483
      curvature: -0.1800987948772503
    - length: 8.105259905490568
      curvature: 0.03989453973268757
    - length: 1.795434631107937
      curvature: -0.18009879487720462
    - length: 8.105259905490527
      curvature: 0.03989453973268592
    - length: 1.795434631108033
      curvature: -0.180098794877189
    - length: 8.105259905490055
      curvature: 0.039894539732683705
    - length: 1.7954346311084348
      curvature: -0.18009879487712593
    - length: 8.105259905490016
      curvature: 0.03989453973268206
    - length: 1.7954346311084348
      curvature: -0.18009879487712593
    - length: 8.10525990548976
      curvature: 0.03989453973268147
    - length: 1.7954346311088198
      curvature: -0.1800987948770645
    - length: 8.105259905489504
      curvature: 0.03989453973267819
    - length: 1.7954346311086808
      curvature: -0.18009879487708078
    - length: 8.105259905489799
      curvature: 0.03989453973268043
    - length: 1.7954346311086442
      curvature: -0.1800987948770928
    - length: 8.105259905489799
      curvature: 0.03989453973268043
    origin:
      x: -611.242808142587
      "y": 246.17288700536264
      heading: -2.4018177283359607
    lane_extents:
    - lane: 0
      from: -.inf
      to: 17.95846121011226
    - lane: 1
      from: -.inf
      to: 36.628900742471565
    - lane: 1
      from: 95.18392808933645
      to: .inf
vehicles:
- id: 0
  lane: 3
  route: null
  s: 30.58665211188223
  speed: 11.120000000000001
  desired_speed: 13.9
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 2
  route: null
  s: 115.53175963325756
  speed: 10.87862038876494
  desired_speed: 12.087355987516599
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 140.27738603047297
  speed: 11.103019177384487
  desired_speed: 12.336687974871653
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 166.0071110579143
  speed: 12.372434073112268
  desired_speed: 13.747148970124742
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 3
  route: null
  s: 133.5002067626333
  speed: 10.803886042714744
  desired_speed: 12.004317825238605
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 3
  route: null
  s: 166.7850232909407
  speed: 11.807854349285538
  desired_speed: 13.11983816587282
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
