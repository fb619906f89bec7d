//! The Monderer-Shapley checker on the paper's cost designs (accepted, and the potential it
//! builds is the library's F up to a constant) and on games that are not potential games.

use pgame::game::checker::{check_potential, CostGame};
use pgame::game::*;
use pgame::solve::bench_gen::{HighwayTraffic, IntersectionTraffic};

/// The cost functions of a built game, each agent's cost evaluated from scratch through
/// `Game::agent_cost` (no tables, no potential).
fn costs_of(game: &Game, acts: Vec<Vec<Action>>) -> CostGame<impl Fn(usize, &[usize]) -> f64 + '_> {
    let sizes = acts.iter().map(Vec::len).collect();
    CostGame {
        sizes,
        cost: move |i: usize, p: &[usize]| {
            let prof: Vec<Action> = p.iter().enumerate().map(|(j, &s)| acts[j][s]).collect();
            game.agent_cost(i, &prof)
        },
    }
}

#[test]
fn accepts_the_lane_change_design() {
    let game = HighwayTraffic::new(3)
        .game(2, 0, GameConfig::default())
        .unwrap();
    // Close traffic so that pair terms are active; 9 actions each keeps it quick.
    let acts: Vec<Vec<Action>> = (0..3)
        .map(|_| {
            [-3.0, 0.0, 3.0]
                .iter()
                .flat_map(|&a| {
                    pgame::vehicle::LaneChoice::ALL.map(|lane| Action { accel: a, lane })
                })
                .collect()
        })
        .collect();
    let cg = costs_of(&game, acts.clone());
    let r = check_potential(&cg, 1e-9).unwrap();
    assert!(r.is_potential, "worst violation {}", r.worst_violation);
    assert!(r.cycles_checked > 0);
    // The constructed potential equals the library's F up to a constant.
    let f = |p: &[usize]| {
        let prof: Vec<Action> = p.iter().enumerate().map(|(j, &s)| acts[j][s]).collect();
        game.potential(&prof)
    };
    let c = f(&[0, 0, 0]);
    for p in [[1, 2, 3], [8, 0, 4], [5, 5, 5], [2, 7, 1]] {
        let phi = r.potential_of(&p).unwrap();
        assert!(
            (phi - (f(&p) - c)).abs() < 1e-8,
            "{p:?}: {phi} vs {}",
            f(&p) - c
        );
    }
}

#[test]
fn accepts_the_intersection_design() {
    let mut gen = IntersectionTraffic::new(4);
    gen.continuous = false;
    let game = gen.game(4, 0, GameConfig::default()).unwrap();
    let acts: Vec<Vec<Action>> = (0..4).map(|i| game.sample_actions(i, 0)).collect();
    let r = check_potential(&costs_of(&game, acts), 1e-9).unwrap();
    assert!(r.is_potential, "worst violation {}", r.worst_violation);
}

/// Crossing strategies (hold the acceleration until past the box, then return to the desired
/// speed) keep the intersection game an exact potential game, and change the trajectories.
#[test]
fn accepts_the_intersection_design_with_crossing_strategies() {
    let mut gen = IntersectionTraffic::new(4);
    gen.continuous = false;
    let crossing = GameConfig {
        return_after_box: true,
        ..GameConfig::default()
    };
    let game = gen.game(4, 0, crossing).unwrap();
    let paper = gen.game(4, 0, GameConfig::default()).unwrap();
    let acts: Vec<Vec<Action>> = (0..4).map(|i| game.sample_actions(i, 0)).collect();
    let differs = (0..4).any(|i| {
        acts[i]
            .iter()
            .any(|a| game.rollout(i, a) != paper.rollout(i, a))
    });
    assert!(
        differs,
        "some strategy must reach past the box within the horizon"
    );
    let r = check_potential(&costs_of(&game, acts), 1e-9).unwrap();
    assert!(r.is_potential, "worst violation {}", r.worst_violation);
}

#[test]
fn rejects_non_potential_designs() {
    // A lopsided collision cost: only the rear vehicle pays (what the builder refuses as an
    // asymmetric pair term), written directly as cost functions.
    let game = HighwayTraffic::new(3)
        .game(2, 0, GameConfig::default())
        .unwrap();
    let acts: Vec<Vec<Action>> = (0..3).map(|i| game.sample_actions(i, 0)).collect();
    let trajs: Vec<Vec<Vec<TrajPoint>>> = (0..3)
        .map(|i| acts[i].iter().map(|a| game.rollout(i, a)).collect())
        .collect();
    let rear_pays = CostGame {
        sizes: vec![21, 21, 21],
        cost: |i: usize, p: &[usize]| {
            let me = &trajs[i][p[i]];
            let mut c = game.self_cost(i, me, &acts[i][p[i]]);
            for j in 0..3 {
                if j != i {
                    let other = &trajs[j][p[j]];
                    for (a, b) in me.iter().zip(other) {
                        if a.s < b.s && (b.s - a.s) < 12.0 && (a.d - b.d).abs() < 4.0 {
                            c += 4.0;
                        }
                    }
                }
            }
            c
        },
    };
    let r = check_potential(&rear_pays, 1e-9).unwrap();
    assert!(!r.is_potential);
    assert!(r.potential.is_none());
    let cyc = r.worst_cycle.clone().unwrap();
    assert!(r.worst_violation >= 4.0, "{r:?}");
    assert_eq!(cyc.violation.abs(), r.worst_violation);

    // Different pair weights for the two agents of a pair (also refused by the builder).
    let two = HighwayTraffic::new(2)
        .game(5, 0, GameConfig::default())
        .unwrap();
    let acts2: Vec<Vec<Action>> = (0..2).map(|i| two.sample_actions(i, 0)).collect();
    let tr2: Vec<Vec<Vec<TrajPoint>>> = (0..2)
        .map(|i| acts2[i].iter().map(|a| two.rollout(i, a)).collect())
        .collect();
    let term = TanhBox::default();
    let weights = [4.0, 1.0];
    let lopsided = CostGame {
        sizes: vec![21, 21],
        cost: |i: usize, p: &[usize]| {
            let (a, b) = (&tr2[i][p[i]], &tr2[1 - i][p[1 - i]]);
            let pair: f64 = a.iter().zip(b).map(|(x, y)| term.eval(x, y)).sum();
            two.self_cost(i, a, &acts2[i][p[i]]) + weights[i] * pair
        },
    };
    let r = check_potential(&lopsided, 1e-9).unwrap();
    let any_contact = (0..21).any(|a| {
        (0..21).any(|b| {
            tr2[0][a]
                .iter()
                .zip(&tr2[1][b])
                .any(|(x, y)| term.eval(x, y) > 1.0)
        })
    });
    assert!(any_contact, "the scenario must let the two vehicles meet");
    assert!(!r.is_potential, "worst violation {}", r.worst_violation);
}

/// The highway design (pair term sized by both footprints, with the check between samples,
/// trucks among the cars, strategies that saturate at the desired speed) is still an exact
/// potential game, and the checker's potential is the library's F up to a constant.
#[test]
fn accepts_footprint_pair_terms_between_cars_and_trucks() {
    let mut gen = HighwayTraffic::new(3);
    gen.truck_share = 0.5;
    gen.tanh_box = TanhBox::footprints();
    let config = GameConfig {
        saturate_at_desired: true,
        ..GameConfig::default()
    };
    // Pick a situation with a truck and with pair terms that actually bind.
    let (game, acts) = (0..50)
        .find_map(|sample| {
            let game = gen.game(3, sample, config).ok()?;
            let has_truck = game.agents().iter().any(|a| a.dims.length > 10.0);
            let acts: Vec<Vec<Action>> = (0..3).map(|i| game.sample_actions(i, 0)).collect();
            let t = pgame::solve::tables::FiniteTables::build(&game, acts.clone());
            (has_truck && t.pairs.len() >= 2).then_some((game, acts))
        })
        .expect("a close situation with a truck");
    let cg = costs_of(&game, acts.clone());
    let r = check_potential(&cg, 1e-9).unwrap();
    assert!(r.is_potential, "worst violation {}", r.worst_violation);
    let f = |p: &[usize]| {
        let prof: Vec<Action> = p.iter().enumerate().map(|(j, &s)| acts[j][s]).collect();
        game.potential(&prof)
    };
    let c = f(&[0, 0, 0]);
    for p in [[1, 2, 3], [20, 0, 4], [5, 15, 5], [2, 7, 11]] {
        let phi = r.potential_of(&p).unwrap();
        assert!((phi - (f(&p) - c)).abs() < 1e-8, "{p:?}");
    }
}

/// A game built by the planner with a non-strategic vehicle (one fixed prediction) and the
/// ego's set restricted by the envelope is an exact potential game over what remains.
#[test]
fn accepts_games_with_non_strategic_vehicles_and_the_envelope() {
    use pgame::planner::{build_restricted_game, Observed};
    use pgame::vehicle::VehicleState;
    let road = std::sync::Arc::new(pgame::road::Highway::straight(3, 5.0, 3000.0).unwrap());
    let env = Environment::Highway(road);
    let obs = |id: u32, x: f64, lane: usize, v: f64, dims: BoxDims| Observed {
        id: AgentId(id),
        kinematics: Kinematics::Highway(VehicleState {
            x,
            y: 2.5 + 5.0 * lane as f64,
            v,
            phi: 0.0,
            beta: 0.0,
        }),
        desired_speed: 27.0,
        weights: Weights::default(),
        dims,
        believed_player: false,
        accel: None,
    };
    let truck = BoxDims {
        length: 12.0,
        width: 2.5,
    };
    let vehicles = vec![
        obs(1, 100.0, 1, 27.0, BoxDims::default()),
        obs(2, 135.0, 1, 22.0, truck),
        obs(3, 95.0, 2, 29.0, BoxDims::default()),
        obs(4, 120.0, 0, 25.0, BoxDims::default()),
    ];
    let mut cfg = pgame::sim::PlannerConfig::highway_safe();
    cfg.non_strategic = vec![AgentId(2)];
    let (game, restriction) = build_restricted_game(&env, AgentId(1), &vehicles, &cfg).unwrap();
    let r = restriction.unwrap();
    assert!(r.bound, "the truck ahead restricts the ego");
    let acts: Vec<Vec<Action>> = (0..game.n()).map(|i| game.sample_actions(i, 0)).collect();
    assert_eq!(acts[game.index_of(AgentId(2)).unwrap()].len(), 1);
    let report = check_potential(&costs_of(&game, acts), 1e-9).unwrap();
    assert!(
        report.is_potential,
        "worst violation {}",
        report.worst_violation
    );
    assert!(report.cycles_checked > 0);
}
