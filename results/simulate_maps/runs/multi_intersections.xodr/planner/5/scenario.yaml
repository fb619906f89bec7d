name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 3 lanelets, seed 5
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
- 5
- 6
- 7
- 8
road:
  highway:
    lanes: 1
    lane_width: 3.75
    segments:
    - length: 39.55132757680275
      curvature: 0.0
    - length: 9.948866306460037
      curvature: 0.001658501847485088
    - length: 10.62153440817592
      curvature: 0.018221012153069916
    - length: 10.15887894636388
      curvature: 0.007251912895307603
    - length: 10.621629392928007
      curvature: 0.01822085197560635
    - length: 10.159107462863629
      curvature: 0.007254221822166446
    - length: 10.622696747176173
      curvature: 0.01824310242950581
    - length: 10.157952021504217
      curvature: 0.007227395123116027
    - length: 10.622562880913275
      curvature: 0.018243328433391354
    - length: 10.157864777670142
      curvature: 0.007227454538148362
    - length: 10.622522020936847
      curvature: 0.01824339741762053
    - length: 10.157870413708464
      curvature: 0.00722745069985073
    - length: 10.622574168401776
      curvature: 0.018243309376721206
    - length: 9.98589780377587
      curvature: 0.0026485141854382796
    - length: 9.87283968872305
      curvature: -0.00040511941268142637
    - length: 9.902837281344494
      curvature: 0.0004038922283138833
    - length: 9.872839688723088
      curvature: -0.00040511941268115494
    - length: 9.90283728134452
      curvature: 0.0004038922283137478
    - length: 9.872839688951782
      curvature: -0.0004051194064884713
    - length: 9.902837280906944
      curvature: 0.0004038922165596064
    - length: 9.872839689159859
      curvature: -0.00040511940085561146
    - length: 9.902837280906985
      curvature: 0.0004038922165598739
    - length: 9.872839689159855
      curvature: -0.00040511940085574666
    - length: 9.902837280906933
      curvature: 0.0004038922165598759
    - length: 9.872839689159855
      curvature: -0.00040511940085574666
    - length: 9.902837280906985
      curvature: 0.0004038922165598739
    - length: 9.872839689159797
      curvature: -0.00040511940085574894
    - length: 9.90283728090698
      curvature: 0.00040389221655973953
    - length: 9.872839689159862
      curvature: -0.0004051194008554764
    - length: 9.902837280872646
      curvature: 0.0004038922156373851
    - length: 9.872839689191
      curvature: -0.0004051194000124711
    - length: 9.902837280958815
      curvature: 0.00040389221795314586
    - length: 9.872839689025355
      curvature: -0.00040511940449729667
    - length: 9.902837281041712
      curvature: 0.00040389222017926104
    - length: 9.872839689025305
      curvature: -0.0004051194044971638
    - length: 9.902837281041712
      curvature: 0.00040389222017926104
    - length: 9.87283968902536
      curvature: -0.00040511940449716147
    - length: 9.90283728104172
      curvature: 0.0004038922201793954
    - length: 9.872839689025355
      curvature: -0.00040511940449729667
    - length: 9.902837281041661
      curvature: 0.0004038922201792633
    - length: 9.87283968902536
      curvature: -0.00040511940449716147
    - length: 9.902837281041712
      curvature: 0.00040389222017926104
    - length: 9.872839689410425
      curvature: -0.0004051193940715212
    - length: 9.902837280286793
      curvature: 0.0004038921998991494
    - length: 9.872839689778962
      curvature: -0.00040511938409348944
    - length: 9.90283728028679
      curvature: 0.000403892199899015
    - length: 9.872839689778962
      curvature: -0.00040511938409348944
    - length: 9.902837280286725
      curvature: 0.00040389219989888313
    - length: 10.091423420154614
      curvature: 0.005485989191210628
    - length: 10.831417596422854
      curvature: 0.022883437132753353
    - length: 10.185622221591935
      curvature: 0.008020711741406472
    - length: 10.831252675573808
      curvature: 0.022883779765013476
    - length: 10.185528269481907
      curvature: 0.008020782203302355
    - length: 10.831229254507614
      curvature: 0.022883828424407122
    - length: 10.185575488820437
      curvature: 0.008020746789747643
    - length: 10.831347334231571
      curvature: 0.022883583105133633
    - length: 10.185763877577122
      curvature: 0.008020605504980918
    - length: 10.829370611844427
      curvature: 0.022830640918529647
    - length: 9.502067535011747
      curvature: -0.010951359067583674
    - length: 10.282521685964461
      curvature: 0.010120139459797176
    - length: 9.502067535011706
      curvature: -0.010951359067584931
    - length: 10.282521685964388
      curvature: 0.010120139459798363
    - length: 9.502067535011777
      curvature: -0.010951359067586059
    - length: 10.28252168596444
      curvature: 0.010120139459798871
    origin:
      x: 169.9999999982468
      "y": 243.74999999907868
      heading: -3.1415926535875744
vehicles:
- id: 0
  lane: 1
  route: null
  s: 328.1494622400284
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
  s: 0.4432519221825415
  speed: 12.706678131171858
  desired_speed: 14.118531256857619
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 27.63052270287422
  speed: 11.186327322518242
  desired_speed: 12.429252580575824
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 66.68440509513209
  speed: 11.313449798844355
  desired_speed: 12.570499776493726
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 141.0144653648562
  speed: 10.893293628814117
  desired_speed: 12.10365958757124
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 183.8898668187628
  speed: 10.961648270158237
  desired_speed: 12.179609189064708
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 370.055854742746
  speed: 12.20357691640633
  desired_speed: 13.559529907118144
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 482.0988676026808
  speed: 12.619002094529959
  desired_speed: 14.021113438366621
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 548.4913747289734
  speed: 11.057577969238233
  desired_speed: 12.286197743598036
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
