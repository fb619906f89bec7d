name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 5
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
- 45
- 46
- 47
- 48
- 49
- 50
- 51
- 52
- 53
- 54
- 55
- 56
- 57
- 58
- 59
- 60
- 61
- 62
- 63
- 64
- 65
- 66
- 67
- 68
- 69
- 70
- 71
- 72
- 73
- 74
- 75
- 76
road:
  highway:
    lanes: 5
    lane_width: 3.5099894261778806
    segments:
    - length: 19.55322148488722
      curvature: -0.001250063062893386
    - length: 19.551824102566272
      curvature: -0.0012501524057605777
    - length: 20.907141083750012
      curvature: 0.002518217937354364
    - length: 19.261158322394223
      curvature: -0.0021357010846765907
    - length: 20.607469238525145
      curvature: 0.0017277250628919666
    - length: 19.16980137782504
      curvature: -0.002417909652492043
    - length: 20.253539792375424
      curvature: 0.0007642375112869373
    - length: 20.287742905321508
      curvature: 0.000861732500240542
    - length: 19.89309712768997
      curvature: -0.0002538284589659088
    - length: 19.591462895223117
      curvature: -0.0011361429747950493
    - length: 20.78670607653034
      curvature: 0.0022027766288638343
    - length: 19.2585797218668
      curvature: -0.0021436475900494982
    - length: 20.64926245659808
      curvature: 0.0018387993818549688
    - length: 19.311816557900194
      curvature: -0.0019800855769853323
    - length: 20.63288223547599
      curvature: 0.0017951836129557858
    - length: 19.332788748089452
      curvature: -0.0019159063164606543
    - length: 20.622178669729085
      curvature: 0.0017666542509880972
    - length: 19.298649555061683
      curvature: -0.002020458139095882
    - length: 20.667268618311315
      curvature: 0.0018866602204331473
    - length: 19.29864955506012
      curvature: -0.0020204581391007393
    - length: 20.598078971927134
      curvature: 0.001702306838889295
    - length: 19.342988512775694
      curvature: -0.0018847446182454956
    - length: 20.616074969345792
      curvature: 0.0017503641559467366
    - length: 19.28386647703427
      curvature: -0.002065852249739609
    - length: 20.682162689655524
      curvature: 0.0019261824569862726
    - length: 19.283866477031307
      curvature: -0.002065852249749384
    - length: 20.775807988681382
      curvature: 0.0021737560849106516
    - length: 19.409089895613906
      curvature: -0.0016836300525611596
    - length: 20.55607465947053
      curvature: 0.001589687115967496
    - length: 19.409089895615242
      curvature: -0.0016836300525563822
    - length: 20.556074659472372
      curvature: 0.001589687115971755
    - length: 19.22925559433004
      curvature: -0.0022339547561185035
    - length: 20.685018835523632
      curvature: 0.0019337545199381956
    - length: 19.281031886770243
      curvature: -0.002074564727821293
    - length: 20.685018835525213
      curvature: 0.001933754519942411
    - length: 19.21881379534714
      curvature: -0.0022662470419576985
    - length: 20.592309278358677
      curvature: 0.0016868337140622878
    - length: 19.373086317165168
      curvature: -0.0017929926586063413
    - length: 20.59230927836188
      curvature: 0.0016868337140708667
    - length: 19.373086317161988
      curvature: -0.0017929926586160339
    - length: 20.79971288992793
      curvature: 0.0022361304967913284
    - length: 19.193871899276903
      curvature: -0.0023437819805404146
    - length: 20.772884555919532
      curvature: 0.002165623699161055
    - length: 19.193871899279845
      curvature: -0.0023437819805306338
    - length: 20.69912381977552
      curvature: 0.0019712341477480222
    - length: 19.19523476462743
      curvature: -0.0023395526355619867
    - length: 20.771510015249817
      curvature: 0.0021620123934583757
    - length: 19.195234764627664
      curvature: -0.0023395526355619424
    - length: 20.78434914224367
      curvature: 0.002195766338996322
    - length: 19.32881177322227
      curvature: -0.001928065892949443
    - length: 20.63688735051696
      curvature: 0.0018058548316035822
    - length: 19.328811773222256
      curvature: -0.001928065892949486
    - length: 20.636887350517195
      curvature: 0.001805854831603581
    - length: 19.328811773222032
      curvature: -0.0019280658929494872
    - length: 20.63688735051718
      curvature: 0.0018058548316035434
    - length: 19.615297341043384
      curvature: -0.0010652527396901904
    - length: 20.36977760518078
      curvature: 0.0010844491707619661
    - length: 19.594421346954352
      curvature: -0.0011273611014788608
    - length: 20.36977760518054
      curvature: 0.0010844491707619492
    - length: 19.594421346954352
      curvature: -0.0011273611014788608
    - length: 20.36977760518054
      curvature: 0.0010844491707619492
    - length: 19.594421346954352
      curvature: -0.0011273611014788608
    - length: 20.93090307140473
      curvature: 0.002578308124137975
    - length: 19.107433609286396
      curvature: -0.0026133183285896714
    - length: 20.860104936242124
      curvature: 0.0023937466573671438
    - length: 19.107433609286222
      curvature: -0.002613318328589538
    - length: 20.860104936241846
      curvature: 0.0023937466573670306
    - length: 19.10743360928484
      curvature: -0.0026133183285944332
    - length: 20.99753916833859
      curvature: 0.002749453209985265
    - length: 19.077405773663664
      curvature: -0.002707552953916026
    origin:
      x: 589.1265621775564
      "y": -5874.9908128156585
      heading: 0.04056065457300058
    lane_extents:
    - lane: 0
      from: 202.9758613426516
      to: .inf
vehicles:
- id: 0
  lane: 5
  route: null
  s: 208.15647761844093
  speed: 22.224000000000004
  desired_speed: 27.78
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
  s: 291.49371431710875
  speed: 27.368283361655642
  desired_speed: 30.409203735172934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 349.1086006868643
  speed: 25.334143105072826
  desired_speed: 28.149047894525363
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 451.58848552748947
  speed: 25.588011287370446
  desired_speed: 28.43112365263383
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 563.4706992897711
  speed: 23.505371439717102
  desired_speed: 26.117079377463448
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 656.2754915507435
  speed: 23.14174814276113
  desired_speed: 25.71305349195681
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 703.2750958433079
  speed: 24.697058486033665
  desired_speed: 27.44117609559296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 747.3812796982384
  speed: 26.42569147546923
  desired_speed: 29.36187941718803
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 847.8698890604476
  speed: 23.182583071239534
  desired_speed: 25.758425634710594
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 1031.0947303178907
  speed: 22.30603485162768
  desired_speed: 24.784483168475198
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 1242.041128037508
  speed: 21.30711092279204
  desired_speed: 23.674567691991157
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 1314.7822812104578
  speed: 22.6106212526544
  desired_speed: 25.122912502949333
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 1389.1123414801818
  speed: 21.770913453845765
  desired_speed: 24.189903837606405
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 6.358339972156046
  speed: 23.828141359478995
  desired_speed: 26.475712621643325
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 100.67041131615264
  speed: 26.774085885928553
  desired_speed: 29.74898431769839
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 149.97494201437573
  speed: 26.837353303612023
  desired_speed: 29.819281448457804
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 207.47408102282225
  speed: 21.491542332557536
  desired_speed: 23.879491480619485
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 257.84681533362584
  speed: 21.744396942084933
  desired_speed: 24.160441046761036
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 370.50985558748755
  speed: 22.97200806002223
  desired_speed: 25.5244534000247
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 441.2877583789795
  speed: 22.02260029425431
  desired_speed: 24.46955588250479
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 516.4780752147151
  speed: 22.80176850973933
  desired_speed: 25.33529834415481
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 561.6595856404847
  speed: 26.058471557305257
  desired_speed: 28.95385728589473
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 640.3970293246882
  speed: 21.686495573206017
  desired_speed: 24.096106192451128
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 743.3206567790314
  speed: 21.726831225919106
  desired_speed: 24.14092358435456
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 2
  route: null
  s: 879.7359879169968
  speed: 26.959103398892616
  desired_speed: 29.954559332102907
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 2
  route: null
  s: 927.2909301493169
  speed: 22.169636842362717
  desired_speed: 24.632929824847462
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 2
  route: null
  s: 1008.0397379515347
  speed: 22.766795754211895
  desired_speed: 25.296439726902104
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 2
  route: null
  s: 1078.4809893864933
  speed: 25.599147441873335
  desired_speed: 28.443497157637037
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 2
  route: null
  s: 1172.6239864961751
  speed: 23.329835342154965
  desired_speed: 25.92203926906107
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 2
  route: null
  s: 1219.548478058073
  speed: 26.110859157286477
  desired_speed: 29.012065730318305
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 2
  route: null
  s: 1294.4806266395449
  speed: 21.582268493803724
  desired_speed: 23.980298326448583
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 2
  route: null
  s: 1357.5010900362713
  speed: 23.98230470715983
  desired_speed: 26.647005230177587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 8.82661425036727
  speed: 24.05137288139816
  desired_speed: 26.723747645997953
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 65.10416277514155
  speed: 24.15847870730425
  desired_speed: 26.842754119226946
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 175.95712852200427
  speed: 24.348224981360335
  desired_speed: 27.053583312622592
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 3
  route: null
  s: 281.2252890461214
  speed: 26.330696557461483
  desired_speed: 29.256329508290534
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 3
  route: null
  s: 341.4524274706637
  speed: 23.820558631525426
  desired_speed: 26.467287368361585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 3
  route: null
  s: 409.88115856147147
  speed: 23.588999407768856
  desired_speed: 26.209999341965396
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 3
  route: null
  s: 614.5420140660418
  speed: 23.655979307053876
  desired_speed: 26.284421452282086
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 3
  route: null
  s: 664.4948567314701
  speed: 26.317657247620335
  desired_speed: 29.24184138624482
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 3
  route: null
  s: 749.9912496971864
  speed: 23.011230381936894
  desired_speed: 25.56803375770766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 3
  route: null
  s: 836.1679958513764
  speed: 25.609748566852186
  desired_speed: 28.455276185391316
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 3
  route: null
  s: 902.7092739861274
  speed: 24.954306524643112
  desired_speed: 27.727007249603457
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 3
  route: null
  s: 972.1310601066898
  speed: 25.861321701015736
  desired_speed: 28.734801890017483
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 3
  route: null
  s: 1179.7227287413623
  speed: 27.467491578130705
  desired_speed: 30.519435086811892
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 3
  route: null
  s: 1229.3402505512122
  speed: 26.959603729098273
  desired_speed: 29.955115254553636
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 3
  route: null
  s: 1355.2429972785847
  speed: 25.2530532539575
  desired_speed: 28.058948059952776
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 4
  route: null
  s: 45.71484718541521
  speed: 22.794327427386822
  desired_speed: 25.327030474874245
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 4
  route: null
  s: 185.10416833675143
  speed: 22.884260692704125
  desired_speed: 25.426956325226804
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 49
  lane: 4
  route: null
  s: 266.14427839583954
  speed: 21.950324649919033
  desired_speed: 24.389249611021146
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 50
  lane: 4
  route: null
  s: 310.99570289070834
  speed: 26.7161090378781
  desired_speed: 29.68456559764233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 51
  lane: 4
  route: null
  s: 412.82696963268074
  speed: 25.094338227596374
  desired_speed: 27.88259803066264
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 52
  lane: 4
  route: null
  s: 513.2674424613281
  speed: 21.552074995999714
  desired_speed: 23.946749995555237
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 53
  lane: 4
  route: null
  s: 720.1703161579234
  speed: 26.93180811425282
  desired_speed: 29.924231238058688
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 54
  lane: 4
  route: null
  s: 798.8355773787067
  speed: 27.115300536955125
  desired_speed: 30.128111707727918
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 55
  lane: 4
  route: null
  s: 1050.574038326618
  speed: 21.91124313632171
  desired_speed: 24.34582570702412
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 56
  lane: 4
  route: null
  s: 1189.6089353982293
  speed: 23.2275760325786
  desired_speed: 25.80841781397622
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 57
  lane: 4
  route: null
  s: 1271.62053022567
  speed: 25.165265388760155
  desired_speed: 27.96140598751128
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 58
  lane: 5
  route: null
  s: 8.555384530188281
  speed: 22.228341317601764
  desired_speed: 24.698157019557517
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 59
  lane: 5
  route: null
  s: 59.188575984165546
  speed: 24.86536743862467
  desired_speed: 27.628186042916298
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 60
  lane: 5
  route: null
  s: 145.35672999903608
  speed: 21.890945920499615
  desired_speed: 24.323273244999573
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 61
  lane: 5
  route: null
  s: 304.33879669210876
  speed: 23.059952218427213
  desired_speed: 25.622169131585792
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 62
  lane: 5
  route: null
  s: 381.5933808996864
  speed: 22.864804082751583
  desired_speed: 25.40533786972398
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 63
  lane: 5
  route: null
  s: 431.1450041662286
  speed: 24.300953425378307
  desired_speed: 27.00105936153145
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 64
  lane: 5
  route: null
  s: 494.1458603171771
  speed: 25.194366298762176
  desired_speed: 27.993740331957973
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 65
  lane: 5
  route: null
  s: 557.9015766627621
  speed: 22.62182307945577
  desired_speed: 25.135358977173077
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 66
  lane: 5
  route: null
  s: 623.112403512429
  speed: 25.671974735855077
  desired_speed: 28.524416373172308
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 67
  lane: 5
  route: null
  s: 668.9839572574573
  speed: 22.492694797406145
  desired_speed: 24.99188310822905
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 68
  lane: 5
  route: null
  s: 713.0083990086521
  speed: 25.075584353541164
  desired_speed: 27.861760392823513
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 69
  lane: 5
  route: null
  s: 813.0516629840281
  speed: 25.71892498614745
  desired_speed: 28.57658331794161
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 70
  lane: 5
  route: null
  s: 913.710534293567
  speed: 26.952044463585057
  desired_speed: 29.946716070650062
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 71
  lane: 5
  route: null
  s: 990.1893431368457
  speed: 26.448228464156315
  desired_speed: 29.38692051572924
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 72
  lane: 5
  route: null
  s: 1066.9598618912948
  speed: 24.045025327929743
  desired_speed: 26.716694808810825
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 73
  lane: 5
  route: null
  s: 1121.422985233763
  speed: 25.57067328838516
  desired_speed: 28.41185920931684
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 74
  lane: 5
  route: null
  s: 1194.3080955231592
  speed: 26.16363258629038
  desired_speed: 29.070702873655975
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 75
  lane: 5
  route: null
  s: 1249.78433424534
  speed: 25.99277538568651
  desired_speed: 28.88086153965168
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 76
  lane: 5
  route: null
  s: 1364.9905252597093
  speed: 25.39084368762249
  desired_speed: 28.212048541802766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
