name: highway_pfo_paper_1200_68
description: "highway study situation 68 of seed 1 at 1200 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 1747688690139560435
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
  speed: 23.582791054691842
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
  s: 1205.1259371159417
  speed: 28.66033303983575
  desired_speed: 28.66033303983575
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1152.5268881527222
  speed: 28.13962175974391
  desired_speed: 28.13962175974391
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1046.2600916072956
  speed: 28.13962175974391
  desired_speed: 35.07074226133263
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 957.7922057488839
  speed: 28.13962175974391
  desired_speed: 32.174948632185945
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 839.6690370913409
  speed: 30.985782646173117
  desired_speed: 30.985782646173117
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 778.8355058166579
  speed: 30.980537831116372
  desired_speed: 30.980537831116372
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 1356.4743922469509
  speed: 27.126601728743978
  desired_speed: 27.126601728743978
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 1297.52638475119
  speed: 23.582791054691842
  desired_speed: 23.582791054691842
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
- id: 10
  lane: 2
  route: null
  s: 1188.8926189521396
  speed: 23.582791054691842
  desired_speed: 28.206309697926578
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 1116.283953409005
  speed: 23.582791054691842
  desired_speed: 30.667600549335422
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1063.1034985285633
  speed: 23.582791054691842
  desired_speed: 26.3604291878356
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 947.0197805721976
  speed: 23.582791054691842
  desired_speed: 29.527404128356103
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 861.9004849812186
  speed: 23.582791054691842
  desired_speed: 33.46303640476918
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 628.0872044589642
  speed: 27.735372637602016
  desired_speed: 27.735372637602016
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 1272.5615178902456
  speed: 26.179164059656536
  desired_speed: 26.179164059656536
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 1232.9689658049522
  speed: 26.179164059656536
  desired_speed: 33.09255208529331
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 505.32222340702253
  speed: 26.902390505324515
  desired_speed: 26.902390505324515
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
