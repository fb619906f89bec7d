name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 2 lanelets, seed 5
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
road:
  highway:
    lanes: 1
    lane_width: 4.0000429028949664
    segments:
    - length: 284.34611565297087
      curvature: 0.0
    - length: 2.5355626498694686
      curvature: 0.0040708951120951905
    - length: 3.522188874831054
      curvature: 0.07332553055039209
    - length: 2.748514078112341
      curvature: 0.02337244867122714
    - length: 5.290720370674239
      curvature: 0.1321331715988286
    - length: 3.981921147504401
      curvature: 0.09393955805493856
    - length: 2.9556008572991352
      curvature: 0.0392554940117861
    - length: 2.8783339059301154
      curvature: 0.03330505006210118
    - length: 2.1188112035175153
      curvature: -0.044407539479298125
    - length: 2.866502483407216
      curvature: 0.032386019979406676
    - length: 2.123817664070925
      curvature: -0.04371119435968544
    - length: 2.8665024834075847
      curvature: 0.03238601997943474
    - length: 2.1238176640712956
      curvature: -0.043711194359634324
    - length: 2.8665024834067427
      curvature: 0.032386019979381044
    - length: 2.1238176640720026
      curvature: -0.043711194359536125
    - length: 2.866502483406128
      curvature: 0.032386019979324776
    - length: 2.123817664072738
      curvature: -0.04371119435943401
    - length: 2.866502483405286
      curvature: 0.03238601997927108
    - length: 2.1238176640734454
      curvature: -0.04371119435933581
    - length: 2.866502483404672
      curvature: 0.032386019979214815
    - length: 2.123817664074181
      curvature: -0.04371119435923369
    - length: 2.86650248340383
      curvature: 0.032386019979161115
    - length: 2.123817664074888
      curvature: -0.0437111943591355
    - length: 2.866502483403215
      curvature: 0.03238601997910485
    - length: 2.123817664075623
      curvature: -0.04371119435903339
    - length: 2.8665024834024724
      curvature: 0.03238601997904879
    - length: 2.1238176640763586
      curvature: -0.04371119435893126
    - length: 2.8665024834016304
      curvature: 0.032386019978995095
    - length: 2.1238176640770656
      curvature: -0.04371119435883307
    - length: 2.866502483401016
      curvature: 0.032386019978938835
    - length: 2.123817664077801
      curvature: -0.04371119435873094
    - length: 2.8665024834002732
      curvature: 0.032386019978882775
    - length: 2.12381766407843
      curvature: -0.04371119435863018
    - length: 2.866502483399517
      curvature: 0.032386019978825634
    - length: 2.1238176640789157
      curvature: -0.04371119435857586
    - length: 2.866502483399891
      curvature: 0.03238601997885364
    - length: 2.1238176640780804
      curvature: -0.04371119435867836
    - length: 2.866502483400604
      curvature: 0.03238601997890754
    - length: 2.123817664077473
      curvature: -0.04371119435877617
    - length: 2.8665024834013475
      curvature: 0.03238601997896359
    - length: 2.123817664076738
      curvature: -0.04371119435887828
    - length: 2.86650248340209
      curvature: 0.03238601997901965
    - length: 2.1238176640760025
      curvature: -0.04371119435898041
    - length: 2.8665024834027255
      curvature: 0.03238601997907754
    - length: 2.123817664075253
      curvature: -0.04371119435908449
    - length: 2.8665024834035893
      curvature: 0.03238601997913285
    - length: 2.123817664074418
      curvature: -0.04371119435918699
    - length: 2.8665024834043034
      curvature: 0.03238601997918675
    - length: 2.1238176640738105
      curvature: -0.04371119435928481
    - length: 2.866502483405046
      curvature: 0.03238601997924281
    - length: 2.123817664073075
      curvature: -0.04371119435938693
    - length: 2.8665024834056814
      curvature: 0.0323860199793007
    - length: 2.1238176640723254
      curvature: -0.043711194359491015
    - length: 2.866502483406545
      curvature: 0.03238601997935601
    - length: 2.12381766407159
      curvature: -0.04371119435959314
    - length: 2.8665024834069137
      curvature: 0.03238601997938407
    - length: 2.1238176640719604
      curvature: -0.043711194359542016
    - length: 2.866502483406171
      curvature: 0.03238601997932801
    - length: 2.1238176640725888
      curvature: -0.04371119435944126
    - length: 2.8665024834054145
      curvature: 0.03238601997927087
    - length: 2.1238176640734454
      curvature: -0.04371119435933581
    - length: 2.8665024834045725
      curvature: 0.032386019979217175
    - length: 2.1238176640741524
      curvature: -0.04371119435923762
    - length: 2.866502483403958
      curvature: 0.032386019979160914
    - length: 2.123817664074888
      curvature: -0.0437111943591355
    - length: 2.866502483403215
      curvature: 0.03238601997910485
    - length: 2.123817664075516
      curvature: -0.04371119435903474
    - length: 2.8665024834024586
      curvature: 0.03238601997904771
    - length: 2.123817664076373
      curvature: -0.0437111943589293
    - length: 2.866502483401616
      curvature: 0.03238601997899402
    - length: 2.1238176640771793
      curvature: -0.043711194358830724
    - length: 2.8665024834010304
      curvature: 0.03238601997893991
    - length: 2.123817664077787
      curvature: -0.04371119435873291
    - length: 2.8665024834001884
      curvature: 0.03238601997888622
    - length: 2.123817664078494
      curvature: -0.04371119435863472
    - length: 2.8665024833995734
      curvature: 0.03238601997882995
    - length: 2.1238176640791226
      curvature: -0.043711194358533954
    - length: 2.866502483398817
      curvature: 0.03238601997877281
    - length: 2.1238176640796085
      curvature: -0.04371119435847962
    - length: 2.866502483399191
      curvature: 0.032386019978800806
    - length: 2.123817664078873
      curvature: -0.04371119435858175
    - length: 2.866502483399827
      curvature: 0.0323860199788587
    - length: 2.123817664078124
      curvature: -0.043711194358685826
    - length: 2.8665024834006907
      curvature: 0.03238601997891401
    - length: 2.1238176640772886
      curvature: -0.04371119435878833
    - length: 2.866502483401404
      curvature: 0.03238601997896791
    - length: 2.123817664076681
      curvature: -0.04371119435888614
    - length: 2.8665024834022463
      curvature: 0.0323860199790216
    - length: 2.1238176640758746
      curvature: -0.04371119435898472
    - length: 2.8665024834028325
      curvature: 0.03238601997907572
    - length: 2.123817664075267
      curvature: -0.043711194359082536
    - length: 2.8665024834034685
      curvature: 0.032386019979133596
    - length: 2.1238176640745174
      curvature: -0.04371119435918662
    - length: 2.866502483404332
      curvature: 0.03238601997918891
    - length: 2.1238176640736826
      curvature: -0.043711194359289114
    - length: 2.866502483405145
      curvature: 0.032386019979240455
    - length: 2.123817664073103
      curvature: -0.043711194359383004
    - length: 2.866502483405654
      curvature: 0.03238601997929854
    - length: 2.1238176640723534
      curvature: -0.04371119435948709
    - length: 2.8665024834061423
      curvature: 0.03238601997932585
    - length: 2.1238176640727238
      curvature: -0.043711194359435976
    - length: 2.866502483405301
      curvature: 0.03238601997927216
    - length: 2.1238176640734308
      curvature: -0.04371119435933779
    - length: 2.8665024834046857
      curvature: 0.03238601997921589
    - length: 2.1238176640741666
      curvature: -0.043711194359235664
    - length: 2.866502483403844
      curvature: 0.0323860199791622
    - length: 2.1238176640748736
      curvature: -0.043711194359137465
    - length: 2.8665024834032296
      curvature: 0.03238601997910593
    - length: 2.123817664075609
      curvature: -0.04371119435903534
    - length: 2.866502483402387
      curvature: 0.03238601997905223
    - length: 2.1238176640764155
      curvature: -0.04371119435893678
    - length: 2.8665024834017023
      curvature: 0.03238601997900049
    - length: 2.123817664076995
      curvature: -0.04371119435884289
    - length: 2.8665024834010873
      curvature: 0.03238601997894422
    - length: 2.1238176640776234
      curvature: -0.04371119435874212
    - length: 2.8665024834004442
      curvature: 0.0323860199788858
    - length: 2.123817664078373
      curvature: -0.04371119435863804
    - length: 2.8665024833996875
      curvature: 0.032386019978828666
    - length: 2.1238176640791226
      curvature: -0.043711194358533954
    - length: 2.866502483398817
      curvature: 0.03238601997877281
    - length: 2.123817664079509
      curvature: -0.043711194358480004
    - length: 2.8665024833991617
      curvature: 0.032386019978798655
    - length: 2.123817664078802
      curvature: -0.0437111943585782
    - length: 2.866502483399976
      curvature: 0.03238601997885019
    - length: 2.123817664078123
      curvature: -0.04371119435867247
    - length: 2.8665024834006614
      curvature: 0.03238601997890194
    - length: 2.123817664077544
      curvature: -0.04371119435876635
    - length: 2.8665024834011685
      curvature: 0.03238601997896003
    - length: 2.1238176640767943
      curvature: -0.04371119435887043
    - length: 2.866502483401926
      curvature: 0.03238601997901717
    - length: 2.1238176640761584
      curvature: -0.04371119435897218
    - length: 2.866502483402683
      curvature: 0.03238601997907431
    - length: 2.1238176640754087
      curvature: -0.043711194359076264
    - length: 2.8665024834034396
      curvature: 0.03238601997913144
    - length: 2.1238176640745454
      curvature: -0.043711194359182685
    - length: 2.8665024834041963
      curvature: 0.03238601997918857
    - length: 2.123817664073796
      curvature: -0.043711194359286776
    - length: 2.8665024834050596
      curvature: 0.032386019979243896
    - length: 2.1238176640730604
      curvature: -0.0437111943593889
    - length: 2.8665024834056956
      curvature: 0.03238601997930178
    - length: 2.123817664072425
      curvature: -0.04371119435949065
    - length: 2.8665024834064523
      curvature: 0.032386019979358915
    - length: 2.1238176640715616
      curvature: -0.043711194359597055
    origin:
      x: 920.365500363782
      "y": 397.63643032534424
      heading: 1.5925053804484424
vehicles:
- id: 0
  lane: 1
  route: null
  s: 289.8939504226151
  speed: 13.333333333333336
  desired_speed: 16.666666666666668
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
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 15.565716567312581
  speed: 14.433369762726226
  desired_speed: 16.03707751414025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 94.33906323869655
  speed: 13.611365937726566
  desired_speed: 15.123739930807295
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 182.28598843924152
  speed: 15.31612588499939
  desired_speed: 17.017917649999323
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 338.3637234354864
  speed: 16.444820960356342
  desired_speed: 18.272023289284824
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 414.96756143334824
  speed: 13.193453632703573
  desired_speed: 14.659392925226191
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 586.2386944186919
  speed: 13.226875497911696
  desired_speed: 14.696528331012995
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 633.5971854297437
  speed: 13.757063262311995
  desired_speed: 15.285625847013327
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
