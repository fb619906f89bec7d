//! Beliefs learnt in closed loop: an ego that tracks the others recognises the vehicles that
//! ignore its game as constant-speed drivers, keeps believing that the ones playing the game
//! are players, and still plays an exact potential game.

use pgame::game::checker::{check_potential, CostGame};
use pgame::game::Action;
use pgame::game::AgentId;
use pgame::planner::beliefs::{BeliefParams, DriverKind};
use pgame::sim::scenario::{BehaviourSpec, RunOptions};
use pgame::sim::{build_game, Scenario};

fn intersection(constant: &[u32]) -> Scenario {
    let path = format!(
        "{}/params/scenarios/intersection.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut sc = Scenario::load(path).expect("scenario loads");
    for v in sc.vehicles.iter_mut() {
        if v.id == sc.ego {
            v.intentions = true;
        } else if constant.contains(&v.id) {
            v.behaviour = BehaviourSpec::ConstantSpeed;
        }
    }
    sc
}

#[test]
fn crossers_that_keep_their_speed_are_believed_constant_speed() {
    let sc = intersection(&[3, 4]);
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    // Eight decisions (4 s): enough evidence, before the crossers have left the scene.
    world.run(80).expect("runs");
    let intentions = world
        .behaviour(AgentId(1))
        .and_then(|b| b.intentions())
        .expect("the ego keeps intentions");
    for id in [3, 4] {
        let b = intentions.belief(AgentId(id)).expect("tracked");
        assert_eq!(
            b.most_likely(),
            DriverKind::ConstantSpeed,
            "vehicle {id}: {b:?}"
        );
        assert!(b.updates >= 6, "vehicle {id}: {b:?}");
        // Vehicles that ignore the game earn no trust from the envelope.
        assert!(!b.trusted(&BeliefParams::default()), "vehicle {id}: {b:?}");
    }
    for id in [2, 5] {
        let b = intentions.belief(AgentId(id)).expect("tracked");
        assert_eq!(b.most_likely(), DriverKind::Player, "vehicle {id}: {b:?}");
    }
}

/// ... and that the vehicles playing the game earn the envelope's trust by playing it: each
/// is trusted at some decision of the episode (`beliefs.csv`'s `trusted` column).
#[test]
fn vehicles_that_play_the_game_stay_players() {
    let sc = intersection(&[]);
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let episode = pgame::sim::log::run_episode(&mut world, 4.0).expect("runs");
    let intentions = world
        .behaviour(AgentId(1))
        .and_then(|b| b.intentions())
        .expect("the ego keeps intentions");
    for id in 2..=5 {
        let b = intentions.belief(AgentId(id)).expect("tracked");
        assert_eq!(b.most_likely(), DriverKind::Player, "vehicle {id}: {b:?}");
    }
    let csv = episode.beliefs_csv();
    for id in ["2", "3", "4", "5"] {
        let trusted = csv.lines().skip(1).any(|l| {
            let r: Vec<&str> = l.split(',').collect();
            r[2] == id && r[10] == "1"
        });
        assert!(trusted, "vehicle {id} never trusted: {csv}");
    }
}

#[test]
fn a_game_with_predicted_vehicles_is_still_an_exact_potential_game() {
    let sc = intersection(&[3, 4]);
    let world = sc.build_world(RunOptions::default()).expect("world builds");
    let mut cfg = world.config().planner.clone();
    cfg.predicted = vec![
        (AgentId(3), Action::keep(0.0)),
        (AgentId(4), Action::keep(1.0)),
    ];
    let game = build_game(world.env(), AgentId(1), &world.observed(), &cfg).expect("builds");
    // Each agent's strategies: a grid of its interval (a single point for the predicted ones).
    let acts: Vec<Vec<Action>> = (0..game.n())
        .map(|i| {
            let mut a = game.sample_actions(i, 5);
            a.dedup();
            a
        })
        .collect();
    for (id, n) in [(3, 1), (4, 1), (1, 5), (2, 5)] {
        let i = game.index_of(AgentId(id)).unwrap();
        assert_eq!(acts[i].len(), n, "vehicle {id}");
    }
    let sizes = acts.iter().map(Vec::len).collect();
    let cg = CostGame {
        sizes,
        cost: |i: usize, p: &[usize]| {
            let prof: Vec<Action> = p.iter().enumerate().map(|(j, &s)| acts[j][s]).collect();
            game.agent_cost(i, &prof)
        },
    };
    let r = check_potential(&cg, 1e-9).expect("checks");
    assert!(r.is_potential, "worst violation {}", r.worst_violation);
    assert!(r.cycles_checked > 0);
}

/// The rows of a log CSV, split at commas, after checking its header line.
fn csv_rows<'a>(csv: &'a str, header: &str) -> Vec<Vec<&'a str>> {
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(header), "{csv}");
    lines.map(|l| l.split(',').collect()).collect()
}

/// The simulator logs the beliefs (`beliefs.csv`, what `pgame simulate` writes): every
/// decision of the ego has a row per other vehicle, and the constant-speed crossers end up
/// believed constant speed and held to their predictions by the game.
#[test]
fn the_episode_logs_each_decisions_beliefs() {
    let sc = intersection(&[3, 4]);
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let episode = pgame::sim::log::run_episode(&mut world, 4.0).expect("runs");
    assert!(episode.has_beliefs());
    let csv = episode.beliefs_csv();
    let rows = csv_rows(
        &csv,
        "time,decider,id,p_player,p_follower,p_constant_speed,most_likely,desired_speed,updates,predicted,trusted",
    );
    assert!(rows.iter().all(|r| r.len() == 11 && r[1] == "1"), "{csv}");
    let last_time = rows.last().expect("rows")[0];
    for id in ["3", "4"] {
        let last = rows
            .iter()
            .rfind(|r| r[0] == last_time && r[2] == id)
            .unwrap_or_else(|| panic!("no row for vehicle {id} at {last_time}: {csv}"));
        assert_eq!(last[6], "constant_speed", "{last:?}");
        assert_eq!(last[9], "1", "{last:?}");
        let p: f64 = last[5].parse().expect("probability");
        assert!(p > 0.5, "{last:?}");
    }
    for id in ["2", "5"] {
        let last = rows
            .iter()
            .rfind(|r| r[0] == last_time && r[2] == id)
            .unwrap_or_else(|| panic!("no row for vehicle {id}: {csv}"));
        assert_eq!(last[6], "player", "{last:?}");
        assert_eq!(last[9], "0", "{last:?}");
    }
}

/// The simulator logs every envelope restriction (`envelope.csv`, what `pgame simulate`
/// writes): a row per decision of the envelope ego, and with the ego started 10 m before the
/// box, the constant-speed crossers, which earn no trust, bind its choice by the crossing
/// rule at some decision.
#[test]
fn the_episode_logs_each_decisions_envelope() {
    let mut sc = intersection(&[3, 4]);
    let ego = sc.ego;
    for v in sc.vehicles.iter_mut().filter(|v| v.id == ego) {
        v.envelope = Some(pgame::planner::envelope::EnvelopeParams::default());
        v.s = 30.0;
    }
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    let episode = pgame::sim::log::run_episode(&mut world, 4.0).expect("runs");
    assert!(episode.has_envelope());
    let csv = episode.envelope_csv();
    let rows = csv_rows(
        &csv,
        "time,decider,bound,minimal_risk,accel_min,accel_max,actions,binding",
    );
    assert_eq!(rows.len(), 8, "one row per decision of the ego: {csv}");
    assert!(rows.iter().all(|r| r.len() == 8 && r[1] == "1"), "{csv}");
    for r in &rows {
        let (lo, hi): (f64, f64) = (r[4].parse().unwrap(), r[5].parse().unwrap());
        assert!((-3.0..=3.0).contains(&lo) && lo <= hi && hi <= 3.0, "{r:?}");
        // A bound row names who bound it; an unbound one names nobody.
        assert_eq!(r[2] == "1", !r[7].is_empty(), "{r:?}");
    }
    assert!(
        rows.iter().any(|r| r[7]
            .split(';')
            .any(|b| b == "3:crossing" || b == "4:crossing")),
        "{csv}"
    );
}
