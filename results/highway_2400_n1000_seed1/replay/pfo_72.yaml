name: highway_pfo_2400_72
description: "highway study situation 72 of seed 1 at 2400 veh/h: ego pfo"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 15618001049911931514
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
- 20
- 21
- 22
- 23
- 24
- 25
- 26
- 27
- 28
- 29
- 30
- 31
- 32
- 33
- 34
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
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 1571.7769208430304
  speed: 28.259077922961623
  desired_speed: 28.259077922961623
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1537.5339836759676
  speed: 23.992937167062728
  desired_speed: 23.992937167062728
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
  s: 1462.026388846351
  speed: 23.992937167062728
  desired_speed: 26.186411766601438
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1414.940682329019
  speed: 23.992937167062728
  desired_speed: 33.34096516497713
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1323.8815662380932
  speed: 23.992937167062728
  desired_speed: 29.801540903345003
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1289.8677229686582
  speed: 23.7638432694351
  desired_speed: 23.7638432694351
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
- id: 8
  lane: 1
  route: null
  s: 1137.927900490092
  speed: 22.11049019951419
  desired_speed: 22.11049019951419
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
  s: 1090.2024262192235
  speed: 22.11049019951419
  desired_speed: 30.534858542517455
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 1041.7141994454798
  speed: 22.11049019951419
  desired_speed: 30.469955548466352
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 966.768989748266
  speed: 22.11049019951419
  desired_speed: 34.0913116806489
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 804.4339959774763
  speed: 22.11049019951419
  desired_speed: 29.644988396520308
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 1
  route: null
  s: 737.361100083407
  speed: 22.11049019951419
  desired_speed: 27.53423357943326
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 1
  route: null
  s: 683.6147368580255
  speed: 22.11049019951419
  desired_speed: 30.410792340825438
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 1
  route: null
  s: 526.3085849955991
  speed: 22.11049019951419
  desired_speed: 30.61915155199238
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 1478.5191588373107
  speed: 29.969297538782357
  desired_speed: 29.969297538782357
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 1445.1764003478675
  speed: 23.092758489443096
  desired_speed: 23.092758489443096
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
- id: 18
  lane: 2
  route: null
  s: 1119.3035163085542
  speed: 30.88495155058043
  desired_speed: 30.88495155058043
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 945.9980813604211
  speed: 30.779587796600488
  desired_speed: 30.779587796600488
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 865.7855935046991
  speed: 24.47039614770811
  desired_speed: 24.47039614770811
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
  lane: 2
  route: null
  s: 778.6160106182351
  speed: 26.357591850144885
  desired_speed: 26.357591850144885
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 702.0605903355681
  speed: 26.357591850144885
  desired_speed: 32.76273331725207
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 585.6608271571571
  speed: 24.028969558561815
  desired_speed: 24.028969558561815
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
- id: 24
  lane: 2
  route: null
  s: 527.4407492496692
  speed: 23.195893905764482
  desired_speed: 23.195893905764482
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
- id: 25
  lane: 3
  route: null
  s: 1665.5961450326727
  speed: 28.22821779724777
  desired_speed: 28.22821779724777
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 1604.8519201274476
  speed: 28.22821779724777
  desired_speed: 32.38959508477101
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 1561.9048173729143
  speed: 28.22821779724777
  desired_speed: 28.686660557092782
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 3
  route: null
  s: 1511.042371575724
  speed: 28.22821779724777
  desired_speed: 34.92209896460126
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 1275.6493039410507
  speed: 32.10906782991236
  desired_speed: 32.10906782991236
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 1142.2450234739729
  speed: 25.894926943657605
  desired_speed: 25.894926943657605
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 3
  route: null
  s: 1063.7424908697965
  speed: 26.876284798852517
  desired_speed: 26.876284798852517
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 866.8824298476773
  speed: 28.31056156841565
  desired_speed: 28.31056156841565
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 617.139096417594
  speed: 23.373539081568712
  desired_speed: 23.373539081568712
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
- id: 34
  lane: 3
  route: null
  s: 539.3730160428132
  speed: 23.373539081568712
  desired_speed: 29.0782028923624
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
