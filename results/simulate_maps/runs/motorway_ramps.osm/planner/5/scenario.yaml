name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 10 lanelets, seed 5
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 5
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
- 42
- 43
- 44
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
  lane: 2
  route: null
  s: 5.0187850573908195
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
  s: 112.50587915758692
  speed: 21.76048579679674
  desired_speed: 24.178317551996376
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 710.3242219434367
  speed: 21.967461501013876
  desired_speed: 24.408290556682083
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 166.72795455243113
  speed: 26.783307679528228
  desired_speed: 29.759230755031364
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 215.9190238108969
  speed: 26.671875831055637
  desired_speed: 29.635417590061817
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 266.5522152648742
  speed: 29.83605404202624
  desired_speed: 33.151171157806935
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 352.7203692797447
  speed: 26.267033741900185
  desired_speed: 29.185593046555763
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 439.9170383104258
  speed: 31.325661593482636
  desired_speed: 34.80629065942515
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 511.7024359728174
  speed: 27.669729083785956
  desired_speed: 30.74414342642884
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 588.957020180395
  speed: 27.435570053697603
  desired_speed: 30.48396672633067
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 638.5086434469372
  speed: 29.158811405541528
  desired_speed: 32.398679339490585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 701.5094995978858
  speed: 30.23082109282719
  desired_speed: 33.58980121425243
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 765.2652159434707
  speed: 27.144016174053
  desired_speed: 30.16001797117
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 830.4760427931376
  speed: 30.80390537059645
  desired_speed: 34.22656152288494
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 4.256797526075518
  speed: 31.9858632672141
  desired_speed: 35.53984807468233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 62.842380932906366
  speed: 29.03892416099222
  desired_speed: 32.26547128999135
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 125.55287550070639
  speed: 30.770116849808986
  desired_speed: 34.18901872200998
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 213.14088314203505
  speed: 31.37529405306214
  desired_speed: 34.86143783673571
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 357.00579029355345
  speed: 29.858825244529807
  desired_speed: 33.176472493922006
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 446.0105911252974
  speed: 29.490570444037715
  desired_speed: 32.76730049337524
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 506.2838110437815
  speed: 27.60706334969472
  desired_speed: 30.67451483299413
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 608.1759194031071
  speed: 32.25115315804461
  desired_speed: 35.834614620049564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 685.2289950391621
  speed: 26.739908513900307
  desired_speed: 29.71100945988923
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 756.2756416623226
  speed: 27.77463158741153
  desired_speed: 30.86070176379059
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 810.5421875370535
  speed: 28.190397083975924
  desired_speed: 31.322663426639917
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 6.770672715586801
  speed: 28.578576364015472
  desired_speed: 31.75397373779497
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 57.39697926612096
  speed: 25.920927378083125
  desired_speed: 28.80103042009236
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 110.96075470482047
  speed: 29.25762675347379
  desired_speed: 32.50847417052643
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 239.76144835956867
  speed: 32.67414129690661
  desired_speed: 36.30460144100734
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 374.54174606182227
  speed: 28.124513992081756
  desired_speed: 31.24945999120195
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 434.203521226449
  speed: 27.58774865567439
  desired_speed: 30.65305406186043
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 739.7683615133284
  speed: 29.22102141512878
  desired_speed: 32.46780157236531
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 874.9325623484516
  speed: 28.91996508712015
  desired_speed: 32.13329454124461
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 5
  route: null
  s: 24.36729606919673
  speed: 30.427418552828367
  desired_speed: 33.80824283647596
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 5
  route: null
  s: 81.07167368277402
  speed: 27.71588371080062
  desired_speed: 30.795426345334025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 136.05731350366972
  speed: 28.034221830131496
  desired_speed: 31.14913536681277
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 197.68566820463164
  speed: 26.856131444562862
  desired_speed: 29.840146049514292
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 307.7933030578783
  speed: 28.984711104919405
  desired_speed: 32.20523456102156
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 5
  route: null
  s: 369.6412125010086
  speed: 32.39615100036777
  desired_speed: 35.99572333374197
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 5
  route: null
  s: 452.6419034765819
  speed: 31.852780949023426
  desired_speed: 35.39197883224825
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 587.3307640862848
  speed: 28.8513138678657
  desired_speed: 32.057015408739666
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 641.8340383186983
  speed: 30.379704775203685
  desired_speed: 33.75522752800409
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 717.4836932645344
  speed: 27.831223595202193
  desired_speed: 30.92358177244688
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 778.4530445545618
  speed: 27.957966862453222
  desired_speed: 31.064407624948025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 836.2610855939986
  speed: 27.176832765021018
  desired_speed: 30.196480850023352
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
