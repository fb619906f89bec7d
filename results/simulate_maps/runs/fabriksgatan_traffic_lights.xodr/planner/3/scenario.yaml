name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 3 lanelets, seed 3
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
road:
  highway:
    lanes: 1
    lane_width: 3.4999999999999996
    segments:
    - length: 14.918799298608214
      curvature: 0.0
    - length: 4.0805811705502455
      curvature: -0.06014862001389591
    - length: 1.7338231935328863
      curvature: -0.549387777727325
    - length: 3.7397045969563827
      curvature: -0.0904922410773666
    - length: 4.658316507838862
      curvature: -0.019400590002432654
    - length: 5.288622569202652
      curvature: 0.016964781682811354
    - length: 4.65894652313687
      curvature: -0.01935891396871425
    - length: 5.28926615681592
      curvature: 0.016997115802305847
    - length: 4.659576527381768
      curvature: -0.01931724988009324
    - length: 5.289909736138996
      curvature: 0.017029441692416294
    - length: 4.660206527021918
      curvature: -0.019275597293359797
    - length: 5.290553314500419
      curvature: 0.01706175972803807
    - length: 4.660836528938294
      curvature: -0.01923395575200922
    - length: 5.291196897591095
      curvature: 0.017094070188705297
    - length: 4.661466536383137
      curvature: -0.019192325054616013
    - length: 5.29184048531477
      curvature: 0.017126373050471096
    - length: 4.662096544917676
      curvature: -0.019150705522806413
    - length: 5.2924796565757255
      curvature: 0.017158446408493514
    - length: 4.659852074810676
      curvature: -0.01929903045793994
    - length: 5.288530068261835
      curvature: 0.016960132722625827
    - length: 4.660286120692187
      curvature: -0.019270336266656553
    - length: 5.289052995933686
      curvature: 0.016986407102597967
    - length: 4.66079802775796
      curvature: -0.019236501685963435
    - length: 5.289575900200411
      curvature: 0.01701267511880348
    - length: 4.661309921630908
      curvature: -0.019202675417289743
    - length: 5.290098800459955
      curvature: 0.017038937716528545
    - length: 4.661821820154801
      curvature: -0.019168856319860036
    - length: 5.290621713184556
      curvature: 0.017065195684912892
    - length: 4.662338113664136
      curvature: -0.019134754446569875
    - length: 5.291141553422069
      curvature: 0.017091294308151265
    - length: 4.662849827459739
      curvature: -0.01910096234190459
    - length: 5.291664508166048
      curvature: 0.0171175442266896
    - length: 4.663361784536148
      curvature: -0.01906716149201378
    - length: 5.292187479301745
      curvature: 0.017143789871178493
    - length: 4.663873750149287
      curvature: -0.019033367389450568
    - length: 5.292710448346435
      curvature: 0.01717003032043406
    - length: 4.664385699635206
      curvature: -0.018999581658619594
    - length: 5.293233382838684
      curvature: 0.01719626394446874
    - length: 4.665697886478183
      curvature: -0.01891301096990884
    - length: 5.296280735382878
      curvature: 0.01734902083121487
    - length: 4.664864234516961
      curvature: -0.018967995159852574
    - length: 5.294991454607599
      curvature: 0.017284410402432
    - length: 4.663602039549286
      curvature: -0.01905129177560264
    - length: 5.293701938509212
      curvature: 0.017219756675126742
    - length: 4.662339711452316
      curvature: -0.019134642225319964
    - length: 5.292412357542321
      curvature: 0.017155068300969908
    - length: 4.66107736584037
      curvature: -0.01921803878821078
    - length: 5.29112278589248
      curvature: 0.017090349064001423
    - length: 4.659815040432301
      curvature: -0.01930147893679973
    - length: 5.289833234833274
      curvature: 0.017025599544648943
    - length: 4.6585527277212195
      curvature: -0.01938496318950268
    - length: 5.288543686106972
      curvature: 0.01696081878928575
    - length: 4.657290407651078
      curvature: -0.019468492956010396
    - length: 5.287254125305574
      curvature: 0.016896005984592507
    - length: 4.656206792340556
      curvature: -0.019540235228950178
    - length: 5.290965639410943
      curvature: 0.017082459261955486
    - length: 4.658295997064317
      curvature: -0.0194019489718399
    - length: 5.290963943657727
      curvature: 0.017082374135519003
    - length: 4.6582943372377486
      curvature: -0.019402058791524193
    - length: 5.290962247904563
      curvature: 0.01708228900902846
    - length: 4.658292677411101
      curvature: -0.01940216861128555
    - length: 5.290960552151384
      curvature: 0.017082203882480374
    - length: 4.658291017584565
      curvature: -0.019402278431122418
    - length: 5.29095885639804
      curvature: 0.017082118755878596
    - length: 4.658289357758019
      curvature: -0.019402388251040643
    origin:
      x: 49.06331192489653
      "y": 5.4276496059030945
      heading: -2.9486133429723864
vehicles:
- id: 0
  lane: 1
  route: null
  s: 4.999999999999995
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
  s: 243.9574938343454
  speed: 13.04804586586962
  desired_speed: 14.497828739855132
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 315.3768732148467
  speed: 10.96119352488922
  desired_speed: 12.179103916543577
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
