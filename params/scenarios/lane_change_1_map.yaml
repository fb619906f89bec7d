# Paper section V-A, scenario 1 on the lane-graph version of its road (the same run as
# lane_change_1.yaml): vehicle 2 ahead of the ego in lane 1 is slow, vehicle 3 in
# lane 2 is faster than the ego. The ego changes to lane 2 once vehicle 3 has passed and keeps
# its desired 27 m/s there. Surrounding vehicles keep constant speed and heading (lane).
name: lane_change_1_map
duration: 20.0
ego: 1
road:
  highway:
    # The paper's highway as a lane graph (params/maps/paper_highway.osm, Lanelet2): the
    # carriageway of the route from the first lanelet of lane 1 to the last; 3 lanes of 5 m
    # from x = 0, 1000 m long.
    map: {file: ../maps/paper_highway.osm, start: [1.0, 2.5], goal: [999.0, 2.5]}
vehicles:
  - {id: 1, lane: 1, s: 0.0,  speed: 27.0, desired_speed: 27.0, behaviour: ne}
  - {id: 2, lane: 1, s: 45.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}
  - {id: 3, lane: 2, s: -10.0, speed: 32.0, desired_speed: 32.0, behaviour: constant_speed}
  - {id: 4, lane: 3, s: -30.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}
  - {id: 5, lane: 3, s: 20.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}
