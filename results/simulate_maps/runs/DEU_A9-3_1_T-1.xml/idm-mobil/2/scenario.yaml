name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 2
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 2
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
  s: 281.47219301290886
  speed: 22.369627777150406
  desired_speed: 24.855141974611563
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 361.7566668430009
  speed: 21.810724386216734
  desired_speed: 24.23413820690748
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 408.67695750651524
  speed: 27.357909740180087
  desired_speed: 30.397677489088984
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 460.4494536892637
  speed: 27.11430153671643
  desired_speed: 30.127001707462696
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 521.5551179046017
  speed: 26.524602049281793
  desired_speed: 29.47178005475755
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 627.4818445041744
  speed: 23.76922406078799
  desired_speed: 26.4102489564311
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 714.8007140194748
  speed: 25.111133721217943
  desired_speed: 27.90125969024216
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 794.1558760281059
  speed: 25.042215488481407
  desired_speed: 27.82468387609045
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 843.3283600964546
  speed: 24.570408537541915
  desired_speed: 27.300453930602128
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 954.3350137916789
  speed: 24.906229025729285
  desired_speed: 27.673587806365873
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 1099.62679320885
  speed: 22.64889776721913
  desired_speed: 25.16544196357681
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 1177.2827571814744
  speed: 26.489725062554935
  desired_speed: 29.43302784728326
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 1
  route: null
  s: 1290.272663171472
  speed: 22.64255664332032
  desired_speed: 25.158396270355908
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 1
  route: null
  s: 1332.9693714455846
  speed: 24.1784611048568
  desired_speed: 26.86495678317422
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 19.045906691774327
  speed: 26.326271936481064
  desired_speed: 29.251413262756735
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 105.67975867615209
  speed: 26.407864105058664
  desired_speed: 29.342071227842958
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 197.2007021832878
  speed: 22.17265475218319
  desired_speed: 24.63628305798132
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 284.7061650893003
  speed: 24.626624935836574
  desired_speed: 27.36291659537397
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 441.3436894567435
  speed: 23.552454996582632
  desired_speed: 26.16939444064737
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 633.2281426591137
  speed: 26.658906667414854
  desired_speed: 29.621007408238725
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 705.9762344230697
  speed: 23.416862351640603
  desired_speed: 26.018735946267334
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 2
  route: null
  s: 759.5696108540714
  speed: 23.906529932370624
  desired_speed: 26.56281103596736
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 2
  route: null
  s: 830.9501240845547
  speed: 24.62273116114506
  desired_speed: 27.35859017905007
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 2
  route: null
  s: 919.3029375283243
  speed: 26.546594829263398
  desired_speed: 29.49621647695933
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 2
  route: null
  s: 977.7673550511332
  speed: 24.70968053219089
  desired_speed: 27.455200591323212
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 2
  route: null
  s: 1052.5714821487138
  speed: 23.433791673332895
  desired_speed: 26.037546303703216
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 2
  route: null
  s: 1152.331972284899
  speed: 25.859284473134846
  desired_speed: 28.73253830348316
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 2
  route: null
  s: 1239.7204620993466
  speed: 24.23448746293261
  desired_speed: 26.927208292147345
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 2
  route: null
  s: 1296.4038899752022
  speed: 26.391479538190765
  desired_speed: 29.323866153545293
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 11.494359130221964
  speed: 25.60264367339621
  desired_speed: 28.44738185932912
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 3
  route: null
  s: 115.83679200029373
  speed: 22.64964670052995
  desired_speed: 25.16627411169994
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 262.43950088161586
  speed: 25.406762304238985
  desired_speed: 28.22973589359887
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 3
  route: null
  s: 309.43887987493906
  speed: 22.376747039342035
  desired_speed: 24.863052265935593
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 410.9697468012683
  speed: 21.6546077424859
  desired_speed: 24.060675269428778
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 3
  route: null
  s: 465.2627421919876
  speed: 25.577230371082667
  desired_speed: 28.419144856758518
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 3
  route: null
  s: 578.9304074324948
  speed: 26.01620462435124
  desired_speed: 28.906894027056932
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 3
  route: null
  s: 710.5944737088472
  speed: 22.4630331852921
  desired_speed: 24.958925761435665
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 3
  route: null
  s: 793.6166713337765
  speed: 24.236072274509986
  desired_speed: 26.928969193899984
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 3
  route: null
  s: 849.7643951305095
  speed: 27.027868448995044
  desired_speed: 30.030964943327827
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 3
  route: null
  s: 897.2098069247568
  speed: 24.241385302218745
  desired_speed: 26.934872558020828
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 3
  route: null
  s: 979.2414210349341
  speed: 25.08724362948721
  desired_speed: 27.874715143874678
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 3
  route: null
  s: 1055.0747670159762
  speed: 26.380285689044545
  desired_speed: 29.311428543382828
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 3
  route: null
  s: 1119.2056050585013
  speed: 26.557066733950602
  desired_speed: 29.507851926611778
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 3
  route: null
  s: 1245.9473430090652
  speed: 21.92921599088838
  desired_speed: 24.365795545431535
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 3
  route: null
  s: 1388.8046421315164
  speed: 26.95685891917085
  desired_speed: 29.952065465745385
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 4
  route: null
  s: 6.61341593394047
  speed: 26.841055470587357
  desired_speed: 29.823394967319285
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 4
  route: null
  s: 130.43837123784746
  speed: 26.082397566829165
  desired_speed: 28.980441740921293
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 4
  route: null
  s: 190.38561469011879
  speed: 23.62314969576658
  desired_speed: 26.24794410640731
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 49
  lane: 4
  route: null
  s: 243.76215012638735
  speed: 27.021771995791656
  desired_speed: 30.024191106435172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 50
  lane: 4
  route: null
  s: 373.77012333158956
  speed: 22.38096514670747
  desired_speed: 24.86773905189719
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 51
  lane: 4
  route: null
  s: 465.4973309541752
  speed: 27.35108713789612
  desired_speed: 30.390096819884576
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 52
  lane: 4
  route: null
  s: 695.3463826002446
  speed: 26.121796588253694
  desired_speed: 29.024218431392992
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 53
  lane: 4
  route: null
  s: 757.7983668069692
  speed: 26.020178990873898
  desired_speed: 28.911309989859888
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 54
  lane: 4
  route: null
  s: 893.1622093155206
  speed: 22.85754940452731
  desired_speed: 25.397277116141456
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 55
  lane: 4
  route: null
  s: 987.8908964174667
  speed: 26.55329605018214
  desired_speed: 29.503662277980155
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 56
  lane: 4
  route: null
  s: 1038.5313327984036
  speed: 23.439612898213316
  desired_speed: 26.044014331348126
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 57
  lane: 4
  route: null
  s: 1103.1868070207404
  speed: 26.832618687569752
  desired_speed: 29.81402076396639
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 58
  lane: 4
  route: null
  s: 1177.1184410760864
  speed: 22.63594960474376
  desired_speed: 25.151055116381954
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 59
  lane: 4
  route: null
  s: 1361.1754622552412
  speed: 26.728976862436724
  desired_speed: 29.698863180485247
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 60
  lane: 5
  route: null
  s: 38.37499317446495
  speed: 24.32105514662972
  desired_speed: 27.023394607366356
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 61
  lane: 5
  route: null
  s: 131.37664122243956
  speed: 25.867777281098526
  desired_speed: 28.74197475677614
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 62
  lane: 5
  route: null
  s: 332.30297694312486
  speed: 21.829130016303363
  desired_speed: 24.254588907003736
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 63
  lane: 5
  route: null
  s: 405.2651122315767
  speed: 26.49575122698338
  desired_speed: 29.439723585537088
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 64
  lane: 5
  route: null
  s: 554.8956700273088
  speed: 21.475280598716523
  desired_speed: 23.8614228874628
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 65
  lane: 5
  route: null
  s: 899.3325313265341
  speed: 27.178033578540077
  desired_speed: 30.19781508726675
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 66
  lane: 5
  route: null
  s: 993.3910636665083
  speed: 24.875143809507037
  desired_speed: 27.63904867723004
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 67
  lane: 5
  route: null
  s: 1064.4076319951241
  speed: 21.844471056635616
  desired_speed: 24.271634507372905
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 68
  lane: 5
  route: null
  s: 1115.1712754756886
  speed: 24.53921586409933
  desired_speed: 27.26579540455481
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 69
  lane: 5
  route: null
  s: 1166.1825425486545
  speed: 26.04854848239155
  desired_speed: 28.94283164710172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 70
  lane: 5
  route: null
  s: 1377.173517317773
  speed: 21.817270483834697
  desired_speed: 24.241411648705217
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
