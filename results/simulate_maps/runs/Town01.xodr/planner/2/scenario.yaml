name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 2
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
    lane_width: 4.000000000000006
    segments:
    - length: 34.921846063174726
      curvature: 0.0
    - length: 2.497489432567584
      curvature: 0.0003074897855772452
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370376
      curvature: 0.00027506796246129343
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420918
      curvature: -0.0002756745964576931
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.497165185537066
      curvature: 0.0002750679624612903
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.497165185537066
      curvature: 0.0002750679624612903
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.497165185537066
      curvature: 0.0002750679624612903
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.497165185537066
      curvature: 0.0002750679624612903
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.497165185537066
      curvature: 0.0002750679624612903
    - length: 2.491670064420975
      curvature: -0.0002756745964576868
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.497165185537123
      curvature: 0.00027506796246128405
    - length: 2.4916700644209464
      curvature: -0.00027567459645768994
    - length: 2.4971651855370944
      curvature: 0.00027506796246128714
    - length: 2.4916700644208647
      curvature: -0.0002756745964658975
    - length: 2.4971651855372294
      curvature: 0.00027506796247763333
    - length: 3.6492949123341516
      curvature: 0.07934721653401192
    - length: 4.231976745059256
      curvature: 0.1023864880694523
    - length: 3.5030296828239718
      curvature: 0.07252783020224313
    - length: 4.150369175665874
      curvature: 0.09939787889947682
    - length: 3.2156422764942296
      curvature: 0.05647822553047314
    - length: 2.4805580620072925
      curvature: -0.001396939880127124
    - length: 2.5082795858617315
      curvature: 0.0013815008906279673
    - length: 2.480558062007119
      curvature: -0.0013969398801458408
    - length: 2.5082795858618008
      curvature: 0.0013815008906371358
    - length: 2.480558062007234
      curvature: -0.0013969398801364663
    - length: 2.508279585861708
      curvature: 0.00138150089062798
    - length: 2.480558062007145
      curvature: -0.0013969398801458256
    - length: 2.5082795858618008
      curvature: 0.0013815008906371358
    - length: 2.480558062007238
      curvature: -0.0013969398801364642
    - length: 2.508279585861612
      curvature: 0.0013815008906188262
    - length: 2.480558062007305
      curvature: -0.0013969398801271168
    - length: 2.5082795858617293
      curvature: 0.0013815008906279684
    - length: 2.4805580620071206
      curvature: -0.0013969398801458397
    - length: 2.5082795858619216
      curvature: 0.0013815008906462756
    - length: 2.4805580620069287
      curvature: -0.0013969398801645667
    - length: 2.5082795858620988
      curvature: 0.001381500890664591
    - length: 2.113051763372272
      curvature: -0.044730810554302176
    - length: 0.8054952118749951
      curvature: -0.5266135828902009
    - length: 1.7466403693230395
      curvature: -0.10609748960802892
    - length: 0.7925356683923149
      curvature: -0.5397292423161211
    - length: 1.7622677963116338
      curvature: -0.10268951127126573
    - length: 1.0033838733894693
      curvature: -0.3736153523557122
    - length: 3.4314682922967883
      curvature: 0.06785772299583985
    - length: 1.5686552935152924
      curvature: -0.1484402760824987
    - length: 3.431468292296731
      curvature: 0.0678577229958389
    - length: 1.5686552935153206
      curvature: -0.14844027608249152
    - length: 3.43146829229676
      curvature: 0.0678577229958404
    - length: 1.5686552935152644
      curvature: -0.1484402760825059
    - length: 3.431468292296817
      curvature: 0.06785772299584342
    - length: 1.5686552935152365
      curvature: -0.14844027608251759
    - length: 3.4314682922968744
      curvature: 0.06785772299584435
    - length: 1.568655293515279
      curvature: -0.14844027608250904
    - length: 3.4314682922968176
      curvature: 0.06785772299584135
    - length: 1.5686552935153208
      curvature: -0.14844027608249377
    - length: 3.4314682922967306
      curvature: 0.06785772299583685
    - length: 1.5686552935153628
      curvature: -0.148440276082483
    - length: 3.4314682922967603
      curvature: 0.06785772299583834
    - length: 1.568655293515378
      curvature: -0.1484402760824906
    - length: 3.431468292296803
      curvature: 0.06785772299584163
    - length: 1.568655293515265
      curvature: -0.1484402760825104
    - length: 3.4314682922968465
      curvature: 0.06785772299584285
    - length: 0.5635405584176827
      curvature: -0.8645299691950544
    - length: 2.4674893919979244
      curvature: -0.0019061580286340943
    - length: 0.4842082512257139
      curvature: -1.0475091753325485
    - length: 2.1256881024719707
      curvature: -0.04196656021490982
    - length: 0.2723056633188957
      curvature: -2.0588635886789657
    - length: 2.545089291282791
      curvature: 0.005409552298281945
    - length: 2.0795577743090083
      curvature: -0.05000873587554448
    - length: 2.9115262180958443
      curvature: 0.035718742571162004
    - length: 2.0795577743090012
      curvature: -0.05000873587554465
    - length: 2.911526218095837
      curvature: 0.035718742571162095
    - length: 2.0795577743091043
      curvature: -0.05000873587553662
    - length: 2.9115262180957515
      curvature: 0.03571874257115521
    - length: 2.079557774309044
      curvature: -0.05000873587553807
    - length: 2.911526218095841
      curvature: 0.035718742571162046
    - length: 2.079557774309058
      curvature: -0.05000873587554328
    - length: 2.911526218095841
      curvature: 0.035718742571162046
    - length: 2.079557774308998
      curvature: -0.05000873587554473
    - length: 2.9115262180958874
      curvature: 0.03571874257116543
    - length: 2.0795577743089098
      curvature: -0.05000873587555796
    - length: 2.9115262180959887
      curvature: 0.03571874257116816
    - length: 2.0795577743088676
      curvature: -0.05000873587556453
    - length: 2.9115262180960158
      curvature: 0.03571874257117576
    - length: 2.8686448648226808
      curvature: 0.03336603763056843
    - length: 4.627579040298838
      curvature: 0.11440263331243745
    - length: 3.0951409434359958
      curvature: 0.049414741129070856
    - length: 4.491425110799505
      curvature: 0.11048313490663057
    - length: 3.176638651921337
      curvature: 0.05428487273743812
    - length: 3.0744594261335867
      curvature: 0.04698966921986738
    - length: 1.9187167744222777
      curvature: -0.07529398470361316
    - length: 3.0744594261335507
      curvature: 0.046989669219865034
    - length: 1.9187167744222702
      curvature: -0.07529398470361068
    - length: 3.0744594261335507
      curvature: 0.046989669219865034
    - length: 1.9187167744223275
      curvature: -0.07529398470360843
    - length: 3.0744594261335507
      curvature: 0.046989669219865034
    - length: 1.918716774422263
      curvature: -0.07529398470361096
    - length: 3.074459426133558
      curvature: 0.04698966921986493
    - length: 1.918716774422256
      curvature: -0.07529398470361123
    - length: 3.0744594261336147
      curvature: 0.04698966921986405
    - length: 1.918716774422263
      curvature: -0.07529398470361096
    - length: 3.074459426133558
      curvature: 0.04698966921986493
    - length: 1.918716774422263
      curvature: -0.07529398470361096
    - length: 3.0744594261335507
      curvature: 0.046989669219865034
    - length: 1.91871677442232
      curvature: -0.07529398470360872
    - length: 3.0744594261335645
      curvature: 0.04698966921986482
    - length: 1.918716774422256
      curvature: -0.07529398470361123
    - length: 3.074459426133558
      curvature: 0.04698966921986493
    - length: 1.91871677442232
      curvature: -0.07529398470360872
    - length: 3.074459426133558
      curvature: 0.04698966921986493
    - length: 1.9187167744222595
      curvature: -0.0752939847036111
    - length: 3.0744594261335543
      curvature: 0.04698966921986498
    - length: 1.918716774422263
      curvature: -0.07529398470361096
    - length: 3.0744594261336182
      curvature: 0.046989669219864
    - length: 1.9187167744222595
      curvature: -0.0752939847036111
    - length: 3.074459426133556
      curvature: 0.04698966921986495
    - length: 1.918716774422263
      curvature: -0.07529398470361096
    - length: 3.074459426133513
      curvature: 0.04698966921985695
    - length: 2.1981552760923777
      curvature: -0.03350385335757941
    - length: 4.595683139005155
      curvature: 0.11321456681726681
    - length: 2.409779768759641
      curvature: -0.007986563907868525
    - length: 4.757381023192314
      curvature: 0.1177783237276673
    - length: 2.616585330420484
      curvature: 0.01271359666036879
    - length: 4.8297862770108
      curvature: 0.11962437396190352
    - length: 1.657243040055327
      curvature: -0.1269581702800762
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433408
      curvature: -0.1349076311863715
    - length: 3.3754365355513962
      curvature: 0.06488248852610215
    - length: 1.623382757243339
      curvature: -0.13490763118637164
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.3754365355513944
      curvature: 0.06488248852610219
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433357
      curvature: -0.13490763118637192
    - length: 3.3754365355513483
      curvature: 0.0648824885261031
    - length: 1.6233827572433923
      curvature: -0.13490763118636723
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.375436535551334
      curvature: 0.06488248852610336
    - length: 1.6233827572433994
      curvature: -0.13490763118636664
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.375436535551341
      curvature: 0.06488248852610322
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.3754365355513913
      curvature: 0.06488248852610226
    - length: 1.6233827572433426
      curvature: -0.13490763118637136
    - length: 3.3754365355513483
      curvature: 0.0648824885261031
    - length: 1.6233827572433215
      curvature: -0.1349076311863731
    - length: 3.3754365355514047
      curvature: 0.064882488526102
    - length: 1.6233827572433497
      curvature: -0.13490763118637078
    - length: 3.375436535551334
      curvature: 0.06488248852610336
    - length: 1.6233827572433357
      curvature: -0.13490763118637192
    - length: 3.3754365355513483
      curvature: 0.0648824885261031
    - length: 1.6233827572433923
      curvature: -0.13490763118636723
    - length: 3.376241923479893
      curvature: 0.06492597880168044
    - length: 1.6289855997861356
      curvature: -0.1335738596885307
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.369704751309887
      curvature: 0.0645723913514642
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.3697047513097877
      curvature: 0.0645723913514661
    - length: 1.6289855997860219
      curvature: -0.13357385968854005
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513099156
      curvature: 0.06457239135146366
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997861213
      curvature: -0.1335738596885319
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.369704751309887
      curvature: 0.0645723913514642
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997861213
      curvature: -0.1335738596885319
    - length: 3.369704751309802
      curvature: 0.06457239135146584
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.369704751309887
      curvature: 0.0645723913514642
    - length: 1.6289855997860359
      curvature: -0.1335738596885389
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.6289855997860079
      curvature: -0.1335738596885412
    - length: 3.3697047513097735
      curvature: 0.06457239135146638
    - length: 1.628985599786043
      curvature: -0.13357385968853722
    - length: 3.3659831427576115
      curvature: 0.06437047249427426
    - length: 1.6310982632401283
      curvature: -0.1330733304583696
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632402704
      curvature: -0.13307333045835798
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632400999
      curvature: -0.1330733304583719
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.367543688794083
      curvature: 0.06445519293973997
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632400999
      curvature: -0.1330733304583719
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632402704
      curvature: -0.13307333045835798
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.36754368879397
      curvature: 0.06445519293974215
    - length: 1.6310982632401563
      curvature: -0.13307333045836733
    - length: 3.367543688793913
      curvature: 0.06445519293974324
    - length: 1.6310982632402133
      curvature: -0.13307333045836264
    - length: 3.367543688793913
      curvature: 0.06445519293974324
    origin:
      x: 325.63212960415166
      "y": 4.0113211494844325
      heading: 3.1410614169049995
vehicles:
- id: 0
  lane: 1
  route: null
  s: 279.4226586989778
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
  s: 22.52661026148637
  speed: 10.500954568829977
  desired_speed: 11.667727298699974
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 69.31247211893808
  speed: 10.62629241780096
  desired_speed: 11.806991575334399
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 157.59240456327547
  speed: 11.147117878196315
  desired_speed: 12.385686531329238
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 190.02096708194375
  speed: 9.071487194326952
  desired_speed: 10.079430215918835
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 452.79190577131465
  speed: 9.127714309377117
  desired_speed: 10.141904788196797
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 573.286774936693
  speed: 9.112039291761075
  desired_speed: 10.12448810195675
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 719.8894838180152
  speed: 10.22123741944474
  desired_speed: 11.356930466049711
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
