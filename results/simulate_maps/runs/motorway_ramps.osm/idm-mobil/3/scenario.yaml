name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 10 lanelets, seed 3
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
road:
  highway:
    lanes: 5
    lane_width: 3.7499878560869884
    segments:
    - length: 40.10004984436268
      curvature: 0.0006650717431721647
    - length: 20.0497767494326
      curvature: 0.0006644199883252521
    - length: 20.05044243019456
      curvature: 0.0006661655974604862
    - length: 20.04952078300993
      curvature: 0.0006637479113162487
    - length: 20.05046312384231
      curvature: 0.0006662210712146233
    - length: 20.049422764600045
      curvature: 0.0006634907841006698
    - length: 20.050692376007284
      curvature: 0.0006668224008599945
    - length: 20.049315156573172
      curvature: 0.0006632086860421868
    - length: 20.05066332149238
      curvature: 0.0006667465881150824
    - length: 20.04926106528232
      curvature: 0.0006630668345518979
    - length: 20.050816922384218
      curvature: 0.0006671497822718323
    - length: 20.049119561831592
      curvature: 0.0006626954083313987
    - length: 20.050979376427577
      curvature: 0.000667576076993232
    - length: 20.048815065540868
      curvature: 0.000661896021223638
    - length: 20.051327118592315
      curvature: 0.0006684861908723465
    - length: 20.048655784134375
      curvature: 0.0006614768540754778
    - length: 20.051437273013143
      curvature: 0.0006687755145946089
    - length: 20.048530084079193
      curvature: 0.0006611486103994604
    - length: 20.051492478381142
      curvature: 0.0006689217724702506
    - length: 20.048402798561316
      curvature: 0.0006608158450518869
    - length: 20.051538174755542
      curvature: 0.0006690412679110046
    - length: 20.04864274180643
      curvature: 0.0006614445047970955
    - length: 20.051215680315323
      curvature: 0.0006681964046143926
    - length: 20.04876679999791
      curvature: 0.0006617700377584112
    - length: 20.051308580995105
      curvature: 0.000668438132324272
    - length: 20.04870907083045
      curvature: 0.0006616176490224191
    - length: 20.051338415676767
      curvature: 0.0006685168846515908
    - length: 20.048404007556815
      curvature: 0.0006608180007617961
    - length: 20.05186590957837
      curvature: 0.0006699004290417186
    - length: 20.04813095457394
      curvature: 0.0006601020496552095
    - length: 20.051802366451792
      curvature: 0.0006697354682251943
    - length: 20.04810551689474
      curvature: 0.000660035075048035
    - length: 20.052020743885638
      curvature: 0.0006703075256801629
    - length: 20.047909035850267
      curvature: 0.0006595197234635707
    - length: 20.051910545633664
      curvature: 0.0006700173899455709
    - length: 20.04839901190228
      curvature: 0.0006608035361636081
    - length: 20.05138886062485
      curvature: 0.0006686485075004057
    - length: 20.048720512363072
      curvature: 0.0006616477454348532
    - length: 20.05130134017243
      curvature: 0.0006684201124583854
    - length: 20.048629910713228
      curvature: 0.0006614105092447067
    - length: 20.051458513821036
      curvature: 0.0006688318946067608
    - length: 20.04849373090649
      curvature: 0.0006610537786945921
    - length: 20.051428881605577
      curvature: 0.0006687537430546693
    - length: 20.04854251706429
      curvature: 0.0006611813806361964
    origin:
      x: -0.000010818619916618646
      "y": -3.7499392804318212
      heading: -5.769949307466923e-7
    lane_extents:
    - lane: 0
      from: 100.24982087178566
      to: 350.87505021188343
vehicles:
- id: 0
  lane: 5
  route: null
  s: 5.056755499646644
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
  s: 66.60848958682769
  speed: 20.351487401257916
  desired_speed: 22.612763779175463
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 153.09775393272974
  speed: 20.086925793396084
  desired_speed: 22.31880643710676
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 731.357576788115
  speed: 18.224377413530807
  desired_speed: 20.24930823725645
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 31.571555622204173
  speed: 28.343248058846452
  desired_speed: 31.492497843162724
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 108.5102149939825
  speed: 28.333650181026478
  desired_speed: 31.481833534473864
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 221.0091877712024
  speed: 31.165721883451788
  desired_speed: 34.62857987050199
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 285.55886840819124
  speed: 28.239647525180562
  desired_speed: 31.377386139089513
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 387.39061888082915
  speed: 29.412519075904626
  desired_speed: 32.68057675100514
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 461.10111811192183
  speed: 31.88393929906757
  desired_speed: 35.42659922118619
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 518.8517417194781
  speed: 31.29538019601552
  desired_speed: 34.772644662239465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 706.7118785127659
  speed: 25.794764350006933
  desired_speed: 28.66084927778548
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 847.3905214862209
  speed: 30.67904468036381
  desired_speed: 34.087827422626454
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 18.14304080222744
  speed: 30.040869904404545
  desired_speed: 33.37874433822727
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 80.07920378941071
  speed: 27.452288999614982
  desired_speed: 30.502543332905535
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 129.24859867015365
  speed: 28.838495814138188
  desired_speed: 32.04277312682021
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 241.50027493278463
  speed: 27.29981725825539
  desired_speed: 30.333130286950436
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 306.7582142474377
  speed: 30.316540241344825
  desired_speed: 33.68504471260536
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 404.4991167311969
  speed: 30.238764703264316
  desired_speed: 33.59862744807146
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 456.8287735168553
  speed: 27.345345975680356
  desired_speed: 30.38371775075595
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 556.0678291386462
  speed: 26.91009542621271
  desired_speed: 29.900106029125233
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 646.5938865742322
  speed: 31.104312899615717
  desired_speed: 34.560347666239686
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 740.5232442025176
  speed: 29.037746670642303
  desired_speed: 32.26416296738034
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 815.0846037778181
  speed: 29.217792170883225
  desired_speed: 32.46421352320358
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 880.7542184078205
  speed: 32.216031447846596
  desired_speed: 35.79559049760733
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 2.7768810088633633
  speed: 29.901008235422555
  desired_speed: 33.22334248380284
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 66.00173276200613
  speed: 31.98761424668298
  desired_speed: 35.54179360742553
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 142.30374203195296
  speed: 32.03357268764027
  desired_speed: 35.59285854182252
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 411.8304216837307
  speed: 32.49372143186242
  desired_speed: 36.10413492429157
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 488.22976201359626
  speed: 26.723034016865043
  desired_speed: 29.692260018738935
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 585.473105599061
  speed: 30.929183475703947
  desired_speed: 34.36575941744883
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 735.7615958863463
  speed: 31.637953055591343
  desired_speed: 35.15328117287927
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 808.8826045126938
  speed: 29.708168935446352
  desired_speed: 33.00907659494039
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 861.5201990638027
  speed: 28.45874351210129
  desired_speed: 31.620826124556988
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 5
  route: null
  s: 74.81853911069113
  speed: 31.496433132604075
  desired_speed: 34.996036814004526
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 683.505930523528
  speed: 29.92075699149405
  desired_speed: 33.2452855461045
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 750.0218624508956
  speed: 25.720860473758442
  desired_speed: 28.578733859731603
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 802.7582998175604
  speed: 31.57853046183755
  desired_speed: 35.087256068708385
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
