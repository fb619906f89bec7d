name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 1
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 1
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
  s: 11.341450913285962
  speed: 13.562193483479003
  desired_speed: 15.069103870532226
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 53.757020174968225
  speed: 13.471151943899734
  desired_speed: 14.967946604333038
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 36.621022946065835
  speed: 12.66614222288551
  desired_speed: 14.073491358761677
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 72.82481824036354
  speed: 12.554828265548007
  desired_speed: 13.94980918394223
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 114.86218604096771
  speed: 12.661293608029391
  desired_speed: 14.068104008921546
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 146.79704106778283
  speed: 10.83724477788621
  desired_speed: 12.041383086540234
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 12.028163351014028
  speed: 11.777790971815334
  desired_speed: 13.086434413128147
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 39.30864835165715
  speed: 11.429541636670788
  desired_speed: 12.699490707411986
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 106.35092284042136
  speed: 12.679230366455077
  desired_speed: 14.08803374050564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 4
  route: null
  s: 10.82269735452251
  speed: 11.76839739749862
  desired_speed: 13.075997108331798
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 4
  route: null
  s: 59.29358287314618
  speed: 13.70938535682741
  desired_speed: 15.232650396474899
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 4
  route: null
  s: 112.62295447996704
  speed: 11.47406117625569
  desired_speed: 12.748956862506322
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 5
  route: null
  s: 3.352927436649984
  speed: 13.630394221908254
  desired_speed: 15.14488246878695
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 5
  route: null
  s: 102.81822033884006
  speed: 11.025659301336086
  desired_speed: 12.250732557040095
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 6
  route: null
  s: 71.84894333045553
  speed: 12.976867759518964
  desired_speed: 14.418741955021071
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
