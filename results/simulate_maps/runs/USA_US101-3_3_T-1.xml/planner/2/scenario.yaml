name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 1 lanelets, seed 2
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
  s: 0.47522417524865196
  speed: 10.636403779794156
  desired_speed: 11.818226421993506
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 50.276473300360266
  speed: 11.17544065790515
  desired_speed: 12.417156286561278
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 86.82035190907705
  speed: 11.429469761814834
  desired_speed: 12.699410846460927
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 122.58546416890601
  speed: 11.361281413340649
  desired_speed: 12.623646014822944
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 24.16801941421058
  speed: 11.530946183277255
  desired_speed: 12.812162425863617
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 103.77854043237288
  speed: 11.586375600537279
  desired_speed: 12.873750667263643
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 141.32543073879035
  speed: 11.017254606559325
  desired_speed: 12.241394007288138
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 3.3157192568516747
  speed: 12.062161844431612
  desired_speed: 13.402402049368458
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 69.53265298155779
  speed: 10.747864408094152
  desired_speed: 11.942071564549058
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 93.62947396010192
  speed: 11.192866310381234
  desired_speed: 12.436518122645815
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 173.91394779019396
  speed: 10.91321342578879
  desired_speed: 12.125792695320877
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 4
  route: null
  s: 32.24667039388116
  speed: 12.069424091869227
  desired_speed: 13.410471213188028
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 5
  route: null
  s: 46.897060528889256
  speed: 13.146089006765713
  desired_speed: 14.606765563073015
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 5
  route: null
  s: 77.27405579900407
  speed: 13.271849117531207
  desired_speed: 14.746499019479119
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 5
  route: null
  s: 110.54940480623418
  speed: 12.102868157913907
  desired_speed: 13.447631286571008
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 6
  route: null
  s: 43.06214402484579
  speed: 10.736418271700785
  desired_speed: 11.929353635223094
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 6
  route: null
  s: 72.95502047099284
  speed: 11.340271197636934
  desired_speed: 12.600301330707705
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 6
  route: null
  s: 121.00112308833712
  speed: 11.786482761855291
  desired_speed: 13.09609195761699
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
