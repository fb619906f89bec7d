//! The intersection scenario of the paper (section V-B): the ego goes straight at desired
//! 5 m/s through a 5-vehicle continuous game with the inverse-distance pair cost.

use pgame::game::AgentId;
use pgame::sim::scenario::{BehaviourSpec, RunOptions};
use pgame::sim::{run_episode, Episode, Scenario, SolverKind};

fn scenario(surrounding: BehaviourSpec) -> Scenario {
    scenario_file("intersection.yaml", surrounding)
}

fn scenario_file(file: &str, surrounding: BehaviourSpec) -> Scenario {
    let path = format!("{}/params/scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
    let mut sc = Scenario::load(path).expect("scenario loads");
    for v in sc.vehicles.iter_mut().filter(|v| v.id != sc.ego) {
        v.behaviour = surrounding.clone();
    }
    sc
}

fn run(sc: &Scenario, solver: SolverKind) -> Episode {
    let mut world = sc
        .build_world(RunOptions {
            solver: Some(solver),
            seed: None,
        })
        .expect("world builds");
    run_episode(&mut world, sc.duration).expect("episode runs")
}

/// The ego slows clearly below its desired speed, and later recovers close to it.
fn assert_yields_then_recovers(ep: &Episode, desired: f64) {
    let track = ep.track(AgentId(1));
    let (t_min, v_min) = track
        .iter()
        .map(|(t, r)| (*t, r.v))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(v_min < 0.8 * desired, "ego never yields: min speed {v_min}");
    let v_end = track.last().unwrap().1.v;
    assert!(
        v_end > 0.9 * desired,
        "ego does not recover: final speed {v_end} (min {v_min} at {t_min} s)"
    );
    assert!(t_min < track.last().unwrap().0 - 3.0);
}

#[test]
fn ne_traffic_no_collision_ego_yields_then_recovers() {
    let sc = scenario(BehaviourSpec::Ne);
    let ep = run(&sc, SolverKind::Pfo);
    let s = ep.summary();
    assert_eq!(s.collision_count, 0, "{:?}", s.collisions);
    assert_yields_then_recovers(&ep, 5.0);
    assert!(s.max_ne_gap.is_some_and(|g| g < 1e-4), "{:?}", s.max_ne_gap);
}

#[test]
fn ne_traffic_with_best_response_no_collision_and_traces() {
    let sc = scenario(BehaviourSpec::Ne);
    let ep = run(&sc, SolverKind::Brd);
    let s = ep.summary();
    assert_eq!(s.collision_count, 0, "{:?}", s.collisions);
    assert_yields_then_recovers(&ep, 5.0);
    assert!(ep.ego_plans().iter().all(|(_, p)| !p.trace.is_empty()));
}

/// Among drivers that ignore the game, the paper's ego (which assumes the others play the
/// equilibrium and may yield to it) is not safe in every situation (docs/safety-envelope.md); the
/// cautious ego of `intersection_cautious.yaml` is the one for such traffic.
#[test]
fn constant_speed_traffic_no_collision_with_cautious_ego() {
    let sc = scenario_file("intersection_cautious.yaml", BehaviourSpec::ConstantSpeed);
    assert!(sc
        .vehicles
        .iter()
        .any(|v| v.id == sc.ego && v.assumed_others_speed_weight.is_some()));
    let ep = run(&sc, SolverKind::Pfo);
    let s = ep.summary();
    assert_eq!(s.collision_count, 0, "{:?}", s.collisions);
    // The others really kept their speed.
    for id in 2..=5 {
        let track = ep.track(AgentId(id));
        assert!(track
            .iter()
            .all(|(_, r)| (r.v - track[0].1.v).abs() < 1e-12));
    }
    assert_yields_then_recovers(&ep, 5.0);
}

#[test]
fn idm_traffic_runs_without_ego_collision() {
    let sc = scenario(BehaviourSpec::Idm);
    let ep = run(&sc, SolverKind::Pfo);
    assert_eq!(ep.summary().ego_collisions, 0);
}
