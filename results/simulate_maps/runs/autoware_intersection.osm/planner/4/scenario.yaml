name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 4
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
road:
  highway:
    lanes: 1
    lane_width: 3.9999569847686702
    segments:
    - length: 154.0779176441791
      curvature: 0.0
    - length: 19.203273617970993
      curvature: -0.0007368726984412921
    - length: 19.330379173961077
      curvature: 0.0009109960860103958
    - length: 19.208423543310545
      curvature: -0.0006696213288008892
    - length: 19.311321397532943
      curvature: 0.0006660533389954453
    - length: 19.208423543310555
      curvature: -0.0006696213288007965
    - length: 19.311321397532932
      curvature: 0.0006660533389953536
    - length: 19.20842354331056
      curvature: -0.0006696213288007038
    - length: 19.311321397532925
      curvature: 0.0006660533389952619
    - length: 19.208423543310676
      curvature: -0.0006696213288006535
    - length: 19.311321397532815
      curvature: 0.0006660533389953116
    - length: 19.20842354331056
      curvature: -0.0006696213288007038
    - length: 19.311321397532925
      curvature: 0.0006660533389952619
    - length: 19.208423543310566
      curvature: -0.000669621328800611
    - length: 19.31132139753292
      curvature: 0.0006660533389951702
    - length: 19.208423543310577
      curvature: -0.0006696213288005183
    - length: 19.31132139753291
      curvature: 0.0006660533389950783
    - length: 19.20842354331069
      curvature: -0.000669621328800468
    - length: 19.31132139753291
      curvature: 0.0006660533389950783
    - length: 19.20842354331058
      curvature: -0.0006696213288004257
    origin:
      x: 1083.1874520248139
      "y": 700.1544988455626
      heading: -3.1175280784519317
vehicles:
- id: 0
  lane: 1
  route: null
  s: 188.51789888187585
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
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 42.13168487335626
  speed: 12.984675642831359
  desired_speed: 14.427417380923732
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 102.64619769054062
  speed: 13.362558212975811
  desired_speed: 14.847286903306456
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 232.5219764566409
  speed: 16.0658360986619
  desired_speed: 17.850928998513222
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 301.0773991299861
  speed: 14.790301625095514
  desired_speed: 16.43366847232835
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 358.42001814232594
  speed: 15.150740087411284
  desired_speed: 16.834155652679204
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 395.6468722358316
  speed: 15.899998610603241
  desired_speed: 17.66666512289249
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 429.3773209836577
  speed: 14.469937701207382
  desired_speed: 16.07770855689709
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 477.5645607878954
  speed: 13.486929181897633
  desired_speed: 14.985476868775148
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
