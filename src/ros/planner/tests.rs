//! The node planner's adaptation: parameters, screening, decisions and commands.

use super::*;
use crate::planner::envelope::EnvelopeParams;
use crate::ros::args::{parse_ros_args, ParamValue, Params};

fn cfg_with(args: &[&str]) -> PlannerConfig {
    let mut a = vec!["--ros-args", "-p", "max_vehicles:=4"];
    a.extend_from_slice(args);
    let args = parse_ros_args(a).expect("args");
    let mut p = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("params");
    apply_scenario_defaults(&mut p).expect("scenario");
    PlannerConfig::from_params(&p).expect("config")
}

fn cfg() -> PlannerConfig {
    cfg_with(&[])
}

fn car(id: u32, x: f64, lane: i64, speed: f64) -> msgs::VehicleState {
    msgs::VehicleState {
        id,
        x,
        y: (lane as f64 + 0.5) * 5.0,
        speed,
        length: 4.5,
        width: 1.8,
        lane: lane as i32,
        desired_speed: f64::NAN,
        station: f64::NAN,
        ..Default::default()
    }
}

const INTERSECTION: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/params/scenarios/intersection.yaml"
);

fn on_route(p: &Planner, id: u32, route: &str, s: f64, speed: f64) -> msgs::VehicleState {
    let Environment::Intersection(ix) = &p.env else {
        panic!("not an intersection")
    };
    let r = ix.route_by_name(route).expect("route");
    let q = r.path.pose(s);
    msgs::VehicleState {
        id,
        x: q.x,
        y: q.y,
        speed,
        phi: q.heading,
        length: 4.5,
        width: 2.0,
        lane: msgs::VehicleState::LANE_UNKNOWN,
        route: route.into(),
        desired_speed: 5.0,
        station: s,
        ..Default::default()
    }
}

/// With a scenario, the node plays the game `pgame simulate` plays for the ego, including
/// the ego's belief about the others (the cautious scenario): same first acceleration.
#[test]
fn the_ego_plays_the_scenarios_game_with_its_beliefs() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/scenarios/intersection_cautious.yaml"
    );
    let sc = crate::sim::Scenario::load(file).expect("scenario loads");
    assert!(sc
        .vehicles
        .iter()
        .any(|v| v.assumed_others_speed_weight.is_some()));
    let mut world = sc.build_world(Default::default()).expect("world");
    let start: Vec<msgs::VehicleState> = world
        .vehicles()
        .iter()
        .map(|v| {
            let crate::sim::Motion::Route { route, s, v: speed } = &v.motion else {
                panic!("route vehicle")
            };
            let q = route.path.pose(*s);
            msgs::VehicleState {
                id: v.id.0,
                x: q.x,
                y: q.y,
                speed: *speed,
                phi: q.heading,
                length: v.dims.length,
                width: v.dims.width,
                lane: msgs::VehicleState::LANE_UNKNOWN,
                route: route.name(),
                desired_speed: v.desired_speed,
                station: *s,
                ..Default::default()
            }
        })
        .collect();
    world.step().expect("first step");
    let ego = world.index_of(AgentId(sc.ego)).expect("ego");
    let simulated = world.vehicles()[ego].action.accel;
    let scenario = format!("scenario:={file}");
    let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
    let me = start.iter().find(|v| v.id == sc.ego).expect("ego state");
    let d = p.decide(me, &start, 0.0, None).expect("decision");
    assert_eq!(d.command.acceleration, simulated);
}

#[test]
fn shipped_params_file_states_the_defaults() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/params/planner.yaml");
    let args = parse_ros_args(["--ros-args", "--params-file", file]).expect("args");
    let from_file = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("file");
    let defaults = Params::resolve(
        PLANNER_PARAMS,
        &parse_ros_args(Vec::<String>::new()).expect("none"),
        "/",
        "pgame_planner",
    )
    .expect("defaults");
    assert_eq!(from_file, defaults);
}

#[test]
fn safety_parameters_have_physical_floors_at_start_up_and_live() {
    let refused = [
        ("fallback_deceleration", 0.01, "324 m"),
        ("fallback_deceleration", 1e-300, "324 m"),
        ("fallback_deceleration", 5e-324, "324 m"),
        ("fallback_deceleration", 3.5, "action bounds"),
        ("max_speed", 0.001, "reject real vehicles"),
        ("max_speed", 5e-324, "reject real vehicles"),
        ("max_speed", 49.9, "reject real vehicles"),
    ];
    for (name, value, why) in refused {
        let arg = format!("{name}:={value:e}");
        let args = parse_ros_args(["--ros-args", "-p", &arg]).expect("args");
        let e = Params::resolve(PLANNER_PARAMS, &args, "/", "n").expect_err(&arg);
        let e = e.to_string();
        assert!(e.contains(&format!("`{name}`")) && e.contains(why), "{e}");

        let mut live = Params::resolve(
            PLANNER_PARAMS,
            &parse_ros_args(Vec::<String>::new()).expect("none"),
            "/",
            "n",
        )
        .expect("defaults");
        let before = live.clone();
        let e = live
            .set_checked(PLANNER_PARAMS, name, ParamValue::Double(value), "set")
            .expect_err(&arg)
            .to_string();
        assert!(e.contains(why), "{e}");
        assert_eq!(live, before, "a refused write leaves the values");
    }
    let floors = cfg_with(&["-p", "fallback_deceleration:=2.0", "-p", "max_speed:=50.0"]);
    assert_eq!(
        (floors.fallback_deceleration, floors.max_speed),
        (MIN_FALLBACK_DECELERATION, MIN_PLAUSIBLE_SPEED_BOUND)
    );
    // The floor's promise: from 36 m/s (130 km/h) the fallback stops within 324 m.
    let v: f64 = 36.0;
    assert!(v * v / (2.0 * MIN_FALLBACK_DECELERATION) <= 324.0);
}

#[test]
fn budget_must_fit_in_the_period() {
    let args = parse_ros_args(["--ros-args", "-p", "time_budget:=0.6"]).expect("args");
    let p = Params::resolve(PLANNER_PARAMS, &args, "/", "n").expect("params");
    let e = PlannerConfig::from_params(&p).expect_err("too long");
    assert!(e.to_string().contains("`time_budget`"), "{e}");
}

#[test]
fn a_scenario_sets_intentions_as_its_ego_plays_it() {
    assert!(cfg().intentions, "on without a scenario");
    let scenario = format!("scenario:={INTERSECTION}");
    // The paper's intersection ego plays without intentions: off, as `pgame simulate`.
    assert!(!cfg_with(&["-p", &scenario]).intentions);
    assert!(cfg_with(&["-p", &scenario, "-p", "intentions:=true"]).intentions);
}

#[test]
fn a_scenario_sets_the_envelope_as_its_ego_plays_it() {
    // Without a scenario: on, with the highway limits.
    let c = cfg();
    assert_eq!(c.envelope, Some(EnvelopeParams::highway()));
    // The paper's intersection scenario has no ego envelope: off, as `pgame simulate`
    // plays it; switched on explicitly, the intersection limits apply.
    let scenario = format!("scenario:={INTERSECTION}");
    assert_eq!(cfg_with(&["-p", &scenario]).envelope, None);
    let on = cfg_with(&["-p", &scenario, "-p", "envelope.enabled:=true"]);
    assert_eq!(on.envelope, Some(EnvelopeParams::default()));
}

#[test]
fn without_a_scenario_the_node_plays_the_highway_planner_while_its_envelope_is_on() {
    // An ego 2 m/s below its desired speed on an empty road: the highway planner's
    // strategies accelerate to the desired speed and hold it; the paper's hold one
    // acceleration for the whole horizon, so no predicted trajectory ends on it.
    let ego = car(0, 0.0, 1, 25.0);
    let desired = 27.0;
    let setting = format!("ego_desired_speed:={desired}");
    let ego_speeds = |p: &Planner| {
        let d = p.decide(&ego, &[], 0.0, None).expect("decision");
        d.status.predictions[0].speed.clone()
    };
    let ours = Planner::new(cfg_with(&["-p", &setting])).expect("planner");
    assert_eq!(ours.sim_cfg.tanh_box, TanhBox::footprints());
    let v = ego_speeds(&ours);
    assert!(v.iter().all(|&s| s <= desired + 1e-9), "{v:?}");
    assert!((v.last().unwrap() - desired).abs() < 1e-9, "{v:?}");
    // Its commands do the same: once the ego is at its desired speed the 20 Hz commands
    // stop accelerating, and its path's poses at the steps are the prediction's.
    let d = ours.decide(&ego, &[], 0.0, None).expect("decision");
    assert!(d.plan.acceleration > 0.0, "{}", d.plan.acceleration);
    assert_eq!(d.command.acceleration, d.plan.acceleration);
    let pred = &d.status.predictions[0];
    for (k, (x, y)) in pred.x.iter().zip(&pred.y).enumerate() {
        let q = d.plan.path[(k + 1) * 5];
        assert_eq!((q.x, q.y), (*x, *y), "step {k}");
    }
    let mut there = ego.clone();
    there.speed = desired;
    let c = ours
        .control_command(&d.plan, &there, 0.0, 0.05)
        .expect("command");
    assert_eq!((c.acceleration, c.speed), (0.0, desired));
    there.speed = desired - 0.01;
    let c = ours
        .control_command(&d.plan, &there, 0.0, 0.05)
        .expect("command");
    assert!((c.acceleration - 0.2).abs() < 1e-9, "{}", c.acceleration);
    // Switched off live: the paper's method, as a scenario without `envelope:` plays.
    let off = cfg_with(&["-p", &setting, "-p", "envelope.enabled:=false"]);
    let paper = ours.reconfigure(off).expect("reconfigure");
    assert_eq!(paper.sim_cfg.tanh_box, TanhBox::default());
    let v = ego_speeds(&paper);
    assert!((v.last().unwrap() - desired).abs() > 0.4, "{v:?}");
    // And on again.
    let again = paper
        .reconfigure(cfg_with(&["-p", &setting]))
        .expect("reconfigure");
    assert!(again.sim_cfg.game.saturate_at_desired);
}

#[test]
fn a_scenario_supplies_weights_and_range_unless_set_explicitly() {
    let scenario = format!("scenario:={INTERSECTION}");
    let c = cfg_with(&["-p", &scenario]);
    let file = crate::sim::Scenario::load(INTERSECTION).expect("scenario loads");
    assert_eq!(c.weights.pair, file.weights.pair);
    assert_ne!(c.weights.pair, crate::game::Weights::default().pair);
    assert_eq!(c.interaction_range, 0.0, "no planning_range = no limit");
    let c = cfg_with(&["-p", &scenario, "-p", "weights.pair:=7.0"]);
    assert_eq!(c.weights.pair, 7.0);
    assert_eq!(c.weights.speed, 1.0);
}

#[test]
fn screening_counts_each_kind_of_bad_vehicle() {
    let p = Planner::new(cfg()).expect("planner");
    let mut nan = car(2, 10.0, 1, 20.0);
    nan.x = f64::NAN;
    let mut inf = car(3, 10.0, 1, 20.0);
    inf.speed = f64::INFINITY;
    let fast = car(4, 10.0, 1, 500.0);
    let s = p.screen(&[car(1, 30.0, 0, 20.0), nan, inf, fast], Some(0));
    assert_eq!(s.accepted.len(), 1);
    let kinds: Vec<Rejection> = s.rejected.iter().map(|r| r.0).collect();
    assert_eq!(
        kinds,
        [
            Rejection::NonFinite,
            Rejection::NonFinite,
            Rejection::Implausible
        ]
    );

    let dup = p.screen(
        &[
            car(1, 30.0, 0, 20.0),
            car(1, 60.0, 2, 20.0),
            car(0, 5.0, 1, 1.0),
        ],
        Some(0),
    );
    assert_eq!(dup.accepted.len(), 1);
    assert!(dup.rejected.iter().all(|r| r.0 == Rejection::DuplicateId));

    let many: Vec<_> = (1..=5).map(|i| car(i, 10.0 * i as f64, 0, 20.0)).collect();
    let big = p.screen(&many, Some(0));
    assert!(big.accepted.is_empty());
    assert_eq!(big.rejected.len(), 5);
    assert!(big.rejected.iter().all(|r| r.0 == Rejection::Oversized));

    let mut routed = car(5, 10.0, 1, 20.0);
    routed.route = "south_straight".into();
    let r = p.screen(&[routed], Some(0));
    assert_eq!(r.rejected[0].0, Rejection::Unsupported);
}

/// The kind of `v`'s rejection by `p` (None: accepted).
fn kind_of(p: &Planner, v: &msgs::VehicleState) -> Option<Rejection> {
    p.check(v).err().map(|e| e.0)
}

#[test]
fn body_sizes_must_be_plausible_and_positive_as_the_msg_says() {
    let p = Planner::new(cfg()).expect("planner");
    let sized = |length: f64, width: f64| {
        let mut v = car(1, 10.0, 1, 20.0);
        (v.length, v.width) = (length, width);
        v
    };
    for (l, w) in [
        (0.0, 1.8),
        (-0.0, 1.8),
        (4.5, 0.0),
        (4.5, -0.0),
        (-4.5, 1.8),
        (5e-324, 1.8),
        (4.5, f64::MIN_POSITIVE / 2.0),
        (30.5, 1.8),
        (4.5, 5.01),
        (1e300, 1e300),
    ] {
        assert_eq!(
            kind_of(&p, &sized(l, w)),
            Some(Rejection::BadSize),
            "{l} x {w}"
        );
    }
    for (l, w) in [(4.5, 1.8), (30.0, 5.0), (MIN_BODY_SIZE, MIN_BODY_SIZE)] {
        assert_eq!(kind_of(&p, &sized(l, w)), None, "{l} x {w}");
    }
    // Accepted sizes reach the game unchanged (no silent default).
    assert_eq!(sized(12.0, 2.5).footprint().length, 12.0);
}

#[test]
fn headings_are_normalised_within_one_turn_and_rejected_beyond() {
    use std::f64::consts::PI;
    let p = Planner::new(cfg()).expect("planner");
    let headed = |phi: f64, beta: f64| {
        let mut v = car(1, 10.0, 1, 20.0);
        (v.phi, v.beta) = (phi, beta);
        v
    };
    for (phi, beta) in [(4.0 * PI, 0.0), (-2.0 * PI - 1e-6, 0.0), (0.0, 1.6)] {
        assert_eq!(
            kind_of(&p, &headed(phi, beta)),
            Some(Rejection::BadHeading),
            "{phi} / {beta}"
        );
    }
    for phi in [PI, -PI, 1.5 * PI, 2.0 * PI, -2.0 * PI] {
        assert_eq!(kind_of(&p, &headed(phi, 0.0)), None, "{phi}");
    }
    assert_eq!(normalized_heading(PI), PI);
    assert_eq!(normalized_heading(-PI), PI);
    assert_eq!(normalized_heading(2.0 * PI), 0.0);
    assert!((normalized_heading(1.5 * PI) + 0.5 * PI).abs() < 1e-12);
    assert!((normalized_heading(-0.25) + 0.25).abs() < 1e-15);
    // The game sees the normalised heading.
    assert!((model_state(&headed(1.5 * PI, 0.0)).phi + 0.5 * PI).abs() < 1e-12);
}

#[test]
fn lanes_must_be_the_roads_and_agree_with_y() {
    let p = Planner::new(cfg()).expect("planner");
    // The default road: 3 lanes of 5 m.
    let beyond = car(1, 10.0, 3, 20.0);
    let e = p.check(&beyond).unwrap_err();
    assert_eq!(e.0, Rejection::BadLane);
    assert!(e.1.contains("beyond the road's 3 lanes"), "{}", e.1);
    let mut negative = car(1, 10.0, 1, 20.0);
    negative.lane = -2;
    assert_eq!(kind_of(&p, &negative), Some(Rejection::BadLane));
    let mut wrong = car(1, 10.0, 1, 20.0);
    wrong.lane = 0; // y = 7.5 is lane 1's centre: 5 m from lane 0's
    let e = p.check(&wrong).unwrap_err();
    assert_eq!(e.0, Rejection::BadLane);
    assert!(e.1.contains("disagrees"), "{}", e.1);
    let mut edge = car(1, 10.0, 1, 20.0);
    edge.y = 7.5 + 2.5; // on the boundary: still half a lane
    assert_eq!(kind_of(&p, &edge), None);
    edge.y = 7.5 + 2.6;
    assert_eq!(kind_of(&p, &edge), Some(Rejection::BadLane));
    edge.lane = msgs::VehicleState::LANE_UNKNOWN; // derived from y: fine
    assert_eq!(kind_of(&p, &edge), None);
}

#[test]
fn vehicles_off_the_road_are_rejected_and_an_ego_there_falls_back_with_the_reason() {
    let p = Planner::new(cfg()).expect("planner");
    let at = |y: f64| {
        let mut v = car(1, 10.0, 1, 20.0);
        (v.y, v.lane) = (y, msgs::VehicleState::LANE_UNKNOWN);
        v
    };
    for y in [1000.0, -2.6, 15.0 + 2.6, -1000.0] {
        assert_eq!(kind_of(&p, &at(y)), Some(Rejection::OffRoad), "y {y}");
    }
    for y in [-2.5, 0.0, 15.0, 17.5] {
        assert_eq!(kind_of(&p, &at(y)), None, "y {y}");
    }
    let mut ego = car(0, 0.0, 1, 25.0);
    (ego.y, ego.lane) = (1000.0, msgs::VehicleState::LANE_UNKNOWN);
    match p.decide(&ego, &[car(1, 40.0, 1, 20.0)], 0.0, None) {
        Err(DecideError::BadEgo(why)) => assert!(why.contains("off the"), "{why}"),
        other => panic!("an ego 1 km off the road was planned for: {other:?}"),
    }
}

#[test]
fn long_routes_and_frame_ids_are_rejected() {
    let p = Planner::new(cfg()).expect("planner");
    let mut route = car(1, 10.0, 1, 20.0);
    route.route = "r".repeat(MAX_ROUTE_BYTES + 1);
    assert_eq!(kind_of(&p, &route), Some(Rejection::LongString));
    let mut frame = car(1, 10.0, 1, 20.0);
    frame.header.frame_id = "f".repeat(MAX_FRAME_ID_BYTES + 1);
    let e = p.check(&frame).unwrap_err();
    assert_eq!(e.0, Rejection::LongString);
    assert!(e.1.contains("frame_id of 257 bytes"), "{}", e.1);
    frame.header.frame_id = "f".repeat(MAX_FRAME_ID_BYTES);
    assert_eq!(kind_of(&p, &frame), None);
}

#[test]
fn every_rejection_kind_has_its_own_diagnostics_key() {
    let keys: HashSet<&str> = Rejection::ALL.iter().map(|r| r.key()).collect();
    assert_eq!(keys.len(), Rejection::ALL.len());
    for (i, r) in Rejection::ALL.iter().enumerate() {
        assert_eq!(r.index(), i);
    }
}

#[test]
fn a_decision_is_an_equilibrium_with_bounded_command() {
    let p = Planner::new(cfg()).expect("planner");
    let ego = car(0, 0.0, 1, 25.0);
    let others = [car(1, 25.0, 1, 20.0), car(2, -20.0, 0, 22.0)];
    let d = p.decide(&ego, &others, 0.0, None).expect("decision");
    assert_eq!(d.status.num_agents, 3);
    assert!(
        d.status.ne_gap.abs() < 1e-9,
        "exact solver: gap {}",
        d.status.ne_gap
    );
    assert!(!d.status.fallback && !d.status.budget_exceeded);
    assert_eq!(d.status.optimality_gap, 0.0);
    assert!((-3.0..=3.0).contains(&d.command.acceleration));
    assert!(d.command.steering_angle.abs() <= 20f64.to_radians() + 1e-12);
    assert_eq!(d.status.predictions.len(), 3);
    assert_eq!(d.status.predictions[0].x.len(), 8);
}

#[test]
fn the_plan_is_the_egos_prediction_and_is_tracked_between_decisions() {
    let p = Planner::new(cfg()).expect("planner");
    let ego = car(0, 0.0, 1, 25.0);
    let d = p.decide(&ego, &[], 0.0, None).expect("decision");
    assert_eq!(d.status.lane_change, 0, "alone: keeps its lane");
    assert_eq!((d.status.target_lane, d.status.route.as_str()), (1, ""));
    assert_eq!(d.status.reference_speed, 30.0);
    assert!(!d.status.envelope_bound && d.status.envelope_binding_ids.is_empty());
    let pred = &d.status.predictions[0];
    assert_eq!(pred.id, 0);
    assert_eq!(d.plan.path.len(), 8 * 5 + 1);
    for (k, (x, y)) in pred.x.iter().zip(&pred.y).enumerate() {
        let q = d.plan.path[(k + 1) * 5];
        assert_eq!((q.x, q.y), (*x, *y), "step {k}");
    }
    // Between decisions the ego has drifted 0.3 m left of the path: the command steers
    // back right, at most max_steer_rate * dt from the previous command.
    let mut later = ego.clone();
    later.x += 5.0;
    later.y += 0.3;
    let c = p
        .control_command(&d.plan, &later, 0.0, 0.05)
        .expect("command");
    assert!(c.steering_angle < 0.0, "{}", c.steering_angle);
    assert!(
        c.steering_angle >= -0.5 * 0.05 - 1e-12,
        "{}",
        c.steering_angle
    );
    assert_eq!(c.acceleration, d.command.acceleration);
    let mut bad = later.clone();
    bad.x = f64::NAN;
    assert!(p.control_command(&d.plan, &bad, 0.0, 0.05).is_none());
}

#[test]
fn an_ego_between_two_lanes_does_not_plan_a_third() {
    // The rule alone: with the safety envelope on, staying 20 m behind a car 10 m/s
    // slower is not RSS-safe, so the envelope leaves only the change on to lane 2, and
    // safety takes precedence over the rule (which then removes nothing).
    let p = Planner::new(cfg_with(&["-p", "envelope.enabled:=false"])).expect("planner");
    // 1.8 m past the boundary into lane 1 (0.7 m right of its centre), heading left, a
    // slow car ahead in lane 1, lane 2 free: going on to lane 2 would pay, but the change
    // under way (from lane 0) is finished or aborted first.
    let mut ego = car(0, 0.0, 1, 25.0);
    ego.y = 6.8;
    ego.phi = 0.1;
    let slow = [car(1, 20.0, 1, 15.0)];
    let d = p.decide(&ego, &slow, 0.0, None).expect("decision");
    assert_ne!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
}

#[test]
fn a_change_under_way_is_remembered_past_the_target_centre() {
    let cfg = cfg_with(&["-p", "envelope.enabled:=false"]);
    // A slow car ahead in lane 0, lanes 1 and 2 free: the ego changes to lane 1.
    let p = Planner::new(cfg.clone()).expect("planner");
    let ego = car(0, 0.0, 0, 25.0);
    let d = p
        .decide(&ego, &[car(1, 25.0, 0, 15.0)], 0.0, None)
        .expect("decision");
    assert_eq!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
    assert_eq!(d.status.target_lane, 1);
    // A fast plant has overshot lane 1's centre by 1.6 m, still heading left, and a slow
    // car is now ahead in lane 1: without the memory the game goes on to lane 2 ...
    let mut past = car(0, 40.0, 1, 25.0);
    past.y = 9.1;
    past.phi = 0.05;
    let slow = [car(2, 65.0, 1, 15.0)];
    let fresh = Planner::new(cfg).expect("planner");
    let f = fresh.decide(&past, &slow, 0.5, None).expect("decision");
    assert_eq!(f.status.lane_change, 1, "{}", f.status.manoeuvre);
    // ... with it, the change to lane 1 is finished (or aborted), and survives a
    // reconfiguration.
    let p = p.reconfigure(p.cfg.clone()).expect("reconfigured");
    let h = p.decide(&past, &slow, 0.5, None).expect("decision");
    assert_ne!(h.status.lane_change, 1, "{}", h.status.manoeuvre);
    assert!(
        [0, 1].contains(&h.status.target_lane),
        "{}",
        h.status.target_lane
    );
}

#[test]
fn a_decision_starts_from_the_last_plan_while_the_ego_follows_it() {
    let p = Planner::new(cfg_with(&["-p", "envelope.enabled:=false"])).expect("planner");
    let others = [car(1, 25.0, 0, 15.0)];
    let d = p
        .decide(&car(0, 0.0, 0, 25.0), &others, 0.0, None)
        .expect("decision");
    assert_eq!(d.status.lane_change, 1, "{}", d.status.manoeuvre);
    // Half a second on, 0.3 m to the right of where the plan has it: the game starts
    // from the plan (the lane driver at the control step, within centimetres of the
    // path at 0.5 s), the command steers the measured state onto the new path.
    let q = d.plan.path[5];
    let mut off = car(0, q.x, 0, q.v);
    (off.y, off.phi) = (q.y - 0.3, q.heading);
    let s = p.decide(&off, &others, 0.5, None).expect("decision");
    let start = s.plan.path[0];
    assert!((start.y - q.y).abs() < 0.05, "{start:?} vs {q:?}");
    assert!(s.command.steering_angle > 0.0, "back onto the path");
    // 2 m off: re-planned from the measurement.
    let mut far = off.clone();
    (far.x, far.y) = (q.x + 12.5, q.y - 2.0);
    let r = p.decide(&far, &others, 1.0, None).expect("decision");
    assert_eq!((r.plan.path[0].x, r.plan.path[0].y), (far.x, far.y));
}

#[test]
fn fallback_brakes_and_holds_the_lane() {
    let p = Planner::new(cfg()).expect("planner");
    let ego = car(0, 0.0, 1, 25.0);
    let d = p.fallback(Some(&ego), "ego state stale");
    assert_eq!(d.command.acceleration, -3.0);
    assert!(d.command.steering_angle.abs() < 1e-6);
    assert!(d.status.fallback);
    let mut bad = ego.clone();
    bad.y = f64::NAN;
    let d = p.fallback(Some(&bad), "x");
    assert_eq!(d.command.steering_angle, 0.0);
}

#[test]
fn reconfigure_keeps_the_road_and_refuses_read_only_changes() {
    let p = Planner::new(cfg()).expect("planner");
    let mut c = p.cfg.clone();
    c.solver = "brd".into();
    c.weights.pair = 9.0;
    let q = p.reconfigure(c).expect("live change");
    assert_eq!(q.solver_name(), "brd");
    assert_eq!(q.cfg.weights.pair, 9.0);
    let mut c = p.cfg.clone();
    c.lanes = 4;
    let e = p.reconfigure(c).err().expect("road is fixed");
    assert!(e.to_string().contains("`road`"), "{e}");
}

#[test]
fn intersection_vehicles_are_located_on_their_routes() {
    let scenario = format!("scenario:={INTERSECTION}");
    let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
    assert!(p.is_intersection());
    // The published station is used when it agrees with x, y ...
    let v = on_route(&p, 1, "south_straight", 18.0, 5.0);
    match p.locate(&v) {
        Ok(Kinematics::Route { s, v, .. }) => assert_eq!((s, v), (18.0, 5.0)),
        other => panic!("{other:?}"),
    }
    // ... else x, y are projected onto the route.
    let mut w = v.clone();
    w.station = 0.0;
    w.x += 0.5;
    match p.locate(&w) {
        Ok(Kinematics::Route { s, .. }) => assert!((s - 18.0).abs() < 1e-9, "{s}"),
        other => panic!("{other:?}"),
    }
    let mut far = v.clone();
    far.station = f64::NAN;
    far.x += 5.0;
    assert_eq!(p.locate(&far).err().map(|e| e.0), Some(Rejection::OffRoute));
    let mut unknown = v.clone();
    unknown.route = "south_sideways".into();
    let e = p.locate(&unknown).expect_err("unknown");
    assert_eq!(e.0, Rejection::UnknownRoute);
    assert!(
        e.1.contains("south_sideways") && e.1.contains("north_left"),
        "{}",
        e.1
    );
    let mut none = v.clone();
    none.route.clear();
    assert_eq!(
        p.locate(&none).err().map(|e| e.0),
        Some(Rejection::Unsupported)
    );
}

#[test]
fn intersection_decision_matches_the_simulators_game() {
    let scenario = format!("scenario:={INTERSECTION}");
    let p = Planner::new(cfg_with(&["-p", &scenario])).expect("planner");
    let ego = on_route(&p, 1, "south_straight", 18.0, 5.0);
    let others = [
        on_route(&p, 2, "north_left", 0.0, 5.0),
        on_route(&p, 3, "west_straight", 24.0, 5.0),
    ];
    let d = p.decide(&ego, &others, 0.0, None).expect("decision");
    assert_eq!(d.status.num_agents, 3);
    assert!(!d.status.fallback);
    assert!(d.status.manoeuvre.starts_with("follow_route"));
    assert_eq!(d.command.steering_angle, 0.0, "straight route");
    assert!((-3.0..=3.0).contains(&d.command.acceleration));
    let expect = (5.0 + d.command.acceleration * 0.5).max(0.0);
    assert!((d.command.speed - expect).abs() < 1e-12);
    assert_eq!(
        d.status.optimality_gap,
        f64::INFINITY,
        "continuous: no bound"
    );
    assert_eq!(d.status.solver_status, "local_optimum");
    assert!(!d.status.budget_exceeded);
    // On the left turn's arc the command steers left by the route's curvature.
    let turning = on_route(&p, 2, "north_left", 45.0, 5.0);
    let d = p.decide(&turning, &[], 0.0, None).expect("decision");
    assert!(
        d.command.steering_angle > 0.01,
        "{}",
        d.command.steering_angle
    );
}

#[test]
fn a_tiny_budget_stops_the_continuous_game_with_its_best_point() {
    tiny_budget_on_the_intersection("pfo");
}

#[test]
fn a_tiny_budget_stops_best_response_dynamics_where_they_are() {
    tiny_budget_on_the_intersection("brd");
}

fn tiny_budget_on_the_intersection(solver: &str) {
    let scenario = format!("scenario:={INTERSECTION}");
    let solver = format!("solver:={solver}");
    let p = Planner::new(cfg_with(&[
        "-p",
        &scenario,
        "-p",
        &solver,
        "-p",
        "max_agents:=24",
        "-p",
        "max_vehicles:=64",
    ]))
    .expect("planner");
    let ego = on_route(&p, 0, "south_straight", 30.0, 5.0);
    let routes = [
        "west_straight",
        "east_straight",
        "north_left",
        "north_straight",
    ];
    let others: Vec<_> = (1..24u32)
        .map(|i| {
            let r = routes[i as usize % routes.len()];
            on_route(&p, i, r, 6.0 * f64::from(i / 4), 4.0 + f64::from(i % 3))
        })
        .collect();
    let started = Instant::now();
    let d = p
        .decide(&ego, &others, 0.0, Some(started + Duration::from_millis(1)))
        .expect("decision");
    assert!(
        started.elapsed() < Duration::from_millis(400),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(d.status.num_agents, 24);
    assert!(d.status.budget_exceeded, "{}", d.status.solver_status);
    assert!(d.status.potential.is_finite());
    assert!(d.command.acceleration.is_finite() && (-3.0..=3.0).contains(&d.command.acceleration));
}

#[test]
fn a_tiny_budget_still_gives_a_bounded_flagged_solution() {
    let p = Planner::new(cfg_with(&[
        "-p",
        "max_agents:=40",
        "-p",
        "max_vehicles:=64",
        "-p",
        "interaction_range:=0.0",
    ]))
    .expect("planner");
    let ego = car(0, 0.0, 1, 25.0);
    let others: Vec<_> = (1..40)
        .map(|i| {
            car(
                i,
                -150.0 + 8.0 * i as f64,
                i64::from(i % 3),
                20.0 + f64::from(i % 7),
            )
        })
        .collect();
    let started = Instant::now();
    let d = p
        .decide(&ego, &others, 0.0, Some(started + Duration::from_millis(2)))
        .expect("decision");
    let took = started.elapsed();
    assert!(took < Duration::from_millis(150), "{took:?}");
    assert!(!d.status.fallback);
    assert_eq!(d.status.num_agents, 40);
    assert!(d.status.budget_exceeded, "{}", d.status.solver_status);
    assert_eq!(d.status.solver_status, "budget_exhausted");
    assert!(d.status.optimality_gap >= 0.0);
    // Within the action bounds, or the envelope's minimal-risk braking.
    let (lo, hi) = p.accel_bounds();
    assert_eq!((lo, hi), (-6.0, 3.0));
    assert!(d.command.acceleration.is_finite() && (lo..=hi).contains(&d.command.acceleration));
    assert!(d.command.steering_angle.abs() <= 20f64.to_radians() + 1e-12);
}

/// The node's decision core keeps tracks and beliefs: a slower car ahead that keeps its
/// speed while the game predicts it would speed up toward the assumed desired speed
/// stops being believed a player, is held to its prediction, and its desired speed is
/// estimated from what it does; all of it on `/planner/status`.
#[test]
fn a_car_that_ignores_the_game_is_believed_not_to_play_and_reported() {
    let run = |intentions: &str| {
        let p = Planner::new(cfg_with(&["-p", intentions])).expect("planner");
        let mut last = None;
        for k in 0..12 {
            let t = 0.5 * k as f64;
            let ego = car(1, 25.0 * t, 1, 25.0);
            let slow = car(2, 60.0 + 20.0 * t, 1, 20.0);
            p.observe(std::slice::from_ref(&slow), t);
            last = Some(p.decide(&ego, &[slow], t, None).expect("decision"));
        }
        last.expect("decided").status
    };
    let status = run("intentions:=true");
    let b = status
        .beliefs
        .iter()
        .find(|b| b.id == 2)
        .unwrap_or_else(|| panic!("no belief about car 2: {:?}", status.beliefs));
    assert_ne!(b.most_likely, "player", "{b:?}");
    assert!(b.p_player < 0.5, "{b:?}");
    assert!(b.predicted, "{b:?}");
    assert!(!b.trusted, "{b:?}");
    assert!(b.updates >= 5, "{b:?}");
    assert!((b.desired_speed - 20.0).abs() < 1.0, "{b:?}");
    let sum = b.p_player + b.p_follower + b.p_constant_speed;
    assert!((sum - 1.0).abs() < 1e-9, "{b:?}");
    // Without intentions the paper's planner: no beliefs, every vehicle a player.
    assert!(run("intentions:=false").beliefs.is_empty());
}

/// The other side: a car that does what the game predicted for it at the last decision
/// (the acceleration of its `/planner/status` prediction) earns trust, and the status
/// says so; trust never comes without *player* being likely.
#[test]
fn a_car_that_plays_the_predicted_equilibrium_is_reported_trusted() {
    let p = Planner::new(cfg_with(&["-p", "intentions:=true"])).expect("planner");
    let mut other = car(2, 40.0, 0, 24.0);
    let mut trusted_at = None;
    for k in 0..12 {
        let t = 0.5 * k as f64;
        let ego = car(1, 25.0 * t, 1, 25.0);
        p.observe(std::slice::from_ref(&other), t);
        let status = p
            .decide(&ego, std::slice::from_ref(&other), t, None)
            .expect("decision")
            .status;
        let b = status
            .beliefs
            .iter()
            .find(|b| b.id == 2)
            .expect("a belief about car 2");
        assert!(
            !b.trusted || (b.most_likely == "player" && b.p_player >= 0.8),
            "{b:?}"
        );
        if b.trusted && trusted_at.is_none() {
            trusted_at = Some(k);
        }
        let a = status
            .predictions
            .iter()
            .find(|q| q.id == 2)
            .map(|q| q.acceleration)
            .unwrap_or_else(|| panic!("no prediction for car 2: {:?}", status.predictions));
        other.x += other.speed * 0.5 + 0.5 * a * 0.25;
        other.speed += a * 0.5;
    }
    let k = trusted_at.expect("car 2 trusted at some decision");
    let needed = crate::planner::beliefs::BeliefParams::default().trust_updates as usize;
    assert!(
        k >= needed,
        "trusted after {k} decisions, before {needed} fitting updates"
    );
}

#[test]
fn a_hard_brake_reaches_the_command_only_as_the_minimal_risk_action_with_its_cause() {
    let p = Planner::new(cfg()).expect("planner");
    let ego = car(0, 0.0, 1, 25.0);
    // Cars alongside in both neighbouring lanes and a stopped car 55 m ahead (bumper to
    // bumper): braking at -3 after the response time does not stop in time, and no lane is
    // free to swerve to.
    let boxed_in = [
        car(1, 59.5, 1, 0.0),
        car(2, 0.0, 0, 25.0),
        car(3, 0.0, 2, 25.0),
    ];
    let d = p.decide(&ego, &boxed_in, 0.0, None).expect("decision");
    assert_eq!(d.command.acceleration, -6.0);
    assert_eq!(d.status.manoeuvre, "minimal_risk_brake a=-6.0");
    assert!(d.status.envelope_bound);
    let k = d
        .status
        .envelope_binding_ids
        .iter()
        .position(|&id| id == 1)
        .expect("the stopped car is a cause");
    assert_eq!(d.status.envelope_rules[k], "longitudinal");
    // With the lane ahead free, the same neighbours ask for no hard brake.
    let d = p.decide(&ego, &boxed_in[1..], 0.0, None).expect("decision");
    assert!(d.command.acceleration >= -3.0, "{}", d.command.acceleration);
    assert!(!d.status.manoeuvre.starts_with("minimal_risk"));
}

const MOTORWAY: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/params/maps/motorway_ramps.osm"
);

/// The centre of lanelet `id` of the motorway map at fraction `f` of its length, and the
/// lane's heading there.
fn on_motorway(id: i64, f: f64) -> (f64, f64, f64) {
    let text = std::fs::read_to_string(MOTORWAY).expect("map");
    let graph = crate::map::parse_by_extension("osm", &text).expect("lanelet2");
    let l = graph.get(crate::map::LaneletId(id)).expect("lanelet");
    let (p, h) = l.centre.at(f * l.length());
    (p.x, p.y, h)
}

#[test]
fn with_a_map_the_road_is_the_routes_carriageway_in_map_coordinates() {
    // Lane 2 of the curved motorway (lanelets 3xx), from its second piece to its tenth.
    let (sx, sy, sh) = on_motorway(302, 0.5);
    let (gx, gy, _) = on_motorway(310, 0.5);
    let p = Planner::new(cfg_with(&[
        "-p",
        &format!("map:={MOTORWAY}"),
        "-p",
        &format!("map.start_x:={sx}"),
        "-p",
        &format!("map.start_y:={sy}"),
        "-p",
        &format!("map.goal_x:={gx}"),
        "-p",
        &format!("map.goal_y:={gy}"),
    ]))
    .expect("planner");
    let Environment::Highway(road) = &p.env else {
        panic!("a map route is a multi-lane road")
    };
    assert!(
        (road.lane_width() - 3.75).abs() < 1e-3,
        "{}",
        road.lane_width()
    );
    // The ego in map coordinates, heading along its lane, a slower car 40 m ahead of it.
    let ego = msgs::VehicleState {
        id: 1,
        x: sx,
        y: sy,
        phi: sh,
        speed: 25.0,
        length: 4.5,
        width: 1.8,
        lane: msgs::VehicleState::LANE_UNKNOWN,
        desired_speed: 30.0,
        station: f64::NAN,
        ..Default::default()
    };
    let f = road.to_frenet(sx, sy);
    let lane = road.lane_of(f.d);
    assert!(
        (f.d - road.lane_center(lane)).abs() < 0.2,
        "the map's lane centre is the road's: {f:?}"
    );
    let (ax, ay) = (sx + 40.0 * sh.cos(), sy + 40.0 * sh.sin());
    let leader = msgs::VehicleState {
        id: 2,
        x: ax,
        y: ay,
        phi: sh,
        speed: 15.0,
        ..ego.clone()
    };
    let d = p.decide(&ego, &[leader], 0.0, None).expect("decision");
    assert!(d.command.acceleration.is_finite());
    // The plan follows the map's lanes: every point lies within a lane of the motorway.
    let text = std::fs::read_to_string(MOTORWAY).expect("map");
    let graph = crate::map::parse_by_extension("osm", &text).expect("lanelet2");
    assert!(!d.plan.path.is_empty());
    for q in &d.plan.path {
        let m = graph.locate(
            crate::road::geometry::Point2::new(q.x, q.y),
            Some(q.heading),
            0.3,
        );
        assert!(m.is_some(), "plan point ({}, {}) is on the map", q.x, q.y);
    }
}

#[test]
fn a_map_that_cannot_be_read_or_routed_stops_the_planner_with_the_reason() {
    let missing = Planner::new(cfg_with(&["-p", "map:=/nonexistent/map.osm"]));
    assert!(
        matches!(&missing, Err(ArgsError::BadParameter { name, reason }) if name == "map" && reason.contains("cannot read"))
    );
    let off = Planner::new(cfg_with(&[
        "-p",
        &format!("map:={MOTORWAY}"),
        "-p",
        "map.start_x:=-5000.0",
    ]));
    assert!(
        matches!(&off, Err(ArgsError::BadParameter { reason, .. }) if reason.contains("lies on no lanelet")),
        "{:?}",
        off.err()
    );
    let wrong = Planner::new(cfg_with(&["-p", &format!("map:={}", INTERSECTION)]));
    assert!(
        matches!(&wrong, Err(ArgsError::BadParameter { reason, .. }) if reason.contains("unknown map format")),
        "{:?}",
        wrong.err()
    );
}

#[test]
fn odometry_and_objects_on_a_map_are_map_coordinates() {
    use crate::ros::ecosystem::inputs::{ego_from_odometry, from_predicted_objects};
    use crate::ros::ecosystem::outputs::trajectory_message;
    use crate::ros::ecosystem::wire::{Odometry, PredictedObject, PredictedObjects, Shape, Uuid};
    let (sx, sy, sh) = on_motorway(302, 0.5);
    let (gx, gy, _) = on_motorway(310, 0.5);
    let p = Planner::new(cfg_with(&[
        "-p",
        &format!("map:={MOTORWAY}"),
        "-p",
        &format!("map.start_x:={sx}"),
        "-p",
        &format!("map.start_y:={sy}"),
        "-p",
        &format!("map.goal_x:={gx}"),
        "-p",
        &format!("map.goal_y:={gy}"),
    ]))
    .expect("planner");
    let pose = |x: f64, y: f64| msgs::Pose {
        position: msgs::Point { x, y, z: 0.0 },
        orientation: msgs::Quaternion::from_yaw(sh),
    };
    let mut odom = Odometry {
        header: msgs::Header::new(msgs::Time::default(), "map"),
        ..Default::default()
    };
    odom.pose.pose = pose(sx, sy);
    odom.twist.twist.linear.x = 25.0;
    let ego = ego_from_odometry(&odom, p.cfg.ego_dims).expect("ego");
    p.check(&ego).expect("the ego is on the map's route");
    let mut lead = PredictedObject {
        object_id: Uuid { uuid: [3; 16] },
        shape: Shape {
            shape_type: Shape::BOUNDING_BOX,
            dimensions: msgs::Vector3 {
                x: 4.5,
                y: 1.8,
                z: 1.5,
            },
            ..Default::default()
        },
        ..Default::default()
    };
    lead.kinematics.initial_pose_with_covariance.pose =
        pose(sx + 40.0 * sh.cos(), sy + 40.0 * sh.sin());
    lead.kinematics.initial_twist_with_covariance.twist.linear.x = 15.0;
    let objects = PredictedObjects {
        header: odom.header.clone(),
        objects: vec![lead],
    };
    let c = from_predicted_objects(&objects, p.cfg.max_vehicles);
    let s = p.screen(&c.vehicles, Some(ego.id));
    assert!(
        c.rejected.is_empty() && s.rejected.is_empty(),
        "{:?}",
        s.rejected
    );
    let d = p.decide(&ego, &s.accepted, 0.0, None).expect("decision");
    let tr = trajectory_message(&odom.header, &d.plan, d.command.acceleration);
    assert_eq!(tr.points.len(), d.plan.path.len());
    assert!(!tr.points.is_empty());
    assert_eq!(
        tr.points[0].acceleration_mps2,
        d.command.acceleration as f32
    );
    let text = std::fs::read_to_string(MOTORWAY).expect("map");
    let graph = crate::map::parse_by_extension("osm", &text).expect("lanelet2");
    for q in &tr.points {
        let (x, y) = (q.pose.position.x, q.pose.position.y);
        let m = graph.locate(crate::road::geometry::Point2::new(x, y), None, 0.3);
        assert!(m.is_some(), "trajectory point ({x}, {y}) is on the map");
    }
}

#[test]
fn input_reliability_is_reliable_unless_best_effort_and_nothing_else() {
    use crate::ros::dds::qos::InputReliability;
    assert_eq!(cfg_with(&[]).input_reliability, InputReliability::Reliable);
    let be = cfg_with(&["-p", "input.reliability:=best_effort"]);
    assert_eq!(be.input_reliability, InputReliability::BestEffort);
    for bad in ["sensor_data", "BEST_EFFORT", "keep_last"] {
        let arg = format!("input.reliability:={bad}");
        let args = parse_ros_args(["--ros-args", "-p", &arg]).expect("args");
        let e = Params::resolve(PLANNER_PARAMS, &args, "/", "n")
            .expect_err(&arg)
            .to_string();
        assert!(
            e.contains("`input.reliability`") && e.contains("reliable, best_effort"),
            "{e}"
        );
    }
}
