name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 4 lanelets, seed 2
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
- 12
- 13
- 14
- 15
- 16
- 17
- 18
- 19
- 20
- 21
- 22
- 23
- 24
- 25
- 26
- 27
- 28
road:
  highway:
    lanes: 5
    lane_width: 3.000351814787695
    segments:
    - length: 158.64076579454317
      curvature: 0.0
    - length: 19.820743954394015
      curvature: -0.00003144864029969754
    - length: 19.8300991491117
      curvature: 1.1512439316690669e-8
    - length: 19.965634291505193
      curvature: 0.00045261042853791164
    - length: 19.73626656475122
      curvature: -0.0003169322804715732
    - length: 19.802609785177474
      curvature: -0.00009252852092496716
    - length: 19.85615392470735
      curvature: 0.00008747952500556414
    - length: 19.8574285293932
      curvature: 0.00009198728403188624
    - length: 19.79579094854123
      curvature: -0.0001155298601531392
    - length: 19.86440914335994
      curvature: 0.00011513078206359169
    - length: 19.795790948541196
      curvature: -0.0001155298601528702
    - length: 19.86440914335977
      curvature: 0.00011513078206301143
    - length: 19.79579094854134
      curvature: -0.00011552986015257773
    - length: 19.864409143359854
      curvature: 0.00011513078206330157
    - length: 19.795790948541107
      curvature: -0.00011552986015316234
    - length: 19.864409143360078
      curvature: 0.00011513078206385918
    - length: 19.795790948540947
      curvature: -0.00011552986015370168
    - length: 19.864409143360156
      curvature: 0.00011513078206412699
    - length: 19.79579094854109
      curvature: -0.00011552986015343169
    - length: 19.864409143359886
      curvature: 0.00011513078206359202
    origin:
      x: 368.1619920224653
      "y": 896.9447694655902
      heading: -1.566308135768233
    lane_extents:
    - lane: 0
      from: 204.55523266095574
      to: 234.90111444397854
vehicles:
- id: 0
  lane: 2
  route: null
  s: 173.4368647488908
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
    route_hypotheses: false
  intentions: false
- id: 1
  lane: 2
  route: null
  s: 1.6453760463754685
  speed: 13.597447479180978
  desired_speed: 15.108274976867753
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 49.691478663719764
  speed: 14.132473335557902
  desired_speed: 15.702748150619891
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 121.48808249291639
  speed: 14.292527575582602
  desired_speed: 15.88058619509178
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 275.66404182201205
  speed: 14.117348753137781
  desired_speed: 15.685943059041978
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 322.2893621597461
  speed: 16.092770037193493
  desired_speed: 17.88085559688166
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 382.2522126809391
  speed: 12.797465271719712
  desired_speed: 14.219405857466347
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 426.18725481657054
  speed: 15.596395432364446
  desired_speed: 17.329328258182716
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 491.79129513665987
  speed: 14.352721587631645
  desired_speed: 15.947468430701829
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 11.125963069516976
  speed: 15.922633872019128
  desired_speed: 17.691815413354586
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 110.80544940792589
  speed: 15.83696082277518
  desired_speed: 17.596623136416866
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 218.3115265552498
  speed: 14.552035219064134
  desired_speed: 16.16892802118237
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 305.4372150505844
  speed: 13.06291091777809
  desired_speed: 14.514345464197877
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 334.05152225643366
  speed: 16.336508560426896
  desired_speed: 18.151676178252107
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 381.26614852910205
  speed: 13.96074631417639
  desired_speed: 15.511940349084878
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 504.37176448587434
  speed: 14.826906258929865
  desired_speed: 16.47434028769985
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 48.51884405199607
  speed: 14.04899349150504
  desired_speed: 15.609992768338934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 102.11222048299769
  speed: 14.342770537779353
  desired_speed: 15.936411708643725
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 173.49273371348096
  speed: 14.772456900135026
  desired_speed: 16.41384100015003
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 210.57723369509804
  speed: 13.277573463832367
  desired_speed: 14.752859404258185
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 261.84554715725056
  speed: 15.926682762937002
  desired_speed: 17.696314181041114
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 320.3099646800595
  speed: 14.824622349526575
  desired_speed: 16.471802610585083
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 4
  route: null
  s: 395.11409177764017
  speed: 14.059150271977979
  desired_speed: 15.621278079975532
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 4
  route: null
  s: 494.8745819138252
  speed: 15.514329537517906
  desired_speed: 17.23814393057545
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 5
  route: null
  s: 33.90748192865307
  speed: 13.365848774815726
  desired_speed: 14.850943083128584
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 5
  route: null
  s: 66.33604444732137
  speed: 13.528225951931152
  desired_speed: 15.03136216881239
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 152.71867400145211
  speed: 16.3821155747507
  desired_speed: 18.202350638611886
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 329.1069831366923
  speed: 13.61207693476664
  desired_speed: 15.124529927518488
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 449.60185230207065
  speed: 13.58870092424403
  desired_speed: 15.098556582493366
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
