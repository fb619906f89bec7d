name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 13 lanelets, seed 5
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
  lane: 2
  route: null
  s: 5.275923016732309
  speed: 27.870861570168707
  desired_speed: 30.967623966854116
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 87.28751784417315
  speed: 30.195902794288642
  desired_speed: 33.55100310476516
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 225.3260418224077
  speed: 25.97703420158765
  desired_speed: 28.863371335097387
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 386.755331610713
  speed: 30.456763742619685
  desired_speed: 33.84084860291076
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 449.78703315883286
  speed: 31.50672806803066
  desired_speed: 35.00747563114518
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 564.5292323770175
  speed: 30.520125984275616
  desired_speed: 33.91125109363957
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 642.9857625627809
  speed: 28.528778522889148
  desired_speed: 31.698642803210163
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 713.3615544790464
  speed: 30.96461196043682
  desired_speed: 34.405124400485356
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 796.5360070630359
  speed: 30.003419079247138
  desired_speed: 33.3371323102746
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 870.3190776609983
  speed: 26.13851962891133
  desired_speed: 29.042799587679255
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 939.9708766821444
  speed: 29.03892416099222
  desired_speed: 32.26547128999135
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1002.6813712499445
  speed: 30.770116849808986
  desired_speed: 34.18901872200998
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1090.2693788912732
  speed: 31.37529405306214
  desired_speed: 34.86143783673571
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 85.08421043326649
  speed: 28.851722255735236
  desired_speed: 32.05746917303915
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 139.54733377573456
  speed: 30.682353357793566
  desired_speed: 34.09150373088174
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 212.4324440651306
  speed: 31.393847595740795
  desired_speed: 34.88205288415644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 267.9086827873114
  speed: 31.188835355995337
  desired_speed: 34.654261506661484
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 383.11487380168086
  speed: 30.466575099139057
  desired_speed: 33.851750110154505
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 483.0599018726344
  speed: 25.920927378083125
  desired_speed: 28.80103042009236
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 536.6236773113338
  speed: 29.25762675347379
  desired_speed: 32.50847417052643
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 665.424370966082
  speed: 32.67414129690661
  desired_speed: 36.30460144100734
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 800.2046686683357
  speed: 28.124513992081756
  desired_speed: 31.24945999120195
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 859.8664438329624
  speed: 27.58774865567439
  desired_speed: 30.65305406186043
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 1165.4312841198416
  speed: 29.22102141512878
  desired_speed: 32.46780157236531
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 7.538599852541827
  speed: 31.64196776481935
  desired_speed: 35.157741960910386
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 102.02505999463821
  speed: 29.155094410379515
  desired_speed: 32.39454934486613
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 189.169311362436
  speed: 27.71588371080062
  desired_speed: 30.795426345334025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 244.1549511833317
  speed: 28.034221830131496
  desired_speed: 31.14913536681277
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 305.7833058842936
  speed: 26.856131444562862
  desired_speed: 29.840146049514292
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 415.8909407375403
  speed: 28.984711104919405
  desired_speed: 32.20523456102156
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 477.7388501806707
  speed: 32.39615100036777
  desired_speed: 35.99572333374197
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 560.739541156244
  speed: 31.852780949023426
  desired_speed: 35.39197883224825
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 695.428401765947
  speed: 28.8513138678657
  desired_speed: 32.057015408739666
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 4
  route: null
  s: 749.9316759983604
  speed: 30.379704775203685
  desired_speed: 33.75522752800409
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 4
  route: null
  s: 825.5813309441966
  speed: 27.831223595202193
  desired_speed: 30.92358177244688
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 4
  route: null
  s: 886.5506822342239
  speed: 27.957966862453222
  desired_speed: 31.064407624948025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 4
  route: null
  s: 944.3587232736606
  speed: 27.176832765021018
  desired_speed: 30.196480850023352
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 4
  route: null
  s: 1028.011097415403
  speed: 26.719047542156265
  desired_speed: 29.68783060239585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 4
  route: null
  s: 1156.2798123377588
  speed: 32.08173688697109
  desired_speed: 35.64637431885677
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 16.048682963218376
  speed: 27.48486106397603
  desired_speed: 30.538734515528922
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 94.52756179719692
  speed: 30.874097876867314
  desired_speed: 34.30455319651924
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 292.1613241843176
  speed: 25.983676572306987
  desired_speed: 28.870751747007763
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 360.5378338782281
  speed: 30.228399955227996
  desired_speed: 33.58711106136444
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 5
  route: null
  s: 528.96276050704
  speed: 26.086563279049876
  desired_speed: 28.985070310055416
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
