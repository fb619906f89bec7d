name: highway_pfo_paper_2400_1032
description: "highway study situation 1032 of seed 1 at 2400 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 12334234805001427681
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
  speed: 22.41076206754555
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
  s: 1663.1678822869676
  speed: 27.890909954644574
  desired_speed: 27.890909954644574
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1603.2270580786385
  speed: 22.507218352006543
  desired_speed: 22.507218352006543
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
  s: 1534.6330286377242
  speed: 22.507218352006543
  desired_speed: 29.68874476360462
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1499.7108105913035
  speed: 22.507218352006543
  desired_speed: 24.67221804642066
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
- id: 6
  lane: 1
  route: null
  s: 1349.6745741563593
  speed: 22.507218352006543
  desired_speed: 30.131552167459684
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1163.918735086139
  speed: 22.507218352006543
  desired_speed: 34.60700976410033
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 1112.9202115680655
  speed: 22.507218352006543
  desired_speed: 24.466756219830664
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
- id: 9
  lane: 1
  route: null
  s: 1061.2209176006122
  speed: 22.507218352006543
  desired_speed: 32.49008172426535
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 1005.4084059693823
  speed: 22.507218352006543
  desired_speed: 27.888065395196996
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 689.9463640492115
  speed: 31.121279654497783
  desired_speed: 31.121279654497783
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 632.3952396416438
  speed: 29.45388554167508
  desired_speed: 29.45388554167508
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1522.9520251533495
  speed: 27.065277676425094
  desired_speed: 27.065277676425094
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1407.0063240426473
  speed: 24.44107980079841
  desired_speed: 24.44107980079841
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
  lane: 2
  route: null
  s: 1153.1732082396993
  speed: 30.679354964739137
  desired_speed: 30.679354964739137
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 1115.3693890664993
  speed: 22.41076206754555
  desired_speed: 22.41076206754555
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
- id: 17
  lane: 2
  route: null
  s: 629.3338420470795
  speed: 31.03145302270985
  desired_speed: 31.03145302270985
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 558.3208338938083
  speed: 24.2172655837244
  desired_speed: 24.2172655837244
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
- id: 19
  lane: 3
  route: null
  s: 1502.5011146526226
  speed: 33.36988173373772
  desired_speed: 33.36988173373772
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 1334.5419327653894
  speed: 31.746279316931766
  desired_speed: 31.746279316931766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 1215.9326900472715
  speed: 31.414944913256086
  desired_speed: 31.414944913256086
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 906.1128752385321
  speed: 33.93209999639719
  desired_speed: 33.93209999639719
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 848.013574323693
  speed: 30.089881948108175
  desired_speed: 30.089881948108175
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
