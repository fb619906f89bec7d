//! The game data layer: tables agree with the game's own potential and agent costs, and
//! bad cost designs are refused with errors that name the agents and the term.

use pgame::game::*;
use pgame::road::Highway;
use pgame::solve::brute::BruteForce;
use pgame::solve::tables::FiniteTables;
use pgame::solve::Solver;
use pgame::vehicle::VehicleState;
use pgame::GameError;
use std::sync::Arc;

fn car(id: u32, x: f64, lane: usize, v: f64, vd: f64) -> AgentSpec {
    AgentSpec {
        id: AgentId(id),
        kinematics: Kinematics::Highway(VehicleState {
            x,
            y: 2.5 + 5.0 * lane as f64,
            v,
            phi: 0.0,
            beta: 0.0,
        }),
        desired_speed: vd,
        weights: Weights::default(),
        actions: ActionSpace::lane_change(),
        pair_term: PairTerm::TanhBox(TanhBox::default()),
        dims: BoxDims::default(),
    }
}

fn highway() -> Environment {
    Environment::Highway(Arc::new(Highway::straight(3, 5.0, 5000.0).unwrap()))
}

#[test]
fn tables_match_game_potential_and_costs() {
    let agents = vec![
        car(1, 0.0, 0, 25.0, 27.0),
        car(2, 20.0, 0, 20.0, 22.0),
        car(3, -10.0, 1, 28.0, 30.0),
    ];
    let g = Game::new(highway(), agents, GameConfig::default()).unwrap();
    let t = FiniteTables::for_finite(&g).unwrap();
    for idx in [[0, 0, 0], [10, 3, 20], [4, 17, 9]] {
        let prof = t.profile(&idx);
        assert!((t.potential(&idx) - g.potential(&prof)).abs() < 1e-9);
        for i in 0..3 {
            assert!((t.agent_cost_with(i, idx[i], &idx) - g.agent_cost(i, &prof)).abs() < 1e-9);
        }
    }
    let sol = BruteForce::default().solve(&g).unwrap();
    assert!(
        sol.max_ne_gap() == 0.0,
        "a potential minimiser is a Nash equilibrium"
    );
}

/// With the footprint box checked between samples, the pruned tables still equal the game's
/// own potential and costs at every profile, including profiles in which a fast vehicle
/// passes through a slow truck between two samples (which only the swept check sees).
#[test]
fn tables_match_the_game_with_footprints_and_sweeps() {
    let truck = BoxDims {
        length: 12.0,
        width: 2.5,
    };
    let with = |mut a: AgentSpec| {
        a.pair_term = PairTerm::TanhBox(TanhBox::footprints());
        a
    };
    let mut slow = with(car(2, 33.5, 0, 5.0, 8.0));
    slow.dims = truck;
    let agents = vec![
        with(car(1, 0.0, 0, 50.0, 50.0)),
        slow,
        with(car(3, -10.0, 1, 28.0, 30.0)),
    ];
    let config = GameConfig {
        saturate_at_desired: true,
        ..GameConfig::default()
    };
    let g = Game::new(highway(), agents.clone(), config).unwrap();
    let t = FiniteTables::for_finite(&g).unwrap();
    let n: Vec<usize> = t.sizes();
    let mut worst: f64 = 0.0;
    for a in 0..n[0] {
        for b in 0..n[1] {
            for c in [0, 10, 20] {
                let idx = [a, b, c];
                let prof = t.profile(&idx);
                worst = worst.max((t.potential(&idx) - g.potential(&prof)).abs());
                for i in 0..3 {
                    worst = worst
                        .max((t.agent_cost_with(i, idx[i], &idx) - g.agent_cost(i, &prof)).abs());
                }
            }
        }
    }
    assert!(worst < 1e-9, "{worst}");
    // The ego at 50 m/s holding its speed passes through the 5 m/s truck 33.5 m ahead between
    // two samples: it closes 22.5 m per step, more than the box's 21.5 m (2 x 10.75 m), and
    // is 11 m behind, then 11.5 m ahead. Only the swept check sees it.
    let keep = |a: f64| {
        t.actions[0]
            .iter()
            .position(|x| x.accel == a && x.lane == pgame::vehicle::LaneChoice::Keep)
            .unwrap()
    };
    let truck_keeps = t.actions[1]
        .iter()
        .position(|x| x.accel == 0.0 && x.lane == pgame::vehicle::LaneChoice::Keep)
        .unwrap();
    let pair = t.pairs.iter().find(|p| p.i == 0 && p.j == 1).unwrap();
    assert!(pair.get(keep(0.0), truck_keeps) >= 4.0 * 4.0 * 0.99);
    let unswept: Vec<AgentSpec> = agents
        .into_iter()
        .map(|mut a| {
            a.pair_term = PairTerm::TanhBox(TanhBox {
                swept: false,
                ..TanhBox::footprints()
            });
            a
        })
        .collect();
    let g0 = Game::new(highway(), unswept, config).unwrap();
    let (ti, tj) = (
        g0.rollout(0, &t.actions[0][keep(0.0)]),
        g0.rollout(1, &t.actions[1][truck_keeps]),
    );
    assert_eq!(g0.pair_cost(0, 1, &ti, &tj), 0.0);
}

#[test]
fn asymmetric_designs_are_refused_by_name() {
    let mut b = car(2, 20.0, 0, 20.0, 22.0);
    b.weights.pair = 3.0;
    let err = Game::new(
        highway(),
        vec![car(1, 0.0, 0, 25.0, 27.0), b],
        GameConfig::default(),
    )
    .unwrap_err();
    assert!(
        matches!(err, GameError::PairWeightMismatch { i: 1, j: 2, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("tanh_box"));

    let mut c = car(3, 20.0, 0, 20.0, 22.0);
    c.pair_term = PairTerm::TanhBox(TanhBox {
        dxc: 5.0,
        ..TanhBox::default()
    });
    let err = Game::new(
        highway(),
        vec![car(1, 0.0, 0, 25.0, 27.0), c],
        GameConfig::default(),
    )
    .unwrap_err();
    assert!(
        matches!(err, GameError::AsymmetricPairTerm { i: 1, j: 3, .. }),
        "{err}"
    );

    let lopsided = CustomPair {
        name: "front_only".into(),
        f: Arc::new(|a: &TrajPoint, b: &TrajPoint| if a.s < b.s { 1.0 } else { 0.0 }),
    };
    let mut a = car(1, 0.0, 0, 25.0, 27.0);
    let mut b = car(2, 5.0, 0, 25.0, 27.0);
    a.pair_term = PairTerm::Custom(lopsided.clone());
    b.pair_term = PairTerm::Custom(lopsided);
    let err = Game::new(highway(), vec![a, b], GameConfig::default()).unwrap_err();
    assert!(
        err.to_string().contains("front_only") && err.to_string().contains("asymmetric"),
        "{err}"
    );
}

#[test]
fn bad_input_is_a_typed_error() {
    assert_eq!(
        Game::new(highway(), vec![], GameConfig::default()).unwrap_err(),
        GameError::EmptyGame
    );
    let mut a = car(1, f64::NAN, 0, 25.0, 27.0);
    assert!(matches!(
        Game::new(highway(), vec![a.clone()], GameConfig::default()),
        Err(GameError::NonFinite { field: "x", .. })
    ));
    a = car(1, 0.0, 0, f64::INFINITY, 27.0);
    assert!(matches!(
        Game::new(highway(), vec![a], GameConfig::default()),
        Err(GameError::NonFinite { field: "v", .. })
    ));
    let a = car(1, 0.0, 0, 25.0, 0.0);
    assert!(matches!(
        Game::new(highway(), vec![a], GameConfig::default()),
        Err(GameError::BadDesiredSpeed { .. })
    ));
    let a = car(1, 0.0, 0, 25.0, -3.0);
    assert!(matches!(
        Game::new(highway(), vec![a], GameConfig::default()),
        Err(GameError::BadDesiredSpeed { .. })
    ));
    let mut b = car(2, 30.0, 0, 25.0, 27.0);
    b.actions = ActionSpace::paper_interval();
    assert!(matches!(
        Game::new(
            highway(),
            vec![car(1, 0.0, 0, 25.0, 27.0), b],
            GameConfig::default()
        ),
        Err(GameError::MixedStrategyKinds { .. })
    ));
    let mut b = car(2, 30.0, 0, 25.0, 27.0);
    b.actions = ActionSpace::Finite(vec![]);
    assert!(matches!(
        Game::new(highway(), vec![b], GameConfig::default()),
        Err(GameError::EmptyStrategySet { agent: 2 })
    ));
    let dup = vec![car(1, 0.0, 0, 25.0, 27.0), car(1, 50.0, 1, 25.0, 27.0)];
    assert!(matches!(
        Game::new(highway(), dup, GameConfig::default()),
        Err(GameError::DuplicateAgent { agent: 1 })
    ));
}

/// Crossing strategies: the first step holds the acceleration (what is executed), the
/// vehicle keeps it until its footprint has left the box, then returns to its desired speed
/// at the same magnitude and holds it; before the box nothing differs from the paper's.
#[test]
fn crossing_strategies_return_to_the_desired_speed_after_the_box() {
    use pgame::road::Intersection;
    let ix = Arc::new(Intersection::new((0.0, 0.0), 4.0, 40.0, 40.0, 3.0).unwrap());
    let route = ix.route_by_name("south_straight").unwrap();
    let exit = route.box_exit;
    let agent = AgentSpec {
        id: AgentId(1),
        kinematics: Kinematics::Route {
            route: route.clone(),
            s: exit - 6.0,
            v: 5.0,
        },
        desired_speed: 5.0,
        weights: Weights::default(),
        actions: ActionSpace::Interval { lo: -3.0, hi: 3.0 },
        pair_term: PairTerm::None,
        dims: BoxDims::default(),
    };
    let env = Environment::Intersection(ix.clone());
    let crossing = GameConfig {
        return_after_box: true,
        ..GameConfig::default()
    };
    let g = Game::new(env.clone(), vec![agent.clone()], crossing).unwrap();
    let paper = Game::new(env, vec![agent], GameConfig::default()).unwrap();
    let go = Action::keep(2.0);
    let (a, b) = (g.rollout(0, &go), paper.rollout(0, &go));
    // 5 m/s + 2 m/s^2 from 6 m before the box exit: at the exit after two steps (the
    // footprint half a car length, 2.25 m, still in), 3.75 m past it at 8 m/s after the
    // third; released from the fourth step on, back to 5 m/s at 2 m/s^2.
    assert_eq!(a[..3], b[..3]);
    assert!((a[2].s - (exit + 3.75)).abs() < 1e-9);
    let speeds: Vec<f64> = a.iter().map(|p| p.v).collect();
    let want = [6.0, 7.0, 8.0, 7.0, 6.0, 5.0, 5.0, 5.0];
    assert!(
        speeds.iter().zip(want).all(|(v, w)| (v - w).abs() < 1e-9),
        "{speeds:?}"
    );
    assert!(
        b.last().unwrap().v > 12.9,
        "the paper's strategy keeps accelerating"
    );
    assert_eq!(g.executed(0, &go), go);
    // Braking before the box is the paper's strategy until the vehicle is past it.
    let stop = Action::keep(-3.0);
    assert_eq!(g.rollout(0, &stop), paper.rollout(0, &stop));
}
