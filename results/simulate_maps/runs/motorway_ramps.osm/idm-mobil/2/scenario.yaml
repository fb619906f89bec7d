name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 13 lanelets, seed 2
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
road:
  highway:
    lanes: 5
    lane_width: 3.749988470908337
    segments:
    - length: 40.10026245824299
      curvature: 0.0006650717429319425
    - length: 20.049882825609036
      curvature: 0.0006644193933756965
    - length: 20.050549158867742
      curvature: 0.0006661667085964513
    - length: 20.04962683767811
      curvature: 0.0006637472746973134
    - length: 20.050569618685326
      curvature: 0.0006662215845507566
    - length: 20.04952851641141
      curvature: 0.0006634893678498466
    - length: 20.050799679383708
      curvature: 0.0006668250432186231
    - length: 20.049420186977972
      curvature: 0.0006632053926277458
    - length: 20.050770601479442
      curvature: 0.0006667491811693558
    - length: 20.049366850632296
      curvature: 0.0006630655318320749
    - length: 20.050923603273308
      curvature: 0.0006671508160304495
    - length: 20.049225305326022
      curvature: 0.0006626940138367264
    - length: 20.0510861250773
      curvature: 0.000667577297954875
    - length: 20.04892088998811
      curvature: 0.0006618948534437255
    - length: 20.05143405888147
      curvature: 0.0006684879210673353
    - length: 20.048761330333743
      curvature: 0.0006614749732379585
    - length: 20.051544112199096
      curvature: 0.0006687769922226638
    - length: 20.04863586057113
      curvature: 0.0006611473475157
    - length: 20.051599181960995
      curvature: 0.000668922905234192
    - length: 20.048508714255714
      curvature: 0.0006608149618504464
    - length: 20.051644750722012
      curvature: 0.0006690420790894076
    - length: 20.048748544420366
      curvature: 0.0006614433332344622
    - length: 20.05132252191409
      curvature: 0.0006681979281050981
    - length: 20.048872466335464
      curvature: 0.00066176851961576
    - length: 20.05141543209007
      curvature: 0.0006684396928227635
    - length: 20.04881467303789
      curvature: 0.0006616159765894415
    - length: 20.051445201540908
      curvature: 0.0006685182849158289
    - length: 20.048509898420264
      curvature: 0.0006608171022263529
    - length: 20.051972365842794
      curvature: 0.00066990096963278
    - length: 20.04823695203074
      curvature: 0.0006601014452168501
    - length: 20.051909037943414
      curvature: 0.0006697365865319286
    - length: 20.048211123183492
      curvature: 0.0006600334581530712
    - length: 20.05212769363057
      curvature: 0.0006703093828392907
    - length: 20.04801453637768
      curvature: 0.0006595178440402573
    - length: 20.052017635262803
      curvature: 0.0006700196309842224
    - length: 20.048504138815257
      curvature: 0.0006608006831329039
    - length: 20.05149627968578
      curvature: 0.0006686516320736496
    - length: 20.048825458506712
      curvature: 0.0006616444253182583
    - length: 20.051408829317896
      curvature: 0.0006684234324007643
    - length: 20.04873503908621
      curvature: 0.0006614076811290923
    - length: 20.051565546816597
      curvature: 0.0006688340283108787
    - length: 20.04859937077553
      curvature: 0.0006610523065147617
    - length: 20.051535388355465
      curvature: 0.0006687545091083526
    - length: 20.048648823986884
      curvature: 0.0006611816714546844
    - length: 20.05159189773813
      curvature: 0.0006689022512934454
    - length: 20.04869500735519
      curvature: 0.0006613017622172829
    - length: 20.05150469904842
      curvature: 0.000668673920334785
    - length: 20.048818911091388
      curvature: 0.0006616282178019804
    - length: 20.05116347500856
      curvature: 0.0006677792233029215
    - length: 20.04918265852204
      curvature: 0.0006625819505002308
    - length: 20.050989477420075
      curvature: 0.0006673224877392228
    - length: 20.04920191967992
      curvature: 0.0006626325320319129
    - length: 20.051100409244874
      curvature: 0.0006676134610763855
    - length: 20.04897711780407
      curvature: 0.0006620428004113665
    - length: 20.051305054386564
      curvature: 0.0006681496302535779
    - length: 20.04900276293328
      curvature: 0.0006621097966939526
    - length: 20.051116353007593
      curvature: 0.0006676553637976609
    - length: 20.0491462383654
      curvature: 0.0006624865528450986
    - length: 20.0509147810828
      curvature: 0.0006671264700182719
    origin:
      x: -0.000010654249279297447
      "y": -3.749942354538657
      heading: -5.68228375204434e-7
    lane_extents:
    - lane: 0
      from: 100.24982100453596
      to: 350.8750504164044
    - lane: 4
      from: -.inf
      to: 902.2492921581307
vehicles:
- id: 0
  lane: 2
  route: null
  s: 5.018784952117319
  speed: 26.66666666666667
  desired_speed: 33.333333333333336
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 1
  lane: 1
  route: null
  s: 101.26695771183739
  speed: 18.459693232398614
  desired_speed: 20.51077025822068
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 188.50180195471313
  speed: 17.96898902911135
  desired_speed: 19.965543365679274
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 2
  route: null
  s: 62.36360842689828
  speed: 25.734110748299
  desired_speed: 28.593456386998888
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 2
  route: null
  s: 174.68582197256347
  speed: 31.796078725181843
  desired_speed: 35.32897636131316
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 2
  route: null
  s: 277.5241165011769
  speed: 28.53382846297708
  desired_speed: 31.704253847752312
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 2
  route: null
  s: 351.6313030104187
  speed: 28.563872837224704
  desired_speed: 31.737636485805226
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 2
  route: null
  s: 406.7754891948355
  speed: 27.297655190115844
  desired_speed: 30.330727989017603
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 2
  route: null
  s: 578.6493004466082
  speed: 31.659335261582736
  desired_speed: 35.17703917953637
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 2
  route: null
  s: 809.2670330758515
  speed: 30.55055042412551
  desired_speed: 33.94505602680612
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 2
  route: null
  s: 884.7813169131657
  speed: 32.499613174977945
  desired_speed: 36.11068130553105
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 2
  route: null
  s: 964.2108875925405
  speed: 27.619978808349988
  desired_speed: 30.6888653426111
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 2
  route: null
  s: 1073.313611132081
  speed: 26.748154510709806
  desired_speed: 29.72017167856645
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 13
  lane: 2
  route: null
  s: 1120.2392784333892
  speed: 27.03453756066063
  desired_speed: 30.0383750674007
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 14
  lane: 3
  route: null
  s: 44.6437779983181
  speed: 27.40461419279336
  desired_speed: 30.449571325325955
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 15
  lane: 3
  route: null
  s: 107.12958992655024
  speed: 27.160966648360642
  desired_speed: 30.178851831511825
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 16
  lane: 3
  route: null
  s: 291.1866111057052
  speed: 32.0722064584074
  desired_speed: 35.635784953786
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 17
  lane: 3
  route: null
  s: 394.2824847447315
  speed: 31.832493755000286
  desired_speed: 35.36943750555587
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 18
  lane: 3
  route: null
  s: 467.2257080853359
  speed: 28.878900137286948
  desired_speed: 32.08766681920772
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 19
  lane: 3
  route: null
  s: 568.0653134570323
  speed: 32.50154819636045
  desired_speed: 36.11283132928939
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 20
  lane: 3
  route: null
  s: 632.2947602033742
  speed: 31.25690840601927
  desired_speed: 34.7298982289103
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 21
  lane: 3
  route: null
  s: 751.331329697943
  speed: 28.979880095345454
  desired_speed: 32.19986677260606
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 22
  lane: 3
  route: null
  s: 808.4806613232937
  speed: 32.98573923065394
  desired_speed: 36.65082136739327
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 23
  lane: 3
  route: null
  s: 993.4610961468014
  speed: 27.95851136639789
  desired_speed: 31.065012629330987
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 24
  lane: 3
  route: null
  s: 1054.025321530808
  speed: 29.929706154300398
  desired_speed: 33.255229060333775
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 25
  lane: 3
  route: null
  s: 1109.329710702783
  speed: 29.322364424751957
  desired_speed: 32.58040491639106
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 26
  lane: 4
  route: null
  s: 38.42004624634724
  speed: 26.178630290178425
  desired_speed: 29.087366989087137
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 27
  lane: 4
  route: null
  s: 97.08705542913839
  speed: 28.780811025896437
  desired_speed: 31.97867891766271
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 28
  lane: 4
  route: null
  s: 176.41777823716288
  speed: 32.2883623417518
  desired_speed: 35.875958157502
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 29
  lane: 4
  route: null
  s: 275.95270009892295
  speed: 26.886837186631556
  desired_speed: 29.87426354070173
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 30
  lane: 4
  route: null
  s: 365.9958237391894
  speed: 27.08164146980015
  desired_speed: 30.090712744222387
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 31
  lane: 4
  route: null
  s: 425.656535854474
  speed: 31.856028285886484
  desired_speed: 35.395586984318314
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 32
  lane: 4
  route: null
  s: 480.8880195609421
  speed: 30.106680351742547
  desired_speed: 33.45186705749172
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 33
  lane: 4
  route: null
  s: 572.6257555836578
  speed: 25.908599622817135
  desired_speed: 28.78733291424126
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 34
  lane: 4
  route: null
  s: 639.1353155866568
  speed: 30.98199640910494
  desired_speed: 34.424440454561044
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 35
  lane: 4
  route: null
  s: 749.2254101362802
  speed: 27.811840899651333
  desired_speed: 30.902045444057038
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 36
  lane: 4
  route: null
  s: 895.8272174242376
  speed: 32.19493080789837
  desired_speed: 35.772145342109305
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 37
  lane: 4
  route: null
  s: 951.9628381017933
  speed: 32.57573485517977
  desired_speed: 36.19526095019974
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 38
  lane: 4
  route: null
  s: 1033.6519204000574
  speed: 26.7018541448076
  desired_speed: 29.668726827564
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 39
  lane: 4
  route: null
  s: 1128.240063361976
  speed: 29.560219402177907
  desired_speed: 32.84468822464212
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 40
  lane: 4
  route: null
  s: 1195.8109019970304
  speed: 31.70756266128952
  desired_speed: 35.23062517921058
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 41
  lane: 5
  route: null
  s: 25.334600907509596
  speed: 31.704325555821942
  desired_speed: 35.22702839535771
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 42
  lane: 5
  route: null
  s: 97.1988966999579
  speed: 26.0798140709937
  desired_speed: 28.977571189992997
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 43
  lane: 5
  route: null
  s: 200.4464828250346
  speed: 31.403721491601306
  desired_speed: 34.893023879557006
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 44
  lane: 5
  route: null
  s: 306.6382637115221
  speed: 30.703470032704924
  desired_speed: 34.11496670300547
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 45
  lane: 5
  route: null
  s: 396.4930533397788
  speed: 26.490569677652765
  desired_speed: 29.43396630850307
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 46
  lane: 5
  route: null
  s: 453.35785050373823
  speed: 29.670755488014212
  desired_speed: 32.96750609779357
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 47
  lane: 5
  route: null
  s: 546.107611029355
  speed: 32.75485000656284
  desired_speed: 36.39427778506982
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 48
  lane: 5
  route: null
  s: 613.7337845728263
  speed: 25.812063241278636
  desired_speed: 28.680070268087373
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
