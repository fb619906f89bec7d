# The intersection of `intersection.yaml` with a cautious ego: the ego plays the same kind of
# potential game, but assumes every other vehicle weights its own speed 1000 times more than
# the pair cost's scale suggests (`assumed_others_speed_weight`), i.e. that the others will
# hardly yield. Its equilibrium then lets the others go first unless the ego is clearly ahead,
# which keeps it safe among drivers that do not play the equilibrium (constant speed, random
# acceleration); a pair weight of 3 keeps it from being needlessly slow. Over 5000 study
# situations (seed 1; results/table1_cautious_n5000_seed1): finite game 1 / 1 / 161 collisions
# with NE / constant-speed / random traffic at 3.44 / 3.67 / 3.27 m/s, continuous game
# 0 / 0 / 158 at 3.67 / 3.67 / 3.44 m/s (the paper's ego, intersection.yaml: 0 / 814 / 633).
# Paper section V-B: 4-way intersection, 5 vehicles. The ego (1) goes straight from the south
# at desired 5 m/s; vehicles 3 (from the west) and 4 (from the east) cross its path and reach
# the conflict zone about when the ego does; vehicle 2 turns left from the north across it,
# vehicle 5 goes straight from the north (no conflict with the ego). Every vehicle solves the
# same continuous game (accelerations in [-3, 3] m/s^2) with the inverse-distance pair cost
# (delta = 0.01) for conflicting pairs; change `behaviour` of vehicles 2-5 to
# constant_speed / random_acceleration / idm to test robustness.
name: intersection_cautious
duration: 16.0
ego: 1
# The paper gives no weights for the intersection game (cost_2), and measures the distance in
# its inverse-distance cost between centres. With 4.5 x 2 m bodies that measure hardly tells a
# crossing from a collision (a right-angle touch is at a centre distance of 3.25 m), so this
# scenario measures the clearance between the footprints (`inverse_distance.body`), as
# `intersection.yaml` does; its common pair weight is 3 instead of that file's 10 (see above).
weights: {speed: 1.0, off_road: 1.0, pair: 3.0}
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
    lane_width: 4.0
    approach_length: 40.0
    exit_length: 40.0
    conflict_distance: 3.0
vehicles:
  - {id: 1, route: south_straight, s: 18.0, speed: 5.0, desired_speed: 5.0, behaviour: ne,
     assumed_others_speed_weight: 1000.0}
  - {id: 2, route: north_left,     s: 0.0 , speed: 5.0, desired_speed: 5.0, behaviour: ne}
  - {id: 3, route: west_straight,  s: 24.0, speed: 5.0, desired_speed: 5.5, behaviour: ne}
  - {id: 4, route: east_straight,  s: 21.0, speed: 5.0, desired_speed: 5.5, behaviour: ne}
  - {id: 5, route: north_straight, s: 5.0,  speed: 5.0, desired_speed: 5.0, behaviour: ne}
