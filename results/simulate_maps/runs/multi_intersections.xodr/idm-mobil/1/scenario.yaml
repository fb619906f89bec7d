name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 3 lanelets, seed 1
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 1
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
    lanes: 2
    lane_width: 3.75
    segments:
    - length: 214.59379240525186
      curvature: 0.0
    - length: 5.060735039220152
      curvature: 0.0018608594764588867
    - length: 9.52469883665369
      curvature: 0.06316553920648918
    - length: 7.916174684867287
      curvature: 0.049676174907113915
    - length: 9.525800061072964
      curvature: 0.06317850294806374
    - length: 4.4378233217359
      curvature: -0.01663876175533718
    - length: 5.569513744480406
      curvature: 0.013830683833600997
    - length: 4.414060988878352
      curvature: -0.017451091840572343
    - length: 5.569513744480408
      curvature: 0.01383068383360099
    - length: 4.414060988877982
      curvature: -0.017451091840584167
    - length: 5.569513744481098
      curvature: 0.013830683833615704
    - length: 4.4140609888773845
      curvature: -0.017451091840607256
    - length: 5.569513744481785
      curvature: 0.013830683833630422
    - length: 4.414060988876986
      curvature: -0.017451091840619198
    - length: 5.569513744481785
      curvature: 0.013830683833630422
    - length: 4.414060988876651
      curvature: -0.01745109184063088
    - length: 5.569513744482475
      curvature: 0.013830683833645135
    - length: 4.414060988876304
      curvature: -0.01745109184064262
    - length: 5.569513744482531
      curvature: 0.013830683833644993
    - length: 4.414060988876304
      curvature: -0.01745109184064262
    - length: 5.56951374448213
      curvature: 0.013830683833637777
    - length: 4.414060988876986
      curvature: -0.017451091840619198
    - length: 5.569513744481785
      curvature: 0.013830683833630422
    - length: 4.414060988876986
      curvature: -0.017451091840619198
    - length: 5.569513744481442
      curvature: 0.013830683833623061
    - length: 4.4140609888777265
      curvature: -0.017451091840595543
    - length: 5.569513744481098
      curvature: 0.013830683833615704
    - length: 4.414060988888571
      curvature: -0.017451091840222373
    - length: 5.569513744270391
      curvature: 0.013830683829116156
    - length: 4.414060989086582
      curvature: -0.01745109183343224
    - length: 5.569513744270391
      curvature: 0.013830683829116156
    - length: 4.414060989086582
      curvature: -0.01745109183343224
    - length: 5.569513744270448
      curvature: 0.013830683829116015
    - length: 4.414060989086582
      curvature: -0.01745109183343224
    - length: 5.569513744270391
      curvature: 0.013830683829116156
    - length: 4.414060989086582
      curvature: -0.01745109183343224
    - length: 5.569513744270391
      curvature: 0.013830683829116156
    - length: 4.414060989086582
      curvature: -0.01745109183343224
    - length: 5.569513744270362
      curvature: 0.013830683829116227
    - length: 4.931687879684638
      curvature: -0.001553812113217242
    - length: 6.288781027412087
      curvature: 0.027426449202995376
    - length: 4.943063417567071
      curvature: -0.0012392773698790397
    - length: 6.288780607140944
      curvature: 0.027426451031692715
    - length: 4.943063243191177
      curvature: -0.00123927741582737
    - length: 6.288780678229035
      curvature: 0.0274264507223848
    - length: 4.943063559564616
      curvature: -0.0012392773325063096
    - length: 6.288781240676732
      curvature: 0.027426448275077196
    - length: 4.943064366688066
      curvature: -0.0012392771198935476
    - length: 6.288782294482471
      curvature: 0.0274264436897512
    - length: 4.943065664561421
      curvature: -0.0012392767779897769
    - length: 6.288783839647657
      curvature: 0.02742643696643572
    - length: 4.943067453182614
      curvature: -0.0012392763068361466
    - length: 6.288785876172111
      curvature: 0.027426428105139084
    - length: 4.943069732552132
      curvature: -0.0012392757064123327
    - length: 6.2887884040541175
      curvature: 0.027426417105854282
    - length: 4.9430725026694935
      curvature: -0.0012392749767069539
    - length: 6.288791423293158
      curvature: 0.027426403968592392
    - length: 4.93706423434691
      curvature: -0.0014054525044484157
    - length: 5.645820842245119
      curvature: 0.01543767372362068
    - length: 4.338445741276156
      curvature: -0.020089761463505076
    - length: 5.645820842245095
      curvature: 0.015437673723618857
    - length: 4.338445741276179
      curvature: -0.020089761463502512
    - length: 5.6458208422451746
      curvature: 0.015437673723620525
    - length: 4.338445741276019
      curvature: -0.020089761463508167
    - length: 5.645820842245255
      curvature: 0.015437673723622194
    - length: 4.338445741276134
      curvature: -0.02008976146350764
    - length: 5.645820842245221
      curvature: 0.015437673723624175
    - length: 4.338445741275975
      curvature: -0.020089761463513288
    - length: 5.645820842245383
      curvature: 0.01543767372362751
    - length: 4.338445741275815
      curvature: -0.02008976146351894
    origin:
      x: 301.00000000000745
      "y": -7.499999999929479
      heading: 5.1182544441229444e-12
    lane_extents:
    - lane: 0
      from: -.inf
      to: 109.00000000000003
vehicles:
- id: 0
  lane: 2
  route: null
  s: 224.95002935312874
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
  s: 3.3851040148689338
  speed: 11.322467725091412
  desired_speed: 12.580519694546014
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 49.028481968332756
  speed: 11.480206410285641
  desired_speed: 12.755784900317378
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 126.41306694822758
  speed: 11.068949406851585
  desired_speed: 12.298832674279538
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 155.5246765715428
  speed: 13.654262002553084
  desired_speed: 15.171402225058982
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 425.68636861756573
  speed: 10.999297236932824
  desired_speed: 12.221441374369805
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 463.1780248355341
  speed: 12.468408016780774
  desired_speed: 13.85378668531197
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 531.9743213403675
  speed: 10.892784635824983
  desired_speed: 12.103094039805535
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
