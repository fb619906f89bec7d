name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 13 lanelets, seed 1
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
  s: 5.0440350139323815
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
  s: 111.031784344497
  speed: 20.185895473040144
  desired_speed: 22.428772747822382
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 188.86025428458873
  speed: 17.50184229548589
  desired_speed: 19.446491439428765
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 17.24660840745249
  speed: 26.08824221444604
  desired_speed: 28.986935793828934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 114.7140750532848
  speed: 31.90053658203198
  desired_speed: 35.445040646702196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 181.38755271275951
  speed: 29.914859445101662
  desired_speed: 33.23873271677962
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 313.0613917524379
  speed: 29.929425818039512
  desired_speed: 33.25491757559946
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 444.15939659156754
  speed: 27.713499289080648
  desired_speed: 30.792776987867388
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 513.9235850099318
  speed: 29.14017712297252
  desired_speed: 32.37797458108058
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 596.9979808936046
  speed: 29.444691817950375
  desired_speed: 32.71632424216708
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 665.8114428314705
  speed: 28.73551460749548
  desired_speed: 31.928349563883867
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 762.6332957232427
  speed: 26.37893780646482
  desired_speed: 29.30993089607202
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 828.9010087120787
  speed: 25.801343029663652
  desired_speed: 28.6681589218485
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1090.3487204328294
  speed: 27.88621003506929
  desired_speed: 30.984677816743655
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1140.980385834875
  speed: 28.285258514518866
  desired_speed: 31.428065016132074
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 12.89439239412692
  speed: 31.349116556789895
  desired_speed: 34.83235172976655
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 68.93034062823136
  speed: 28.445901487269946
  desired_speed: 31.606557208077717
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 156.5411543536644
  speed: 31.87494639143704
  desired_speed: 35.41660710159671
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 218.31531073899305
  speed: 32.113364035003606
  desired_speed: 35.68151559444845
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 333.6714649880604
  speed: 26.63077539657632
  desired_speed: 29.589750440640355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 669.9693237163997
  speed: 32.219701937747445
  desired_speed: 35.79966881971938
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 729.2943679428203
  speed: 28.06212203103463
  desired_speed: 31.180135590038475
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 869.4130989148953
  speed: 25.867519162387687
  desired_speed: 28.74168795820854
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 919.2483632692592
  speed: 30.472011986112935
  desired_speed: 33.85779109568104
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 1069.7084286751328
  speed: 28.23466027516175
  desired_speed: 31.371844750179722
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 94.81734224471603
  speed: 29.1832764871482
  desired_speed: 32.425862763497996
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 182.87028948017132
  speed: 26.770734652890265
  desired_speed: 29.745260725433628
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 263.7313101411185
  speed: 30.48913299915577
  desired_speed: 33.87681444350641
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 317.6771220569185
  speed: 31.40964238874692
  desired_speed: 34.899602654163246
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 396.23090739264796
  speed: 32.531069675897776
  desired_speed: 36.14563297321975
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 612.1454071563012
  speed: 28.457137589777624
  desired_speed: 31.61904176641958
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 891.1855447274837
  speed: 31.336359417012044
  desired_speed: 34.81817713001338
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 945.1731278604632
  speed: 28.6182363008249
  desired_speed: 31.79804033424989
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 1097.7903477334728
  speed: 32.46455768798894
  desired_speed: 36.07173076443216
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 1168.063544348011
  speed: 31.800293781455952
  desired_speed: 35.33365975717328
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 7.237261878554968
  speed: 26.733448457846208
  desired_speed: 29.70383161982912
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 75.33413558219168
  speed: 25.881918084164017
  desired_speed: 28.75768676018224
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 156.77644054326288
  speed: 26.82641869270322
  desired_speed: 29.807131880781355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 5
  route: null
  s: 225.3668855155068
  speed: 28.78445406859951
  desired_speed: 31.982726742888342
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 5
  route: null
  s: 338.09663241715293
  speed: 29.380350356414436
  desired_speed: 32.64483372934937
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 491.7834715489803
  speed: 28.93140859907364
  desired_speed: 32.146009554526266
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 563.990256450655
  speed: 31.56294421139697
  desired_speed: 35.0699380126633
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 632.646775627999
  speed: 32.57458665902099
  desired_speed: 36.193985176689985
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
