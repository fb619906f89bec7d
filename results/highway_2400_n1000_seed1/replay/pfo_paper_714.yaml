name: highway_pfo_paper_2400_714
description: "highway study situation 714 of seed 1 at 2400 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 3422801365848408490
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
  s: 1624.9713037249714
  speed: 31.044915849382622
  desired_speed: 31.044915849382622
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1546.1312191190907
  speed: 23.421908511252283
  desired_speed: 23.421908511252283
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
- id: 4
  lane: 1
  route: null
  s: 1367.8050837357491
  speed: 22.890201587348564
  desired_speed: 22.890201587348564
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
- id: 5
  lane: 1
  route: null
  s: 1275.4260959622434
  speed: 22.890201587348564
  desired_speed: 32.3787617605737
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1228.3023371349673
  speed: 22.890201587348564
  desired_speed: 27.999919474710055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1173.7958567475775
  speed: 22.890201587348564
  desired_speed: 32.102256371654406
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 847.5477132577615
  speed: 33.459048352381515
  desired_speed: 33.459048352381515
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 684.6700824003899
  speed: 26.431187672068468
  desired_speed: 26.431187672068468
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 613.8220495917574
  speed: 24.34919336313194
  desired_speed: 24.34919336313194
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
  lane: 1
  route: null
  s: 555.951949385227
  speed: 24.34919336313194
  desired_speed: 29.301688563320425
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1314.3237802121464
  speed: 31.340773102114493
  desired_speed: 31.340773102114493
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1134.738591800493
  speed: 30.153153682095898
  desired_speed: 30.153153682095898
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1046.165072704629
  speed: 30.153153682095898
  desired_speed: 36.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 712.3271965419294
  speed: 25.0
  desired_speed: 25.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 673.5449386665239
  speed: 25.0
  desired_speed: 31.495842731573116
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 598.0580628194527
  speed: 25.0
  desired_speed: 32.964128814003296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 1327.3596416269233
  speed: 31.03325345144638
  desired_speed: 31.03325345144638
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 1245.217235024857
  speed: 30.555828380787236
  desired_speed: 30.555828380787236
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 1184.3786035691276
  speed: 22.068823485800444
  desired_speed: 22.068823485800444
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
- id: 21
  lane: 3
  route: null
  s: 902.8557755688325
  speed: 32.6367086204861
  desired_speed: 32.6367086204861
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 704.6422261879644
  speed: 29.626561852724162
  desired_speed: 29.626561852724162
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 660.5403621124477
  speed: 29.626561852724162
  desired_speed: 30.40615607920628
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 534.4611027224114
  speed: 31.286387269381137
  desired_speed: 31.286387269381137
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
