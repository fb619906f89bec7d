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
road:
  highway:
    lanes: 3
    lane_width: 3.0232198862277944
    segments:
    - length: 9.864367758182308
      curvature: 0.0
    - length: 4.393127179404206
      curvature: -0.01328021517544756
    - length: 3.5542110689439435
      curvature: -0.04278253098890964
    - length: 6.982317092239287
      curvature: 0.032211509677621805
    - length: 3.192877465340489
      curvature: -0.06032508679201967
    - length: 5.797041150004766
      curvature: 0.016425448916762404
    - length: 4.670093266141283
      curvature: -0.0061815325270099435
    - length: 5.619696827003567
      curvature: 0.013466054045097254
    - length: 4.741519510550692
      curvature: -0.004427628946162986
    - length: 5.589557548116524
      curvature: 0.012972784324962792
    - length: 4.116603516275089
      curvature: -0.021888925850979332
    - length: 5.865320232379364
      curvature: 0.017507874358727873
    - length: 3.887568551179118
      curvature: -0.029679319072624256
    - length: 6.190776258620764
      curvature: 0.022349311876808914
    - length: 3.90989389503783
      curvature: -0.028899366713813032
    - length: 6.2128343427736
      curvature: 0.022666056381869373
    - length: 3.1200304886744323
      curvature: -0.06433201431014958
    - length: 6.835737225119302
      curvature: 0.03056366982699143
    - length: 2.6286915277677245
      curvature: -0.0971540089120674
    - length: 6.852206890453348
      curvature: 0.030748121030393396
    - length: 3.021814453287454
      curvature: -0.0700404741274004
    - length: 6.860988998256533
      curvature: 0.030848222768911374
    - length: 3.0218144532874986
      curvature: -0.07004047412739378
    - length: 6.860988998256794
      curvature: 0.03084822276891266
    - length: 3.021814453287196
      curvature: -0.07004047412741198
    - length: 6.799465897136189
      curvature: 0.030140667670514307
    - length: 3.190191751371877
      curvature: -0.060425739474830244
    - length: 7.29530215968978
      curvature: 0.03550842290381152
    - length: 2.8288225018248117
      curvature: -0.08241784220842054
    - length: 7.057922204929621
      curvature: 0.0330331561926536
    - length: 2.828822501824698
      curvature: -0.08241784220842793
    - length: 7.057922204929525
      curvature: 0.033033156192652416
    - length: 2.8288225018249054
      curvature: -0.08241784220841374
    - length: 7.05792220492941
      curvature: 0.033033156192651326
    - length: 2.8288225018248117
      curvature: -0.08241784220842054
    - length: 7.057922204929621
      curvature: 0.0330331561926536
    - length: 2.8288225018246047
      curvature: -0.08241784220843473
    - length: 7.057922204929834
      curvature: 0.033033156192655885
    - length: 2.8288225018244915
      curvature: -0.08241784220844212
    - length: 7.057922204929738
      curvature: 0.0330331561926547
    - length: 2.828822501824698
      curvature: -0.08241784220842793
    - length: 7.057922204929621
      curvature: 0.0330331561926536
    - length: 2.8288225018246047
      curvature: -0.08241784220843473
    - length: 7.057922204929834
      curvature: 0.033033156192655885
    - length: 2.8288225018244915
      curvature: -0.08241784220844212
    - length: 7.057922204929738
      curvature: 0.0330331561926547
    - length: 2.828822501824698
      curvature: -0.08241784220842793
    - length: 7.0579222049298584
      curvature: 0.033033156192654504
    - length: 2.82882250182435
      curvature: -0.0824178422084522
    - length: 7.057922204930095
      curvature: 0.03303315619265869
    - length: 2.8288225018239928
      curvature: -0.08241784220847202
    - length: 7.057922204930274
      curvature: 0.03303315619266049
    - length: 2.8288225018243214
      curvature: -0.08241784220845838
    - length: 7.057922204930095
      curvature: 0.03303315619265869
    - length: 2.828822501824236
      curvature: -0.0824178422084596
    - length: 7.057922204929997
      curvature: 0.03303315619265751
    - length: 2.82882250182453
      curvature: -0.0824178422084391
    - length: 7.057922204929589
      curvature: 0.03303315619265312
    - length: 2.828822501824748
      curvature: -0.0824178422084249
    - length: 7.057922204929775
      curvature: 0.03303315619265541
    - length: 2.82882250182435
      curvature: -0.0824178422084522
    - length: 7.057922204929997
      curvature: 0.03303315619265751
    - length: 2.82882250182453
      curvature: -0.0824178422084391
    - length: 7.057922204929589
      curvature: 0.03303315619265312
    - length: 2.828822501824748
      curvature: -0.0824178422084249
    - length: 7.057922204929775
      curvature: 0.03303315619265541
    - length: 2.82882250182435
      curvature: -0.0824178422084522
    origin:
      x: -517.8898647462547
      "y": 170.58534161200413
      heading: 2.8298782199470063
vehicles:
- id: 0
  lane: 2
  route: null
  s: 138.46860150281415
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
  intentions: false
- id: 1
  lane: 2
  route: null
  s: 47.38508556221287
  speed: 11.102413510599499
  desired_speed: 12.33601501177722
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 190.42648940400218
  speed: 10.965816999406194
  desired_speed: 12.184241110451326
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 215.37026045412642
  speed: 12.986864357093959
  desired_speed: 14.429849285659953
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 3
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
- id: 5
  lane: 3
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
- id: 6
  lane: 3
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
