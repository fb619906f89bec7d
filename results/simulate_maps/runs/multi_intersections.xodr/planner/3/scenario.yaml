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
- 3
- 4
- 5
- 6
- 7
- 8
- 9
- 10
- 11
road:
  highway:
    lanes: 1
    lane_width: 3.75
    segments:
    - length: 214.59379240567318
      curvature: 0.0
    - length: 5.025420100408973
      curvature: 0.0018739361694469665
    - length: 7.268576071296741
      curvature: 0.08277174679576946
    - length: 6.441504890161986
      curvature: 0.06104866558519477
    - length: 7.26895336035004
      curvature: 0.0827940086782463
    - length: 4.714722888362474
      curvature: -0.015661553657978774
    - length: 5.2806505577225495
      curvature: 0.014587252731217457
    - length: 4.702924175691953
      curvature: -0.016379210336601897
    - length: 5.280650557722588
      curvature: 0.014587252731219372
    - length: 4.702924175691941
      curvature: -0.016379210336604205
    - length: 5.2806505577226
      curvature: 0.014587252731221358
    - length: 4.702924175691902
      curvature: -0.016379210336606605
    - length: 5.28065055772264
      curvature: 0.014587252731223266
    - length: 4.702924175691875
      curvature: -0.01637921033660821
    - length: 5.280650557722646
      curvature: 0.014587252731223584
    - length: 4.702924175691875
      curvature: -0.01637921033660821
    - length: 5.280650557722646
      curvature: 0.014587252731223584
    - length: 4.702924175691875
      curvature: -0.01637921033660821
    - length: 5.280650557722646
      curvature: 0.014587252731223584
    - length: 4.702924175691883
      curvature: -0.01637921033660781
    - length: 5.28065055772262
      curvature: 0.014587252731222312
    - length: 4.702924175691923
      curvature: -0.016379210336605405
    - length: 5.280650557722636
      curvature: 0.01458725273122025
    - length: 4.702924175691905
      curvature: -0.016379210336603195
    - length: 5.280650557722596
      curvature: 0.014587252731218341
    - length: 4.702924175691945
      curvature: -0.01637921033660079
    - length: 5.280650557722554
      curvature: 0.01458725273121711
    - length: 4.702924176442596
      curvature: -0.01637921029105669
    - length: 5.280650556212121
      curvature: 0.014587252659760021
    - length: 4.702924177176801
      curvature: -0.01637921024650886
    - length: 5.280650556212129
      curvature: 0.014587252659760337
    - length: 4.702924177176789
      curvature: -0.016379210246509658
    - length: 5.280650556212136
      curvature: 0.014587252659760654
    - length: 4.702924177176795
      curvature: -0.016379210246509256
    - length: 5.280650556212109
      curvature: 0.014587252659759384
    - length: 4.702924177176834
      curvature: -0.016379210246506855
    - length: 5.2806505562120885
      curvature: 0.01458725265975843
    - length: 4.702924177176815
      curvature: -0.016379210246508055
    - length: 5.280650556455867
      curvature: 0.014587252671291257
    - length: 4.960423815155876
      curvature: -0.001544810866176605
    - length: 5.641985027914835
      curvature: 0.030570611714714955
    - length: 4.966035266726028
      curvature: -0.0012335447683909726
    - length: 5.641984607741917
      curvature: 0.03057061398671402
    - length: 4.9660350923916745
      curvature: -0.0012335448139023561
    - length: 5.6419846788127455
      curvature: 0.030570613602413053
    - length: 4.966035408691245
      curvature: -0.0012335447313306064
    - length: 5.641985241127493
      curvature: 0.030570610561812556
    - length: 4.966036215624552
      curvature: -0.0012335445206833303
    - length: 5.641986294686087
      curvature: 0.03057060486491926
    - length: 4.966037513191329
      curvature: -0.0012335441819560694
    - length: 5.641987839487983
      curvature: 0.030570596511732773
    - length: 4.96603930139127
      curvature: -0.0012335437151498154
    - length: 5.641989875532886
      curvature: 0.03057058550226001
    - length: 4.966041580223923
      curvature: -0.0012335431202606648
    - length: 5.64199240282009
      curvature: 0.03057057183650771
    - length: 4.966044349688526
      curvature: -0.0012335423972920216
    - length: 5.641995421349107
      curvature: 0.030570555514497312
    - length: 4.963084768919306
      curvature: -0.00139808399190995
    - length: 5.318977066729548
      curvature: 0.01638629738319078
    - length: 4.665289516805947
      curvature: -0.018682300353671175
    - length: 5.31897706672952
      curvature: 0.016386297383190862
    - length: 4.665289516806044
      curvature: -0.018682300353668503
    - length: 5.318977066729326
      curvature: 0.016386297383187455
    - length: 4.665289516806122
      curvature: -0.018682300353663618
    - length: 5.318977066729398
      curvature: 0.016386297383185228
    - length: 4.665289516806083
      curvature: -0.018682300353666064
    - length: 5.318977066729326
      curvature: 0.016386297383187455
    - length: 4.665289516806083
      curvature: -0.018682300353666064
    - length: 5.31897706672948
      curvature: 0.016386297383188985
    - length: 4.665289516806032
      curvature: -0.01868230035367083
    origin:
      x: 279.00000000003496
      "y": 3.749999999957872
      heading: 3.141592653588712
vehicles:
- id: 0
  lane: 1
  route: null
  s: 223.6603647897494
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
  s: 10.263192626926344
  speed: 12.806388576110782
  desired_speed: 14.229320640123092
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 55.32777819327973
  speed: 12.698735400794478
  desired_speed: 14.109706000882753
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 87.44084932139033
  speed: 13.443185518463332
  desired_speed: 14.936872798292592
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 141.41938691272128
  speed: 11.064540743794302
  desired_speed: 12.293934159771446
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 184.91396999143217
  speed: 11.529524080157172
  desired_speed: 12.810582311285746
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 278.5895616970749
  speed: 13.132394343707011
  desired_speed: 14.591549270785567
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 320.2846542207342
  speed: 10.921852831647751
  desired_speed: 12.135392035164168
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 386.1736669768153
  speed: 12.759025392946851
  desired_speed: 14.176694881052057
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 421.69955348678
  speed: 12.642529433667695
  desired_speed: 14.04725492629744
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 465.5955124247469
  speed: 10.776995131451717
  desired_speed: 11.974439034946352
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 509.0471092178579
  speed: 10.888875106362148
  desired_speed: 12.098750118180165
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
