name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 3 lanelets, seed 2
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
road:
  highway:
    lanes: 1
    lane_width: 3.749999999999943
    segments:
    - length: 214.19939612582624
      curvature: 0.0
    - length: 4.991093107689445
      curvature: 0.0005221172657575655
    - length: 6.983452228857747
      curvature: 0.07618773707369002
    - length: 6.706368901160635
      curvature: 0.06892543908281588
    - length: 6.986148630236215
      curvature: 0.07622726979296131
    - length: 5.261389708443467
      curvature: 0.014147980460369601
    - length: 4.7342232271326425
      curvature: -0.013972948107425633
    - length: 5.230356143245451
      curvature: 0.012647524120727777
    - length: 4.7342232271326425
      curvature: -0.013972948107425633
    - length: 5.230356143245354
      curvature: 0.012647524120725971
    - length: 4.7342232271327775
      curvature: -0.013972948107420731
    - length: 5.230356143245311
      curvature: 0.012647524120724035
    - length: 4.7342232271327775
      curvature: -0.013972948107420731
    - length: 5.230356143245272
      curvature: 0.012647524120722094
    - length: 4.734223227132818
      curvature: -0.013972948107418361
    - length: 5.230356143245311
      curvature: 0.012647524120724035
    - length: 4.7342232271327775
      curvature: -0.013972948107420731
    - length: 5.230356143245311
      curvature: 0.012647524120724035
    - length: 4.734223227132739
      curvature: -0.013972948107423097
    - length: 5.230356143245393
      curvature: 0.012647524120727912
    - length: 4.7342232271326985
      curvature: -0.013972948107425465
    - length: 5.230356143245393
      curvature: 0.012647524120727912
    - length: 4.7342232271326585
      curvature: -0.013972948107427836
    - length: 5.230356143245433
      curvature: 0.012647524120729853
    - length: 4.7342232271326985
      curvature: -0.013972948107425465
    - length: 5.230356143245393
      curvature: 0.012647524120727912
    - length: 4.7342232271326985
      curvature: -0.013972948107425465
    - length: 5.230356144063277
      curvature: 0.012647524160146334
    - length: 4.734223225517068
      curvature: -0.013972948203869762
    - length: 5.2303561448848255
      curvature: 0.012647524199741328
    - length: 4.734223225517188
      curvature: -0.013972948203862658
    - length: 5.230356144884665
      curvature: 0.012647524199733565
    - length: 4.734223225517307
      curvature: -0.013972948203855551
    - length: 5.230356144884583
      curvature: 0.012647524199729688
    - length: 4.734223225517387
      curvature: -0.013972948203850815
    - length: 5.230356144884543
      curvature: 0.012647524199727745
    - length: 4.816422356046857
      curvature: -0.009133323557705367
    - length: 5.607753978863592
      curvature: 0.029560684417471447
    - length: 4.863841512254567
      curvature: -0.006401928376044354
    - length: 5.607743543393784
      curvature: 0.029560739239000884
    - length: 4.863831721345278
      curvature: -0.006401941466795522
    - length: 5.6077343752463795
      curvature: 0.02956078740297315
    - length: 4.863823196352401
      curvature: -0.0064019528650227885
    - length: 5.607726474428008
      curvature: 0.029560828909276585
    - length: 4.863815937282828
      curvature: -0.006401962570687596
    - length: 5.607719840944893
      curvature: 0.029560863757823373
    - length: 4.863809944141595
      curvature: -0.006401970583779478
    - length: 5.607714474802151
      curvature: 0.029560891948549422
    - length: 4.863805216933416
      curvature: -0.0064019769042830054
    - length: 5.607710376003856
      curvature: 0.02956091348138964
    - length: 4.863801755661927
      curvature: -0.00640198153217293
    - length: 5.607707544552989
      curvature: 0.029560928356297526
    - length: 4.863799560329875
      curvature: -0.006401984467443159
    - length: 5.607705980451781
      curvature: 0.029560936573243064
    - length: 4.863798630938883
      curvature: -0.006401985710086238
    - length: 5.607705683701606
      curvature: 0.029560938132209454
    - length: 4.863798967489454
      curvature: -0.006401985260100298
    - length: 5.607706654302351
      curvature: 0.029560933033192623
    - length: 4.863800569981685
      curvature: -0.0064019831174833555
    - length: 5.5913637781423775
      curvature: 0.028868990449276554
    - length: 4.529575597391847
      curvature: -0.026778712804047616
    - length: 5.439297127742721
      curvature: 0.022299977588669462
    - length: 4.529575597391802
      curvature: -0.02677871280404709
    - length: 5.439297127742716
      curvature: 0.022299977588669164
    - length: 4.529575597391796
      curvature: -0.026778712804047523
    - length: 5.439297127742729
      curvature: 0.02229997758866976
    - length: 4.52957559739179
      curvature: -0.02677871280404795
    - length: 5.439297127742721
      curvature: 0.022299977588669462
    - length: 4.529575597391745
      curvature: -0.026778712804047426
    origin:
      x: 293.74999999998903
      "y": 11.000000000014449
      heading: 1.5707963267987477
vehicles:
- id: 0
  lane: 1
  route: null
  s: 223.6494914614252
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
  s: 47.82011413902523
  speed: 13.693623238183745
  desired_speed: 15.215136931315273
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 86.64055333818769
  speed: 11.643262426023108
  desired_speed: 12.936958251136787
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 258.74769326000194
  speed: 12.690242400618773
  desired_speed: 14.100269334020858
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 434.70770208806084
  speed: 10.973800974988054
  desired_speed: 12.193112194431171
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 483.6171109864872
  speed: 11.454836962882712
  desired_speed: 12.727596625425235
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 511.2709380846583
  speed: 11.740807494807225
  desired_speed: 13.045341660896916
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 550.0237188028209
  speed: 12.639274983066414
  desired_speed: 14.043638870073794
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
