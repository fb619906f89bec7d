name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 8 lanelets, seed 4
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
    lane_width: 4.0
    segments:
    - length: 159.8999091988086
      curvature: 0.0
    - length: 3.155993569093412
      curvature: -0.144603800501195
    - length: 2.416246980966294
      curvature: -0.2683748171325141
    - length: 2.7855418937507475
      curvature: -0.19848437429530397
    - length: 5.68763389755525
      curvature: 0.030094094056870243
    - length: 4.318320381762737
      curvature: -0.03963675094532735
    - length: 5.687633897555193
      curvature: 0.030094094056868675
    - length: 4.318320381762779
      curvature: -0.039636750945324095
    - length: 5.687633897555076
      curvature: 0.03009409405686304
    - length: 4.318320381762967
      curvature: -0.03963675094531167
    - length: 5.687633897554886
      curvature: 0.030094094056855928
    - length: 4.318320381763108
      curvature: -0.03963675094529968
    - length: 7.818568833537872
      curvature: 0.08986419943259248
    - length: 7.540788220272057
      curvature: 0.08420470647553534
    - length: 6.804688189961502
      curvature: 0.06596650416412526
    - length: 3.9789578771264535
      curvature: -0.06482818843594694
    - length: 6.042546925422854
      curvature: 0.042688726164752576
    - length: 3.9789578771265033
      curvature: -0.06482818843594479
    - length: 6.042546925422854
      curvature: 0.042688726164752576
    - length: 3.9789578771264598
      curvature: -0.0648281884359455
    - length: 6.042546925422911
      curvature: 0.04268872616475217
    - length: 3.9789578771264886
      curvature: -0.06482818843594503
    - length: 6.04254692542281
      curvature: 0.04268872616475288
    - length: 3.9804138113615526
      curvature: -0.06471049371506032
    - length: 6.0430279630412125
      curvature: 0.04270470607472754
    - length: 3.9785020993369367
      curvature: -0.06486504883484769
    - length: 6.043027963041271
      curvature: 0.042704706074727136
    - length: 3.9785020993369367
      curvature: -0.06486504883484769
    - length: 6.043027963041226
      curvature: 0.04270470607472744
    - length: 3.9785020993369944
      curvature: -0.06486504883484677
    - length: 6.0430279630412125
      curvature: 0.04270470607472754
    - length: 3.9785020993369944
      curvature: -0.06486504883484677
    - length: 6.0430279630412125
      curvature: 0.04270470607472754
    - length: 3.9785020993369367
      curvature: -0.06486504883484769
    - length: 6.043027963041271
      curvature: 0.042704706074727136
    - length: 3.9785020993369367
      curvature: -0.06486504883484769
    - length: 6.043027963041271
      curvature: 0.042704706074727136
    - length: 3.97850209933694
      curvature: -0.06486504883484764
    - length: 6.043027963041211
      curvature: 0.04270470607472756
    - length: 3.978502099336997
      curvature: -0.0648650488348467
    - length: 6.043027963041212
      curvature: 0.04270470607472756
    - length: 3.9785020993369224
      curvature: -0.06486504883484882
    - length: 6.917696774930468
      curvature: 0.06881572436969313
    - length: 6.9256524136543725
      curvature: 0.06999592513876521
    - length: 7.7155200856252915
      curvature: 0.08758010776879513
    - length: 5.424735674715663
      curvature: 0.019690185265693185
    - length: 4.644615643458246
      curvature: -0.019048214706383505
    - length: 5.352388731500061
      curvature: 0.016529374162333157
    - length: 4.644615643458242
      curvature: -0.01904821470638352
    - length: 5.352388731500008
      curvature: 0.016529374162333316
    - length: 4.644615643458303
      curvature: -0.01904821470638327
    - length: 5.352388731500008
      curvature: 0.016529374162333316
    - length: 4.6446156434582955
      curvature: -0.019048214706383296
    - length: 5.352388731500008
      curvature: 0.016529374162333316
    - length: 4.644615643458239
      curvature: -0.01904821470638353
    - length: 5.3523887315000644
      curvature: 0.016529374162333143
    - length: 4.64461564345826
      curvature: -0.019048214706383442
    - length: 5.35238873149998
      curvature: 0.016529374162333407
    - length: 4.644615643458303
      curvature: -0.01904821470638327
    - length: 5.352388731500008
      curvature: 0.016529374162333316
    - length: 4.644687598933823
      curvature: -0.019044010181601442
    - length: 5.359355443599288
      curvature: 0.01682987209995803
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242926972
      curvature: 0.016820643924217452
    - length: 4.6379875902320284
      curvature: -0.019436060324247873
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.63798759023207
      curvature: -0.019436060324247696
    - length: 5.35914124292693
      curvature: 0.016820643924217584
    - length: 4.637987590232056
      curvature: -0.01943606032424776
    - length: 5.35914124292693
      curvature: 0.016820643924217584
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232127
      curvature: -0.01943606032424746
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232042
      curvature: -0.019436060324247818
    - length: 5.359141242926887
      curvature: 0.01682064392421772
    - length: 4.637987590232127
      curvature: -0.01943606032424746
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232042
      curvature: -0.019436060324247818
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242927028
      curvature: 0.016820643924217275
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242926916
      curvature: 0.01682064392421763
    - length: 4.637987590232014
      curvature: -0.019436060324247936
    - length: 5.359141242926944
      curvature: 0.016820643924217542
    - length: 4.637987590231985
      curvature: -0.019436060324248057
    - length: 5.359141242927057
      curvature: 0.01682064392421718
    - length: 4.637987590231985
      curvature: -0.019436060324248057
    - length: 5.357414026415428
      curvature: 0.0167462256379127
    - length: 4.636203594493619
      curvature: -0.01954065246086923
    - length: 5.360959139916306
      curvature: 0.016898924392706117
    - length: 4.636203594493704
      curvature: -0.01954065246086887
    - length: 5.360959139916306
      curvature: 0.016898924392706117
    - length: 4.636203594493646
      curvature: -0.01954065246086911
    - length: 5.360959139916251
      curvature: 0.016898924392706297
    - length: 4.636203594493646
      curvature: -0.01954065246086911
    - length: 5.36095913991642
      curvature: 0.01689892439270576
    - length: 4.636203594493646
      curvature: -0.01954065246086911
    - length: 5.360959139916251
      curvature: 0.016898924392706297
    - length: 4.636203594493646
      curvature: -0.01954065246086911
    - length: 5.360959139916306
      curvature: 0.016898924392706117
    - length: 4.636203594493704
      curvature: -0.01954065246086887
    - length: 5.360959139916306
      curvature: 0.016898924392706117
    - length: 4.63620359449359
      curvature: -0.019540652460869348
    origin:
      x: 325.1595068787795
      "y": -53.47139508844576
      heading: -3.1414708008046133
vehicles:
- id: 0
  lane: 1
  route: null
  s: 162.29078936332388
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
  s: 44.43096483781096
  speed: 9.670527347556119
  desired_speed: 10.745030386173465
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 221.92982709077532
  speed: 11.405441845507209
  desired_speed: 12.672713161674675
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 264.5171490751353
  speed: 8.743789702910446
  desired_speed: 9.715321892122716
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 289.4135175131302
  speed: 13.021790642522644
  desired_speed: 14.468656269469605
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 416.14893155952336
  speed: 9.115627867256418
  desired_speed: 10.128475408062686
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 485.0227512143714
  speed: 8.915892519370615
  desired_speed: 9.906547243745129
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 510.1827731819549
  speed: 10.583788752618716
  desired_speed: 11.759765280687462
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 626.5455554704964
  speed: 10.255389269783493
  desired_speed: 11.394876966426102
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
