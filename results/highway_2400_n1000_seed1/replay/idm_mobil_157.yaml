name: highway_idm_mobil_2400_157
description: "highway study situation 157 of seed 1 at 2400 veh/h: ego idm_mobil"
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 12574662382484438403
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
  return_after_box: false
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
    lanes: 3
    lane_width: 5.0
    segments:
    - length: 5000.0
      curvature: 0.0
vehicles:
- id: 1
  lane: 2
  route: null
  s: 1000.0
  speed: 30.0
  desired_speed: 30.0
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 1474.110313466486
  speed: 31.68334269946807
  desired_speed: 31.68334269946807
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 1430.9315123032916
  speed: 31.68334269946807
  desired_speed: 33.63012718725428
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 1365.4854192126784
  speed: 30.04387887690564
  desired_speed: 30.04387887690564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 1285.781819320281
  speed: 29.037486652166926
  desired_speed: 29.037486652166926
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 1176.4086713096008
  speed: 29.037486652166926
  desired_speed: 32.22914249547409
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 1051.9543859835724
  speed: 29.23626859399601
  desired_speed: 29.23626859399601
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 927.7818784428039
  speed: 30.55600069612539
  desired_speed: 30.55600069612539
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 844.2747707420915
  speed: 30.184798803435207
  desired_speed: 30.184798803435207
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 697.0159017039382
  speed: 27.495003396955735
  desired_speed: 27.495003396955735
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 621.603295671853
  speed: 27.495003396955735
  desired_speed: 31.429397765534723
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 520.5498014458299
  speed: 22.223530103772166
  desired_speed: 22.223530103772166
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 13
  lane: 2
  route: null
  s: 1374.5873237846301
  speed: 31.574382876885196
  desired_speed: 31.574382876885196
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 2
  route: null
  s: 1186.9671798087081
  speed: 29.793932713909644
  desired_speed: 29.793932713909644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 2
  route: null
  s: 1078.0831837700161
  speed: 30.555484090315073
  desired_speed: 30.555484090315073
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 2
  route: null
  s: 938.3444276604646
  speed: 29.2209537890354
  desired_speed: 33.5546665910754
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 2
  route: null
  s: 905.3765714314472
  speed: 26.369499152597754
  desired_speed: 26.369499152597754
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 2
  route: null
  s: 834.593048343716
  speed: 26.369499152597754
  desired_speed: 30.75966176285596
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 2
  route: null
  s: 755.6307844563163
  speed: 27.722893668452116
  desired_speed: 27.722893668452116
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 2
  route: null
  s: 666.7315505424292
  speed: 27.722893668452116
  desired_speed: 29.920330238583496
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 2
  route: null
  s: 626.0401842937813
  speed: 27.722893668452116
  desired_speed: 31.050332596335167
  weights: null
  behaviour: constant_speed
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 1617.1550416512616
  speed: 25.88206187922209
  desired_speed: 25.88206187922209
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 1537.7911898724417
  speed: 25.88206187922209
  desired_speed: 31.80365637536534
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 1442.2153625413268
  speed: 22.682390526796283
  desired_speed: 22.682390526796283
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 25
  lane: 3
  route: null
  s: 1392.2137109176106
  speed: 22.682390526796283
  desired_speed: 22.878669327159376
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 26
  lane: 3
  route: null
  s: 1349.33462631358
  speed: 22.682390526796283
  desired_speed: 32.62908460403053
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 3
  route: null
  s: 1131.6289753951287
  speed: 28.237592400784518
  desired_speed: 28.237592400784518
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 3
  route: null
  s: 1065.7524834803596
  speed: 28.237592400784518
  desired_speed: 33.06715390968675
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 3
  route: null
  s: 993.8731278659942
  speed: 28.237592400784518
  desired_speed: 32.14142156067583
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 3
  route: null
  s: 961.8282746082185
  speed: 25.544853257775717
  desired_speed: 25.544853257775717
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 3
  route: null
  s: 926.540827249007
  speed: 25.544853257775717
  desired_speed: 28.787447359211548
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 3
  route: null
  s: 825.8418536726874
  speed: 23.133288590808892
  desired_speed: 23.133288590808892
  weights: null
  behaviour: idm_mobil
  size:
    length: 12.0
    width: 2.5
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
  idm_mobil:
    idm:
      max_accel: 0.3
      comfort_decel: 2.0
      time_headway: 2.0
      min_gap: 2.0
      exponent: 4.0
    mobil:
      politeness: 0.2
      threshold: 0.1
      safe_decel: 4.0
    max_brake: 6.0
- id: 33
  lane: 3
  route: null
  s: 763.4964903440265
  speed: 23.133288590808892
  desired_speed: 26.49127954585857
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 3
  route: null
  s: 622.7029475059405
  speed: 23.133288590808892
  desired_speed: 32.15615406665452
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
