name: highway_pfo_paper_2400_1385
description: "highway study situation 1385 of seed 1 at 2400 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 10186489366780452964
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
  speed: 26.994957881321817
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
  s: 1595.028326507936
  speed: 31.18272854447715
  desired_speed: 31.18272854447715
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1557.9750963791992
  speed: 29.330152314004614
  desired_speed: 29.330152314004614
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1487.7282593249158
  speed: 28.85149680140028
  desired_speed: 28.85149680140028
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1378.8978498712593
  speed: 28.17147072008102
  desired_speed: 28.17147072008102
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1230.4838242843273
  speed: 29.048623638716396
  desired_speed: 29.048623638716396
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1171.4153419010122
  speed: 25.566922215713177
  desired_speed: 25.566922215713177
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 1106.1441823322436
  speed: 25.566922215713177
  desired_speed: 29.223182700818374
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 1026.014267200658
  speed: 25.566922215713177
  desired_speed: 28.124763624885972
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 972.0149734758994
  speed: 25.566922215713177
  desired_speed: 30.61027945078337
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 579.2540242951475
  speed: 33.488374897275996
  desired_speed: 33.488374897275996
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1666.1498542636011
  speed: 31.367641756762275
  desired_speed: 31.367641756762275
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1498.1738250779529
  speed: 30.597022789958995
  desired_speed: 30.597022789958995
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1371.0257083213364
  speed: 31.37747227471148
  desired_speed: 31.37747227471148
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 1253.227699366921
  speed: 33.54885823371268
  desired_speed: 33.54885823371268
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 1216.3577087012309
  speed: 26.994957881321817
  desired_speed: 26.994957881321817
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 1163.1382527274118
  speed: 26.994957881321817
  desired_speed: 27.90896463232017
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 1058.0920409143857
  speed: 26.994957881321817
  desired_speed: 32.714691830731276
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 932.7118159009538
  speed: 26.994957881321817
  desired_speed: 30.164129616578524
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 667.148400645523
  speed: 29.356604701232055
  desired_speed: 29.356604701232055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 631.6207887228998
  speed: 28.973687618533575
  desired_speed: 28.973687618533575
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 594.7462856625855
  speed: 26.74089148266152
  desired_speed: 26.74089148266152
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 512.7397591993888
  speed: 25.0
  desired_speed: 25.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 1559.918176911764
  speed: 29.752873892088797
  desired_speed: 29.752873892088797
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 1238.6234764340415
  speed: 29.67974464068242
  desired_speed: 29.67974464068242
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 1047.2810650047863
  speed: 36.0
  desired_speed: 36.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 990.0099884704815
  speed: 23.801522793222798
  desired_speed: 23.801522793222798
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
- id: 28
  lane: 3
  route: null
  s: 667.0186893821933
  speed: 29.43274816350499
  desired_speed: 29.43274816350499
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 602.3310582013538
  speed: 28.443000813671468
  desired_speed: 28.443000813671468
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
