name: highway_pfo_paper_1800_1458
description: "highway study situation 1458 of seed 1 at 1800 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 15909791491157763527
ego: 1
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
  saturate_at_desired: false
  return_after_box: false
tanh_box:
  dxc: 7.0
  dyc: 4.5
  beta: 1000.0
  footprints: false
  margin_x: 2.5
  margin_y: 2.0
  swept: false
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
    lane_width: 5.0
    segments:
    - length: 5000.0
      curvature: 0.0
vehicles:
- id: 1
  lane: 2
  route: null
  s: 1000.0
  speed: 30.0
  desired_speed: 30.0
  weights: null
  behaviour: ne
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 1655.252734687097
  speed: 28.609576364148513
  desired_speed: 28.609576364148513
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1458.7354199510723
  speed: 25.897722762465627
  desired_speed: 25.897722762465627
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1225.8393803600788
  speed: 32.73099492523887
  desired_speed: 32.73099492523887
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1172.5560000480382
  speed: 31.894839173943918
  desired_speed: 31.894839173943918
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1115.0161060279931
  speed: 27.84520518301751
  desired_speed: 27.84520518301751
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 943.5079623200925
  speed: 29.12331125367977
  desired_speed: 29.12331125367977
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 534.6984870987051
  speed: 29.41317963773428
  desired_speed: 29.41317963773428
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 1551.1088183397947
  speed: 25.0
  desired_speed: 25.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 1347.6336822410253
  speed: 23.041018821211324
  desired_speed: 23.041018821211324
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 11
  lane: 2
  route: null
  s: 1084.520730854629
  speed: 32.01891166807508
  desired_speed: 32.01891166807508
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 849.7330240044585
  speed: 28.88377119626684
  desired_speed: 28.88377119626684
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 1292.4271527212077
  speed: 28.674877114432324
  desired_speed: 28.674877114432324
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 1252.1533687409392
  speed: 23.36008166673112
  desired_speed: 23.36008166673112
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 15
  lane: 3
  route: null
  s: 1213.4421948930078
  speed: 23.36008166673112
  desired_speed: 28.461173847931367
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 695.4315791920553
  speed: 32.791704664143126
  desired_speed: 32.791704664143126
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 539.3865935209959
  speed: 31.775870878481257
  desired_speed: 31.775870878481257
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
