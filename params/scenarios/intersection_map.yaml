# The paper's intersection scenario (intersection.yaml) on the lane-graph version of its
# intersection (params/maps/paper_intersection.osm, Lanelet2, an all-way stop: no approach has
# priority), routes named by side and turn as on the drawn one. Everything else is
# intersection.yaml's.
#
# Paper section V-B: 4-way intersection, 5 vehicles. The ego (1) goes straight from the south
# at desired 5 m/s; vehicles 3 (from the west) and 4 (from the east) cross its path and reach
# the conflict zone about when the ego does; vehicle 2 turns left from the north across it,
# vehicle 5 goes straight from the north (no conflict with the ego). Every vehicle solves the
# same continuous game (accelerations in [-3, 3] m/s^2) with the inverse-distance pair cost
# (delta = 0.01) for conflicting pairs; change `behaviour` of vehicles 2-5 to
# constant_speed / random_acceleration / idm to test robustness.
name: intersection_map
duration: 16.0
ego: 1
# The paper gives no weights for the intersection game (cost_2), and measures the distance in
# its inverse-distance cost between centres. With 4.5 x 2 m bodies that measure hardly tells a
# crossing from a collision (a right-angle touch is at a centre distance of 3.25 m), so this
# scenario measures the clearance between the footprints (`inverse_distance.body`) and uses a
# common pair weight of 10: over 5000 study situations with NE traffic neither game collides,
# and the ego's mean speeds come within 0.2 m/s of the paper's Table I (see
# docs/reproducing-the-paper.md).
weights: {speed: 1.0, off_road: 1.0, pair: 10.0}
inverse_distance:
  delta: 0.01
  clearance: 2.5
  body: {length: 4.5, width: 2.0}
actions:
  kind: continuous
  accel_min: -3.0
  accel_max: 3.0
road:
  intersection:
    map: {file: ../maps/paper_intersection.osm, junction: 0, route_names: compass}
    approach_length: 40.0
    exit_length: 40.0
    conflict_distance: 3.0
vehicles:
  - {id: 1, route: south_straight, s: 18.0, speed: 5.0, desired_speed: 5.0, behaviour: ne}
  - {id: 2, route: north_left,     s: 0.0 , speed: 5.0, desired_speed: 5.0, behaviour: ne}
  - {id: 3, route: west_straight,  s: 24.0, speed: 5.0, desired_speed: 5.5, behaviour: ne}
  - {id: 4, route: east_straight,  s: 21.0, speed: 5.0, desired_speed: 5.5, behaviour: ne}
  - {id: 5, route: north_straight, s: 5.0,  speed: 5.0, desired_speed: 5.0, behaviour: ne}
