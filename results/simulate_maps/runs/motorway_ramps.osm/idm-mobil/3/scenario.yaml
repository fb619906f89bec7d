name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 12 lanelets, seed 3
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
  lane: 4
  route: null
  s: 105.29395629937164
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
  s: 130.91522310342572
  speed: 21.95659649105272
  desired_speed: 24.396218323391913
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 31.571555622204173
  speed: 28.343248058846452
  desired_speed: 31.492497843162724
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 108.5102149939825
  speed: 28.333650181026478
  desired_speed: 31.481833534473864
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 221.0091877712024
  speed: 31.165721883451788
  desired_speed: 34.62857987050199
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 285.55886840819124
  speed: 28.239647525180562
  desired_speed: 31.377386139089513
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 387.39061888082915
  speed: 29.412519075904626
  desired_speed: 32.68057675100514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 461.10111811192183
  speed: 31.88393929906757
  desired_speed: 35.42659922118619
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 518.8517417194781
  speed: 31.29538019601552
  desired_speed: 34.772644662239465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 706.7118785127659
  speed: 25.794764350006933
  desired_speed: 28.66084927778548
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 847.3905214862209
  speed: 30.67904468036381
  desired_speed: 34.087827422626454
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 1129.412408131471
  speed: 30.826845582167323
  desired_speed: 34.25205064685258
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1198.4511496392154
  speed: 29.80522991958902
  desired_speed: 33.11692213287669
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 46.544038357594516
  speed: 28.838495814138188
  desired_speed: 32.04277312682021
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 158.7957146202255
  speed: 27.29981725825539
  desired_speed: 30.333130286950436
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 224.05365393487855
  speed: 30.316540241344825
  desired_speed: 33.68504471260536
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 321.7945564186378
  speed: 30.238764703264316
  desired_speed: 33.59862744807146
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 374.12421320429615
  speed: 27.345345975680356
  desired_speed: 30.38371775075595
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 473.3632688260871
  speed: 26.91009542621271
  desired_speed: 29.900106029125233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 563.8893262616731
  speed: 31.104312899615717
  desired_speed: 34.560347666239686
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 657.8186838899585
  speed: 29.037746670642303
  desired_speed: 32.26416296738034
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 732.380043465259
  speed: 29.217792170883225
  desired_speed: 32.46421352320358
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 798.0496580952614
  speed: 32.216031447846596
  desired_speed: 35.79559049760733
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 861.2544566077725
  speed: 29.291550865382995
  desired_speed: 32.54616762820333
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 911.9457665670398
  speed: 27.949879232422894
  desired_speed: 31.055421369358772
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 1034.8451869130186
  speed: 32.96580345189101
  desired_speed: 36.62867050210112
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 3
  route: null
  s: 1189.2169945582048
  speed: 28.953424964566302
  desired_speed: 32.17047218285145
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 8.153560112433588
  speed: 25.601373849540057
  desired_speed: 28.445970943933396
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 224.8337856117875
  speed: 31.637953055591343
  desired_speed: 35.15328117287927
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 297.954794238135
  speed: 29.708168935446352
  desired_speed: 33.00907659494039
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 350.59238878924396
  speed: 28.45874351210129
  desired_speed: 31.620826124556988
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 412.97762466186373
  speed: 28.594546774427624
  desired_speed: 31.771718638252914
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 503.89981987890195
  speed: 29.8832602369483
  desired_speed: 33.20362248549811
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 633.2279063927257
  speed: 31.017052484442697
  desired_speed: 34.463391649380775
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 715.3648798470203
  speed: 27.41783377990565
  desired_speed: 30.46425975545072
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 4
  route: null
  s: 766.375841358214
  speed: 32.364632849721545
  desired_speed: 35.96070316635727
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 4
  route: null
  s: 852.8406736087115
  speed: 30.70492505641181
  desired_speed: 34.11658339601312
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 4
  route: null
  s: 936.0012635099404
  speed: 27.16022850140919
  desired_speed: 30.178031668232432
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 4
  route: null
  s: 1039.1497357585943
  speed: 30.911901760117857
  desired_speed: 34.34655751124206
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 4
  route: null
  s: 1119.511111611512
  speed: 32.061818761574195
  desired_speed: 35.62424306841577
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 28.059939022188562
  speed: 27.088680203459518
  desired_speed: 30.098533559399463
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 78.56823312156232
  speed: 29.451041261089742
  desired_speed: 32.7233791789886
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 230.92139724768438
  speed: 25.79961822683924
  desired_speed: 28.66624247426582
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 379.8379463610585
  speed: 29.267944466371397
  desired_speed: 32.51993829596822
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 433.177114110083
  speed: 26.140879154719425
  desired_speed: 29.045421283021582
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 5
  route: null
  s: 486.865801000288
  speed: 28.145482215763227
  desired_speed: 31.272758017514697
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 5
  route: null
  s: 680.9655657978374
  speed: 27.592876580923903
  desired_speed: 30.658751756582113
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
