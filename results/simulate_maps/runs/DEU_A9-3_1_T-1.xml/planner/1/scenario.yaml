name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 1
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
  lane: 4
  route: null
  s: 208.28883294106095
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
  s: 294.67025816633395
  speed: 22.095995750600864
  desired_speed: 24.551106389556516
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 339.46027589675333
  speed: 26.021735032367012
  desired_speed: 28.913038924852234
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 431.3117304984978
  speed: 26.53845516593
  desired_speed: 29.487172406588886
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 543.0870065829735
  speed: 26.023836845110072
  desired_speed: 28.915374272344522
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 668.7086461547718
  speed: 26.862083235903917
  desired_speed: 29.846759151004353
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 716.7516529480793
  speed: 27.493531132986462
  desired_speed: 30.548367925540514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 792.932104744498
  speed: 25.135525348465627
  desired_speed: 27.92836149829514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 837.2425102966849
  speed: 24.601774198307627
  desired_speed: 27.33530466478625
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 945.1898775703039
  speed: 26.560306037782908
  desired_speed: 29.511451153092118
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 992.6111331579484
  speed: 22.975120382996977
  desired_speed: 25.527911536663307
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 1036.3016009032683
  speed: 26.0693633032802
  desired_speed: 28.965959225866886
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 1144.512720183293
  speed: 25.247157936407383
  desired_speed: 28.052397707119315
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 1
  route: null
  s: 1213.6288810297715
  speed: 21.487856719508855
  desired_speed: 23.875396355009837
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 1
  route: null
  s: 1336.0019937211018
  speed: 23.778435600121778
  desired_speed: 26.420484000135307
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 28.985123192893578
  speed: 26.73385034307458
  desired_speed: 29.704278158971753
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 85.76115286442705
  speed: 25.170639206355265
  desired_speed: 27.967376895950295
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 131.19792797892197
  speed: 26.047030420269763
  desired_speed: 28.94114491141085
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 219.66247170148756
  speed: 24.993426717811918
  desired_speed: 27.77047413090213
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 302.06879637088105
  speed: 24.01035842808001
  desired_speed: 26.67817603120001
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 347.0775950342377
  speed: 24.399196494357515
  desired_speed: 27.110218327063905
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 515.9581966666462
  speed: 27.384749980931513
  desired_speed: 30.427499978812794
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 622.444859406468
  speed: 24.139217139717935
  desired_speed: 26.821352377464372
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 679.1703064458337
  speed: 25.40264714134852
  desired_speed: 28.225163490387246
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 2
  route: null
  s: 773.7434276803956
  speed: 22.946338468655945
  desired_speed: 25.495931631839937
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 2
  route: null
  s: 851.923760072323
  speed: 26.37346466480106
  desired_speed: 29.303849627556733
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 2
  route: null
  s: 1012.2753604058095
  speed: 21.46459991936023
  desired_speed: 23.84955546595581
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 2
  route: null
  s: 1076.275020100154
  speed: 24.037133571095275
  desired_speed: 26.70792619010586
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 2
  route: null
  s: 1120.6734986966505
  speed: 22.514793402797626
  desired_speed: 25.016437114219585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 2
  route: null
  s: 1162.874355524262
  speed: 24.127111152253292
  desired_speed: 26.807901280281435
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 2
  route: null
  s: 1222.676155984038
  speed: 24.23201304909232
  desired_speed: 26.924458943435912
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 2
  route: null
  s: 1318.6106690959382
  speed: 24.6193293307666
  desired_speed: 27.354810367518443
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 45.77804108773257
  speed: 24.029502196180378
  desired_speed: 26.699446884644864
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 113.6563697794695
  speed: 21.930926499819908
  desired_speed: 24.36769611091101
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 180.92844338009766
  speed: 27.10403987908087
  desired_speed: 30.115599865645407
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 3
  route: null
  s: 259.0454084905309
  speed: 23.838908842807413
  desired_speed: 26.487676492008237
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 3
  route: null
  s: 411.95872720509544
  speed: 22.6594544567482
  desired_speed: 25.177171618609112
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 3
  route: null
  s: 522.4902264601731
  speed: 26.59201406632919
  desired_speed: 29.546682295921322
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 3
  route: null
  s: 783.2314430070905
  speed: 24.034168106907998
  desired_speed: 26.704631229897775
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 3
  route: null
  s: 829.9972940236273
  speed: 24.097524052998068
  desired_speed: 26.77502672555341
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 3
  route: null
  s: 883.6968521787691
  speed: 26.506367319797835
  desired_speed: 29.451519244219817
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 3
  route: null
  s: 934.4070629407612
  speed: 23.158780134459757
  desired_speed: 25.731977927177507
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 3
  route: null
  s: 989.2521068064345
  speed: 21.87905305358691
  desired_speed: 24.3100589484299
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 3
  route: null
  s: 1113.7175112600178
  speed: 24.810545468405365
  desired_speed: 27.56727274267263
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 3
  route: null
  s: 1221.8092669083285
  speed: 26.52900284904522
  desired_speed: 29.476669832272467
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 4
  route: null
  s: 33.273637122546575
  speed: 23.303084298285878
  desired_speed: 25.892315886984306
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 4
  route: null
  s: 303.86307399747034
  speed: 22.46847179400834
  desired_speed: 24.964968660009266
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 4
  route: null
  s: 378.0852524250204
  speed: 25.36378659596435
  desired_speed: 28.181985106627053
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 4
  route: null
  s: 515.2551973494294
  speed: 24.62390176449257
  desired_speed: 27.359890849436187
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 49
  lane: 4
  route: null
  s: 582.9905723816488
  speed: 26.865435483919757
  desired_speed: 29.850483871021954
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 50
  lane: 4
  route: null
  s: 659.9675771765278
  speed: 26.8925416963643
  desired_speed: 29.880601884849224
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 51
  lane: 4
  route: null
  s: 866.09025604109
  speed: 22.45521129229514
  desired_speed: 24.95023476921682
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 52
  lane: 4
  route: null
  s: 1005.8448263118864
  speed: 26.315503326094635
  desired_speed: 29.23944814010515
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 53
  lane: 4
  route: null
  s: 1085.2077786402724
  speed: 25.84138706766156
  desired_speed: 28.712652297401732
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 54
  lane: 4
  route: null
  s: 1143.587197260812
  speed: 23.78523711976373
  desired_speed: 26.42804124418192
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 55
  lane: 4
  route: null
  s: 1266.3924972795976
  speed: 23.213319190053536
  desired_speed: 25.792576877837263
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 56
  lane: 4
  route: null
  s: 1313.9585790023996
  speed: 23.118061000824024
  desired_speed: 25.686734445360027
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 57
  lane: 4
  route: null
  s: 1368.9739880650686
  speed: 24.66348148480902
  desired_speed: 27.403868316454464
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 58
  lane: 5
  route: null
  s: 7.496618874492477
  speed: 25.10480705831062
  desired_speed: 27.89423006478958
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 59
  lane: 5
  route: null
  s: 83.1762416639249
  speed: 22.51593406055172
  desired_speed: 25.017704511724133
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 60
  lane: 5
  route: null
  s: 135.62527777476964
  speed: 21.915855844856406
  desired_speed: 24.35095093872934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 61
  lane: 5
  route: null
  s: 280.20517912266973
  speed: 25.685215365526588
  desired_speed: 28.53912818391843
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 62
  lane: 5
  route: null
  s: 398.9550020893621
  speed: 26.5737131428626
  desired_speed: 29.526347936514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 63
  lane: 5
  route: null
  s: 505.7161927373706
  speed: 27.494703325179504
  desired_speed: 30.54967036131056
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 64
  lane: 5
  route: null
  s: 633.5365730581594
  speed: 21.749896106474644
  desired_speed: 24.16655122941627
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 65
  lane: 5
  route: null
  s: 689.914754483249
  speed: 22.221610840609394
  desired_speed: 24.690678711788216
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 66
  lane: 5
  route: null
  s: 750.7887187638006
  speed: 21.45810195135172
  desired_speed: 23.842335501501907
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 67
  lane: 5
  route: null
  s: 805.3136409361487
  speed: 25.850286903151904
  desired_speed: 28.722541003502116
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 68
  lane: 5
  route: null
  s: 884.7161467966363
  speed: 24.321342624389306
  desired_speed: 27.023714027099228
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 69
  lane: 5
  route: null
  s: 972.7690940320915
  speed: 22.31073025971875
  desired_speed: 24.789700288576388
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 70
  lane: 5
  route: null
  s: 1053.6301146930386
  speed: 25.409643441496417
  desired_speed: 28.23293715721824
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 71
  lane: 5
  route: null
  s: 1107.5759266088387
  speed: 26.176795966781686
  desired_speed: 29.08532885197965
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 72
  lane: 5
  route: null
  s: 1186.1297119445683
  speed: 27.11139346789321
  desired_speed: 30.12377051988134
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
