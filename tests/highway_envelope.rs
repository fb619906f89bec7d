//! The highway safety envelope (`pgame::planner::envelope::highway`): situations it must refuse,
//! a closed loop behind a braking leader, and a property test against an independent RSS
//! check written here from the textbook formula.

use pgame::game::*;
use pgame::planner::envelope::{self, EnvelopeParams, Rule};
use pgame::planner::{plan, Observed};
use pgame::road::Highway;
use pgame::sim::PlannerConfig;
use pgame::solve::ExactPfo;
use pgame::vehicle::{LaneChoice, LaneDriver, VehicleState};
use proptest::prelude::*;
use std::sync::Arc;

const TRUCK: BoxDims = BoxDims {
    length: 12.0,
    width: 2.5,
};

fn road(lanes: usize) -> Arc<Highway> {
    Arc::new(Highway::straight(lanes, 5.0, 5000.0).unwrap())
}

fn car(id: u32, s: f64, lane: usize, v: f64) -> Observed {
    Observed {
        id: AgentId(id),
        kinematics: Kinematics::Highway(VehicleState {
            x: s,
            y: 2.5 + 5.0 * lane as f64,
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

fn finite(r: &envelope::Restriction) -> &[Action] {
    match &r.actions {
        ActionSpace::Finite(a) => a,
        ActionSpace::Interval { .. } => panic!("finite set expected"),
    }
}

#[test]
fn envelope_refuses_a_cut_in_into_an_unsafe_gap() {
    let road = road(3);
    // Ego in lane 0 at 25 m/s; in lane 1 a follower 12 m behind (7.5 m between bumpers)
    // closing at 28 m/s. Nothing ahead in either lane.
    let ego = car(1, 100.0, 0, 25.0);
    let r = restrict(&road, &ego, &[car(2, 88.0, 1, 28.0)]);
    let acts = finite(&r);
    assert!(r.bound && !r.minimal_risk);
    assert!(
        acts.iter().all(|a| a.lane != LaneChoice::Left),
        "a cut-in 7.5 m ahead of a faster follower is refused: {acts:?}"
    );
    assert!(acts
        .iter()
        .any(|a| a.lane == LaneChoice::Keep && a.accel == 3.0));
    assert!(r
        .binding
        .iter()
        .any(|b| b.by == AgentId(2) && b.rule == Rule::LaneChange));
    // The same follower 110 m behind leaves a safe gap: the lane change is offered. (At 90 m
    // it does not: the ego enters lane 1 about 1 s later, when a follower that accelerated
    // at 2 m/s^2 until then is at 30 m/s and RSS asks for 83 m plus the margin; about 81 m
    // would be left.)
    let r = restrict(&road, &ego, &[car(2, -10.0, 1, 28.0)]);
    assert!(finite(&r)
        .iter()
        .any(|a| a.lane == LaneChoice::Left && a.accel == 0.0));

    // In closed form the planner then does not cut in, although its game would like to
    // leave the slow leader ahead (20 m/s, 40 m ahead) for the free lane 1.
    let env = Environment::Highway(road.clone());
    let mut me = car(1, 100.0, 0, 25.0);
    me.desired_speed = 30.0;
    let vehicles = vec![me, car(2, 88.0, 1, 28.0), car(3, 140.0, 0, 20.0)];
    let cfg = PlannerConfig::highway_safe();
    let p = plan(&env, AgentId(1), &vehicles, &cfg, &ExactPfo::default()).unwrap();
    assert_ne!(p.action.lane, LaneChoice::Left, "{:?}", p.action);
    assert!(p.envelope.is_some_and(|e| e.bound));
}

/// RSS judges a cut-in at the moment the ego's footprint enters the new lane: the gap then
/// must be the safe distance `d_min` for the new follower, whose response time starts there
/// (the study's blame, `pgame::study::highway`). So a lane change the envelope keeps, driven
/// as held (the lane driver, constant acceleration >= 0) past a follower that never reacts,
/// must enter with at least `d_min` (textbook formula, written out here) at that moment.
#[test]
fn a_kept_cut_in_leaves_the_new_follower_its_rss_distance_when_the_ego_enters() {
    let road = road(3);
    let p = EnvelopeParams::highway();
    let cfg = GameConfig::default();
    let d_min = |v_rear: f64, v_front: f64| {
        let (rho, a) = (p.response_time, p.others_max_accel);
        (v_rear * rho
            + 0.5 * a * rho * rho
            + (v_rear + a * rho).powi(2) / (2.0 * p.others_min_brake)
            - v_front * v_front / (2.0 * p.others_max_brake))
            .max(0.0)
    };
    let mut kept = 0;
    for v_f in [22.0, 26.0, 30.0, 34.0] {
        for behind in (10..=140).step_by(5) {
            let ego = car(1, 200.0, 0, 25.0);
            let follower = car(2, 200.0 - behind as f64, 1, v_f);
            let r = restrict(&road, &ego, std::slice::from_ref(&follower));
            for a in finite(&r)
                .iter()
                .filter(|a| a.lane == LaneChoice::Left && a.accel >= 0.0)
            {
                kept += 1;
                let Kinematics::Highway(mut st) = ego.kinematics else {
                    unreachable!()
                };
                let mut driver = LaneDriver::start(&road, st.y, a.lane);
                let (mut s_f, dt) = (200.0 - behind as f64, 0.05);
                let entered = (0..200).find_map(|_| {
                    st = highway_step(&road, &cfg, &mut driver, st, a.accel, None, dt, 1);
                    s_f += v_f * dt;
                    let edge = st.y + 0.5 * ego.dims.width;
                    (road.lane_of(edge - 1e-6) >= 1).then_some((st.x, st.v, s_f))
                });
                let (s_e, v_e, s_f) = entered.expect("the lane change enters lane 1");
                let gap = s_e - s_f - 0.5 * (ego.dims.length + follower.dims.length);
                assert!(
                    gap >= d_min(v_f, v_e) - 0.5,
                    "follower {behind} m behind at {v_f} m/s, {a:?}: entered with {gap:.1} m, \
                     RSS needs {:.1} m",
                    d_min(v_f, v_e)
                );
            }
        }
    }
    assert!(
        kept > 20,
        "the grid must contain safe lane changes ({kept})"
    );
}

/// Closed loop on a one-lane road: the leader, 40 m ahead at the ego's 27 m/s, brakes at
/// 5 m/s^2 to a standstill after 1 s. The ego, planning every 0.5 s with pgame's planner (the
/// leader predicted at constant speed, as a non-player), must never touch it.
#[test]
fn envelope_refuses_catching_up_on_a_braking_leader() {
    let road = road(1);
    let env = Environment::Highway(road.clone());
    let mut cfg = PlannerConfig::highway_safe();
    cfg.non_strategic = vec![AgentId(2)];
    let bike = cfg.game.bicycle;
    let mut ego = VehicleState {
        x: 0.0,
        y: 2.5,
        v: 27.0,
        phi: 0.0,
        beta: 0.0,
    };
    let mut lead = VehicleState { x: 44.5, ..ego };
    let mut min_gap = f64::INFINITY;
    let mut refused_acceleration = false;
    for k in 0..40 {
        let t0 = k as f64 * 0.5;
        let mut me = car(1, 0.0, 0, 0.0);
        me.kinematics = Kinematics::Highway(ego);
        me.desired_speed = 30.0;
        let mut other = car(2, 0.0, 0, 0.0);
        other.kinematics = Kinematics::Highway(lead);
        let p = plan(&env, AgentId(1), &[me, other], &cfg, &ExactPfo::default()).unwrap();
        let r = p.envelope.as_ref().unwrap();
        if r.bound
            && !finite(r).iter().any(|a| a.accel > 0.0)
            && r.binding
                .iter()
                .any(|b| b.by == AgentId(2) && b.rule == Rule::Longitudinal)
        {
            refused_acceleration = true;
        }
        let mut driver = p.driver(&env, &ego).unwrap();
        for j in 0..50 {
            let t = t0 + j as f64 * 0.01;
            let (a, steer) = p.command(&env, &cfg, &mut driver, &ego);
            ego = bike.step(&ego, a, steer, 0.01);
            let a_lead = if t >= 1.0 { -5.0 } else { 0.0 };
            lead = bike.step(&lead, a_lead, 0.0, 0.01);
            min_gap = min_gap.min(lead.x - ego.x - 4.5);
        }
    }
    assert!(
        min_gap > 0.0,
        "the ego touched its leader (gap {min_gap} m)"
    );
    assert!(refused_acceleration, "the envelope never bound the ego");
    assert!(ego.v < 0.5, "both stop: ego at {} m/s", ego.v);
}

/// Distance covered until standstill at `accel` for `t1`, then `-brake` (written out here
/// independently of the library).
fn stopping_travel(v: f64, accel: f64, t1: f64, brake: f64) -> f64 {
    let v1 = v + accel * t1;
    if v1 <= 0.0 {
        v * v / (-2.0 * accel)
    } else {
        v * t1 + 0.5 * accel * t1 * t1 + v1 * v1 / (2.0 * brake)
    }
}

/// The RSS check of one action against the vehicles in the lane it ends in: the nearest
/// leader must be at the RSS distance for the ego holding the action for `rho` then braking,
/// and, for a lane change, the new follower (accelerating for `rho`, then braking at its
/// minimum) must be at its RSS distance behind the ego. A vehicle alongside counts as leader
/// or follower by its centre (its gap is then negative, and only the difference in stopping
/// distances can make it safe). Returns a description of the violation.
fn independent_rss_violation(ego: &Observed, others: &[Observed], a: &Action) -> Option<String> {
    let p = EnvelopeParams::highway();
    let st = |o: &Observed| match o.kinematics {
        Kinematics::Highway(s) => s,
        _ => unreachable!(),
    };
    let e = st(ego);
    let lane = (e.y / 5.0).floor() as i64 + a.lane.delta();
    if !(0..3).contains(&lane) {
        return None;
    }
    // 0.3 m for sampling; a lane change also advances less in station than the distance it
    // drives (its course turns by up to about 0.2 rad, cos = 0.98), which the envelope counts
    // and this straight-line formula does not.
    let tol = if a.lane == LaneChoice::Keep {
        0.3
    } else {
        0.3 + 0.02 * stopping_travel(e.v, a.accel, p.response_time, p.ego_brake)
    };
    let ego_travel = stopping_travel(e.v, a.accel, p.response_time, p.ego_brake);
    let in_lane = others
        .iter()
        .filter(|o| (st(o).y / 5.0).floor() as i64 == lane);
    let mut leader: Option<(f64, &Observed)> = None;
    let mut follower: Option<(f64, &Observed)> = None;
    for o in in_lane {
        let s = st(o);
        let half = 0.5 * (o.dims.length + ego.dims.length);
        if s.x > e.x {
            let gap = s.x - e.x - half;
            if leader.is_none_or(|(g, _)| gap < g) {
                leader = Some((gap, o));
            }
        } else if a.lane != LaneChoice::Keep {
            let gap = e.x - s.x - half;
            if follower.is_none_or(|(g, _)| gap < g) {
                follower = Some((gap, o));
            }
        }
    }
    if let Some((gap, o)) = leader {
        let v = st(o).v;
        let lead_travel = v * v / (2.0 * p.others_max_brake);
        if gap + lead_travel - ego_travel < p.margin - tol {
            return Some(format!(
                "{a:?}: leader {} at {gap:.2} m, needs {:.2}",
                o.id.0,
                ego_travel - lead_travel + p.margin
            ));
        }
    }
    if let Some((gap, o)) = follower {
        let f_travel = stopping_travel(
            st(o).v,
            p.others_max_accel,
            p.response_time,
            p.others_min_brake,
        );
        if gap + ego_travel - f_travel < p.margin - tol {
            return Some(format!(
                "{a:?}: follower {} at {gap:.2} m, needs {:.2}",
                o.id.0,
                f_travel - ego_travel + p.margin
            ));
        }
    }
    None
}

fn scene() -> impl Strategy<Value = (Observed, Vec<Observed>)> {
    let other = (
        -90.0..90.0f64,
        0usize..3,
        20.0..30.0f64,
        prop::bool::weighted(0.3),
    );
    (
        0usize..3,
        20.0..30.0f64,
        prop::collection::vec(other, 0..10),
    )
        .prop_map(|(lane, v, others)| {
            let ego = car(1, 0.0, lane, v);
            let mut placed: Vec<Observed> = Vec::new();
            for (k, (s, l, v, truck)) in others.into_iter().enumerate() {
                let mut o = car(k as u32 + 2, s, l, v);
                if truck {
                    o.dims = TRUCK;
                }
                // Drop vehicles that would start overlapping another (no scene begins in a
                // collision).
                let clear = |b: &Observed| {
                    let (Kinematics::Highway(x), Kinematics::Highway(y)) =
                        (&o.kinematics, &b.kinematics)
                    else {
                        unreachable!()
                    };
                    (x.y - y.y).abs() > 1.0
                        || (x.x - y.x).abs() > 0.5 * (o.dims.length + b.dims.length) + 0.5
                };
                if clear(&ego) && placed.iter().all(clear) {
                    placed.push(o);
                }
            }
            (ego, placed)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Over random highway scenes (cars and trucks, 20-30 m/s), the restriction is never empty,
    /// every action it keeps stays on the road and passes the independent RSS check.
    #[test]
    fn every_kept_action_passes_an_independent_rss_check((ego, others) in scene()) {
        let road = road(3);
        let r = restrict(&road, &ego, &others);
        let acts = finite(&r);
        prop_assert!(!acts.is_empty());
        if r.minimal_risk {
            prop_assert_eq!(acts.len(), 1);
            prop_assert_eq!(acts[0].lane, LaneChoice::Keep);
            prop_assert!(r.bound);
        } else {
            // The drivable area ends at the outer lanes: no kept action leaves it.
            let Kinematics::Highway(e) = ego.kinematics else { unreachable!() };
            let lane = (e.y / 5.0).floor() as i64;
            for a in acts {
                prop_assert!((0..3).contains(&(lane + a.lane.delta())), "{:?} from lane {}", a, lane);
            }
            for a in acts {
                if let Some(why) = independent_rss_violation(&ego, &others, a) {
                    return Err(TestCaseError::fail(why));
                }
            }
        }
    }
}

/// A dense random 3-lane scene: the ego (pgame's planner, desired 30 m/s) among IDM followers
/// (which never make room for it), slow constant-speed trucks and cars. Returns the
/// collisions the ego is to blame for.
fn dense_scene_collisions(seed: u64, ours: bool) -> Vec<(f64, u32, u32)> {
    use pgame::sim::scenario::RunOptions;
    use pgame::sim::{run_episode, Scenario};
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut lines = vec![
        "  - {id: 1, lane: 2, s: 0.0, speed: 27.0, desired_speed: 30.0, behaviour: ne}".to_string(),
    ];
    let mut placed: Vec<(usize, f64, f64)> = vec![(2, 0.0, 4.5)];
    let mut id = 2;
    while id <= 14 {
        let lane = rng.gen_range(1..=3usize);
        let s: f64 = rng.gen_range(-120.0..250.0);
        let truck = rng.gen_bool(0.25);
        let len = if truck { 12.0 } else { 4.5 };
        if placed
            .iter()
            .any(|&(l, s2, len2)| l == lane && (s - s2).abs() < 0.5 * (len + len2) + 15.0)
        {
            continue;
        }
        placed.push((lane, s, len));
        let (v, size) = if truck {
            (
                rng.gen_range(18.0..23.0),
                ", size: {length: 12.0, width: 2.5}",
            )
        } else {
            (rng.gen_range(22.0..32.0), "")
        };
        let behaviour = if truck || rng.gen_bool(0.2) {
            "constant_speed"
        } else {
            "idm"
        };
        lines.push(format!(
            "  - {{id: {id}, lane: {lane}, s: {s:.1}, speed: {v:.1}, desired_speed: {v:.1}{size}, behaviour: {behaviour}}}"
        ));
        id += 1;
    }
    let yaml = format!(
        "name: dense\nduration: 30.0\nego: 1\nplanning_range: 150.0\nnon_strategic: [{}]\nroad:\n  highway:\n    lanes: 3\n    lane_width: 5.0\n    segments:\n      - {{length: 6000.0, curvature: 0.0}}\nvehicles:\n{}\n",
        (2..=14).map(|i| i.to_string()).collect::<Vec<_>>().join(", "),
        lines.join("\n")
    );
    let mut sc = Scenario::parse(&yaml).expect("scenario parses");
    if ours {
        let cfg = PlannerConfig::highway_safe();
        sc.game = cfg.game;
        sc.tanh_box = cfg.tanh_box;
        sc.vehicles[0].envelope = cfg.envelope;
    }
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let ep = run_episode(&mut world, sc.duration).expect("episode runs");
    // RSS blame: the ego is at fault if it hit a vehicle ahead of it, or if it was hit from
    // behind within 3 s of a lane change (it cut in); a follower that runs into an ego that
    // kept its lane is at fault itself (the constant-speed drivers never brake).
    let summary = ep.summary();
    let station = |id: u32, t: f64| {
        ep.track(AgentId(id))
            .iter()
            .min_by(|x, y| (x.0 - t).abs().total_cmp(&(y.0 - t).abs()))
            .map(|(_, r)| r.s)
            .unwrap()
    };
    summary
        .collisions
        .iter()
        .filter(|c| c.a == 1 || c.b == 1)
        .filter(|c| {
            let other = if c.a == 1 { c.b } else { c.a };
            let hit_ahead = station(other, c.time) > station(1, c.time);
            let cut_in = summary
                .ego_lane_changes
                .iter()
                .any(|l| l.time <= c.time && c.time - l.time < 3.0);
            hit_ahead || cut_in
        })
        .map(|c| (c.time, c.a, c.b))
        .collect()
}

/// Among traffic that does not play the game, pgame's planner is never to blame for a collision
/// in these seeded dense scenes (the paper's planner, run on the same scenes, is reported but
/// not asserted).
#[test]
fn our_planner_never_collides_among_idm_traffic_and_slow_trucks() {
    let mut paper = 0;
    for seed in 0..12 {
        let ours = dense_scene_collisions(seed, true);
        assert!(
            ours.is_empty(),
            "seed {seed}: ego-at-fault collisions {ours:?}"
        );
        paper += usize::from(!dense_scene_collisions(seed, false).is_empty());
    }
    eprintln!("paper's planner was to blame in {paper} of the scenes");
}

/// A road of 3 lanes of 5 m whose rightmost lane (an acceleration lane) ends at 300 m.
fn road_with_ramp() -> Arc<Highway> {
    Arc::new(
        Highway::straight(3, 5.0, 5000.0)
            .unwrap()
            .with_lane_extents(&[pgame::road::LaneExtent {
                lane: 0,
                from: 50.0,
                to: 300.0,
            }])
            .unwrap(),
    )
}

/// Distance the ego covers holding `a` for the response time, then braking at `b`.
fn stop_distance(v: f64, a: f64, rho: f64, b: f64) -> f64 {
    let v1 = (v + a * rho).max(0.0);
    v * rho + 0.5 * a * rho * rho + v1 * v1 / (2.0 * b)
}

#[test]
fn the_end_of_a_lane_is_a_wall_the_ego_stops_short_of() {
    let road = road_with_ramp();
    let p = EnvelopeParams::highway();
    let ego_state = VehicleState {
        x: 200.0,
        y: 2.5,
        v: 25.0,
        phi: 0.0,
        beta: 0.0,
    };
    let room = envelope::highway::lane_end_room(
        &road,
        &GameConfig::default(),
        ego_state,
        BoxDims::default(),
        &p,
    );
    assert!(room > envelope::highway::LANE_END_ROOM, "{room}");
    // In the acceleration lane at 25 m/s (wanting 40), front at 202.5 m, 97.5 m short of the
    // lane's end: keeping the lane is safe only for accelerations whose fallback stops
    // `room + margin` short of the end; changing left may use the room.
    let fast = |mut o: Observed| {
        o.desired_speed = 40.0;
        o
    };
    let ego = fast(car(1, 200.0, 0, 25.0));
    let r = restrict(&road, &ego, &[]);
    let acts = finite(&r);
    assert!(r.bound && !r.minimal_risk, "{r:?}");
    let ActionSpace::Finite(all) = ActionSpace::lane_change() else {
        unreachable!()
    };
    let mut checked = 0;
    for a in all {
        let slack = 300.0
            - room
            - p.margin
            - (202.5 + stop_distance(25.0, a.accel, p.response_time, p.ego_brake));
        if a.lane == LaneChoice::Keep && slack.abs() > 0.2 {
            assert_eq!(acts.contains(&a), slack > 0.0, "{a:?}: slack {slack}");
            checked += 1;
        }
        if a.lane == LaneChoice::Right {
            assert!(!acts.contains(&a), "no lane right of the rightmost: {a:?}");
        }
    }
    assert_eq!(checked, 7);
    assert!(acts.iter().any(|a| a.lane == LaneChoice::Keep));
    assert!(acts
        .iter()
        .any(|a| a.lane == LaneChoice::Left && a.accel > 0.0));
    assert!(!r.binding.is_empty());
    assert!(r
        .binding
        .iter()
        .all(|b| b.by == AgentId(1) && b.rule == Rule::LaneEnd));
    // Too close to stop in the lane or to leave it: the minimal-risk braking.
    let late = fast(car(1, 270.0, 0, 25.0));
    let r = restrict(&road, &late, &[]);
    assert!(r.minimal_risk, "{r:?}");
    assert_eq!(finite(&r), &[Action::keep(-p.ego_brake)]);
    // In lane 1 the ramp's end binds nothing but a change into it.
    let beside = fast(car(1, 270.0, 1, 25.0));
    let r = restrict(&road, &beside, &[]);
    let acts = finite(&r);
    assert!(acts
        .iter()
        .any(|a| a.lane == LaneChoice::Keep && a.accel == 3.0));
    assert!(acts.iter().all(|a| a.lane != LaneChoice::Right));
    // Before the acceleration lane begins, it cannot be entered.
    let before = fast(car(1, 20.0, 1, 25.0));
    let r = restrict(&road, &before, &[]);
    assert!(finite(&r).iter().all(|a| a.lane != LaneChoice::Right));
    // Where the map has no lane under the ego (before the acceleration lane begins), keeping
    // the lane stays open: a restriction never empties without a cause.
    let nowhere = fast(car(1, 20.0, 0, 25.0));
    let r = restrict(&road, &nowhere, &[]);
    assert!(!r.minimal_risk, "{r:?}");
    assert!(finite(&r).iter().any(|a| a.lane == LaneChoice::Keep));
    // On the same road without lane ends a change right from lane 1 is open.
    let r = restrict(&self::road(3), &beside, &[]);
    assert!(finite(&r).iter().any(|a| a.lane == LaneChoice::Right));
}
