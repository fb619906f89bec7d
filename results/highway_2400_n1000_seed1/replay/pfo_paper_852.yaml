name: highway_pfo_paper_2400_852
description: "highway study situation 852 of seed 1 at 2400 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 13377045953306766885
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
  speed: 23.889887029937597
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
  s: 1509.4910333373193
  speed: 32.35098893769526
  desired_speed: 32.35098893769526
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1442.4066148154527
  speed: 32.35098893769526
  desired_speed: 36.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1402.6485009090682
  speed: 22.79185892530588
  desired_speed: 22.79185892530588
  weights: null
  behaviour: constant_speed
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1310.5172140552856
  speed: 22.79185892530588
  desired_speed: 30.981102963330123
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1081.6111688848366
  speed: 28.14457818831837
  desired_speed: 28.14457818831837
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1043.286939978936
  speed: 28.14457818831837
  desired_speed: 29.174752496278465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 996.4688338388962
  speed: 22.792516177087705
  desired_speed: 22.792516177087705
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
  s: 632.2381555380646
  speed: 28.70730291621703
  desired_speed: 28.70730291621703
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 580.5808034086344
  speed: 28.70730291621703
  desired_speed: 36.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 1586.4713935684294
  speed: 29.918592773359833
  desired_speed: 29.918592773359833
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1467.9760734825948
  speed: 32.64261423641515
  desired_speed: 32.64261423641515
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1208.5967365000138
  speed: 23.889887029937597
  desired_speed: 23.889887029937597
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
- id: 14
  lane: 2
  route: null
  s: 1138.2049980131235
  speed: 23.889887029937597
  desired_speed: 29.27230627239375
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 1095.1030688520932
  speed: 23.889887029937597
  desired_speed: 29.324773602914984
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 581.9327232908462
  speed: 29.344623536764725
  desired_speed: 29.344623536764725
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 1630.8289227919433
  speed: 28.967642713008342
  desired_speed: 28.967642713008342
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 1539.1295443917775
  speed: 24.466282032851208
  desired_speed: 24.466282032851208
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
  s: 1474.8347662935437
  speed: 24.466282032851208
  desired_speed: 34.825347188503756
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 1399.6505762859106
  speed: 24.466282032851208
  desired_speed: 27.359050066853833
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 1240.7535226277244
  speed: 24.466282032851208
  desired_speed: 31.910955529327616
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 1128.8667303858078
  speed: 25.89593238970354
  desired_speed: 25.89593238970354
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 1067.8170444734276
  speed: 25.89593238970354
  desired_speed: 27.848874577542
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 894.0989530629001
  speed: 29.30307532055361
  desired_speed: 29.30307532055361
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 855.1272814342052
  speed: 29.30307532055361
  desired_speed: 32.47167162869493
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 768.5651668628778
  speed: 28.16327492398921
  desired_speed: 28.16327492398921
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 729.3462285463232
  speed: 23.313383213520627
  desired_speed: 23.313383213520627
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
  s: 659.8216551414015
  speed: 23.313383213520627
  desired_speed: 30.233211737201902
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 622.2671695615213
  speed: 23.313383213520627
  desired_speed: 28.111755605093077
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 554.8511901210214
  speed: 23.313383213520627
  desired_speed: 32.78566627561423
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
