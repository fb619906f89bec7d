name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 4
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
  lane: 3
  route: null
  s: 208.42315437441718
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
  s: 270.6905593505972
  speed: 26.25902544893422
  desired_speed: 29.176694943260244
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 386.00134358614827
  speed: 27.344578572130246
  desired_speed: 30.382865080144718
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 623.4475927258571
  speed: 24.745483595757882
  desired_speed: 27.494981773064314
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 779.5128130847597
  speed: 26.792422437577713
  desired_speed: 29.769358263975235
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 848.067203210958
  speed: 27.3656686468374
  desired_speed: 30.406298496486
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 938.2876196754939
  speed: 21.495269227473305
  desired_speed: 23.883632474970337
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 985.3185137967442
  speed: 26.060777365568782
  desired_speed: 28.956419295076426
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 1034.7807295178222
  speed: 21.31064229330012
  desired_speed: 23.678491437000133
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 1124.1932774710353
  speed: 22.232647913940863
  desired_speed: 24.70294212660096
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 1165.6759814231061
  speed: 23.620712692406663
  desired_speed: 26.24523632489629
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 1324.2282469105505
  speed: 26.697425638754144
  desired_speed: 29.663806265282382
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 29.693003116761464
  speed: 26.8973451879437
  desired_speed: 29.88593909771522
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 114.4714942530628
  speed: 23.057336256011435
  desired_speed: 25.619262506679373
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 167.86597447349402
  speed: 21.558966262645093
  desired_speed: 23.95440695849455
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 210.20624427070064
  speed: 23.14332449300669
  desired_speed: 25.714804992229656
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 277.39048633807954
  speed: 25.638858830018208
  desired_speed: 28.487620922242453
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 369.8494390390865
  speed: 22.92504367641455
  desired_speed: 25.47227075157172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 520.4041939511391
  speed: 26.092793756623685
  desired_speed: 28.991993062915206
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 572.8493896630099
  speed: 25.91566402564045
  desired_speed: 28.79518225071161
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 718.5745884451746
  speed: 25.51682248427316
  desired_speed: 28.352024982525734
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 826.3790386103831
  speed: 23.256244343557388
  desired_speed: 25.84027149284154
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 916.7609628465688
  speed: 21.84615672263465
  desired_speed: 24.273507469594055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 1031.309307634684
  speed: 25.117873571672675
  desired_speed: 27.90874841296964
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 2
  route: null
  s: 1079.4335793480257
  speed: 25.78601375647801
  desired_speed: 28.651126396086678
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 2
  route: null
  s: 1163.2202954296415
  speed: 26.589906183450452
  desired_speed: 29.544340203833833
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 2
  route: null
  s: 1271.1744827615958
  speed: 24.349420913185682
  desired_speed: 27.05491212576187
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 2
  route: null
  s: 1337.474671333921
  speed: 27.008900009649533
  desired_speed: 30.00988889961059
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 3
  route: null
  s: 21.5642060133173
  speed: 26.63890008798731
  desired_speed: 29.598777875541455
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 81.86808694398106
  speed: 23.803261375409697
  desired_speed: 26.448068194899662
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 268.7863098362484
  speed: 26.18434595250042
  desired_speed: 29.093717725000463
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 3
  route: null
  s: 371.260742285438
  speed: 24.435469990179836
  desired_speed: 27.15052221131093
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 451.81704079413726
  speed: 25.854369256611683
  desired_speed: 28.727076951790757
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 534.8974023136799
  speed: 24.257773026171186
  desired_speed: 26.953081140190207
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 651.4014467259835
  speed: 24.081065202722
  desired_speed: 26.756739114135556
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 3
  route: null
  s: 735.2869695830015
  speed: 22.512419922135052
  desired_speed: 25.01379991348339
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 3
  route: null
  s: 790.9286847842326
  speed: 22.612907216944507
  desired_speed: 25.125452463271674
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 3
  route: null
  s: 837.580997448875
  speed: 26.94205565887549
  desired_speed: 29.935617398750544
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 3
  route: null
  s: 889.6186208777216
  speed: 21.823740403700285
  desired_speed: 24.24860044855587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 3
  route: null
  s: 1038.0979981872797
  speed: 26.129509855852383
  desired_speed: 29.03278872872487
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 3
  route: null
  s: 1118.3500622060321
  speed: 23.703214369374653
  desired_speed: 26.336904854860723
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 3
  route: null
  s: 1211.143278149237
  speed: 23.103954569213553
  desired_speed: 25.671060632459504
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 3
  route: null
  s: 1274.0685140209
  speed: 25.261830444631777
  desired_speed: 28.068700494035305
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 3
  route: null
  s: 1326.7700421808413
  speed: 26.892381669620914
  desired_speed: 29.88042407735657
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 4
  route: null
  s: 33.91691063754667
  speed: 24.616233526514563
  desired_speed: 27.35137058501618
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 4
  route: null
  s: 99.97751745275662
  speed: 26.059260753751914
  desired_speed: 28.954734170835458
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 4
  route: null
  s: 233.43948952812207
  speed: 26.70985229170458
  desired_speed: 29.67761365744953
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 4
  route: null
  s: 292.5895860281935
  speed: 24.804027098405868
  desired_speed: 27.560030109339852
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 4
  route: null
  s: 368.25496279831566
  speed: 21.953449152002204
  desired_speed: 24.392721280002448
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 49
  lane: 4
  route: null
  s: 534.6989485642785
  speed: 26.35808460795336
  desired_speed: 29.286760675503732
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 50
  lane: 4
  route: null
  s: 748.109411818506
  speed: 22.25754076851879
  desired_speed: 24.730600853909767
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 51
  lane: 4
  route: null
  s: 847.2763131507613
  speed: 26.76585989826872
  desired_speed: 29.73984433140969
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 52
  lane: 4
  route: null
  s: 919.8307155403871
  speed: 23.74895658341001
  desired_speed: 26.387729537122233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 53
  lane: 4
  route: null
  s: 1010.2418351084821
  speed: 23.403953203221032
  desired_speed: 26.00439244802337
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 54
  lane: 4
  route: null
  s: 1066.854062644412
  speed: 24.512396559404895
  desired_speed: 27.235996177116547
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 55
  lane: 4
  route: null
  s: 1148.1055647287483
  speed: 26.36487685524992
  desired_speed: 29.294307616944355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 56
  lane: 5
  route: null
  s: 31.069975900988055
  speed: 25.860948763454456
  desired_speed: 28.734387514949393
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 57
  lane: 5
  route: null
  s: 96.3572150698715
  speed: 26.294397882377865
  desired_speed: 29.215997647086517
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 58
  lane: 5
  route: null
  s: 149.67748503821255
  speed: 24.607741417595058
  desired_speed: 27.34193490843895
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 59
  lane: 5
  route: null
  s: 203.82288454847014
  speed: 26.35700651793802
  desired_speed: 29.285562797708913
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 60
  lane: 5
  route: null
  s: 254.07121423752994
  speed: 24.90224447325335
  desired_speed: 27.669160525837057
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 61
  lane: 5
  route: null
  s: 371.51007937364534
  speed: 22.33762730334766
  desired_speed: 24.819585892608508
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 62
  lane: 5
  route: null
  s: 432.73235151737725
  speed: 27.414538920846617
  desired_speed: 30.460598800940684
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 63
  lane: 5
  route: null
  s: 560.6262268715503
  speed: 26.92862586679438
  desired_speed: 29.92069540754931
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 64
  lane: 5
  route: null
  s: 620.2428231689355
  speed: 21.950010274096467
  desired_speed: 24.38890030455163
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 65
  lane: 5
  route: null
  s: 709.1515590940052
  speed: 25.190295362403766
  desired_speed: 27.989217069337517
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 66
  lane: 5
  route: null
  s: 758.6664747064926
  speed: 24.002930846838215
  desired_speed: 26.66992316315357
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 67
  lane: 5
  route: null
  s: 811.6397327981363
  speed: 24.53836702752812
  desired_speed: 27.264852252809025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 68
  lane: 5
  route: null
  s: 931.7703571086015
  speed: 24.52248015860354
  desired_speed: 27.247200176226155
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 69
  lane: 5
  route: null
  s: 1040.3408437830997
  speed: 27.09473538356406
  desired_speed: 30.1052615372934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 70
  lane: 5
  route: null
  s: 1124.1967442736318
  speed: 22.648037106457362
  desired_speed: 25.16448567384151
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 71
  lane: 5
  route: null
  s: 1275.6363548548059
  speed: 22.8453186964957
  desired_speed: 25.383687440550776
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
