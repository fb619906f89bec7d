name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 3
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 3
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
    lanes: 5
    lane_width: 3.8392126045336936
    segments:
    - length: 12.0301293293405
      curvature: -0.03338083686337465
    - length: 12.027997792612659
      curvature: -0.033386752434777935
    - length: 11.54086527750387
      curvature: -0.036713328156425154
    - length: 9.934779850051026
      curvature: -0.05161922779427296
    - length: 19.026097817945107
      curvature: -0.001836086795650115
    - length: 18.713830337631567
      curvature: -0.002813293660484025
    - length: 20.86768248410641
      curvature: 0.002851884252010488
    - length: 18.444568050089888
      curvature: -0.0036193150751738603
    - length: 21.007273227585518
      curvature: 0.0031772308057632444
    - length: 18.418261584008704
      curvature: -0.003699321471947317
    - length: 21.032528834716647
      curvature: 0.003235610495532101
    - length: 18.419826753377414
      curvature: -0.0036945554350945615
    - length: 20.973635542338368
      curvature: 0.0030992517009275724
    - length: 18.4725659700804
      curvature: -0.003534424860277067
    - length: 20.979183902068506
      curvature: 0.0031121275595105695
    - length: 18.429817278300717
      curvature: -0.0036640990860869064
    - length: 20.961761921855064
      curvature: 0.003071656259172081
    - length: 18.489795539865614
      curvature: -0.003482316885101103
    - length: 20.904142149600766
      curvature: 0.002937320852291754
    - length: 18.526265572840913
      curvature: -0.0033723515202586348
    - length: 20.924893498127098
      curvature: 0.002985777675517313
    - length: 18.526265572839357
      curvature: -0.0033723515202639135
    - length: 21.234023439725437
      curvature: 0.003696343833842533
    - length: 18.257863836598382
      curvature: -0.004192327148227409
    - length: 21.1965099690359
      curvature: 0.003611110430095622
    - length: 18.257863836598148
      curvature: -0.004192327148227492
    - length: 21.11598409267818
      curvature: 0.003427713764465691
    - length: 18.159842338916775
      curvature: -0.004498062638131728
    - length: 21.29586892217211
      curvature: 0.0038356785833749837
    - length: 18.159842338913258
      curvature: -0.004498062638142755
    - length: 21.295868922175675
      curvature: 0.0038356785833830024
    - length: 17.981019783872412
      curvature: -0.005064542330157892
    - length: 21.421655320208338
      curvature: 0.0041168386648878785
    - length: 18.035872963019745
      curvature: -0.004889671770751319
    - length: 21.421655320208334
      curvature: 0.004116838664887859
    - length: 18.113385975827924
      curvature: -0.004643893526618539
    - length: 21.521942480223515
      curvature: 0.004338527862095556
    - length: 17.937133490782138
      curvature: -0.005205600278593006
    - length: 21.52194248022174
      curvature: 0.004338527862091628
    - length: 17.937133490780145
      curvature: -0.005205600278598702
    - length: 21.382540618947736
      curvature: 0.004029829040192216
    - length: 18.053174250709425
      curvature: -0.004834683336900049
    - length: 21.40409202103049
      curvature: 0.004077789454568194
    - length: 18.05317425071295
      curvature: -0.004834683336888854
    - length: 21.471657500141788
      curvature: 0.004227759524758937
    - length: 18.09367719046073
      curvature: -0.004706380075397088
    - length: 21.362986396048303
      curvature: 0.003986133784905229
    - length: 18.093677190464245
      curvature: -0.004706380075385983
    - length: 21.36298639604474
      curvature: 0.003986133784897262
    - length: 18.093677190467762
      curvature: -0.004706380075374875
    - length: 21.413788196455705
      curvature: 0.004099590491954352
    - length: 18.329138938974758
      curvature: -0.003972146894370936
    - length: 21.12431730839229
      curvature: 0.003446550780787851
    - length: 18.329138938976488
      curvature: -0.003972146894365531
    - length: 21.124317308394097
      curvature: 0.003446550780791921
    - length: 18.32913893897297
      curvature: -0.003972146894376353
    - length: 21.124317308395852
      curvature: 0.003446550780795999
    - length: 18.331172037114044
      curvature: -0.003965865518176933
    - length: 21.81121236424587
      curvature: 0.00496596448205752
    - length: 17.652818914457374
      curvature: -0.006135773920088169
    - length: 21.811212364242092
      curvature: 0.0049659644820499805
    - length: 17.65281891446084
      curvature: -0.0061357739200766405
    - length: 21.811212364238564
      curvature: 0.004965964482042428
    - length: 17.652818914462518
      curvature: -0.006135773920070956
    - length: 21.97040432757047
      curvature: 0.0053041190649110595
    - length: 17.607505998530804
      curvature: -0.0062868980059679275
    origin:
      x: 746.0134664402141
      "y": -5924.055015685809
      heading: 1.8227862801857633
vehicles:
- id: 0
  lane: 5
  route: null
  s: 76.81277083205887
  speed: 22.224000000000004
  desired_speed: 27.78
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 5
  route: null
  s: 165.54559420437425
  speed: 25.134199243717024
  desired_speed: 27.926888048574472
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 5
  route: null
  s: 227.3517811575063
  speed: 23.057677847590934
  desired_speed: 25.619642052878817
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 5
  route: null
  s: 300.08541835441247
  speed: 25.363184025845385
  desired_speed: 28.18131558427265
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 5
  route: null
  s: 348.3489355177735
  speed: 27.471870758196705
  desired_speed: 30.52430084244078
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 5
  route: null
  s: 414.3940250272076
  speed: 27.300699060274813
  desired_speed: 30.334110066972013
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 5
  route: null
  s: 523.3428954177976
  speed: 27.380411454369938
  desired_speed: 30.422679393744374
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 5
  route: null
  s: 578.934207174902
  speed: 22.863516144064587
  desired_speed: 25.403906826738428
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 5
  route: null
  s: 654.2688205363991
  speed: 22.419075484662816
  desired_speed: 24.910083871847572
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 5
  route: null
  s: 699.0112887211745
  speed: 25.553209369755606
  desired_speed: 28.392454855284008
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 5
  route: null
  s: 748.2096060507226
  speed: 26.884462663947872
  desired_speed: 29.8716251821643
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 5
  route: null
  s: 806.8065012306038
  speed: 25.505904398408624
  desired_speed: 28.339893776009582
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 5
  route: null
  s: 893.4239248703554
  speed: 22.251734742471385
  desired_speed: 24.724149713857095
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 5
  route: null
  s: 946.9084181626273
  speed: 24.604366006564643
  desired_speed: 27.338184451738492
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 5
  route: null
  s: 997.5391498830447
  speed: 21.80569396310387
  desired_speed: 24.22854884789319
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 5
  route: null
  s: 1122.6128046710583
  speed: 23.881762420576315
  desired_speed: 26.53529157841813
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 5
  route: null
  s: 1254.7306759177272
  speed: 22.41769958976525
  desired_speed: 24.908555099739164
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
