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
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 189.77068888520762
  speed: 26.489176123011948
  desired_speed: 29.43241791445772
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 258.12251743741035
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
  s: 360.6024022780355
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
  s: 472.48461604031723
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
  s: 565.2894083012897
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
  s: 612.2890125938541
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
  s: 656.3951964487845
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
  s: 756.8838058109937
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
  s: 940.1086470684368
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
  s: 1151.0550447880541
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
  s: 1223.7961979610038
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
  s: 1298.126258230728
  speed: 21.770913453845765
  desired_speed: 24.189903837606405
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 1
  route: null
  s: 1341.0016596846347
  speed: 21.907524384532074
  desired_speed: 24.341693760591195
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 14.175048389891476
  speed: 25.029264937728485
  desired_speed: 27.81029437525387
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 79.65642691951325
  speed: 21.491542332557536
  desired_speed: 23.879491480619485
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 130.02916123031687
  speed: 21.744396942084933
  desired_speed: 24.160441046761036
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 242.6922014841786
  speed: 22.97200806002223
  desired_speed: 25.5244534000247
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 313.47010427567056
  speed: 22.02260029425431
  desired_speed: 24.46955588250479
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 388.66042111140615
  speed: 22.80176850973933
  desired_speed: 25.33529834415481
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 433.8419315371757
  speed: 26.058471557305257
  desired_speed: 28.95385728589473
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 512.5793752213792
  speed: 21.686495573206017
  desired_speed: 24.096106192451128
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 615.5030026757224
  speed: 21.726831225919106
  desired_speed: 24.14092358435456
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 751.9183338136878
  speed: 26.959103398892616
  desired_speed: 29.954559332102907
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 2
  route: null
  s: 799.4732760460079
  speed: 22.169636842362717
  desired_speed: 24.632929824847462
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 2
  route: null
  s: 880.2220838482257
  speed: 22.766795754211895
  desired_speed: 25.296439726902104
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 2
  route: null
  s: 950.6633352831842
  speed: 25.599147441873335
  desired_speed: 28.443497157637037
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 2
  route: null
  s: 1044.8063323928661
  speed: 23.329835342154965
  desired_speed: 25.92203926906107
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 2
  route: null
  s: 1091.730823954764
  speed: 26.110859157286477
  desired_speed: 29.012065730318305
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 2
  route: null
  s: 1166.6629725362359
  speed: 21.582268493803724
  desired_speed: 23.980298326448583
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 2
  route: null
  s: 1229.6834359329623
  speed: 23.98230470715983
  desired_speed: 26.647005230177587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 2
  route: null
  s: 1357.9730507187326
  speed: 21.626831038731847
  desired_speed: 24.029812265257608
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 2
  route: null
  s: 1397.3869731424022
  speed: 26.821339510047736
  desired_speed: 29.801488344497482
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 23.25236946887661
  speed: 24.348224981360335
  desired_speed: 27.053583312622592
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 128.52052999299377
  speed: 26.330696557461483
  desired_speed: 29.256329508290534
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 3
  route: null
  s: 188.747668417536
  speed: 23.820558631525426
  desired_speed: 26.467287368361585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 3
  route: null
  s: 257.1763995083438
  speed: 23.588999407768856
  desired_speed: 26.209999341965396
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 3
  route: null
  s: 461.83725501291417
  speed: 23.655979307053876
  desired_speed: 26.284421452282086
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 3
  route: null
  s: 511.7900976783425
  speed: 26.317657247620335
  desired_speed: 29.24184138624482
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 3
  route: null
  s: 597.2864906440587
  speed: 23.011230381936894
  desired_speed: 25.56803375770766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 3
  route: null
  s: 683.4632367982488
  speed: 25.609748566852186
  desired_speed: 28.455276185391316
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 3
  route: null
  s: 750.0045149329998
  speed: 24.954306524643112
  desired_speed: 27.727007249603457
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 3
  route: null
  s: 819.4263010535622
  speed: 25.861321701015736
  desired_speed: 28.734801890017483
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 3
  route: null
  s: 1027.0179696882346
  speed: 27.467491578130705
  desired_speed: 30.519435086811892
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 3
  route: null
  s: 1076.6354914980845
  speed: 26.959603729098273
  desired_speed: 29.955115254553636
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 3
  route: null
  s: 1202.538238225457
  speed: 25.2530532539575
  desired_speed: 28.058948059952776
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 3
  route: null
  s: 1262.6433493266902
  speed: 22.704629685657725
  desired_speed: 25.227366317397472
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 3
  route: null
  s: 1385.4866888933925
  speed: 27.000911305422857
  desired_speed: 30.001012561580954
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 4
  route: null
  s: 46.582567366297624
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
  s: 127.62267742538572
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
  s: 172.4741019202545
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
  s: 274.3053686622269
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
  s: 374.7458414908742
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
  s: 581.6487151874695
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
  s: 660.3139764082529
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
  s: 912.052437356164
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
  s: 1051.0873344277754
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
  s: 1133.0989292552163
  speed: 25.165265388760155
  desired_speed: 27.96140598751128
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 58
  lane: 4
  route: null
  s: 1271.1374532334507
  speed: 21.649260303603146
  desired_speed: 24.05473367067016
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 59
  lane: 5
  route: null
  s: 28.907026946841697
  speed: 23.302090986048437
  desired_speed: 25.891212206720486
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 60
  lane: 5
  route: null
  s: 82.98030861840778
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
  s: 263.8821964307141
  speed: 21.873500217360345
  desired_speed: 24.303889130400382
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 62
  lane: 5
  route: null
  s: 319.21695951905804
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
  s: 368.76858278560024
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
  s: 431.76943893654874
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
  s: 495.5251552821337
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
  s: 560.7359821318006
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
  s: 606.6075358768289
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
  s: 650.6319776280237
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
  s: 750.6752416033997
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
  s: 851.3341129129386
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
  s: 927.8129217562173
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
  s: 1004.5834405106665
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
  s: 1059.0465638531346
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
  s: 1131.9316741425307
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
  s: 1187.4079128647115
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
  s: 1302.6141038790809
  speed: 25.39084368762249
  desired_speed: 28.212048541802766
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 77
  lane: 5
  route: null
  s: 1351.9328253995002
  speed: 23.817385541770495
  desired_speed: 26.463761713078327
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
