# Parameters of the pgame_planner node (ROS 2 parameter file).
#   pgame_planner --ros-args --params-file params/planner.yaml [-p name:=value ...]
# Units: seconds, metres, m/s, m/s^2. Every value here is the built-in default.
# Parameters marked (live) can be changed while the node runs (`ros2 param set`), with the
# same checks as at start-up; the change takes effect at the next decision. The others are
# read-only while it runs.
/**:
  ros__parameters:
    use_sim_time: false          # follow /clock (the traffic node publishes it in sim-time mode)
    decision_period: 0.5         # [s] time between decisions = planning step dt
    horizon_steps: 8             # (live) planning horizon T, in decision periods (a scenario sets its own)
    time_budget: 0.2             # (live) [s] build + solve budget (< decision_period); past it the best
                                 # solution found so far is published, flagged budget_exceeded
    state_timeout: 1.0           # (live) [s] ego state / traffic older than this -> fallback brake
    fallback_deceleration: 3.0   # (live) [m/s^2] fallback brake, in [2, 3] (at 2: stops from 130 km/h in 324 m)
    solver: ""                   # (live) "" = the scenario's, else pfo (potential minimisation); "pfo" | "brd"
    scenario: ""                 # plan with this scenario file's road (highway or intersection), game,
                                 # weights, range and solver (as pgame simulate)
    max_vehicles: 64             # (live) longer /traffic/vehicles arrays are rejected whole
    max_agents: 5                # (live) ego + most relevant others in one game (lane leaders and followers first)
    default_desired_speed: 25.0  # (live) [m/s] for vehicles that do not state theirs
    ego_desired_speed: 30.0      # (live) [m/s] when /ego/state does not state it
    max_speed: 80.0              # (live) [m/s] faster incoming vehicles are rejected as implausible, in [50, 150]
    route_tolerance: 2.0         # (live) [m] intersection: vehicles farther from their route are rejected
    frame_id: ""                 # (live) outgoing header frame ("" = copy the ego state's)
    input:                       # where the inputs come from (docs/ros-interface.md, "The ecosystem's messages")
      ego: ""                    # "" = pgame (VehicleState on ego/state) | odometry (nav_msgs/Odometry on
                                 # localization/kinematic_state, size from vehicle.length/width)
      objects: ""                # "" = pgame (VehicleStateArray on traffic/vehicles) | predicted_objects |
                                 # tracked_objects (autoware_perception_msgs on perception/object_recognition/...)
      reliability: ""            # "" = reliable | best_effort: the QoS reliability both input subscriptions
                                 # request; a reliable one never matches a best-effort publisher (sensor-data
                                 # QoS), a best-effort one matches both kinds but repairs no lost sample
    output:
      control: false             # also every command as autoware_control_msgs/Control on control/command/control_cmd
    stats_file: ""               # timing statistics (JSON) written at shutdown
    thread_priority: 0           # SCHED_FIFO priority 1..99 of the decision/watchdog threads (0 = normal)
    spin_before: 0.001           # [s] busy-wait this long before each decision instant (system clock)
    control_rate: 20.0           # [Hz] /ego/command rate: between decisions the path-tracking law recomputes
                                 # the steering from the latest /ego/state (a multiple of 1/decision_period)
    control:                     # (live) pure pursuit on the decision's planned path (/planner/path)
      lookahead_time: 1.0        # [s] lookahead distance = max(min_lookahead, lookahead_time * speed)
      min_lookahead: 6.0         # [m]
    vehicle:                     # the ego (the game's bicycle model; the others' sizes from their messages)
      lf: 1.5                    # [m] centre of mass to front axle
      lr: 1.5                    # [m] centre of mass to rear axle
      max_steer: 0.3490658503988659  # [rad] front steering limit (20 deg)
      max_steer_rate: 0.5        # [rad/s] consecutive commands differ by at most this times their interval
      length: 4.5                # [m] footprint in the game
      width: 2.0                 # [m]
    # (live) intentions: track every other vehicle and believe what kind of driver it is
    # (player, follower, constant speed; on /planner/status as `beliefs`); the ones believed
    # not to play are held to their predictions in the game. Built-in default: on. With
    # `scenario`, as the scenario's ego plays it (its `intentions:`, else off) unless set
    # here or with -p; uncomment to force it:
    # intentions: true
    # (live) envelope.*: the safety envelope (RSS) restricting the ego's strategy set before
    # solving. Built-in defaults: on, with the highway values (EnvelopeParams::highway). With
    # `scenario`, the scenario's ego plays it as `pgame simulate` does (on with its `envelope:`
    # limits, else off; the intersection values on an intersection) unless set here or with
    # -p; uncomment to force them:
    # envelope:
    #   enabled: true
    #   response_time: 0.5         # [s] the ego's response time
    #   ego_brake: 6.0             # [m/s^2] braking the ego is sure to apply after it (commands may brake this hard)
    #   ego_max_accel: 3.0         # [m/s^2] the ego's largest acceleration during it
    #   others_max_accel: 2.0      # [m/s^2] any other vehicle's largest acceleration
    #   others_accel_time: 60.0    # [s] (intersection) how long it may go on accelerating towards a crossing (60 = no bound)
    #   players_accel_time: 0.5    # [s] (intersection) the same for a vehicle the beliefs trust to play the game
    #   others_max_brake: 6.0      # [m/s^2] any other vehicle's strongest braking
    #   others_min_brake: 4.0      # [m/s^2] braking another vehicle applies at least when it must respond
    #   margin: 1.0                # [m] added to every safe distance
    #   lateral_margin: 0.5        # [m] (highway) added to each vehicle's width
    #   lateral_motion: 0.5        # [m/s] (highway) moving sideways faster than this also occupies the next lane
    road:                        # straight highway used without a scenario
      lanes: 3
      lane_width: 5.0            # [m]
      length: 100000.0           # [m]
    # A map instead (.xml CommonRoad, .osm Lanelet2, .xodr OpenDRIVE; not with `scenario`): the
    # road is the carriageway of the shortest route from map.start to map.goal, and vehicles
    # come in the map's coordinates (docs/maps.md).
    # map: params/maps/motorway_ramps.osm
    # map.start_x: 0.0           # [m]
    # map.start_y: 0.0           # [m]
    # map.goal_x: 0.0            # [m]
    # map.goal_y: 0.0            # [m]
    # (live) interaction_range and weights: built-in defaults 100 m (0 = no limit) and theta =
    # (1, 1, 4) of eq. cost_1. With `scenario`, the scenario's planning_range and weights apply
    # unless set here or with -p; uncomment to force them:
    # interaction_range: 100.0     # [m] farther vehicles are ignored
    # weights: {speed: 1.0, off_road: 1.0, pair: 4.0}
