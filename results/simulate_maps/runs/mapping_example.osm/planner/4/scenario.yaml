name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 21 lanelets, seed 4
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
road:
  highway:
    lanes: 1
    lane_width: 6.031091454257204
    segments:
    - length: 6.414119008906843
      curvature: 0.03758739796615471
    - length: 6.386556956287967
      curvature: 0.03774961147926366
    - length: 5.470671838693621
      curvature: 0.017804897056542552
    - length: 7.03079909447688
      curvature: 0.048548415442379554
    - length: 3.1863805022191314
      curvature: -0.09260434344474508
    - length: 0.8905844914006547
      curvature: -0.7686527355998691
    - length: 6.816571554030128
      curvature: 0.04497685705616671
    - length: 3.276364379411348
      curvature: -0.08541960401160889
    - length: 6.653623478735797
      curvature: 0.04209793339788276
    - length: 3.2370951037003466
      curvature: -0.08850673455226656
    - length: 6.674618697764985
      curvature: 0.04247716171749453
    - length: 3.2547605061401605
      curvature: -0.08710907410691998
    - length: 6.685648716344078
      curvature: 0.042675805155305765
    - length: 3.334441013059681
      curvature: -0.08098855302978847
    - length: 6.591836858657976
      curvature: 0.04096719246042228
    - length: 3.334447986084965
      curvature: -0.08098803037726102
    - length: 6.591845001295826
      curvature: 0.04096734294197072
    - length: 3.014889685289579
      curvature: -0.10741877854781139
    - length: 7.332637576373888
      curvature: 0.05324167918420174
    - length: 2.2653210511029997
      curvature: -0.1994605812908475
    - length: 7.715524960586246
      curvature: 0.058562736297474695
    - length: 2.265321051102997
      curvature: -0.19946058129084696
    - length: 7.851356373774664
      curvature: 0.060336487574553004
    - length: 2.2494121705696317
      curvature: -0.20208071262496882
    - length: 7.711641996605929
      curvature: 0.05851126565538191
    - length: 2.2689687510955343
      curvature: -0.19886476324750962
    - length: 7.711641996605712
      curvature: 0.05851126565537836
    - length: 2.215488802297825
      curvature: -0.20779487996650878
    - length: 7.829280613538442
      curvature: 0.06004645075445184
    - length: 2.15860099905685
      curvature: -0.21778944464909517
    - length: 7.935011903934468
      curvature: 0.06138882636213991
    - length: 2.1698466259266125
      curvature: -0.21577252523944437
    - length: 7.490578281638004
      curvature: 0.05549478541469036
    - length: 2.4125405375836917
      curvature: -0.17685404350727607
    - length: 7.660774749072086
      curvature: 0.05783382110391328
    - length: 2.3061855368522233
      curvature: -0.19289416861979833
    - length: 7.672044489419511
      curvature: 0.05798320674855406
    - length: 2.306185536852002
      curvature: -0.1928941686198376
    - length: 7.462679457282269
      curvature: 0.05512078608199538
    - length: 3.0110409130583333
      curvature: -0.10777285463925398
    - length: 6.906801352094761
      curvature: 0.04651576570118646
    - length: 2.753003816695559
      curvature: -0.13388861444735858
    - length: 7.119061556741395
      curvature: 0.04995473923333631
    - length: 2.7793964943953315
      curvature: -0.1310055367433179
    - length: 7.3378238647379
      curvature: 0.05328395678720615
    - length: 3.4292031963488743
      curvature: -0.07397504054274279
    origin:
      x: 178.84354527242087
      "y": 626.7948620343734
      heading: 2.754067679212604
vehicles:
- id: 0
  lane: 1
  route: null
  s: 61.652421090207376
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
