name: finite_pfo_rss_random_acceleration_83515
description: "study situation 83515 of seed 1: ego finite_pfo_rss, surrounding random_acceleration"
duration: 12.0
sim_dt: 0.05
decision_period: 0.5
seed: 1141238654529166167
ego: 1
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
  saturate_at_desired: false
  return_after_box: true
tanh_box:
  dxc: 7.0
  dyc: 4.5
  beta: 1000.0
  footprints: false
  margin_x: 2.5
  margin_y: 2.0
  swept: false
inverse_distance:
  delta: 0.01
  clearance: 2.5
  body:
    length: 4.5
    width: 2.0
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
  pair: 10.0
vehicle_size:
  length: 4.5
  width: 2.0
planning_range: null
road:
  intersection:
    lane_width: 4.0
    approach_length: 40.0
    exit_length: 40.0
    conflict_distance: 3.0
vehicles:
- id: 1
  lane: null
  route: south_straight
  s: 28.580096850130285
  speed: 5.0
  desired_speed: 5.0
  weights: null
  behaviour: ne
  size: null
  assumed_others_speed_weight: null
  envelope:
    response_time: 0.5
    ego_brake: 3.0
    ego_max_accel: 3.0
    others_max_accel: 3.0
    others_accel_time: 60.0
    players_accel_time: 0.5
    others_max_brake: 3.0
    others_min_brake: 3.0
    margin: 0.25
    lateral_margin: 0.5
    lateral_motion: 0.5
    route_hypotheses: false
  intentions: true
- id: 2
  lane: null
  route: north_left
  s: 12.162639468140117
  speed: 5.0
  desired_speed: 5.0
  weights: null
  behaviour: random_acceleration
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: null
  route: west_straight
  s: 6.0964884468135025
  speed: 5.0
  desired_speed: 5.5
  weights: null
  behaviour: random_acceleration
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: null
  route: east_straight
  s: 17.86989423508331
  speed: 5.0
  desired_speed: 5.5
  weights: null
  behaviour: random_acceleration
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: null
  route: north_straight
  s: 24.881845664167134
  speed: 5.0
  desired_speed: 5.0
  weights: null
  behaviour: random_acceleration
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
