name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 5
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
    lanes: 2
    lane_width: 3.5061252775247205
    segments:
    - length: 16.075429977368994
      curvature: -0.0025939286806449927
    - length: 16.06678383010024
      curvature: -0.0025953245722941725
    - length: 11.993631918334508
      curvature: -0.05274040485000481
    origin:
      x: -68.47764449018139
      "y": -16.18822657887199
      heading: -0.3077912125807295
vehicles:
- id: 0
  lane: 1
  route: null
  s: 4.611110116756623
  speed: 11.120000000000001
  desired_speed: 13.9
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 46.90505189148965
  speed: 10.963508984696606
  desired_speed: 12.181676649662895
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 19.497459916138162
  speed: 12.766768189091682
  desired_speed: 14.185297987879647
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
