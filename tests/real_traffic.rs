//! Traffic as recorded roads have it: narrow lanes, followers that do not react, many cars
//! beside the ego. The ego must not brake without cause (a follower that does not react
//! rear-ends it), must keep its leader in its game however many cars are nearer, and must
//! not count a car centred in the next lane as a contact. The ego is the command-driven
//! bicycle (`pgame simulate --ego-plant command`): 20 Hz pure-pursuit commands through an
//! actuator, decided by the same `planner::ego::EgoPlanner` as the planner node.

use pgame::game::{Action, ActionSpace, AgentId, BoxDims, Environment, GameConfig, Kinematics};
use pgame::game::{TanhBox, Weights};
use pgame::planner::control::{ActuatorParams, PurePursuitParams};
use pgame::planner::envelope::{self, EnvelopeParams, Rule};
use pgame::planner::{build_game, Observed, PlannerConfig};
use pgame::road::Highway;
use pgame::sim::world::CommandPlant;
use pgame::sim::{run_episode, Episode, Scenario, Summary, HARD_BRAKE};
use pgame::vehicle::VehicleState;
use std::sync::Arc;

/// The highway planner's settings in a scenario file (as `PlannerConfig::highway_safe`): the
/// RSS envelope with the highway parameters on the ego, footprint pair terms checked between
/// samples, accelerations that stop at the desired speed.
const HIGHWAY_SAFE: &str = "game: {saturate_at_desired: true}\n\
tanh_box: {footprints: true, swept: true}\n";
const ENVELOPE: &str =
    "{ego_brake: 6.0, others_max_accel: 2.0, others_max_brake: 6.0, others_min_brake: 4.0}";

fn scenario(lanes: usize, lane_width: f64, extra: &str, vehicles: &str) -> Scenario {
    let text = format!(
        "name: real_traffic\nduration: 20.0\nego: 1\nplanning_range: 100.0\n{HIGHWAY_SAFE}{extra}\
         road:\n  highway:\n    lanes: {lanes}\n    lane_width: {lane_width}\n    segments:\n      \
         - {{length: 3000.0, curvature: 0.0}}\nvehicles:\n{vehicles}"
    );
    Scenario::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// The episode with the ego driven by its commands (the default actuator, 50 ms latency).
fn run_commanded(sc: &Scenario) -> Episode {
    let mut world = sc.build_world(Default::default()).expect("world");
    let bicycle = world.config().planner.game.bicycle;
    world.set_ego_plant(CommandPlant::tracking(
        bicycle,
        ActuatorParams {
            latency: 0.05,
            ..ActuatorParams::default()
        },
        PurePursuitParams::default(),
        1,
    ));
    run_episode(&mut world, sc.duration).expect("episode")
}

/// The ego's lowest speed after `from` s and the lanes it drove in.
fn ego_figures(ep: &Episode, from: f64) -> (f64, Vec<i64>) {
    let track = ep.track(AgentId(1));
    let min = track
        .iter()
        .filter(|(t, _)| *t >= from)
        .map(|(_, r)| r.v)
        .fold(f64::INFINITY, f64::min);
    let mut lanes: Vec<i64> = track.iter().map(|(_, r)| r.lane).collect();
    lanes.dedup();
    (min, lanes)
}

fn assert_drives_on(s: &Summary, ep: &Episode, lane: i64, min_speed: f64) {
    assert_eq!(s.collision_count, 0, "{:?}", s.collisions);
    assert_eq!(s.ego_off_road_steps, 0);
    assert_eq!(
        s.ego_hard_brakes, 0,
        "no hard brake where nothing requires one: {:?}",
        s.ego_hard_brake_causes
    );
    let (lowest, lanes) = ego_figures(ep, 0.0);
    assert_eq!(lanes, vec![lane], "the ego keeps its lane");
    assert!(
        lowest >= min_speed,
        "the ego keeps its speed: lowest {lowest}"
    );
}

#[test]
fn a_follower_that_does_not_react_and_a_car_changing_lanes_beside_the_ego() {
    // 3.5 m lanes. The ego (lane 2) at its desired 25 m/s; 10 m behind it (bumper to bumper)
    // a follower that holds 25 m/s whatever happens; beside the ego in lane 3 a car that
    // changes to lane 4 (away from the ego) from t = 1 s (it crosses the line at 2.2 s).
    let sc = scenario(
        4,
        3.5,
        "",
        &format!(
            "  - {{id: 1, lane: 2, s: 100.0, speed: 25.0, desired_speed: 25.0, behaviour: ne, envelope: {ENVELOPE}}}\n\
             \x20 - {{id: 2, lane: 2, s: 85.5, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}}\n\
             \x20 - {{id: 3, lane: 3, s: 102.0, speed: 25.0, desired_speed: 25.0, behaviour: {{scripted: [{{at: 0.0, accel: 0.0}}, {{at: 1.0, accel: 0.0, lane: left}}, {{at: 2.5, accel: 0.0}}]}}}}\n"
        ),
    );
    let ep = run_commanded(&sc);
    let s = ep.summary();
    assert_drives_on(&s, &ep, 1, 24.0);
    // The car beside did change lanes, and stayed on the road.
    let mut lanes: Vec<i64> = ep.track(AgentId(3)).iter().map(|(_, r)| r.lane).collect();
    lanes.dedup();
    assert_eq!(lanes, vec![2, 3]);
    assert_eq!(s.off_road_steps, 0);
}

#[test]
fn a_slower_car_in_the_next_lane_on_narrow_lanes_is_passed_without_braking() {
    // 3.5 m lanes: the ego at 25 m/s passes a car at 20 m/s centred in the next lane, a
    // follower that does not react 10 m behind it.
    let sc = scenario(
        3,
        3.5,
        "",
        &format!(
            "  - {{id: 1, lane: 2, s: 100.0, speed: 25.0, desired_speed: 25.0, behaviour: ne, envelope: {ENVELOPE}}}\n\
             \x20 - {{id: 2, lane: 2, s: 85.5, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}}\n\
             \x20 - {{id: 3, lane: 1, s: 125.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}}\n"
        ),
    );
    let ep = run_commanded(&sc);
    let s = ep.summary();
    assert_drives_on(&s, &ep, 1, 24.0);
}

#[test]
fn the_leader_beyond_the_nearest_five_is_still_a_player() {
    // Five 3.5 m lanes, games of at most 5 agents. The ego (lane 3) closes in on a slower
    // leader 13 m ahead; six cars beside it in lanes 2 and 4 are nearer by straight-line
    // distance. The leader must be in every one of the ego's games.
    let mut vehicles = format!(
        "  - {{id: 1, lane: 3, s: 100.0, speed: 24.0, desired_speed: 25.0, behaviour: ne, envelope: {ENVELOPE}}}\n\
         \x20 - {{id: 2, lane: 3, s: 117.5, speed: 23.0, desired_speed: 23.0, behaviour: constant_speed}}\n"
    );
    let mut id = 3;
    for lane in [2, 4] {
        for s in [92.0, 100.0, 108.0] {
            vehicles.push_str(&format!(
                "  - {{id: {id}, lane: {lane}, s: {s}, speed: 24.0, desired_speed: 24.0, behaviour: constant_speed}}\n"
            ));
            id += 1;
        }
    }
    let sc = scenario(5, 3.5, "max_players: 5\n", &vehicles);
    // The premise: by straight-line distance the leader is not among the nearest four others.
    let ego_pos = (100.0, 3.5 * 2.5);
    let mut by_distance: Vec<(f64, u32)> = sc
        .vehicles
        .iter()
        .skip(1)
        .map(|v| {
            let y = 3.5 * (v.lane.unwrap_or(1) as f64 - 0.5);
            ((v.s - ego_pos.0).hypot(y - ego_pos.1), v.id)
        })
        .collect();
    by_distance.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert!(by_distance.iter().take(4).all(|&(_, id)| id != 2));

    let ep = run_commanded(&sc);
    let plans = ep.ego_plans();
    assert!(plans.len() >= 30);
    for (t, p) in &plans {
        assert_eq!(p.players.len(), 5, "at {t}");
        assert!(
            p.players.contains(&AgentId(2)),
            "the leader plays at {t}: {:?}",
            p.players
        );
    }
    let s = ep.summary();
    assert_eq!(s.collision_count, 0, "{:?}", s.collisions);
    assert_eq!(s.ego_hard_brakes, 0, "{:?}", s.ego_hard_brake_causes);
}

fn car(id: u32, s: f64, d: f64, v: f64) -> Observed {
    Observed {
        id: AgentId(id),
        kinematics: Kinematics::Highway(VehicleState {
            x: s,
            y: d,
            v,
            phi: 0.0,
            beta: 0.0,
        }),
        desired_speed: v.max(1.0),
        weights: Weights::default(),
        dims: BoxDims::default(),
        believed_player: false,
        accel: None,
    }
}

fn restrict(road: &Arc<Highway>, me: &Observed, others: &[Observed]) -> envelope::Restriction {
    let others: Vec<&Observed> = others.iter().collect();
    envelope::restrict(
        &Environment::Highway(road.clone()),
        me,
        &others,
        &ActionSpace::lane_change(),
        &GameConfig::default(),
        &EnvelopeParams::highway(),
    )
}

#[test]
fn the_hard_brake_is_never_one_more_choice() {
    let road = Arc::new(Highway::straight(3, 3.5, 5000.0).expect("road"));
    let offered = |r: &envelope::Restriction| match &r.actions {
        ActionSpace::Finite(a) => a.clone(),
        ActionSpace::Interval { .. } => panic!("finite set expected"),
    };
    // Alone on the road, and beside a car centred in the next lane: the game's own set,
    // nothing added, nothing harder than its -3 m/s^2.
    let ego = car(1, 100.0, 5.25, 25.0);
    for others in [vec![], vec![car(2, 100.0, 8.75, 25.0)]] {
        let r = restrict(&road, &ego, &others);
        let ActionSpace::Finite(game) = ActionSpace::lane_change() else {
            unreachable!()
        };
        let kept = offered(&r);
        assert!(kept.iter().all(|a| a.accel >= -HARD_BRAKE), "{kept:?}");
        assert!(kept.iter().all(|a| game.contains(a)));
        assert!(!r.minimal_risk);
    }
    // A stopped car 55 m ahead (bumper to bumper) on a one-lane road: braking at -3 after
    // the response time would not stop in time, -6 would, and there is no lane to swerve
    // to. Every action of the set is unsafe: the restriction is the minimal-risk brake
    // alone, with its cause.
    let single = Arc::new(Highway::straight(1, 3.5, 5000.0).expect("road"));
    let ego = car(1, 100.0, 1.75, 25.0);
    let r = restrict(&single, &ego, &[car(2, 159.5, 1.75, 0.0)]);
    assert!(r.minimal_risk && r.bound, "{r:?}");
    assert_eq!(offered(&r), vec![Action::keep(-6.0)]);
    assert_eq!(r.binding[0].by, AgentId(2));
    assert_eq!(r.binding[0].rule, Rule::Longitudinal);
}

#[test]
fn a_car_centred_in_the_next_lane_is_no_contact_on_narrow_lanes() {
    for lane_width in [3.5, 3.75] {
        let road = Arc::new(Highway::straight(3, lane_width, 5000.0).expect("road"));
        let env = Environment::Highway(road);
        let (d0, d1) = (1.5 * lane_width, 2.5 * lane_width);
        let vehicles = [car(1, 100.0, d0, 25.0), car(2, 100.0, d1, 25.0)];
        let pair = |cfg: &PlannerConfig| {
            let g = build_game(&env, AgentId(1), &vehicles, cfg).expect("game");
            let keep = Action::keep(0.0);
            let (i, j) = (
                g.index_of(AgentId(1)).unwrap(),
                g.index_of(AgentId(2)).unwrap(),
            );
            let (ti, tj) = (g.rollout(i, &keep), g.rollout(j, &keep));
            g.pair_cost(i, j, &ti, &tj)
        };
        assert_eq!(pair(&PlannerConfig::highway_safe()), 0.0, "{lane_width} m");
        // The same car half a metre over the line towards the ego is a contact.
        let mut closer = vehicles.clone();
        if let Kinematics::Highway(s) = &mut closer[1].kinematics {
            s.y = d0 + lane_width - 0.6;
        }
        let g =
            build_game(&env, AgentId(1), &closer, &PlannerConfig::highway_safe()).expect("game");
        let keep = Action::keep(0.0);
        let (ti, tj) = (g.rollout(0, &keep), g.rollout(1, &keep));
        assert!(g.pair_cost(0, 1, &ti, &tj) > 0.0, "{lane_width} m");
        // The paper's fixed 4.5 m box stays as it is.
        assert!(pair(&PlannerConfig::paper()) > 0.0);
    }
    // On the paper's 5 m lanes the footprint box is unchanged: 4 m between two cars.
    let t = TanhBox {
        lane_width: Some(5.0),
        ..TanhBox::footprints()
    };
    assert_eq!(t.extent(&BoxDims::default(), &BoxDims::default()).1, 4.0);
    let truck = BoxDims {
        length: 12.0,
        width: 2.5,
    };
    assert_eq!(t.extent(&truck, &truck).1, 4.5);
}
