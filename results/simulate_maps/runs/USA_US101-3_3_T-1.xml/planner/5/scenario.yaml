name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 5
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
road:
  highway:
    lanes: 6
    lane_width: 3.4876860397270995
    segments:
    - length: 19.718167314252202
      curvature: 0.0005680721780052317
    - length: 19.717659009598727
      curvature: 0.0005680868224278505
    - length: 19.26695639206622
      curvature: -0.0005435904088726705
    - length: 19.477667709945504
      curvature: -0.000019677636735656698
    - length: 19.785084488576878
      curvature: 0.0007218897322758054
    - length: 18.949506434537046
      curvature: -0.0013536181938525048
    - length: 20.197137867131165
      curvature: 0.0016805166422982599
    - length: 18.840311774263007
      curvature: -0.0016356479914134438
    - length: 19.910845224608686
      curvature: 0.0010205772042007212
    origin:
      x: -58.87764631651386
      "y": 26.42612691784781
      heading: -0.734398600119622
vehicles:
- id: 0
  lane: 5
  route: null
  s: 5.116865160551109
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
  s: 10.910716194075194
  speed: 11.17892988196239
  desired_speed: 12.421033202180432
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 54.503464321686444
  speed: 13.401127051893884
  desired_speed: 14.890141168770981
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 30.244714457205518
  speed: 12.246851553317313
  desired_speed: 13.607612837019238
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 75.80582461886735
  speed: 12.591416840795752
  desired_speed: 13.990463156439723
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 131.45530572258562
  speed: 13.476097238606737
  desired_speed: 14.973441376229708
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 3
  route: null
  s: 34.28676765596392
  speed: 11.38011892431652
  desired_speed: 12.64457658257391
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 148.7941364904773
  speed: 13.114132943516044
  desired_speed: 14.571258826128938
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 4
  route: null
  s: 5.772080460045677
  speed: 10.641085764495033
  desired_speed: 11.823428627216703
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 4
  route: null
  s: 101.35898522747632
  speed: 13.715964187641845
  desired_speed: 15.239960208490938
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 5
  route: null
  s: 96.36927099529937
  speed: 13.092149271007035
  desired_speed: 14.54683252334115
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 5
  route: null
  s: 137.07328001856365
  speed: 12.710712348308139
  desired_speed: 14.123013720342376
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 5
  route: null
  s: 164.5056821200511
  speed: 12.81296204691545
  desired_speed: 14.236624496572722
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 6
  route: null
  s: 22.413269848775027
  speed: 11.64009943390403
  desired_speed: 12.933443815448923
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 6
  route: null
  s: 69.93188730895095
  speed: 13.229900072914957
  desired_speed: 14.699888969905507
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 6
  route: null
  s: 120.96081748410316
  speed: 13.254123402083012
  desired_speed: 14.726803780092235
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 6
  route: null
  s: 151.47483712677777
  speed: 10.647398922815135
  desired_speed: 11.830443247572372
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
