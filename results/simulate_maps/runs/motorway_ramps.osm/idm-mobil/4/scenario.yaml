name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 10 lanelets, seed 4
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
  lane: 3
  route: null
  s: 5.031378370583652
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
  s: 87.58824557035007
  speed: 17.009578815184934
  desired_speed: 18.899532016872147
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 184.43355202280026
  speed: 20.16472678447885
  desired_speed: 22.40525198275428
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 762.8631114603711
  speed: 19.684618364606877
  desired_speed: 21.87179818289653
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 16.4251364891558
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
  s: 66.23281439884052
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
  s: 129.25932230840837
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
  s: 196.2220671933724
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
  s: 419.11095848864034
  speed: 29.28594369782564
  desired_speed: 32.53993744202849
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 538.5374358281001
  speed: 26.99124772104015
  desired_speed: 29.990275245600166
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 596.2853635596235
  speed: 26.75276504691225
  desired_speed: 29.725294496569166
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 658.0856396942557
  speed: 30.400191317387662
  desired_speed: 33.77799035265296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 736.8204939214287
  speed: 32.22718026984205
  desired_speed: 35.80797807760228
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 795.2632737418974
  speed: 26.644061589549434
  desired_speed: 29.60451287727715
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 78.42115842074352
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
  s: 229.86076900191762
  speed: 27.41218946063799
  desired_speed: 30.457988289597765
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 379.0257615246867
  speed: 31.16026272761508
  desired_speed: 34.62251414179453
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 434.61339796070234
  speed: 30.886554267288417
  desired_speed: 34.318393630320465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 489.9600870584719
  speed: 28.21310285370018
  desired_speed: 31.347892059666865
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 610.9537495803264
  speed: 29.26135380536483
  desired_speed: 32.51261533929426
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 677.163767671216
  speed: 31.90141255889664
  desired_speed: 35.4460139543296
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 742.4332153351913
  speed: 28.22260623692137
  desired_speed: 31.358451374357074
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 800.3729868437313
  speed: 31.65400745025336
  desired_speed: 35.1711193891704
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 41.33774214705518
  speed: 26.75556716081757
  desired_speed: 29.728407956463965
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 4
  route: null
  s: 119.55202598079796
  speed: 26.986209696865785
  desired_speed: 29.984677440961985
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 229.9776804455651
  speed: 30.483464819970198
  desired_speed: 33.87051646663355
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 284.7225926788718
  speed: 28.61159893264029
  desired_speed: 31.790665480711432
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 343.2874888539087
  speed: 27.5792204489453
  desired_speed: 30.643578276605886
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 450.33959477094317
  speed: 30.407467436606964
  desired_speed: 33.78607492956329
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 515.3928653775412
  speed: 25.897488745042555
  desired_speed: 28.77498749449173
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 593.5180970366324
  speed: 27.43745305295447
  desired_speed: 30.486058947727187
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 642.478957979401
  speed: 31.414218016306865
  desired_speed: 34.9046866847854
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 698.4319674920517
  speed: 31.91887266816555
  desired_speed: 35.4654140757395
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 795.2246192374638
  speed: 26.498201587497704
  desired_speed: 29.442446208330782
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 877.4457550166667
  speed: 31.407507007715736
  desired_speed: 34.89723000857304
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 40.17705498919906
  speed: 26.43030279622411
  desired_speed: 29.36700310691568
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 154.78946688281007
  speed: 25.99664519894851
  desired_speed: 28.885161332165012
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 208.08752250904203
  speed: 29.43157043460361
  desired_speed: 32.701744927337344
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 5
  route: null
  s: 264.28297493770543
  speed: 31.448093523349346
  desired_speed: 34.94232613705483
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 5
  route: null
  s: 327.4707897613457
  speed: 32.52023556044988
  desired_speed: 36.13359506716654
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 399.12532533569805
  speed: 27.47156702113854
  desired_speed: 30.523963356820598
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 496.1195413580663
  speed: 32.97285830982377
  desired_speed: 36.636509233137524
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 553.6614953792523
  speed: 26.537976050610098
  desired_speed: 29.48664005623344
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 636.3882192811478
  speed: 27.116348608074894
  desired_speed: 30.129276231194325
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 779.9455616900094
  speed: 27.360914664287684
  desired_speed: 30.401016293652983
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 5
  route: null
  s: 847.1223207659564
  speed: 32.200030978111805
  desired_speed: 35.777812197902
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
