name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 13 lanelets, seed 4
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 4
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
    lane_width: 3.749988470908337
    segments:
    - length: 40.10026245824299
      curvature: 0.0006650717429319425
    - length: 20.049882825609036
      curvature: 0.0006644193933756965
    - length: 20.050549158867742
      curvature: 0.0006661667085964513
    - length: 20.04962683767811
      curvature: 0.0006637472746973134
    - length: 20.050569618685326
      curvature: 0.0006662215845507566
    - length: 20.04952851641141
      curvature: 0.0006634893678498466
    - length: 20.050799679383708
      curvature: 0.0006668250432186231
    - length: 20.049420186977972
      curvature: 0.0006632053926277458
    - length: 20.050770601479442
      curvature: 0.0006667491811693558
    - length: 20.049366850632296
      curvature: 0.0006630655318320749
    - length: 20.050923603273308
      curvature: 0.0006671508160304495
    - length: 20.049225305326022
      curvature: 0.0006626940138367264
    - length: 20.0510861250773
      curvature: 0.000667577297954875
    - length: 20.04892088998811
      curvature: 0.0006618948534437255
    - length: 20.05143405888147
      curvature: 0.0006684879210673353
    - length: 20.048761330333743
      curvature: 0.0006614749732379585
    - length: 20.051544112199096
      curvature: 0.0006687769922226638
    - length: 20.04863586057113
      curvature: 0.0006611473475157
    - length: 20.051599181960995
      curvature: 0.000668922905234192
    - length: 20.048508714255714
      curvature: 0.0006608149618504464
    - length: 20.051644750722012
      curvature: 0.0006690420790894076
    - length: 20.048748544420366
      curvature: 0.0006614433332344622
    - length: 20.05132252191409
      curvature: 0.0006681979281050981
    - length: 20.048872466335464
      curvature: 0.00066176851961576
    - length: 20.05141543209007
      curvature: 0.0006684396928227635
    - length: 20.04881467303789
      curvature: 0.0006616159765894415
    - length: 20.051445201540908
      curvature: 0.0006685182849158289
    - length: 20.048509898420264
      curvature: 0.0006608171022263529
    - length: 20.051972365842794
      curvature: 0.00066990096963278
    - length: 20.04823695203074
      curvature: 0.0006601014452168501
    - length: 20.051909037943414
      curvature: 0.0006697365865319286
    - length: 20.048211123183492
      curvature: 0.0006600334581530712
    - length: 20.05212769363057
      curvature: 0.0006703093828392907
    - length: 20.04801453637768
      curvature: 0.0006595178440402573
    - length: 20.052017635262803
      curvature: 0.0006700196309842224
    - length: 20.048504138815257
      curvature: 0.0006608006831329039
    - length: 20.05149627968578
      curvature: 0.0006686516320736496
    - length: 20.048825458506712
      curvature: 0.0006616444253182583
    - length: 20.051408829317896
      curvature: 0.0006684234324007643
    - length: 20.04873503908621
      curvature: 0.0006614076811290923
    - length: 20.051565546816597
      curvature: 0.0006688340283108787
    - length: 20.04859937077553
      curvature: 0.0006610523065147617
    - length: 20.051535388355465
      curvature: 0.0006687545091083526
    - length: 20.048648823986884
      curvature: 0.0006611816714546844
    - length: 20.05159189773813
      curvature: 0.0006689022512934454
    - length: 20.04869500735519
      curvature: 0.0006613017622172829
    - length: 20.05150469904842
      curvature: 0.000668673920334785
    - length: 20.048818911091388
      curvature: 0.0006616282178019804
    - length: 20.05116347500856
      curvature: 0.0006677792233029215
    - length: 20.04918265852204
      curvature: 0.0006625819505002308
    - length: 20.050989477420075
      curvature: 0.0006673224877392228
    - length: 20.04920191967992
      curvature: 0.0006626325320319129
    - length: 20.051100409244874
      curvature: 0.0006676134610763855
    - length: 20.04897711780407
      curvature: 0.0006620428004113665
    - length: 20.051305054386564
      curvature: 0.0006681496302535779
    - length: 20.04900276293328
      curvature: 0.0006621097966939526
    - length: 20.051116353007593
      curvature: 0.0006676553637976609
    - length: 20.0491462383654
      curvature: 0.0006624865528450986
    - length: 20.0509147810828
      curvature: 0.0006671264700182719
    origin:
      x: -0.000010654249279297447
      "y": -3.749942354538657
      heading: -5.68228375204434e-7
    lane_extents:
    - lane: 0
      from: 100.24982100453596
      to: 350.8750504164044
    - lane: 4
      from: -.inf
      to: 902.2492921581307
vehicles:
- id: 0
  lane: 3
  route: null
  s: 5.031378298148383
  speed: 26.66666666666667
  desired_speed: 33.333333333333336
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 184.43355202280026
  speed: 18.721664829390477
  desired_speed: 20.80184981043386
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 22.743235199065126
  speed: 27.963770473373373
  desired_speed: 31.070856081525967
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 107.59762809161464
  speed: 25.587692061256977
  desired_speed: 28.430768956952196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 157.40530600129935
  speed: 27.441606515944006
  desired_speed: 30.49067390660445
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 220.43181391086722
  speed: 31.614744651553927
  desired_speed: 35.12749405728214
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 287.3945587958313
  speed: 32.4189825490607
  desired_speed: 36.02109172117856
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 510.2834500910992
  speed: 29.28594369782564
  desired_speed: 32.53993744202849
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 629.709927430559
  speed: 26.99124772104015
  desired_speed: 29.990275245600166
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 687.4578551620824
  speed: 26.75276504691225
  desired_speed: 29.725294496569166
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 749.2581312967146
  speed: 30.400191317387662
  desired_speed: 33.77799035265296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 827.9929855238876
  speed: 32.22718026984205
  desired_speed: 35.80797807760228
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 886.4357653443562
  speed: 26.644061589549434
  desired_speed: 29.60451287727715
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1060.0005062871874
  speed: 29.65406970529816
  desired_speed: 32.94896633922018
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1131.620545511202
  speed: 29.145156548167517
  desired_speed: 32.383507275741685
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 68.33556617360222
  speed: 30.886554267288417
  desired_speed: 34.318393630320465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 123.68225527137176
  speed: 28.21310285370018
  desired_speed: 31.347892059666865
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 244.67591779322623
  speed: 29.26135380536483
  desired_speed: 32.51261533929426
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 310.88593588411567
  speed: 31.90141255889664
  desired_speed: 35.4460139543296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 376.15538354809115
  speed: 28.22260623692137
  desired_speed: 31.358451374357074
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 434.0951550566312
  speed: 31.65400745025336
  desired_speed: 35.1711193891704
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 583.4869059825796
  speed: 29.63726505530665
  desired_speed: 32.93029450589628
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 671.1392857219213
  speed: 29.499990265088144
  desired_speed: 32.777766961209046
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 739.6544016188435
  speed: 31.008836148108205
  desired_speed: 34.454262386786894
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 828.120537102861
  speed: 27.467437176093046
  desired_speed: 30.519374640103383
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 938.6667780922156
  speed: 31.64582778811334
  desired_speed: 35.16203087568149
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 1014.5133373777305
  speed: 27.471352330087676
  desired_speed: 30.523724811208528
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 1197.2652369492016
  speed: 25.578170967137474
  desired_speed: 28.42018996348608
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 45.75370960497448
  speed: 29.843475510246904
  desired_speed: 33.15941723360767
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 135.57320019243394
  speed: 31.414218016306865
  desired_speed: 34.9046866847854
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 191.52620970508474
  speed: 31.91887266816555
  desired_speed: 35.4654140757395
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 288.31886145049685
  speed: 26.498201587497704
  desired_speed: 29.442446208330782
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 370.53999722969974
  speed: 31.407507007715736
  desired_speed: 34.89723000857304
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 514.6207351508546
  speed: 27.997133274242792
  desired_speed: 31.107925860269766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 595.985836588638
  speed: 31.863962068750094
  desired_speed: 35.40440229861122
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 4
  route: null
  s: 727.9832717325276
  speed: 28.782214054667115
  desired_speed: 31.980237838519017
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 4
  route: null
  s: 827.791468688851
  speed: 30.053072045034547
  desired_speed: 33.39230227226061
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 4
  route: null
  s: 916.7724414438316
  speed: 26.64277590684335
  desired_speed: 29.603084340937055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 4
  route: null
  s: 995.5433844681804
  speed: 29.36870847631872
  desired_speed: 32.6318983070208
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 4
  route: null
  s: 1133.0115378190485
  speed: 28.640147812834236
  desired_speed: 31.822386458704706
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 13.143780140923578
  speed: 32.97285830982377
  desired_speed: 36.636509233137524
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 70.68573416210958
  speed: 26.537976050610098
  desired_speed: 29.48664005623344
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 153.41245806400502
  speed: 27.116348608074894
  desired_speed: 30.129276231194325
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 296.96980047286655
  speed: 27.360914664287684
  desired_speed: 30.401016293652983
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 364.1465595488135
  speed: 32.200030978111805
  desired_speed: 35.777812197902
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 5
  route: null
  s: 443.3914884360668
  speed: 27.912273007484533
  desired_speed: 31.013636674982813
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 5
  route: null
  s: 579.7169808817173
  speed: 31.334136594296385
  desired_speed: 34.815707326995984
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
