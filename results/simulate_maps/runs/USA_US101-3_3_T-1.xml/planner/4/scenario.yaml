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
- 9
- 10
- 11
- 12
- 13
- 14
- 15
- 16
- 17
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
  s: 48.51676997189468
  speed: 11.379531856262602
  desired_speed: 12.643924284736224
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 113.95174557775744
  speed: 11.646773941294551
  desired_speed: 12.940859934771723
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 4.38949927085724
  speed: 11.817590879142603
  desired_speed: 13.13065653238067
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 65.04339018777675
  speed: 11.250942675943266
  desired_speed: 12.501047417714739
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 112.50488546604774
  speed: 13.42316558681038
  desired_speed: 14.914628429789312
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 145.07486045050626
  speed: 10.935525225435102
  desired_speed: 12.150583583816779
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 24.38788211508906
  speed: 10.809294333663155
  desired_speed: 12.010327037403506
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 80.54120708662157
  speed: 11.495423782407165
  desired_speed: 12.772693091563516
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 164.70845507952163
  speed: 13.330830897200311
  desired_speed: 14.812034330222568
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 4
  route: null
  s: 3.0419061772185185
  speed: 13.682132546890225
  desired_speed: 15.202369496544694
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 4
  route: null
  s: 48.49797785197572
  speed: 12.889918896820117
  desired_speed: 14.322132107577907
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 5
  route: null
  s: 47.79501964789308
  speed: 12.967144511862923
  desired_speed: 14.407938346514358
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 5
  route: null
  s: 88.72607953251529
  speed: 13.246301695217431
  desired_speed: 14.718112994686035
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 6
  route: null
  s: 48.90783654777556
  speed: 10.75537229164431
  desired_speed: 11.950413657382565
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 6
  route: null
  s: 95.93873066902592
  speed: 13.039769812145648
  desired_speed: 14.488633124606276
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 6
  route: null
  s: 138.90094639010388
  speed: 12.040995152185355
  desired_speed: 13.378883502428172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 6
  route: null
  s: 173.80232577031228
  speed: 13.443115239511727
  desired_speed: 14.936794710568584
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
