name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 10 lanelets, seed 1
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
- 35
- 36
- 37
- 38
- 39
- 40
- 41
road:
  highway:
    lanes: 5
    lane_width: 3.7499878560869884
    segments:
    - length: 40.10004984436268
      curvature: 0.0006650717431721647
    - length: 20.0497767494326
      curvature: 0.0006644199883252521
    - length: 20.05044243019456
      curvature: 0.0006661655974604862
    - length: 20.04952078300993
      curvature: 0.0006637479113162487
    - length: 20.05046312384231
      curvature: 0.0006662210712146233
    - length: 20.049422764600045
      curvature: 0.0006634907841006698
    - length: 20.050692376007284
      curvature: 0.0006668224008599945
    - length: 20.049315156573172
      curvature: 0.0006632086860421868
    - length: 20.05066332149238
      curvature: 0.0006667465881150824
    - length: 20.04926106528232
      curvature: 0.0006630668345518979
    - length: 20.050816922384218
      curvature: 0.0006671497822718323
    - length: 20.049119561831592
      curvature: 0.0006626954083313987
    - length: 20.050979376427577
      curvature: 0.000667576076993232
    - length: 20.048815065540868
      curvature: 0.000661896021223638
    - length: 20.051327118592315
      curvature: 0.0006684861908723465
    - length: 20.048655784134375
      curvature: 0.0006614768540754778
    - length: 20.051437273013143
      curvature: 0.0006687755145946089
    - length: 20.048530084079193
      curvature: 0.0006611486103994604
    - length: 20.051492478381142
      curvature: 0.0006689217724702506
    - length: 20.048402798561316
      curvature: 0.0006608158450518869
    - length: 20.051538174755542
      curvature: 0.0006690412679110046
    - length: 20.04864274180643
      curvature: 0.0006614445047970955
    - length: 20.051215680315323
      curvature: 0.0006681964046143926
    - length: 20.04876679999791
      curvature: 0.0006617700377584112
    - length: 20.051308580995105
      curvature: 0.000668438132324272
    - length: 20.04870907083045
      curvature: 0.0006616176490224191
    - length: 20.051338415676767
      curvature: 0.0006685168846515908
    - length: 20.048404007556815
      curvature: 0.0006608180007617961
    - length: 20.05186590957837
      curvature: 0.0006699004290417186
    - length: 20.04813095457394
      curvature: 0.0006601020496552095
    - length: 20.051802366451792
      curvature: 0.0006697354682251943
    - length: 20.04810551689474
      curvature: 0.000660035075048035
    - length: 20.052020743885638
      curvature: 0.0006703075256801629
    - length: 20.047909035850267
      curvature: 0.0006595197234635707
    - length: 20.051910545633664
      curvature: 0.0006700173899455709
    - length: 20.04839901190228
      curvature: 0.0006608035361636081
    - length: 20.05138886062485
      curvature: 0.0006686485075004057
    - length: 20.048720512363072
      curvature: 0.0006616477454348532
    - length: 20.05130134017243
      curvature: 0.0006684201124583854
    - length: 20.048629910713228
      curvature: 0.0006614105092447067
    - length: 20.051458513821036
      curvature: 0.0006688318946067608
    - length: 20.04849373090649
      curvature: 0.0006610537786945921
    - length: 20.051428881605577
      curvature: 0.0006687537430546693
    - length: 20.04854251706429
      curvature: 0.0006611813806361964
    origin:
      x: -0.000010818619916618646
      "y": -3.7499392804318212
      heading: -5.769949307466923e-7
    lane_extents:
    - lane: 0
      from: 100.24982087178566
      to: 350.87505021188343
vehicles:
- id: 0
  lane: 4
  route: null
  s: 5.044035053364467
  speed: 26.66666666666667
  desired_speed: 33.333333333333336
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
  s: 63.26076052788905
  speed: 18.842535314219592
  desired_speed: 20.93615034913288
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 111.031784344497
  speed: 20.330478538908586
  desired_speed: 22.589420598787317
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 161.72408134659267
  speed: 18.761050496158465
  desired_speed: 20.845611662398294
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 703.4420324682934
  speed: 18.640976160535857
  desired_speed: 20.71219573392873
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 40.18750765264767
  speed: 28.086991261117873
  desired_speed: 31.20776806790875
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 382.88159003177657
  speed: 26.08824221444604
  desired_speed: 28.986935793828934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 480.3490566776089
  speed: 31.90053658203198
  desired_speed: 35.445040646702196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 547.0225343370836
  speed: 29.914859445101662
  desired_speed: 33.23873271677962
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 678.6963733767619
  speed: 29.929425818039512
  desired_speed: 33.25491757559946
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 809.7943782158916
  speed: 27.713499289080648
  desired_speed: 30.792776987867388
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 879.5585666342557
  speed: 29.14017712297252
  desired_speed: 32.37797458108058
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 37.374055721882215
  speed: 31.9183734611039
  desired_speed: 35.464859401226555
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 102.92619454388085
  speed: 27.43241491904701
  desired_speed: 30.480461021163343
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 152.22464866334386
  speed: 27.78246917335322
  desired_speed: 30.869410192614687
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 255.88183792609075
  speed: 27.85375472768603
  desired_speed: 30.94861636409559
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 326.65836635218096
  speed: 25.978414562432327
  desired_speed: 28.864905069369254
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 373.17305269798777
  speed: 27.43415885911904
  desired_speed: 30.48239873235449
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 520.7126341090898
  speed: 31.349116556789895
  desired_speed: 34.83235172976655
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 576.7485823431941
  speed: 28.445901487269946
  desired_speed: 31.606557208077717
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 664.3593960686272
  speed: 31.87494639143704
  desired_speed: 35.41660710159671
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 726.1335524539559
  speed: 32.113364035003606
  desired_speed: 35.68151559444845
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 841.4897067030232
  speed: 26.63077539657632
  desired_speed: 29.589750440640355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 147.88473438774633
  speed: 26.09778750476919
  desired_speed: 28.997541671965767
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 4
  route: null
  s: 204.26291581283584
  speed: 26.663799904738898
  desired_speed: 29.626444338598773
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 265.1368800933875
  speed: 25.74766252861977
  desired_speed: 28.608513920688633
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 319.6618022657356
  speed: 31.017862854753904
  desired_speed: 34.46429206083767
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 399.0643081262232
  speed: 29.1832764871482
  desired_speed: 32.425862763497996
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 487.1172553616785
  speed: 26.770734652890265
  desired_speed: 29.745260725433628
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 567.9782760226257
  speed: 30.48913299915577
  desired_speed: 33.87681444350641
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 621.9240879384257
  speed: 31.40964238874692
  desired_speed: 34.899602654163246
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 700.4778732741552
  speed: 32.531069675897776
  desired_speed: 36.14563297321975
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 5
  route: null
  s: 27.07884960765259
  speed: 32.9383287121751
  desired_speed: 36.59814301352789
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 5
  route: null
  s: 98.2231210597742
  speed: 27.539765248131282
  desired_speed: 30.59973916459031
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 5
  route: null
  s: 173.51785592348432
  speed: 32.64563980279139
  desired_speed: 36.272933114212655
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 232.96468955447335
  speed: 31.97479433215257
  desired_speed: 35.5275492579473
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 364.94294669330134
  speed: 26.585589281783246
  desired_speed: 29.53954364642583
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 456.58426227335417
  speed: 26.733448457846208
  desired_speed: 29.70383161982912
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 5
  route: null
  s: 524.6811359769908
  speed: 25.881918084164017
  desired_speed: 28.75768676018224
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 5
  route: null
  s: 606.1234409380621
  speed: 26.82641869270322
  desired_speed: 29.807131880781355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 674.7138859103061
  speed: 28.78445406859951
  desired_speed: 31.982726742888342
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 787.4436328119523
  speed: 29.380350356414436
  desired_speed: 32.64483372934937
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
