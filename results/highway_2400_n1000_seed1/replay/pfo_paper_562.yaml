name: highway_pfo_paper_2400_562
description: "highway study situation 562 of seed 1 at 2400 veh/h: ego pfo_paper"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 1553094930045522084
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
  speed: 22.29338474712123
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
  s: 1669.0944037189252
  speed: 30.26149220624208
  desired_speed: 30.26149220624208
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1619.212353178715
  speed: 30.26149220624208
  desired_speed: 32.82830846406367
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1571.8930874432497
  speed: 22.727736233988796
  desired_speed: 22.727736233988796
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
  s: 1500.1891456351743
  speed: 22.727736233988796
  desired_speed: 30.079840920075885
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1464.25942608156
  speed: 22.727736233988796
  desired_speed: 29.429719553614504
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1324.3507988327724
  speed: 22.727736233988796
  desired_speed: 31.85179657852721
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 1005.5973488356051
  speed: 30.689560819224194
  desired_speed: 30.689560819224194
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 951.2703774997661
  speed: 23.23768078877566
  desired_speed: 23.23768078877566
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
  lane: 1
  route: null
  s: 778.3451254884221
  speed: 29.12962082684853
  desired_speed: 29.12962082684853
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 623.7028711291468
  speed: 28.269297355069646
  desired_speed: 28.269297355069646
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1473.5675061842828
  speed: 29.179805370913133
  desired_speed: 29.179805370913133
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1416.6642830195585
  speed: 22.29338474712123
  desired_speed: 22.29338474712123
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
  s: 1243.1328172104763
  speed: 22.29338474712123
  desired_speed: 30.377429292192467
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 1209.9670740058273
  speed: 22.29338474712123
  desired_speed: 26.665743204649033
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 1143.1356548207996
  speed: 22.29338474712123
  desired_speed: 29.401457080602373
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 784.538431352504
  speed: 27.915475846196706
  desired_speed: 27.915475846196706
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 699.6981494043763
  speed: 27.915475846196706
  desired_speed: 30.208082523438318
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 537.1806428937991
  speed: 31.42105400480111
  desired_speed: 31.42105400480111
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 1536.9623832341417
  speed: 33.76104142621972
  desired_speed: 33.76104142621972
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 1413.1218351925147
  speed: 30.32337447323047
  desired_speed: 30.32337447323047
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 1239.9139814636271
  speed: 30.528910532985655
  desired_speed: 30.528910532985655
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 1130.8649001827755
  speed: 22.300493864653326
  desired_speed: 22.300493864653326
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
  lane: 3
  route: null
  s: 1087.8895612136869
  speed: 22.300493864653326
  desired_speed: 30.092880350318335
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 810.9183827148403
  speed: 30.376455325342246
  desired_speed: 30.376455325342246
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 732.937950981056
  speed: 30.376455325342246
  desired_speed: 32.27700085845402
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 679.9062044743641
  speed: 28.077833028306703
  desired_speed: 28.077833028306703
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 3
  route: null
  s: 632.6257465476051
  speed: 28.077833028306703
  desired_speed: 29.70793379971621
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 593.3212310246022
  speed: 28.077833028306703
  desired_speed: 32.215743083247496
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 531.2634535239113
  speed: 22.542968221642006
  desired_speed: 22.542968221642006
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
