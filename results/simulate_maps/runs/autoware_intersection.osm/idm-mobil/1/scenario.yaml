name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 3 lanelets, seed 1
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
road:
  highway:
    lanes: 3
    lane_width: 3.1999693475093975
    segments:
    - length: 174.45414753340398
      curvature: 0.0
    - length: 19.359521065251744
      curvature: -0.00013028711539224904
    - length: 19.30684950538074
      curvature: -0.00041542553086141974
    - length: 19.081323597891135
      curvature: -0.0016533792878991667
    - length: 19.442070123096332
      curvature: 0.0003322235341063366
    - length: 18.926248463545754
      curvature: -0.00249607184193495
    - length: 20.64046695466676
      curvature: 0.006274329141919125
    - length: 18.15600095719437
      curvature: -0.0071218147436274745
    - length: 20.63860774211957
      curvature: 0.006265135561367182
    - length: 18.15600095719443
      curvature: -0.007121814743626765
    - length: 20.638607742119362
      curvature: 0.006265135561366041
    - length: 18.15600095719457
      curvature: -0.007121814743626025
    - length: 20.638607742119277
      curvature: 0.006265135561366068
    - length: 18.15600095719468
      curvature: -0.007121814743625345
    - length: 20.63860774211911
      curvature: 0.006265135561365
    - length: 18.156000957194788
      curvature: -0.0071218147436246685
    - length: 20.63860774211913
      curvature: 0.0062651355613649925
    - length: 18.156000957194877
      curvature: -0.007121814743623947
    - length: 20.638607742118833
      curvature: 0.006265135561363879
    origin:
      x: 613.6197672920634
      "y": 646.2381044028631
      heading: -3.1033920904548897
    lane_extents:
    - lane: 0
      from: -.inf
      to: 190.08043311402278
vehicles:
- id: 0
  lane: 2
  route: null
  s: 195.08331162939726
  speed: 13.333333333333336
  desired_speed: 16.666666666666668
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 44.01582253024999
  speed: 13.001469557748734
  desired_speed: 14.446077286387483
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 2
  route: null
  s: 48.15175351682605
  speed: 13.129428430776288
  desired_speed: 14.588253811973653
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 117.32233162340488
  speed: 14.348552683002298
  desired_speed: 15.942836314446998
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 281.9224819704906
  speed: 14.658146912374479
  desired_speed: 16.28682990263831
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 364.67426378613345
  speed: 13.929581993678447
  desired_speed: 15.477313326309385
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 445.65015471503295
  speed: 15.05987887151128
  desired_speed: 16.733198746123644
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 3
  route: null
  s: 26.74869752927186
  speed: 14.257353913616331
  desired_speed: 15.84150434846259
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 3
  route: null
  s: 61.93748286467643
  speed: 15.813981812843334
  desired_speed: 17.57109090315926
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 3
  route: null
  s: 160.36473991222013
  speed: 12.958030036053612
  desired_speed: 14.39781115117068
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 3
  route: null
  s: 188.48901624126623
  speed: 14.151486078022751
  desired_speed: 15.72387342002528
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 3
  route: null
  s: 228.72359904374326
  speed: 14.123668284338176
  desired_speed: 15.692964760375752
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 3
  route: null
  s: 456.98688631927746
  speed: 12.895480497110357
  desired_speed: 14.328311663455953
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 3
  route: null
  s: 483.71082665027893
  speed: 15.902662651340995
  desired_speed: 17.66962516815666
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
