name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 3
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
road:
  highway:
    lanes: 1
    lane_width: 3.9999999999999973
    segments:
    - length: 34.94391914389779
      curvature: 0.0
    - length: 2.4990963216057414
      curvature: 0.00031031692045301095
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.498802311449627
      curvature: 0.0002809381538376652
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841554
      curvature: -0.00028157098610174256
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841554
      curvature: -0.00028157098610174256
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.498802311449627
      curvature: 0.0002809381538376652
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.498802311449684
      curvature: 0.0002809381538376588
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841838
      curvature: -0.00028157098610173936
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.493186240184212
      curvature: -0.00028157098610173616
    - length: 2.4988023114496554
      curvature: 0.000280938153837662
    - length: 2.4931862401841025
      curvature: -0.0002815709861099422
    - length: 2.498802311449843
      curvature: 0.0002809381538536357
    - length: 3.777608351689238
      curvature: 0.08500647885558596
    - length: 4.074787661897536
      curvature: 0.09682628169584515
    - length: 3.701614590955826
      curvature: 0.08179214689016012
    - length: 3.9037885968605446
      curvature: 0.09011712960570593
    - length: 3.458606089461911
      curvature: 0.06970264131994881
    - length: 2.1610018013328287
      curvature: -0.03883906945752997
    - length: 2.832452193811439
      curvature: 0.029632026709300097
    - length: 2.1610018013326595
      curvature: -0.038839069457554394
    - length: 2.8324521938115335
      curvature: 0.02963202670930726
    - length: 2.161001801332655
      curvature: -0.038839069457554456
    - length: 2.832452193811626
      curvature: 0.029632026709314446
    - length: 2.1610018013324717
      curvature: -0.03883906945757913
    - length: 2.832452193811722
      curvature: 0.029632026709321586
    - length: 2.1610018013324717
      curvature: -0.03883906945757913
    - length: 2.8324521938118083
      curvature: 0.029632026709328844
    - length: 2.161001801332292
      curvature: -0.03883906945760374
    - length: 2.8324521938119047
      curvature: 0.029632026709335988
    - length: 2.1610018013323837
      curvature: -0.038839069457591406
    - length: 2.8324521938117115
      curvature: 0.029632026709321704
    - length: 2.161001801332475
      curvature: -0.03883906945757907
    - length: 2.8324521938118044
      curvature: 0.029632026709328883
    - length: 1.719241514998299
      curvature: -0.11278026473671181
    - length: 1.165919418169914
      curvature: -0.2854513818340838
    - length: 1.3469351904148472
      curvature: -0.2132926631810345
    - length: 1.222265355603632
      curvature: -0.260938861661601
    - length: 1.2919683474671537
      curvature: -0.2327817390601444
    - length: 1.5589022261004732
      curvature: -0.1503115266183351
    - length: 2.9499665143822043
      curvature: 0.03835976217962075
    - length: 2.0446864029458145
      curvature: -0.055343456955805004
    - length: 2.9499665143822473
      curvature: 0.0383597621796238
    - length: 2.0446864029458
      curvature: -0.0553434569558106
    - length: 2.9499665143822615
      curvature: 0.03835976217962722
    - length: 2.0446864029457297
      curvature: -0.05534345695581772
    - length: 2.949966514382332
      curvature: 0.038359762179629914
    - length: 2.0446864029457017
      curvature: -0.05534345695582369
    - length: 2.949966514382404
      curvature: 0.0383597621796326
    - length: 2.0446864029456586
      curvature: -0.05534345695583006
    - length: 2.9499665143824187
      curvature: 0.03835976217963602
    - length: 2.0446864029456524
      curvature: -0.05534345695583285
    - length: 2.9499665143824614
      curvature: 0.03835976217963547
    - length: 2.0446864029456164
      curvature: -0.055343456955836416
    - length: 2.9499665143824894
      curvature: 0.03835976217963871
    - length: 2.0446864029455885
      curvature: -0.0553434569558424
    - length: 2.9499665143825187
      curvature: 0.038359762179641946
    - length: 2.0446864029455605
      curvature: -0.055343456955848365
    - length: 2.9499665143825893
      curvature: 0.03835976217964464
    - length: 2.8037291055420335
      curvature: 0.028088324986733762
    - length: 4.349422365880735
      curvature: 0.10580583126188178
    - length: 2.9879426275124716
      curvature: 0.041891298762564755
    - length: 4.388695318070838
      curvature: 0.10717249371385626
    - length: 3.2045110697740373
      curvature: 0.05597807673690933
    - length: 3.8274153846995693
      curvature: 0.08642975388590166
    - length: 1.459874275840663
      curvature: -0.17864686105654248
    - length: 3.5462899311696674
      curvature: 0.0735421981783953
    - length: 1.4598742758406915
      curvature: -0.17864686105653171
    - length: 3.5462899311696883
      curvature: 0.07354219817839536
    - length: 1.4598742758405927
      curvature: -0.17864686105656083
    - length: 3.546289931169682
      curvature: 0.073542198178396
    - length: 1.459874275840677
      curvature: -0.1786468610565359
    - length: 3.5462899311696385
      curvature: 0.0735421981783939
    - length: 1.4598742758406489
      curvature: -0.17864686105654665
    - length: 3.5462899311697256
      curvature: 0.0735421981783981
    - length: 1.4598742758405927
      curvature: -0.17864686105656083
    - length: 3.5462899311697256
      curvature: 0.0735421981783981
    - length: 1.459874275840607
      curvature: -0.17864686105655908
    - length: 3.5462899311697105
      curvature: 0.07354219817839841
    - length: 1.4598742758405654
      curvature: -0.1786468610565715
    - length: 3.5462899311698264
      curvature: 0.07354219817840202
    - length: 1.4598742758404943
      curvature: -0.17864686105658742
    - length: 3.5462899311698264
      curvature: 0.07354219817840202
    - length: 1.459874275840509
      curvature: -0.17864686105658567
    - length: 3.5462899311698117
      curvature: 0.07354219817840232
    - length: 1.459874275840481
      curvature: -0.17864686105659644
    - length: 3.5462899311698983
      curvature: 0.07354219817840654
    - length: 1.4598742758404246
      curvature: -0.1786468610566106
    - length: 3.5462899311698695
      curvature: 0.07354219817840414
    - length: 1.4598742758405436
      curvature: -0.1786468610565729
    - length: 3.546289931169711
      curvature: 0.07354219817839741
    - length: 1.4598742758405931
      curvature: -0.1786468610565656
    - length: 3.5462899311697975
      curvature: 0.07354219817840162
    - length: 1.4598742758404941
      curvature: -0.17864686105658503
    - length: 3.546289931169754
      curvature: 0.07354219817839952
    - length: 1.4598742758406071
      curvature: -0.17864686105655664
    - length: 3.546289931169711
      curvature: 0.07354219817839741
    - length: 1.4598742758405645
      curvature: -0.17864686105656916
    - length: 3.546289931169848
      curvature: 0.07354219817840409
    - length: 1.4598742758404246
      curvature: -0.1786468610566106
    - length: 3.546289931169855
      curvature: 0.07354219817840443
    - length: 1.4598742758405372
      curvature: -0.1786468610565822
    - length: 3.5462899311698117
      curvature: 0.07354219817840232
    - length: 1.4598742758404664
      curvature: -0.17864686105659822
    - length: 3.5462899311698983
      curvature: 0.07354219817840654
    - length: 1.4598742758404737
      curvature: -0.17864686105659608
    - length: 3.546289931169754
      curvature: 0.07354219817839952
    - length: 1.4598742758406071
      curvature: -0.17864686105655664
    - length: 3.54628993116974
      curvature: 0.0735421981783968
    - length: 1.4598742758405785
      curvature: -0.1786468610565601
    - length: 3.5462899311696674
      curvature: 0.0735421981783953
    - length: 1.4598742758407197
      curvature: -0.17864686105652824
    - length: 3.5462899311697185
      curvature: 0.07354219817839776
    - length: 1.475461714121938
      curvature: -0.17406480770098537
    - length: 5.063092008720428
      curvature: 0.12521085836617477
    - length: 2.3343613892439294
      curvature: -0.016156499515423157
    - length: 5.259382332251447
      curvature: 0.12956857247660789
    - length: 2.1753902416586857
      curvature: -0.0356301303116521
    - length: 5.405306633933611
      curvature: 0.13246991697840071
    - length: 0.7622394917325471
      curvature: -0.575233108608016
    - length: 4.269962630397448
      curvature: 0.10268600226422035
    - length: 0.7622394917322762
      curvature: -0.5752331086083067
    - length: 4.269962630397839
      curvature: 0.10268600226423172
    - length: 0.762239491731929
      curvature: -0.5752331086086853
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318245
      curvature: -0.5752331086087944
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318533
      curvature: -0.5752331086087726
    - length: 4.269962630398101
      curvature: 0.10268600226424122
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398101
      curvature: 0.10268600226424122
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398172
      curvature: 0.1026860022642395
    - length: 0.7622394917318961
      curvature: -0.5752331086087403
    - length: 4.269962630398079
      curvature: 0.10268600226423637
    - length: 0.7622394917320194
      curvature: -0.5752331086085867
    - length: 4.269962630397926
      curvature: 0.10268600226423462
    - length: 0.7622394917320767
      curvature: -0.5752331086085435
    - length: 4.269962630397899
      curvature: 0.10268600226423531
    - length: 0.7622394917321026
      curvature: -0.575233108608496
    - length: 4.269962630397752
      curvature: 0.10268600226422882
    - length: 0.7622394917321862
      curvature: -0.5752331086084049
    - length: 4.269962630397809
      curvature: 0.10268600226422744
    - length: 0.762239491732153
      curvature: -0.5752331086084602
    - length: 4.269962630397999
      curvature: 0.1026860022642337
    - length: 0.7622394917320914
      curvature: -0.575233108608537
    - length: 4.269962630397971
      curvature: 0.1026860022642344
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397912
      curvature: 0.10268600226423578
    - length: 0.7622394917320342
      curvature: -0.5752331086085803
    - length: 4.269962630397912
      curvature: 0.10268600226423578
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397971
      curvature: 0.1026860022642344
    - length: 0.7622394917319768
      curvature: -0.5752331086086235
    - length: 4.269962630397846
      curvature: 0.10268600226423197
    - length: 0.7622394917322695
      curvature: -0.5752331086083142
    - length: 4.269962630397483
      curvature: 0.10268600226421991
    - length: 0.7622394917325328
      curvature: -0.5752331086080269
    - length: 4.269962630397476
      curvature: 0.10268600226421966
    - length: 0.7622394917323664
      curvature: -0.5752331086082083
    - length: 4.269962630397535
      curvature: 0.10268600226422324
    - length: 0.7622394917323664
      curvature: -0.5752331086082083
    - length: 4.269962630397591
      curvature: 0.10268600226422187
    - length: 0.7622394917322475
      curvature: -0.5752331086083284
    - length: 4.269962630397868
      curvature: 0.10268600226423102
    - length: 0.7622394917319005
      curvature: -0.5752331086087068
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398087
      curvature: 0.10268600226424157
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398144
      curvature: 0.1026860022642402
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398116
      curvature: 0.10268600226424088
    - length: 0.7622394917318389
      curvature: -0.5752331086087835
    - length: 4.269962630398087
      curvature: 0.10268600226424157
    - length: 0.7622394917318674
      curvature: -0.5752331086087621
    - length: 4.269962630397992
      curvature: 0.10268600226423845
    - length: 0.7622394917321026
      curvature: -0.575233108608496
    - length: 4.269962630397752
      curvature: 0.10268600226422882
    - length: 0.7622394917321862
      curvature: -0.5752331086084049
    - length: 4.269962630397752
      curvature: 0.10268600226422882
    - length: 0.7622394917321862
      curvature: -0.5752331086084049
    - length: 4.269962630397752
      curvature: 0.10268600226422882
    - length: 0.7622394917321862
      curvature: -0.5752331086084049
    - length: 4.269962630397752
      curvature: 0.10268600226422882
    - length: 0.7622394917320957
      curvature: -0.5752331086085035
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917319482
      curvature: -0.5752331086086451
    - length: 4.269962630397999
      curvature: 0.1026860022642337
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917319482
      curvature: -0.5752331086086451
    - length: 4.269962630397999
      curvature: 0.1026860022642337
    - length: 0.7622394917319482
      curvature: -0.5752331086086451
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.762239491732063
      curvature: -0.5752331086085586
    - length: 4.269962630397883
      curvature: 0.10268600226423648
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    - length: 4.269962630397941
      curvature: 0.10268600226423509
    - length: 0.7622394917320057
      curvature: -0.5752331086086018
    origin:
      x: 325.63212960415166
      "y": 4.011321149484424
      heading: 3.1410614169049995
vehicles:
- id: 0
  lane: 1
  route: null
  s: 280.39788463792377
  speed: 11.120000000000001
  desired_speed: 13.9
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
  s: 29.992124815358622
  speed: 10.419543092501407
  desired_speed: 11.577270102779341
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 74.62228923402898
  speed: 10.198563224230123
  desired_speed: 11.331736915811247
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 117.96011078177118
  speed: 10.957213403499916
  desired_speed: 12.17468155944435
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 336.5635136144353
  speed: 8.774847119479231
  desired_speed: 9.7498301327547
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 385.25854066425694
  speed: 10.203705711765588
  desired_speed: 11.337450790850653
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 427.02205782761797
  speed: 12.507785886105529
  desired_speed: 13.897539873450587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 473.83390459925545
  speed: 8.827107382887458
  desired_speed: 9.807897092097175
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 499.5671473370521
  speed: 10.983175403082479
  desired_speed: 12.203528225647199
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 525.2858296492113
  speed: 10.582239265112314
  desired_speed: 11.758043627902572
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 608.5160177276422
  speed: 11.015244003385112
  desired_speed: 12.239160003761235
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 664.1073294847465
  speed: 9.198079784955572
  desired_speed: 10.220088649950636
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
