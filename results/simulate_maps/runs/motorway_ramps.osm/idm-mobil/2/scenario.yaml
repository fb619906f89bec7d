name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 2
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
  lane: 3
  route: null
  s: 255.6564032487321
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
  s: 39.027895625808846
  speed: 30.920169791834155
  desired_speed: 34.35574421314906
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 172.45815901127304
  speed: 28.678080055803502
  desired_speed: 31.864533395337222
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 266.91269899652724
  speed: 31.824996005669327
  desired_speed: 35.36110667296592
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 428.82688971465393
  speed: 30.232629824678344
  desired_speed: 33.59181091630927
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 557.2771549265299
  speed: 32.20669002950247
  desired_speed: 35.78521114389163
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 681.1021102304369
  speed: 31.296373370325373
  desired_speed: 34.77374818925041
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 741.0493536827082
  speed: 28.34551199396038
  desired_speed: 31.495013326622644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 794.4258891189768
  speed: 32.423532512349
  desired_speed: 36.026147235943334
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 22.679794473731917
  speed: 31.659335261582736
  desired_speed: 35.17703917953637
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 328.8118109402893
  speed: 32.499613174977945
  desired_speed: 36.11068130553105
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 408.24138161966414
  speed: 27.619978808349988
  desired_speed: 30.6888653426111
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 517.3441051592044
  speed: 26.748154510709806
  desired_speed: 29.72017167856645
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 564.2697724605127
  speed: 27.03453756066063
  desired_speed: 30.0383750674007
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 4
  route: null
  s: 44.643777998318285
  speed: 27.40461419279336
  desired_speed: 30.449571325325955
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 4
  route: null
  s: 107.12958992655044
  speed: 27.160966648360642
  desired_speed: 30.178851831511825
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 291.1866111057054
  speed: 32.0722064584074
  desired_speed: 35.635784953786
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 394.28248474473173
  speed: 31.832493755000286
  desired_speed: 35.36943750555587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 467.2257080853361
  speed: 28.878900137286948
  desired_speed: 32.08766681920772
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 568.0653134570325
  speed: 32.50154819636045
  desired_speed: 36.11283132928939
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 632.2947602033744
  speed: 31.25690840601927
  desired_speed: 34.7298982289103
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 751.3313296979433
  speed: 28.979880095345454
  desired_speed: 32.19986677260606
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 5
  route: null
  s: 1.7885017095955793
  speed: 28.926697753718848
  desired_speed: 32.14077528190983
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 5
  route: null
  s: 315.04579844243807
  speed: 32.611031411735155
  desired_speed: 36.234479346372396
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 5
  route: null
  s: 409.1043307824124
  speed: 29.847784748628552
  desired_speed: 33.164205276253945
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 5
  route: null
  s: 480.12089911102817
  speed: 26.211268366493417
  desired_speed: 29.123631518326018
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 530.8845425915925
  speed: 29.44470346064235
  desired_speed: 32.7163371784915
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 581.8958096645584
  speed: 31.2557577182524
  desired_speed: 34.72861968694711
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 792.8867844336771
  speed: 26.178630290178425
  desired_speed: 29.087366989087137
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
