# Paper section V-A, scenario 4 = scenario 1 on a curved road (after 60 m straight, a left
# curve of radius 500 m along the right edge). Scenario 1: vehicle 2 ahead of the ego in lane 1 is slow, vehicle 3 in
# lane 2 is faster than the ego. The ego changes to lane 2 once vehicle 3 has passed and keeps
# its desired 27 m/s there. Surrounding vehicles keep constant speed and heading (lane).
name: lane_change_4_map
duration: 20.0
ego: 1
road:
  highway:
    # Scenario 4's road as a lane graph (params/maps/paper_curved.osm, Lanelet2): the
    # carriageway of the route along lane 1, fitted as a corridor of lines and arcs.
    map: {file: ../maps/paper_curved.osm, start: [1.0, 2.5], goal: [131.2, 992.4]}
vehicles:
  - {id: 1, lane: 1, s: 0.0,  speed: 27.0, desired_speed: 27.0, behaviour: ne}
  - {id: 2, lane: 1, s: 45.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}
  - {id: 3, lane: 2, s: -10.0, speed: 32.0, desired_speed: 32.0, behaviour: constant_speed}
  - {id: 4, lane: 3, s: -30.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}
  - {id: 5, lane: 3, s: 20.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}
