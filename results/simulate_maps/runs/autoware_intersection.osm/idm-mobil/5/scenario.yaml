name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 4 lanelets, seed 5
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
    lanes: 1
    lane_width: 3.0118306625992113
    segments:
    - length: 14.90074170659973
      curvature: 0.0
    - length: 4.89823484148916
      curvature: -0.004655920380486996
    - length: 5.014484487098666
      curvature: 0.0031463792391523246
    - length: 4.919446351941414
      curvature: -0.003207163724635304
    - length: 5.014484487098593
      curvature: 0.003146379239147854
    - length: 5.390939330221483
      curvature: 0.026301476028653615
    - length: 4.690013180849942
      curvature: -0.019715352098568055
    - length: 5.210791248617036
      curvature: 0.015453978976648597
    - length: 4.725362404798437
      curvature: -0.017067027454177545
    - length: 5.210885604725476
      curvature: 0.015459644853999997
    - length: 4.721692477329625
      curvature: -0.017341223214027632
    - length: 5.215301336579025
      curvature: 0.01572459474794158
    - length: 4.72635772930366
      curvature: -0.01699272447415463
    - length: 5.208135132224408
      curvature: 0.015294769657149153
    - length: 4.620414538300019
      curvature: -0.02494185810809915
    - length: 3.223758215603237
      curvature: -0.1814302187098304
    - length: 4.895846704792024
      curvature: -0.004340155297600884
    - length: 3.237792584827558
      curvature: -0.18036257813839315
    - length: 3.8756980036546604
      curvature: -0.09297608898980128
    - length: 5.29217792435439
      curvature: 0.020275838718670527
    - length: 4.758284795089722
      curvature: -0.014627679229270558
    - length: 5.086492214795378
      curvature: 0.0077870910829991435
    - length: 4.70066153731684
      curvature: -0.01803347036904724
    - length: 5.399094823774754
      curvature: 0.026320336827124927
    - length: 4.543096441690256
      curvature: -0.031279546042503555
    - length: 5.3990948237748935
      curvature: 0.026320336827132806
    - length: 4.543096441690256
      curvature: -0.031279546042503555
    - length: 5.3990948237748935
      curvature: 0.026320336827132806
    - length: 4.543096441690256
      curvature: -0.031279546042503555
    - length: 5.399094823775038
      curvature: 0.026320336827140654
    - length: 4.5430964416899835
      curvature: -0.03127954604252576
    - length: 5.399094823775179
      curvature: 0.026320336827148526
    - length: 4.5430964416899835
      curvature: -0.03127954604252576
    - length: 5.399094823775179
      curvature: 0.026320336827148526
    - length: 4.5430964416899835
      curvature: -0.03127954604252576
    - length: 5.399094823775322
      curvature: 0.02632033682715638
    - length: 4.543096441689711
      curvature: -0.03127954604254798
    - length: 5.399094823775461
      curvature: 0.02632033682716426
    - length: 4.543096441689711
      curvature: -0.03127954604254798
    - length: 5.3990948237754335
      curvature: 0.026320336827164392
    - length: 4.543096441689739
      curvature: -0.031279546042547776
    - length: 5.399094823775606
      curvature: 0.02632033682717211
    - length: 4.543096441689438
      curvature: -0.03127954604257019
    - length: 5.399094823775745
      curvature: 0.026320336827179984
    - length: 4.543096441689409
      curvature: -0.03127954604257038
    - length: 5.399094823775745
      curvature: 0.026320336827179984
    - length: 4.543096441689467
      curvature: -0.031279546042569994
    - length: 5.3990948237758625
      curvature: 0.026320336827187967
    - length: 4.543096441689194
      curvature: -0.0312795460425922
    - length: 5.399094823776001
      curvature: 0.026320336827195846
    - length: 4.5430964416891655
      curvature: -0.03127954604259239
    - length: 5.399094823776029
      curvature: 0.026320336827195704
    - length: 4.543096441689305
      curvature: -0.03127954604258127
    - length: 5.399094823775745
      curvature: 0.026320336827179984
    - length: 4.543096441689409
      curvature: -0.03127954604257038
    - length: 5.399094823775745
      curvature: 0.026320336827179984
    - length: 4.543096441689409
      curvature: -0.03127954604257038
    - length: 5.399094823775828
      curvature: 0.026320336827179415
    - length: 4.543096441689582
      curvature: -0.031279546042558636
    - length: 5.399094823775428
      curvature: 0.02632033682716409
    - length: 4.543096441689717
      curvature: -0.03127954604254755
    - length: 5.399094823775428
      curvature: 0.02632033682716409
    - length: 4.543096441689717
      curvature: -0.03127954604254755
    - length: 5.399094823775484
      curvature: 0.026320336827163816
    - length: 4.543096441689827
      curvature: -0.03127954604253662
    - length: 5.399094823775172
      curvature: 0.026320336827148225
    - length: 4.543096441690019
      curvature: -0.031279546042525135
    - length: 5.399094823775172
      curvature: 0.026320336827148225
    - length: 4.54309644168999
      curvature: -0.031279546042525336
    - length: 5.399094823775172
      curvature: 0.026320336827148225
    - length: 4.543096441690127
      curvature: -0.03127954604251421
    - length: 5.399094823774861
      curvature: 0.02632033682713264
    - length: 4.543096441690262
      curvature: -0.031279546042503124
    origin:
      x: 371.8989966398775
      "y": 728.7397033376844
      heading: -1.6415110586361488
vehicles:
- id: 0
  lane: 1
  route: null
  s: 5.108538008746669
  speed: 13.333333333333336
  desired_speed: 16.666666666666668
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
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
- id: 2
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
- id: 3
  lane: 1
  route: null
  s: 263.3342867376267
  speed: 14.34654892608027
  desired_speed: 15.940609917866967
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 319.88898662937316
  speed: 16.332715086453376
  desired_speed: 18.14746120717042
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 354.10075236017695
  speed: 14.322863623841904
  desired_speed: 15.914292915379894
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
