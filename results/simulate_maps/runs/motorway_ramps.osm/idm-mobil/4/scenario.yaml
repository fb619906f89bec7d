name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 4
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
road:
  highway:
    lanes: 5
    lane_width: 3.749988462932999
    segments:
    - length: 40.099884878544685
      curvature: 0.0006648556848075147
    - length: 20.050171986242958
      curvature: 0.0006654581395955153
    - length: 20.04983465342297
      curvature: 0.000664572817303176
    - length: 20.050142923910037
      curvature: 0.0006653823022999122
    - length: 20.04978078142799
      curvature: 0.0006644315473604432
    - length: 20.0502964572445
      curvature: 0.0006657853412169541
    - length: 20.04963915251628
      curvature: 0.000664059813712653
    - length: 20.05045890173304
      curvature: 0.0006662116338223405
    - length: 20.04933482325972
      curvature: 0.0006632609068326273
    - length: 20.050806568123562
      curvature: 0.0006671215975760502
    - length: 20.049175594596132
      curvature: 0.0006628419017143144
    - length: 20.050916586247567
      curvature: 0.0006674105807914828
    - length: 20.04904996754186
      curvature: 0.0006625138681433947
    - length: 20.050971790702587
      curvature: 0.0006675568441101195
    - length: 20.048922682454833
      curvature: 0.0006621811220485074
    - length: 20.05101748634491
      curvature: 0.0006676763440756764
    - length: 20.049162625960257
      curvature: 0.0006628097481292237
    - length: 20.050694993761
      curvature: 0.0006668314397520347
    - length: 20.049286683930674
      curvature: 0.0006631352627159563
    - length: 20.05078789429708
      curvature: 0.0006670731801963267
    - length: 20.049228954454033
      curvature: 0.000662982881403272
    - length: 20.050817728812884
      curvature: 0.0006671519362925849
    - length: 20.048923875693326
      curvature: 0.0006621832359193814
    - length: 20.051345267306452
      curvature: 0.0006685356724911775
    - length: 20.04865074187011
      curvature: 0.0006614671114938929
    - length: 20.05128184229291
      curvature: 0.0006683710123177213
    - length: 20.048625201331962
      curvature: 0.0006613998708862063
    - length: 20.05150025361599
      curvature: 0.0006689431899701613
    - length: 20.048428719626944
      curvature: 0.0006608845456062166
    - length: 20.051390055785536
      curvature: 0.0006686530395961516
    - length: 20.04891869659567
      curvature: 0.0006621682906541792
    - length: 20.05086837231828
      curvature: 0.000667284086958707
    - length: 20.04924019776807
      curvature: 0.0006630124557543195
    - length: 20.050780852146136
      curvature: 0.0006670556801894429
    - length: 20.049149595975443
      curvature: 0.0006627752320779575
    - length: 20.050938017102578
      curvature: 0.000667467461739824
    - length: 20.049013440620588
      curvature: 0.0006624185850165765
    - length: 20.050908357522708
      curvature: 0.0006673892341717023
    - length: 20.049062243364798
      curvature: 0.000662546223516806
    origin:
      x: 100.17581266596264
      "y": -0.4094883864611383
      heading: 0.0666689239007836
vehicles:
- id: 0
  lane: 2
  route: null
  s: 255.6437682769416
  speed: 26.66666666666667
  desired_speed: 33.333333333333336
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 2
  route: null
  s: 4.268876196489179
  speed: 27.20262212190355
  desired_speed: 30.225135691003942
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 52.83256455391173
  speed: 30.370863323640215
  desired_speed: 33.74540369293357
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 119.69269257875959
  speed: 30.418172139426506
  desired_speed: 33.79796904380723
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 343.8063313642487
  speed: 25.587692061256977
  desired_speed: 28.430768956952196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 393.61400927393345
  speed: 27.441606515944006
  desired_speed: 30.49067390660445
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 456.6405171835013
  speed: 31.614744651553927
  desired_speed: 35.12749405728214
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 523.6032620684654
  speed: 32.4189825490607
  desired_speed: 36.02109172117856
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 746.4921533637332
  speed: 29.28594369782564
  desired_speed: 32.53993744202849
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 34.24647025749779
  speed: 26.33790529649204
  desired_speed: 29.264339218324487
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 123.1552061825674
  speed: 30.225936359975723
  desired_speed: 33.58437373330636
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 225.64337988669854
  speed: 29.443684938238693
  desired_speed: 32.71520548693188
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 345.7740041971638
  speed: 29.42462222054661
  desired_speed: 32.69402468949623
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 454.34449087166195
  speed: 32.51108157375098
  desired_speed: 36.123423970834416
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 538.2003913621938
  speed: 27.175470490109625
  desired_speed: 30.194967211232917
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 689.6400019433679
  speed: 27.41218946063799
  desired_speed: 30.457988289597765
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 2.562480424834023
  speed: 30.190096076539103
  desired_speed: 33.54455119615456
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 72.82649271801851
  speed: 30.5207174137566
  desired_speed: 33.91190823750733
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 179.6890902615323
  speed: 27.428275265689535
  desired_speed: 30.475861406321705
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 236.94909281647148
  speed: 29.869956271314464
  desired_speed: 33.188840301460516
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 420.09927453644457
  speed: 27.018435421911054
  desired_speed: 30.020483802123394
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 516.1431650569174
  speed: 26.90971348501039
  desired_speed: 29.899681650011544
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 4
  route: null
  s: 565.8901980351571
  speed: 29.15787813055436
  desired_speed: 32.39764236728262
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 643.056902077674
  speed: 31.911826071252374
  desired_speed: 35.45758452361375
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 4
  route: null
  s: 728.9454682997516
  speed: 31.700661322058288
  desired_speed: 35.222957024509206
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 786.1514496674439
  speed: 30.711690347301055
  desired_speed: 34.12410038589006
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 29.30910768431747
  speed: 31.008836148108205
  desired_speed: 34.454262386786894
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 117.77524316833495
  speed: 27.467437176093046
  desired_speed: 30.519374640103383
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 228.32148415768967
  speed: 31.64582778811334
  desired_speed: 35.16203087568149
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 5
  route: null
  s: 304.1680434432045
  speed: 27.471352330087676
  desired_speed: 30.523724811208528
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 5
  route: null
  s: 486.91994301467565
  speed: 25.578170967137474
  desired_speed: 28.42018996348608
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 5
  route: null
  s: 621.568213723227
  speed: 30.182962497613463
  desired_speed: 33.53662499734829
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 5
  route: null
  s: 679.7821325431712
  speed: 25.91939536478445
  desired_speed: 28.79932818309383
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 5
  route: null
  s: 757.4734010317454
  speed: 31.91774158190851
  desired_speed: 35.464157313231674
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
