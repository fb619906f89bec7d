name: map
description: IDM/MOBIL traffic at 20 veh/km/lane on a route of 6 lanelets, seed 5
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
- 9
- 10
- 11
- 12
road:
  highway:
    lanes: 1
    lane_width: 4.0
    segments:
    - length: 54.829281260973254
      curvature: 0.0
    - length: 1.6141175885278432
      curvature: -0.13512665679901806
    - length: 0.36513687241570725
      curvature: -1.4651384119430269
    - length: 1.7221160988538342
      curvature: -0.11018319669394368
    - length: 0.6396855609292795
      curvature: -0.7286460947720647
    - length: 2.0317108824211663
      curvature: -0.055688462806010676
    - length: 2.103270335492005
      curvature: -0.04635126208288839
    - length: 2.883184211904464
      curvature: 0.03381304397722284
    - length: 2.103270335491968
      curvature: -0.04635126208289192
    - length: 2.8831842119044557
      curvature: 0.03381304397722096
    - length: 2.103270335491991
      curvature: -0.0463512620828887
    - length: 2.883184211904464
      curvature: 0.03381304397722284
    - length: 2.1032703354919597
      curvature: -0.04635126208289481
    - length: 2.883184211904533
      curvature: 0.03381304397722797
    - length: 2.1032703354918545
      curvature: -0.04635126208290799
    - length: 2.8831842119046156
      curvature: 0.03381304397723293
    - length: 2.1032703354918088
      curvature: -0.0463512620829144
    - length: 2.8831842119046334
      curvature: 0.03381304397723668
    - length: 2.1032703354917777
      curvature: -0.046351262082920515
    - length: 2.8831842119046933
      curvature: 0.033813043977239936
    - length: 2.1032703354917324
      curvature: -0.04635126208292695
    - length: 2.8831842119047395
      curvature: 0.03381304397724335
    - length: 2.103270335491687
      curvature: -0.046351262082933366
    - length: 2.883184211904785
      curvature: 0.03381304397724678
    - length: 2.1032703354916413
      curvature: -0.04635126208293979
    - length: 2.984746426684745
      curvature: 0.04121066589966273
    - length: 3.5937095726778843
      curvature: 0.07677002939337356
    - length: 3.703345834965888
      curvature: 0.08184039423214827
    - length: 3.642877294730615
      curvature: 0.07919077837421024
    - length: 3.9040053399941854
      curvature: 0.090440084764112
    - length: 3.6076380147240434
      curvature: 0.0774662262710298
    - length: 2.4538295903464205
      curvature: -0.003914294552520786
    - length: 2.530669684732879
      curvature: 0.0037954427068268883
    - length: 2.453829590346337
      curvature: -0.003914294552530149
    - length: 2.5306696847330885
      curvature: 0.0037954427068444727
    - length: 2.4538295903461558
      curvature: -0.003914294552548898
    - length: 2.5306696847332413
      curvature: 0.0037954427068621435
    - length: 2.453829590346065
      curvature: -0.003914294552558273
    - length: 2.5306696847331542
      curvature: 0.0037954427068533246
    - length: 2.4538295903461522
      curvature: -0.003914294552548904
    - length: 2.5306696847332733
      curvature: 0.0037954427068620953
    - length: 2.4538295903460616
      curvature: -0.003914294552558278
    - length: 2.5306696847331542
      curvature: 0.0037954427068533246
    - length: 2.4538295903461522
      curvature: -0.003914294552548904
    - length: 2.530669684733245
      curvature: 0.003795442706862138
    - length: 2.45382959034609
      curvature: -0.003914294552558233
    - length: 2.530669684733143
      curvature: 0.0037954427068533406
    - length: 2.557573834338927
      curvature: 0.006513086426005797
    - length: 4.317488193793781
      curvature: 0.10528938671900741
    - length: 3.437518586918793
      curvature: 0.06940114397202281
    - length: 4.226659676653067
      curvature: 0.10208939869962441
    - length: 3.1153332209262325
      curvature: 0.05069842105537052
    - length: 4.078686818822581
      curvature: 0.0965982220187135
    - length: 1.4897197045816784
      curvature: -0.16935099580526186
    - length: 3.508003828114745
      curvature: 0.07191711520372376
    - length: 1.4897197045816355
      curvature: -0.16935099580527385
    - length: 3.508003828114771
      curvature: 0.07191711520372501
    - length: 1.4897197045816641
      curvature: -0.16935099580527058
    - length: 3.508003828114771
      curvature: 0.07191711520372501
    - length: 1.4897197045816641
      curvature: -0.16935099580527058
    - length: 3.508003828114757
      curvature: 0.0719171152037253
    - length: 1.48971970458165
      curvature: -0.16935099580527221
    - length: 3.508003828114757
      curvature: 0.0719171152037253
    - length: 1.4897197045816781
      curvature: -0.169350995805269
    - length: 3.508003828114771
      curvature: 0.07191711520372501
    - length: 1.48971970458165
      curvature: -0.16935099580527221
    - length: 3.508003828114757
      curvature: 0.0719171152037253
    - length: 1.4897197045816641
      curvature: -0.16935099580527058
    - length: 3.508003828114757
      curvature: 0.0719171152037253
    - length: 1.4897197045816781
      curvature: -0.169350995805269
    - length: 3.5089839350575214
      curvature: 0.07196595252042207
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.50645751027492
      curvature: 0.07184001180609827
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.4912259187890768
      curvature: -0.16892406828623677
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.50645751027492
      curvature: 0.07184001180609827
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749487
      curvature: 0.07184001180609768
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.4912259187890622
      curvature: -0.1689240682862384
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749127
      curvature: 0.07184001180609842
    - length: 1.4912259187891053
      curvature: -0.16892406828623358
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789055
      curvature: -0.16892406828623924
    - length: 3.5064575102749127
      curvature: 0.07184001180609842
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789055
      curvature: -0.16892406828623924
    - length: 3.5064575102749056
      curvature: 0.07184001180609856
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.5064575102749127
      curvature: 0.07184001180609842
    - length: 1.4912259187890518
      curvature: -0.1689240682862396
    - length: 3.5064575102749087
      curvature: 0.07184001180609849
    - length: 1.4912259187891053
      curvature: -0.16892406828623358
    - length: 3.5064575102749087
      curvature: 0.07184001180609849
    - length: 1.4912259187890518
      curvature: -0.1689240682862396
    - length: 3.5064575102749087
      curvature: 0.07184001180609849
    - length: 1.491225918789048
      curvature: -0.16892406828624001
    - length: 3.506457510274911
      curvature: 0.07184001180609845
    - length: 1.4912259187889472
      curvature: -0.16892406828627052
    - length: 3.9209211034465947
      curvature: 0.09049428227528963
    - length: 2.9557151810135744
      curvature: 0.039727299906112214
    - length: 4.018305059752984
      curvature: 0.09449344312199875
    - length: 3.185219254013872
      curvature: 0.05496827850885617
    - length: 4.159340169499794
      curvature: 0.0998135847722854
    - length: 3.269593075261905
      curvature: 0.05982753915803248
    - length: 2.9576690378742185
      curvature: 0.03922358509554639
    - length: 2.0314144947405945
      curvature: -0.05688310727746551
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.0314144947405928
      curvature: -0.05688310727746556
    - length: 2.955839843775214
      curvature: 0.03909317646985316
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.0314144947405928
      curvature: -0.05688310727746556
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.0314144947405928
      curvature: -0.05688310727746556
    - length: 2.955839843775267
      curvature: 0.039093176469852456
    - length: 2.0314144947406034
      curvature: -0.05688310727746526
    - length: 2.9558398437752103
      curvature: 0.03909317646985321
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.031414494740589
      curvature: -0.05688310727746566
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.031414494740589
      curvature: -0.05688310727746566
    - length: 2.9558398437752746
      curvature: 0.03909317646985236
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775203
      curvature: 0.0390931764698533
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.9558398437752316
      curvature: 0.03909317646985293
    - length: 2.031414494740582
      curvature: -0.05688310727746586
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.031414494740596
      curvature: -0.05688310727746546
    - length: 2.955839843775217
      curvature: 0.039093176469853115
    - length: 2.0327867272219042
      curvature: -0.05667491313933292
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.0269428707135835
      curvature: -0.05756346778496391
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.026942870713541
      curvature: -0.05756346778496513
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713541
      curvature: -0.05756346778496513
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.026942870713541
      curvature: -0.05756346778496513
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713541
      curvature: -0.05756346778496513
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.0269428707135977
      curvature: -0.057563467784963504
    - length: 2.96036575583581
      curvature: 0.03941332600888081
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.960365755835767
      curvature: 0.03941332600888138
    - length: 2.026942870713612
      curvature: -0.05756346778496311
    - length: 2.9603657558358525
      curvature: 0.03941332600888025
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.0269428707135835
      curvature: -0.05756346778496391
    - length: 2.9603657558359093
      curvature: 0.039413326008879486
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.960365755835824
      curvature: 0.03941332600888062
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558359373
      curvature: 0.03941332600887911
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713555
      curvature: -0.05756346778496471
    - length: 2.9603657558357948
      curvature: 0.039413326008881006
    - length: 2.026942870713526
      curvature: -0.05756346778496552
    - length: 2.96036575583581
      curvature: 0.03941332600888202
    - length: 2.0231460451780707
      curvature: -0.05814353263212687
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.024540469799262
      curvature: -0.057930249250845216
    - length: 2.9627975420704185
      curvature: 0.03958493024533062
    - length: 2.024540469799262
      curvature: -0.057930249250845216
    - length: 2.9627975420704185
      curvature: 0.03958493024533062
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992906
      curvature: -0.057930249250844404
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992906
      curvature: -0.057930249250844404
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697994043
      curvature: -0.05793024925084115
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992906
      curvature: -0.057930249250844404
    - length: 2.9627975420703905
      curvature: 0.039584930245331
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    - length: 2.962797542070447
      curvature: 0.039584930245330247
    - length: 2.0245404697992337
      curvature: -0.057930249250846035
    origin:
      x: 94.38821987213683
      "y": -119.83939056702775
      heading: 1.5709483394834813
vehicles:
- id: 0
  lane: 1
  route: null
  s: 173.1347391823306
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
  s: 19.491469855975176
  speed: 10.113859287081985
  desired_speed: 11.237621430091094
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 2
  lane: 1
  route: null
  s: 59.61547791114006
  speed: 10.661734355033971
  desired_speed: 11.8463715055933
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 3
  lane: 1
  route: null
  s: 96.4469267147
  speed: 9.393072511590702
  desired_speed: 10.43674723510078
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 4
  lane: 1
  route: null
  s: 135.4857358901906
  speed: 9.846845114123301
  desired_speed: 10.940939015692557
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 5
  lane: 1
  route: null
  s: 248.14253287927602
  speed: 13.285137331929183
  desired_speed: 14.761263702143538
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 6
  lane: 1
  route: null
  s: 314.10264558188504
  speed: 9.309417028468093
  desired_speed: 10.343796698297881
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 7
  lane: 1
  route: null
  s: 390.071720769505
  speed: 10.502394976746524
  desired_speed: 11.669327751940582
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 8
  lane: 1
  route: null
  s: 485.6249436511532
  speed: 10.155637284849297
  desired_speed: 11.28404142761033
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 9
  lane: 1
  route: null
  s: 547.0530723547175
  speed: 9.301988509454372
  desired_speed: 10.335542788282634
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 10
  lane: 1
  route: null
  s: 575.764583241374
  speed: 10.68045029477352
  desired_speed: 11.8671669941928
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 11
  lane: 1
  route: null
  s: 602.7734162158365
  speed: 8.993548083879466
  desired_speed: 9.992831204310518
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
- id: 12
  lane: 1
  route: null
  s: 646.6564360854428
  speed: 9.67595908288358
  desired_speed: 10.75106564764842
  weights: null
  behaviour: idm_mobil
  size: null
  assumed_others_speed_weight: null
  envelope: null
  intentions: false
