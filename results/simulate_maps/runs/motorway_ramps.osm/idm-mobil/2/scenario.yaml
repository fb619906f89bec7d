name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 10 lanelets, seed 2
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
  lane: 2
  route: null
  s: 5.0187850573908195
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
  s: 101.26695771183739
  speed: 18.459693232398614
  desired_speed: 20.51077025822068
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 188.50180195471313
  speed: 17.96898902911135
  desired_speed: 19.965543365679274
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 763.0774161446626
  speed: 21.24395387085081
  desired_speed: 23.604393189834234
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 175.578643223207
  speed: 32.20669002950247
  desired_speed: 35.78521114389163
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 299.403598527114
  speed: 31.296373370325373
  desired_speed: 34.77374818925041
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 359.35084197938534
  speed: 28.34551199396038
  desired_speed: 31.495013326622644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 412.7273774156539
  speed: 32.423532512349
  desired_speed: 36.026147235943334
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 542.735350620856
  speed: 26.855009775266947
  desired_speed: 29.838899750296605
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 634.4625582434417
  speed: 32.81867907114965
  desired_speed: 36.465198967944055
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 864.3116098895111
  speed: 31.34364841403131
  desired_speed: 34.826276015590345
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 46.66408783318629
  speed: 31.872131826814062
  desired_speed: 35.41347980757118
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 118.62682571201714
  speed: 27.619978808349988
  desired_speed: 30.6888653426111
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 227.72954925155744
  speed: 26.748154510709806
  desired_speed: 29.72017167856645
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 274.6552165528657
  speed: 27.03453756066063
  desired_speed: 30.0383750674007
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 529.217465496704
  speed: 26.23760239731906
  desired_speed: 29.15289155257673
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 640.9056719617926
  speed: 30.552207049625654
  desired_speed: 33.94689672180628
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 700.0106667629034
  speed: 27.055450874908427
  desired_speed: 30.061612083231584
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 817.0200081430979
  speed: 26.644597807167745
  desired_speed: 29.605108674630827
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 878.2355410529645
  speed: 31.25624897616973
  desired_speed: 34.72916552907748
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 22.526000915246303
  speed: 29.307474506488532
  desired_speed: 32.563860562765036
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 89.59459069875368
  speed: 32.50154819636045
  desired_speed: 36.11283132928939
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 4
  route: null
  s: 153.82403744509548
  speed: 31.25690840601927
  desired_speed: 34.7298982289103
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 272.8606069396644
  speed: 28.979880095345454
  desired_speed: 32.19986677260606
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 4
  route: null
  s: 330.00993856501503
  speed: 32.98573923065394
  desired_speed: 36.65082136739327
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 4
  route: null
  s: 514.9903733885228
  speed: 27.95851136639789
  desired_speed: 31.065012629330987
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 575.5545987725294
  speed: 29.929706154300398
  desired_speed: 33.255229060333775
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 630.8589879445043
  speed: 29.322364424751957
  desired_speed: 32.58040491639106
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 741.111354330602
  speed: 25.616837544353988
  desired_speed: 28.463152827059986
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 814.2487306771485
  speed: 28.038700226054154
  desired_speed: 31.154111362282393
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 5
  route: null
  s: 21.872073505976232
  speed: 32.2883623417518
  desired_speed: 35.875958157502
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 5
  route: null
  s: 121.40699536773633
  speed: 26.886837186631556
  desired_speed: 29.87426354070173
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 5
  route: null
  s: 211.4501190080028
  speed: 27.08164146980015
  desired_speed: 30.090712744222387
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 5
  route: null
  s: 271.1108311232874
  speed: 31.856028285886484
  desired_speed: 35.395586984318314
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 5
  route: null
  s: 326.34231482975554
  speed: 30.106680351742547
  desired_speed: 33.45186705749172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 5
  route: null
  s: 418.0800508524712
  speed: 25.908599622817135
  desired_speed: 28.78733291424126
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 5
  route: null
  s: 484.5896108554702
  speed: 30.98199640910494
  desired_speed: 34.424440454561044
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 5
  route: null
  s: 594.6797054050936
  speed: 27.811840899651333
  desired_speed: 30.902045444057038
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 5
  route: null
  s: 741.281512693051
  speed: 32.19493080789837
  desired_speed: 35.772145342109305
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 5
  route: null
  s: 797.4171333706067
  speed: 32.57573485517977
  desired_speed: 36.19526095019974
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 5
  route: null
  s: 879.1062156688708
  speed: 26.7018541448076
  desired_speed: 29.668726827564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
