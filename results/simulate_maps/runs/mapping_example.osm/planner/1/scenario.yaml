name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 2 lanelets, seed 1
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
non_strategic:
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
road:
  highway:
    lanes: 2
    lane_width: 3.0232198862277944
    segments:
    - length: 9.864367758182308
      curvature: 0.0
    - length: 4.56950688914908
      curvature: -0.012767608332998724
    - length: 4.013916277370115
      curvature: -0.03788273962152672
    - length: 6.302361761231281
      curvature: 0.035686776340326985
    - length: 3.7751816924347463
      curvature: -0.05102022257602322
    - length: 5.509173165748614
      curvature: 0.017283719428128386
    - length: 4.757368585845554
      curvature: -0.006068130502798012
    - length: 5.390914235266401
      curvature: 0.014037533874020533
    - length: 4.804988048722688
      curvature: -0.004369144901263918
    - length: 5.370337451203433
      curvature: 0.013502340439972602
    - length: 4.389019901836475
      curvature: -0.020530330493129634
    - length: 5.554867929649059
      curvature: 0.0184863602524372
    - length: 4.236388832989993
      curvature: -0.027235551786144837
    - length: 5.772484796606841
      curvature: 0.023968809661445913
    - length: 4.251497962719503
      curvature: -0.02657732838533925
    - length: 5.787103147351116
      curvature: 0.02433349638306989
    - length: 3.726844672360017
      curvature: -0.05385731461633533
    - length: 6.2041103586657265
      curvature: 0.03367529000846996
    - length: 3.4007853665642314
      curvature: -0.07509674754153527
    - length: 6.2152371745021
      curvature: 0.03389934782494179
    - length: 3.6616768774490107
      curvature: -0.057801199864673684
    - length: 6.2211265740950275
      curvature: 0.03402105945160837
    - length: 3.6616768774490045
      curvature: -0.057801199864669174
    - length: 6.221126574095238
      curvature: 0.03402105945160993
    - length: 3.6616768774488038
      curvature: -0.05780119986468155
    - length: 6.179885877563077
      curvature: 0.033162496201854096
    - length: 3.7729769287023265
      curvature: -0.05109220100888623
    - length: 6.512153148932617
      curvature: 0.03977865206376685
    - length: 3.5336724523422642
      curvature: -0.06597822795841994
    - length: 6.353072254412133
      curvature: 0.036698063118851126
    - length: 3.533672452342185
      curvature: -0.06597822795842469
    - length: 6.353072254412073
      curvature: 0.03669806311884966
    - length: 3.533672452342323
      curvature: -0.0659782279584156
    - length: 6.353072254411993
      curvature: 0.03669806311884831
    - length: 3.5336724523422642
      curvature: -0.06597822795841994
    - length: 6.353072254412133
      curvature: 0.036698063118851126
    - length: 3.533672452342127
      curvature: -0.06597822795842904
    - length: 6.353072254412276
      curvature: 0.036698063118853944
    - length: 3.5336724523420484
      curvature: -0.06597822795843379
    - length: 6.353072254412215
      curvature: 0.03669806311885247
    - length: 3.533672452342185
      curvature: -0.06597822795842469
    - length: 6.353072254412133
      curvature: 0.036698063118851126
    - length: 3.533672452342127
      curvature: -0.06597822795842904
    - length: 6.353072254412276
      curvature: 0.036698063118853944
    - length: 3.5336724523420484
      curvature: -0.06597822795843379
    - length: 6.353072254412215
      curvature: 0.03669806311885247
    - length: 3.533672452342185
      curvature: -0.06597822795842469
    - length: 6.353072254412329
      curvature: 0.03669806311885223
    - length: 3.533672452341958
      curvature: -0.06597822795844024
    - length: 6.353072254412451
      curvature: 0.036698063118857406
    - length: 3.533672452341681
      curvature: -0.06597822795845296
    - length: 6.3530722544125755
      curvature: 0.03669806311885962
    - length: 3.533672452341975
      curvature: -0.0659782279584442
    - length: 6.353072254412451
      curvature: 0.036698063118857406
    - length: 3.533672452341879
      curvature: -0.06597822795844499
    - length: 6.35307225441239
      curvature: 0.03669806311885594
    - length: 3.533672452342071
      curvature: -0.06597822795843185
    - length: 6.353072254412116
      curvature: 0.03669806311885052
    - length: 3.533672452342221
      curvature: -0.06597822795842274
    - length: 6.353072254412234
      curvature: 0.03669806311885335
    - length: 3.533672452341958
      curvature: -0.06597822795844024
    - length: 6.35307225441239
      curvature: 0.03669806311885594
    - length: 3.533672452342071
      curvature: -0.06597822795843185
    - length: 6.353072254412116
      curvature: 0.03669806311885052
    - length: 3.533672452342221
      curvature: -0.06597822795842274
    - length: 6.353072254412234
      curvature: 0.03669806311885335
    - length: 3.533672452341958
      curvature: -0.06597822795844024
    origin:
      x: -518.8170587741454
      "y": 167.7078132081257
      heading: 2.8298782199470063
vehicles:
- id: 0
  lane: 1
  route: null
  s: 138.7646957888828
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
  s: 15.908066900461904
  speed: 13.367592701917307
  desired_speed: 14.852880779908118
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 60.03973230250759
  speed: 11.794952800554368
  desired_speed: 13.105503111727074
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 96.60492482730268
  speed: 11.43060103244312
  desired_speed: 12.700667813825689
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 233.16272942096487
  speed: 11.266072118130632
  desired_speed: 12.517857909034035
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 285.6117655318096
  speed: 10.965816999406194
  desired_speed: 12.184241110451326
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 310.55553658193384
  speed: 12.986864357093959
  desired_speed: 14.429849285659953
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 18.996537863879492
  speed: 13.291852645229245
  desired_speed: 14.768725161365827
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 80.77069424920812
  speed: 13.391272802596502
  desired_speed: 14.879192002885002
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 196.12684849827548
  speed: 11.105033340372325
  desired_speed: 12.338925933747028
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
