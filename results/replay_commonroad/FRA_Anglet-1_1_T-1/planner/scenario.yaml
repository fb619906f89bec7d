name: FRA_Anglet-1_1_T-1
description: "CommonRoad FRA_Anglet-1_1_T-1 (2020a), planning problem 1: recorded traffic replayed"
duration: 3.3000000000000003
sim_dt: 0.05
decision_period: 0.5
seed: 0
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
- 330
road:
  highway:
    lanes: 1
    lane_width: 3.4999636399539553
    segments:
    - length: 66.8605102385776
      curvature: 0.0
    - length: 8.99402135118116
      curvature: -0.017067504816614662
    - length: 7.107333295095608
      curvature: -0.10030731638811295
    - length: 7.920357485040135
      curvature: -0.0579474329708951
    - length: 8.722079955637861
      curvature: -0.02738004646152468
    - length: 9.996874847881253
      curvature: 0.012550051135145476
    - length: 9.20188143548578
      curvature: -0.010981885891484647
    - length: 9.909252170209006
      curvature: 0.010197945331865915
    - length: 9.261776566758515
      curvature: -0.009013363968191307
    - length: 9.901395323656743
      curvature: 0.0099843603822688
    - length: 9.216204096050753
      curvature: -0.010508210692418042
    - length: 10.005022145206514
      curvature: 0.012765873120047639
    origin:
      x: 488.8298250419647
      "y": 807.0378135346033
      heading: -2.9918044801542547
vehicles:
- id: 0
  lane: 1
  route: null
  s: 61.012121697763064
  speed: 7.0088298
  desired_speed: 13.88888888888889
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
- id: 330
  lane: 1
  route: null
  s: 49.294644178901834
  speed: 6.2013202
  desired_speed: 6.2013202
  weights: null
  behaviour:
    replay:
      samples:
      - t: 0.0
        s: 49.294644178901834
        d: 1.7477387325983216
        v: 6.2013202
      - t: 0.1
        s: 49.91477717725975
        d: 1.747666291982246
        v: 6.0947146
      - t: 0.2
        s: 50.51359073296341
        d: 1.7476560197939364
        v: 5.8452639
      - t: 0.30000000000000004
        s: 51.083830979027766
        d: 1.747690202695547
        v: 5.7500949
      - t: 0.4
        s: 51.66360063592791
        d: 1.7477425273241272
        v: 5.8661876
      - t: 0.5
        s: 52.2570705694748
        d: 1.7478408932755078
        v: 5.9746014
      - t: 0.6000000000000001
        s: 52.85852514970651
        d: 1.7479073637903246
        v: 6.0296624
      - t: 0.7000000000000001
        s: 53.4630004183761
        d: 1.7479528257140826
        v: 6.1016093
      - t: 0.8
        s: 54.07885042172563
        d: 1.7479806535290745
        v: 6.259578
      - t: 0.9
        s: 54.71491465363152
        d: 1.747860279214093
        v: 6.3604034
      - t: 1.0
        s: 55.35092795311507
        d: 1.7477374783060835
        v: 6.4235518
      - t: 1.1
        s: 55.99961896191851
        d: 1.7476532312550734
        v: 6.5655944
      - t: 1.2000000000000002
        s: 56.664046428301404
        d: 1.7475706722956623
        v: 6.6706634
      - t: 1.3
        s: 57.333760420600804
        d: 1.7476712628237507
        v: 6.6834039
      - t: 1.4000000000000001
        s: 58.00072517805453
        d: 1.7477822342802565
        v: 6.7281075
      - t: 1.5
        s: 58.6793825793424
        d: 1.7478377064770019
        v: 6.8485447
      - t: 1.6
        s: 59.3704391512495
        d: 1.7477613911318475
        v: 6.9422427
      - t: 1.7000000000000002
        s: 60.06782739537276
        d: 1.7476902668178003
        v: 7.0157132
      - t: 1.8
        s: 60.773582376683855
        d: 1.7474385633508813
        v: 7.1232027
      - t: 1.9000000000000001
        s: 61.49246860592983
        d: 1.7473491179229708
        v: 7.3136352
      - t: 2.0
        s: 62.236306713316736
        d: 1.7472763230694763
        v: 7.5188878
      - t: 2.1
        s: 62.996241905774255
        d: 1.7473833954662652
        v: 7.7098732
      - t: 2.2
        s: 63.778279563640005
        d: 1.7471887678781162
        v: 7.9701958
      - t: 2.3000000000000003
        s: 64.59027802116857
        d: 1.7469627785033754
        v: 8.27293
      - t: 2.4000000000000004
        s: 65.43286955411429
        d: 1.7465392125094894
        v: 8.5525994
      - t: 2.5
        s: 66.30079822193248
        d: 1.746205626830287
        v: 8.7591816
      - t: 2.6
        s: 67.17531894982903
        d: 1.7468601658785232
        v: 8.9161394
      - t: 2.7
        s: 68.04848073067424
        d: 1.7575886971365478
        v: 8.9618354
      - t: 2.8000000000000003
        s: 68.91503649661479
        d: 1.7813102898164743
        v: 8.7478842
      - t: 2.9000000000000004
        s: 69.74543700901094
        d: 1.8150607738778959
        v: 8.3336969
      - t: 3.0
        s: 70.53012607472738
        d: 1.854133952099545
        v: 7.8706394
      - t: 3.1
        s: 71.27037912749928
        d: 1.8697091396240069
        v: 7.640271
      - t: 3.2
        s: 72.0107901034004
        d: 1.8777446070449955
        v: 7.6417446
      - t: 3.3000000000000003
        s: 72.75128941059599
        d: 1.868329668013466
        v: 7.6198948
  size:
    length: 2.5
    width: 0.8
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
