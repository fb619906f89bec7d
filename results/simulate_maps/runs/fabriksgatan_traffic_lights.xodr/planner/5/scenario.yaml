name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 2 lanelets, seed 5
duration: 60.0
sim_dt: 0.05
decision_period: 0.5
seed: 5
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
road:
  highway:
    lanes: 1
    lane_width: 3.5
    segments:
    - length: 113.81152131870722
      curvature: 0.0
    - length: 6.848758978811524
      curvature: 0.08032177389928502
    - length: 7.634331445539273
      curvature: 0.09957726517394225
    - length: 6.378854560315802
      curvature: 0.06401386253662429
    - length: 4.1781318399389775
      curvature: -0.0533705502449096
    - length: 5.736911436462447
      curvature: 0.03876512891561793
    - length: 4.17874552352103
      curvature: -0.05331961916040813
    - length: 5.737558248089344
      curvature: 0.038792142590493905
    - length: 4.179362132676343
      curvature: -0.053268460303241685
    - length: 5.738205183156516
      curvature: 0.03881915532612408
    - length: 4.17997590132453
      curvature: -0.05321755210954606
    - length: 5.73885211862717
      curvature: 0.03884616201724101
    - length: 4.180589672694231
      curvature: -0.05316665855782477
    - length: 5.739499058658631
      curvature: 0.03887316288214846
    - length: 4.181203448513834
      curvature: -0.05311577946740005
    - length: 5.740146001749847
      curvature: 0.03890015786030081
    - length: 4.181817223223805
      curvature: -0.053064915323261706
    - length: 5.740706313832238
      curvature: 0.03892353246621338
    - length: 4.178156601967621
      curvature: -0.0533684962088747
    - length: 5.738224931183913
      curvature: 0.03881997974032539
    - length: 4.178655323887866
      curvature: -0.053327104624403945
    - length: 5.738750607301694
      curvature: 0.03884192412118189
    - length: 4.179154015586326
      curvature: -0.05328572539415942
    - length: 5.739276261841902
      curvature: 0.038863863586643406
    - length: 4.179652696440629
      curvature: -0.053244356965461564
    - length: 5.739801914649759
      curvature: 0.03888579891087931
    - length: 4.180156185077052
      curvature: -0.05320259980747707
    - length: 5.740326560912291
      curvature: 0.038907688265393016
    - length: 4.180653179743298
      curvature: -0.053161390878929966
    - length: 5.740852244296979
      curvature: 0.03892961702296738
    - length: 4.181151901834301
      curvature: -0.05312004841095803
    - length: 5.741377950316783
      curvature: 0.038951542803499196
    - length: 4.181650643293738
      curvature: -0.05307871407942335
    - length: 5.741903672110396
      curvature: 0.03897346529093043
    - length: 4.182149392446401
      curvature: -0.053037388913707156
    - length: 5.74242939127068
      curvature: 0.038995383660078535
    - length: 4.182648125639517
      curvature: -0.05299607497489904
    - length: 5.742955075623681
      curvature: 0.039017296484464906
    - length: 4.184289019894076
      curvature: -0.05286020826740069
    - length: 5.745649382047018
      curvature: 0.03912953485088128
    - length: 4.183261428697051
      curvature: -0.05294527419399514
    - length: 5.7443533153576105
      curvature: 0.0390755536110101
    - length: 4.182031794338729
      curvature: -0.05304712507610149
    - length: 5.743057018218183
      curvature: 0.03902153887566564
    - length: 4.1808020322353245
      curvature: -0.05314904574112135
    - length: 5.741763792729158
      curvature: 0.038967628326037555
    - length: 4.179571188484706
      curvature: -0.0532511153657957
    - length: 5.74045989251448
      curvature: 0.03891324854915861
    - length: 4.178341430051569
      curvature: -0.05335315505258797
    - length: 5.739163566019357
      curvature: 0.03885915996324575
    - length: 4.177111689128929
      curvature: -0.053455253452011256
    - length: 5.7378672438622536
      curvature: 0.03880504720178133
    - length: 4.175881940513578
      curvature: -0.05355741235959968
    - length: 5.736570907531398
      curvature: 0.03875090963098953
    - length: 4.174916585574906
      curvature: -0.053637651592050854
    - length: 5.740551321120405
      curvature: 0.038917061261410604
    - length: 4.176722635226896
      curvature: -0.053487568631979156
    - length: 5.740549616450052
      curvature: 0.03891699015643347
    - length: 4.176721018240424
      curvature: -0.05348770295052542
    - length: 5.7405479117797515
      curvature: 0.038916919051412736
    - length: 4.17671940125373
      curvature: -0.053487837269175866
    - length: 5.740546207109295
      curvature: 0.03891684794634921
    - length: 4.176717784267353
      curvature: -0.05348797158792745
    - length: 5.740544502438841
      curvature: 0.03891677684124567
    - length: 4.176716167280783
      curvature: -0.05348810590678804
    origin:
      x: -94.60068322408443
      "y": -23.901107335149764
      heading: 0.14572989246020082
vehicles:
- id: 0
  lane: 1
  route: null
  s: 120.12805261309207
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
  s: 20.632571716539882
  speed: 12.81296204691545
  desired_speed: 14.236624496572722
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 85.35607427686764
  speed: 12.551917733791223
  desired_speed: 13.946575259768025
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 223.16209236159494
  speed: 11.329687696775894
  desired_speed: 12.588541885306547
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 314.1481756110489
  speed: 11.052228466479225
  desired_speed: 12.280253851643582
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
