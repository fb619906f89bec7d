name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 5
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
  lane: 4
  route: null
  s: 255.66913923235845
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
  s: 647.7029221842466
  speed: 17.240280774337826
  desired_speed: 19.155867527042027
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 41.798433341616764
  speed: 32.31558449034416
  desired_speed: 35.90620498927129
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 120.46369456240012
  speed: 32.535757783723454
  desired_speed: 36.15084198191495
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 372.2021555103113
  speed: 26.29138845250985
  desired_speed: 29.212653836122055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 511.23705258192274
  speed: 27.870861570168707
  desired_speed: 30.967623966854116
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 593.2486474093636
  speed: 30.195902794288642
  desired_speed: 33.55100310476516
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 731.2871713875982
  speed: 25.97703420158765
  desired_speed: 28.863371335097387
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 28.907026946841775
  speed: 27.960272361469208
  desired_speed: 31.066969290521342
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 82.98030861840786
  speed: 26.267033741900185
  desired_speed: 29.185593046555763
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 170.17697764908897
  speed: 31.325661593482636
  desired_speed: 34.80629065942515
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 241.9623753114805
  speed: 27.669729083785956
  desired_speed: 30.74414342642884
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 319.21695951905815
  speed: 27.435570053697603
  desired_speed: 30.48396672633067
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 368.76858278560036
  speed: 29.158811405541528
  desired_speed: 32.398679339490585
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 431.76943893654885
  speed: 30.23082109282719
  desired_speed: 33.58980121425243
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 495.5251552821338
  speed: 27.144016174053
  desired_speed: 30.16001797117
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 560.7359821318007
  speed: 30.80390537059645
  desired_speed: 34.22656152288494
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 644.1319776280238
  speed: 27.014407901981347
  desired_speed: 30.016008779979273
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 750.6752416033999
  speed: 30.86024116408381
  desired_speed: 34.28915684898201
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 39.16862702041442
  speed: 29.143350466306906
  desired_speed: 32.381500518118784
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 160.6794124104603
  speed: 29.858825244529807
  desired_speed: 33.176472493922006
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 309.95743316068837
  speed: 27.60706334969472
  desired_speed: 30.67451483299413
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 4
  route: null
  s: 411.8495415200139
  speed: 32.25115315804461
  desired_speed: 35.834614620049564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 488.9026171560689
  speed: 26.739908513900307
  desired_speed: 29.71100945988923
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 4
  route: null
  s: 559.9492637792295
  speed: 27.77463158741153
  desired_speed: 30.86070176379059
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 614.2158096539603
  speed: 28.190397083975924
  desired_speed: 31.322663426639917
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 6.770672715586989
  speed: 28.578576364015472
  desired_speed: 31.75397373779497
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 57.39697926612115
  speed: 25.920927378083125
  desired_speed: 28.80103042009236
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 110.96075470482066
  speed: 29.25762675347379
  desired_speed: 32.50847417052643
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 5
  route: null
  s: 239.76144835956887
  speed: 32.67414129690661
  desired_speed: 36.30460144100734
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 5
  route: null
  s: 374.54174606182244
  speed: 28.124513992081756
  desired_speed: 31.24945999120195
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 5
  route: null
  s: 434.2035212264492
  speed: 27.58774865567439
  desired_speed: 30.65305406186043
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 5
  route: null
  s: 739.7683615133285
  speed: 29.22102141512878
  desired_speed: 32.46780157236531
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
