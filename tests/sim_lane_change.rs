//! Closed-loop lane-change scenarios 1-4 of the paper (section V-A): the ego (vehicle 1) plays
//! the finite game with exact potential minimisation; surrounding vehicles keep constant speed
//! and lane. Each test checks the behaviour the paper reports.
//!
//! Speed band: the strategy holds one acceleration from {-3..3} m/s^2 for the whole 4 s
//! horizon, so from 1 m/s below the desired speed accelerating (overshooting for 4 s) costs
//! more than staying: the ego settles up to 1 m/s below its desired 27 m/s. The band asserted
//! once free is therefore [desired - 1.5, desired + 1.0] m/s.

use pgame::game::AgentId;
use pgame::sim::scenario::RunOptions;
use pgame::sim::{run_episode, Episode, LaneChange, Scenario};

fn run(name: &str) -> (Scenario, Episode) {
    let path = format!(
        "{}/params/scenarios/{name}.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sc = Scenario::load(&path).expect("scenario file loads");
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let ep = run_episode(&mut world, sc.duration).expect("episode runs");
    (sc, ep)
}

fn lanes(changes: &[LaneChange]) -> Vec<(i64, i64)> {
    changes.iter().map(|c| (c.from_lane, c.to_lane)).collect()
}

/// Station of vehicle `id` at time `t`.
fn station(ep: &Episode, id: u32, t: f64) -> f64 {
    ep.track(AgentId(id))
        .iter()
        .find(|(tt, _)| (*tt - t).abs() < 1e-6)
        .map(|(_, r)| r.s)
        .expect("time is on the log grid")
}

fn check_common(sc: &Scenario, ep: &Episode) {
    let s = ep.summary();
    assert_eq!(s.collision_count, 0, "collisions: {:?}", s.collisions);
    assert_eq!(s.off_road_steps, 0);
    let last_change = s.ego_lane_changes.last().map_or(0.0, |c| c.time);
    let free_speed = ep.ego_mean_speed_from(last_change + 2.0);
    let vd = sc.vehicles[0].desired_speed;
    assert!(
        free_speed >= vd - 1.5 && free_speed <= vd + 1.0,
        "mean speed once free {free_speed} m/s, desired {vd} m/s"
    );
    // Every ego decision is an exact equilibrium of its game.
    assert!(s.ego_decisions >= 39);
    assert!(
        s.max_ne_gap.is_some_and(|g| g <= 1e-9),
        "{:?}",
        s.max_ne_gap
    );
}

#[test]
fn scenario_1_changes_to_lane_2_once_vehicle_3_has_passed() {
    let (sc, ep) = run("lane_change_1");
    check_common(&sc, &ep);
    let s = ep.summary();
    assert_eq!(lanes(&s.ego_lane_changes), vec![(1, 2)]);
    assert_eq!(s.ego_final_lane, Some(2));
    let t = s.ego_lane_changes[0].time;
    assert!(
        station(&ep, 3, t) > station(&ep, 1, t),
        "the faster vehicle 3 passes before the ego moves into its lane"
    );
}

#[test]
fn scenario_2_makes_two_consecutive_lane_changes() {
    let (sc, ep) = run("lane_change_2");
    check_common(&sc, &ep);
    let s = ep.summary();
    assert_eq!(lanes(&s.ego_lane_changes), vec![(1, 2), (2, 3)]);
    assert_eq!(s.ego_final_lane, Some(3));
    let t = s.ego_lane_changes[1].time;
    assert!(
        station(&ep, 5, t) > station(&ep, 1, t),
        "vehicle 5 passed first"
    );
}

#[test]
fn scenario_3_follows_vehicle_3_overtakes_vehicle_2_and_returns_to_lane_1() {
    let (sc, ep) = run("lane_change_3");
    check_common(&sc, &ep);
    let s = ep.summary();
    assert_eq!(lanes(&s.ego_lane_changes), vec![(1, 2), (2, 1)]);
    assert_eq!(s.ego_final_lane, Some(1));
    let (t_in, t_back) = (s.ego_lane_changes[0].time, s.ego_lane_changes[1].time);
    // In lane 2 the ego stays behind vehicle 3 ...
    for (t, r) in ep.track(AgentId(1)) {
        if t > t_in && t < t_back {
            assert!(station(&ep, 3, t) > r.s, "behind vehicle 3 at {t} s");
        }
    }
    // ... and goes back only once it is ahead of vehicle 2.
    assert!(station(&ep, 1, t_back) > station(&ep, 2, t_back) + 4.5);
}

#[test]
fn scenario_4_is_scenario_1_on_a_curved_road() {
    scenario_4_checks("lane_change_4");
}

/// Scenario 4 on the lane-graph version of its road (`params/maps/paper_curved.osm`, fitted as
/// a corridor of lines and arcs within 1 cm): the same behaviour (docs/maps.md says by how much
/// the run differs from the drawn road's).
#[test]
fn scenario_4_on_its_map_behaves_as_on_the_drawn_road() {
    scenario_4_checks("lane_change_4_map");
}

fn scenario_4_checks(name: &str) {
    let (sc, ep) = run(name);
    check_common(&sc, &ep);
    let s = ep.summary();
    assert_eq!(lanes(&s.ego_lane_changes), vec![(1, 2)]);
    assert_eq!(s.ego_final_lane, Some(2));
    // The road really curves under the ego: its heading turns by more than 30 degrees.
    let track = ep.track(AgentId(1));
    let turn = track.last().map(|(_, r)| r.heading).unwrap() - track[0].1.heading;
    assert!(
        turn.to_degrees() > 30.0,
        "heading change {} deg",
        turn.to_degrees()
    );
    // And it ends centred in lane 2 (centre 7.5 m from the right edge).
    let d = track.last().map(|(_, r)| r.d).unwrap();
    assert!((d - 7.5).abs() < 0.2, "d = {d}");
}

/// Scenarios 1-4 driven by pgame's highway planner (`PlannerConfig::highway_safe`:
/// speed-tracking strategies, footprint pair term with the check between samples, the ego's RSS
/// envelope).
fn run_ours(name: &str) -> (Scenario, Episode) {
    let path = format!(
        "{}/params/scenarios/{name}.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut sc = Scenario::load(&path).expect("scenario file loads");
    let ours = pgame::sim::PlannerConfig::highway_safe();
    sc.game = ours.game;
    sc.tanh_box = ours.tanh_box;
    sc.vehicles[0].envelope = ours.envelope;
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let ep = run_episode(&mut world, sc.duration).expect("episode runs");
    (sc, ep)
}

/// With strategies that accelerate only up to the desired speed, the ego ends within 0.5 m/s
/// of its desired speed once free (the paper's strategies settle up to 1 m/s below), with the
/// same lane changes as the paper's planner and no collision.
#[test]
fn our_planner_keeps_the_lane_changes_and_reaches_the_desired_speed() {
    let expected: [(&str, Vec<(i64, i64)>); 4] = [
        ("lane_change_1", vec![(1, 2)]),
        ("lane_change_2", vec![(1, 2), (2, 3)]),
        ("lane_change_3", vec![(1, 2), (2, 1)]),
        ("lane_change_4", vec![(1, 2)]),
    ];
    for (name, changes) in expected {
        let (sc, ep) = run_ours(name);
        let s = ep.summary();
        assert_eq!(
            s.collision_count, 0,
            "{name}: collisions {:?}",
            s.collisions
        );
        assert_eq!(s.off_road_steps, 0, "{name}");
        assert_eq!(lanes(&s.ego_lane_changes), changes, "{name}");
        let vd = sc.vehicles[0].desired_speed;
        let track = ep.track(AgentId(1));
        let v_end = track.last().map(|(_, r)| r.v).unwrap();
        assert!(
            (v_end - vd).abs() <= 0.5,
            "{name}: final speed {v_end} m/s, desired {vd} m/s"
        );
        let last_change = s.ego_lane_changes.last().map_or(0.0, |c| c.time);
        let free_speed = ep.ego_mean_speed_from(last_change + 4.0);
        assert!(
            (free_speed - vd).abs() <= 0.5,
            "{name}: mean speed once free {free_speed} m/s, desired {vd} m/s"
        );
    }
}
