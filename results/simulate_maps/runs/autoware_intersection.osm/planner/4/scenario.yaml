name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 4 lanelets, seed 4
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
- 29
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
  lane: 4
  route: null
  s: 173.34247116949095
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
  s: 37.308727506923
  speed: 15.308868781061413
  desired_speed: 17.009854201179348
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 145.1131776721314
  speed: 13.952630395702776
  desired_speed: 15.502922661891974
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 184.3851213706741
  speed: 13.878063153517674
  desired_speed: 15.420070170575194
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 235.49510190831708
  speed: 13.106645501940635
  desired_speed: 14.562939446600705
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 350.04344669643245
  speed: 15.069518581517084
  desired_speed: 16.743909535018982
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 387.22791461338835
  speed: 15.97364138001618
  desired_speed: 17.7484904222402
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 481.95443449138975
  speed: 15.952667496670536
  desired_speed: 17.725186107411705
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 36.72318562353819
  speed: 15.837193051922506
  desired_speed: 17.596881168802785
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 70.94204296764826
  speed: 14.36731545099879
  desired_speed: 15.9636838344431
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 197.90700551025316
  speed: 15.982061487873358
  desired_speed: 17.757846097637064
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 258.2108864409169
  speed: 14.28081436009701
  desired_speed: 15.8675715112189
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 295.76977321531507
  speed: 12.823788092658868
  desired_speed: 14.248653436287631
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 363.5812443076498
  speed: 13.283273981536604
  desired_speed: 14.759193312818448
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 445.12910933318426
  speed: 15.709350823434377
  desired_speed: 17.45483424826042
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 4
  route: null
  s: 9.179083752351136
  speed: 12.94596274217788
  desired_speed: 14.38440304686431
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 4
  route: null
  s: 44.78156425228981
  speed: 15.45558358794323
  desired_speed: 17.172870653270255
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 4
  route: null
  s: 85.16729855702455
  speed: 14.09907144364984
  desired_speed: 15.665634937388711
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 4
  route: null
  s: 135.41239033151837
  speed: 15.388123766786949
  desired_speed: 17.097915296429942
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 4
  route: null
  s: 317.2526346299859
  speed: 12.822021594525891
  desired_speed: 14.246690660584322
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 4
  route: null
  s: 350.0387703001735
  speed: 13.247693429927798
  desired_speed: 14.719659366586443
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 4
  route: null
  s: 399.67322792226486
  speed: 13.745765806989935
  desired_speed: 15.273073118877704
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 4
  route: null
  s: 469.5037811059527
  speed: 14.114811757611358
  desired_speed: 15.68312417512373
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 5
  route: null
  s: 46.3747927720815
  speed: 14.764923350795502
  desired_speed: 16.40547038977278
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 5
  route: null
  s: 91.28337595570514
  speed: 13.215410974088087
  desired_speed: 14.683789971208984
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 5
  route: null
  s: 215.95825254753944
  speed: 15.67645179736764
  desired_speed: 17.418279774852934
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 5
  route: null
  s: 296.2103165662917
  speed: 14.220790958348124
  desired_speed: 15.800878842609025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 5
  route: null
  s: 389.0035325094966
  speed: 13.861263840420898
  desired_speed: 15.401404267134332
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 5
  route: null
  s: 451.9287683811596
  speed: 15.155885795915392
  desired_speed: 16.839873106572657
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 5
  route: null
  s: 504.630296541101
  speed: 16.134138270710892
  desired_speed: 17.926820300789878
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
