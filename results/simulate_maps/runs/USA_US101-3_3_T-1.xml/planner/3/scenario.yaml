name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 3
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
- 12
- 13
- 14
- 15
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
  lane: 6
  route: null
  s: 5.078943985658753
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
  s: 44.12157059354595
  speed: 12.6582499080954
  desired_speed: 14.064722120106
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 137.89093665571843
  speed: 11.586395057357675
  desired_speed: 12.873772285952972
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 36.411581315233086
  speed: 12.306125641452743
  desired_speed: 13.673472934947492
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 71.6161464390326
  speed: 12.133302503550457
  desired_speed: 13.481447226167173
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 100.23832681368035
  speed: 12.033239939722954
  desired_speed: 13.37026659969217
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 135.0120427897863
  speed: 11.372166212615147
  desired_speed: 12.635740236239052
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 46.92414970095028
  speed: 12.874589309799598
  desired_speed: 14.305099233110663
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 111.06317903383794
  speed: 12.448967764521614
  desired_speed: 13.832186405024014
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 148.56294532744874
  speed: 11.559242024454932
  desired_speed: 12.843602249394369
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 4
  route: null
  s: 16.13158087065206
  speed: 10.66921427076328
  desired_speed: 11.854682523070311
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 5
  route: null
  s: 38.01524509156182
  speed: 10.96367066106574
  desired_speed: 12.181856290073044
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 5
  route: null
  s: 111.94385269175102
  speed: 13.724294724479911
  desired_speed: 15.249216360533234
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 6
  route: null
  s: 40.1802448122551
  speed: 10.717542299217111
  desired_speed: 11.908380332463457
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 6
  route: null
  s: 120.33768205717739
  speed: 11.210974894859993
  desired_speed: 12.456638772066658
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 6
  route: null
  s: 156.54525090294624
  speed: 10.716107211062061
  desired_speed: 11.906785790068957
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
