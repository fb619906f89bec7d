name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 4 lanelets, seed 3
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
road:
  highway:
    lanes: 2
    lane_width: 2.9686584977760697
    segments:
    - length: 19.96889185614097
      curvature: 0.0
    - length: 4.992148457030568
      curvature: -2.5135917960244283e-6
    - length: 4.998985037094602
      curvature: 0.00023154943332414255
    - length: 5.418448466384509
      curvature: 0.013315639958792022
    - length: 4.036218810114334
      curvature: -0.04001734242707746
    - length: 6.891814361064558
      curvature: 0.04602556314838895
    - length: 3.688563901175619
      curvature: -0.05973829298215608
    - length: 8.584708105224118
      curvature: 0.06903401716156532
    - length: 5.02400581322061
      curvature: 0.0018026406571140141
    - length: 5.65100222786377
      curvature: 0.020110814512459795
    - length: 7.090573448481914
      curvature: 0.04923884346189864
    - length: 3.895970912991749
      curvature: -0.046994150930222606
    - length: 8.674723562070042
      curvature: 0.07118974620161485
    - length: 3.0787458638380136
      curvature: -0.1058652841742632
    - length: 9.174508239889432
      curvature: 0.07533010188551485
    - length: 1.5314185605564412
      curvature: -0.3888168534100648
    - length: 8.602066607112684
      curvature: 0.06922073185029526
    - length: 1.531418560556636
      curvature: -0.38881685341000544
    - length: 8.602066607112498
      curvature: 0.06922073185029323
    - length: 1.5314185605566133
      curvature: -0.3888168534100014
    - length: 8.6020666071127
      curvature: 0.06922073185029336
    - length: 1.5314185605564412
      curvature: -0.3888168534100648
    - length: 8.602066607112684
      curvature: 0.06922073185029526
    - length: 1.5314185605564412
      curvature: -0.3888168534100648
    - length: 8.602066607112889
      curvature: 0.06922073185029537
    - length: 1.5314185605562698
      curvature: -0.388816853410128
    - length: 8.602066607112873
      curvature: 0.06922073185029724
    - length: 1.5314185605564647
      curvature: -0.3888168534100687
    - length: 8.602066607112684
      curvature: 0.06922073185029526
    - length: 1.5314185605564412
      curvature: -0.3888168534100648
    - length: 8.60206660711283
      curvature: 0.0692207318502946
    - length: 1.5314185605564414
      curvature: -0.38881685341006356
    - length: 8.602066607112606
      curvature: 0.06922073185029443
    - length: 1.5314185605564599
      curvature: -0.38881685341005884
    - length: 8.602066607112942
      curvature: 0.06922073185029597
    - length: 1.5314185605562183
      curvature: -0.3888168534101469
    - length: 8.602066607112983
      curvature: 0.06922073185029863
    - length: 1.5314185605560464
      curvature: -0.3888168534102114
    - length: 8.602066607113391
      curvature: 0.06922073185030081
    - length: 1.5314185605558048
      curvature: -0.38881685341029937
    - length: 8.602066607113377
      curvature: 0.06922073185030267
    - length: 1.5314185605559998
      curvature: -0.38881685341024
    - length: 8.60206660711319
      curvature: 0.06922073185030068
    - length: 1.5314185605559765
      curvature: -0.38881685341023614
    - length: 8.602066607113391
      curvature: 0.06922073185030081
    - length: 1.5314185605558048
      curvature: -0.38881685341029937
    - length: 8.602066607113377
      curvature: 0.06922073185030267
    - length: 1.5314185605558048
      curvature: -0.38881685341029937
    - length: 8.60206660711358
      curvature: 0.06922073185030281
    - length: 1.5314185605556334
      curvature: -0.38881685341036265
    - length: 8.602066607113768
      curvature: 0.0692207318503048
    - length: 1.53141856055527
      curvature: -0.388816853410484
    - length: 8.602066607114129
      curvature: 0.0692207318503087
    origin:
      x: -645.2383031300321
      "y": 133.5511638245217
      heading: 1.2401898948936236
    lane_extents:
    - lane: 0
      from: -.inf
      to: 34.44113708323559
    - lane: 0
      from: 94.37912543708563
      to: .inf
vehicles:
- id: 0
  lane: 2
  route: null
  s: 80.93078692007403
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
  s: 173.08046140128317
  speed: 12.702545424730145
  desired_speed: 14.113939360811273
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 202.0324819807446
  speed: 12.641997280640792
  desired_speed: 14.046663645156436
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 21.61822207734755
  speed: 11.826369182524461
  desired_speed: 13.140410202804956
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 135.05634829167292
  speed: 10.897859903697944
  desired_speed: 12.108733226331047
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 199.40030841164247
  speed: 10.64481366863705
  desired_speed: 11.827570742930057
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 224.56808405531206
  speed: 11.920351668899537
  desired_speed: 13.244835187666151
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 286.8797175977801
  speed: 12.948985506032141
  desired_speed: 14.387761673369045
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
