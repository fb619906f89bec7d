//! Solvers against their oracles: the potential identity, brute force (values, profiles and
//! certificates, including deliberate ties), best-response dynamics' descent and termination,
//! the continuous solver against the dense reference, the anytime bound, and typed errors.

use pgame::game::*;
use pgame::road::Highway;
use pgame::solve::bench_gen::{HighwayTraffic, IntersectionTraffic};
use pgame::solve::brute::BruteForce;
use pgame::solve::certificate::{self, Frozen};
use pgame::solve::line::LineSearch;
use pgame::solve::reference::DenseReference;
use pgame::solve::tables::{tie_tolerance, FiniteTables};
use pgame::solve::{BestResponse, ContinuousPfo, ExactPfo, Solver, Status};
use pgame::vehicle::VehicleState;
use pgame::SolveError;
use proptest::prelude::*;
use std::sync::Arc;
use std::time::Duration;

fn no_budget() -> ExactPfo {
    ExactPfo {
        time_budget: None,
        ..ExactPfo::default()
    }
}

fn cfg(tie_break: f64, seed: u64) -> GameConfig {
    GameConfig {
        tie_break,
        tie_break_seed: seed,
        ..GameConfig::default()
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// Brute force and the exact solver agree on the value, the profile and every gap.
fn assert_matches_brute_force(game: &Game) {
    let exact = no_budget().solve(game).unwrap();
    let t = FiniteTables::for_finite(game).unwrap();
    let (idx, f) = BruteForce::default().minimise(&t).unwrap();
    assert_eq!(exact.status, Status::Optimal);
    assert!(
        (exact.potential - f).abs() <= tie_tolerance(f),
        "exact {} vs brute {f}",
        exact.potential
    );
    assert_eq!(
        exact.indices.as_deref(),
        Some(&idx[..]),
        "tie-break differs"
    );
    assert_eq!(exact.ne_gaps, t.ne_gaps(&idx));
    assert_eq!(exact.lower_bound, exact.potential);
    // A potential minimiser is an equilibrium up to rounding: at exact ties the potential and
    // an agent's own cost add the same terms in different orders, so a gap can be a residue of a
    // few ulps (2.7e-15 for `exact_equals_brute_force_with_ties` at seed 366957, n 3).
    let tolerance = tie_tolerance(exact.potential);
    assert!(
        exact.ne_gaps.iter().all(|&g| g <= tolerance),
        "{:?} above {tolerance}",
        exact.ne_gaps
    );
    // The game-level certificate (fresh rollouts) agrees with the tables'.
    let cert = certificate::gaps(game, &exact.profile, &LineSearch::default()).unwrap();
    assert!(cert.iter().all(|&g| g.abs() < 1e-9), "{cert:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// F changes exactly as the deviating agent's own cost (finite lane-change games).
    #[test]
    fn potential_identity_finite(seed in 0u64..1_000_000, n in 2usize..5, picks in prop::collection::vec(0usize..21, 8), who in 0usize..4, to in 0usize..21) {
        let game = HighwayTraffic::new(n).game(seed, 0, cfg(1e-6, seed)).unwrap();
        let acts = game.sample_actions(0, 0);
        let prof: Vec<Action> = (0..n).map(|i| acts[picks[i]]).collect();
        let i = who % n;
        let mut dev = prof.clone();
        dev[i] = acts[to];
        let df = game.potential(&dev) - game.potential(&prof);
        let dv = game.agent_cost(i, &dev) - game.agent_cost(i, &prof);
        prop_assert!(close(df, dv), "dF {df} vs dV {dv}");
    }

    /// The same identity for continuous intersection games at random accelerations.
    #[test]
    fn potential_identity_continuous(seed in 0u64..1_000_000, n in 2usize..6, us in prop::collection::vec(-3.0f64..3.0, 6), who in 0usize..5, to in -3.0f64..3.0) {
        let game = IntersectionTraffic::new(n).game(seed, 0, cfg(1e-6, seed)).unwrap();
        let prof: Vec<Action> = (0..n).map(|i| Action::keep(us[i])).collect();
        let i = who % n;
        let mut dev = prof.clone();
        dev[i] = Action::keep(to);
        let df = game.potential(&dev) - game.potential(&prof);
        let dv = game.agent_cost(i, &dev) - game.agent_cost(i, &prof);
        prop_assert!(close(df, dv), "dF {df} vs dV {dv}");
    }

    /// Exact PFO equals brute force on random small lane-change games.
    #[test]
    fn exact_equals_brute_force_lane_change(seed in 0u64..1_000_000, n in 1usize..4) {
        let game = HighwayTraffic::new(n).game(seed, 1, cfg(1e-6, seed)).unwrap();
        assert_matches_brute_force(&game);
    }

    /// ... and on pgame's highway design: footprint pair terms checked between samples, trucks
    /// among the cars, strategies that saturate at the desired speed.
    #[test]
    fn exact_equals_brute_force_with_footprints(seed in 0u64..1_000_000, n in 1usize..4) {
        let mut gen = HighwayTraffic::new(n);
        gen.truck_share = 0.4;
        gen.tanh_box = TanhBox::footprints();
        let config = GameConfig { saturate_at_desired: true, ..cfg(1e-6, seed) };
        let game = gen.game(seed, 3, config).unwrap();
        assert_matches_brute_force(&game);
    }

    /// ... and with the tie-breaking term switched off, so that lane choices tie exactly.
    #[test]
    fn exact_equals_brute_force_with_ties(seed in 0u64..1_000_000, n in 2usize..4) {
        let game = HighwayTraffic::new(n).game(seed, 2, cfg(0.0, 0)).unwrap();
        assert_matches_brute_force(&game);
    }

    /// ... and on finite intersection games with up to five vehicles (7 accelerations).
    #[test]
    fn exact_equals_brute_force_intersection(seed in 0u64..1_000_000, n in 2usize..6, ties in any::<bool>()) {
        let mut gen = IntersectionTraffic::new(n);
        gen.continuous = false;
        let game = gen.game(seed, 3, cfg(if ties { 0.0 } else { 1e-6 }, seed)).unwrap();
        assert_matches_brute_force(&game);
    }

    /// Finite BRD: terminates, every accepted move strictly lowers F, ends at a Nash
    /// equilibrium (exact certificate 0).
    #[test]
    fn brd_descends_and_stops_at_equilibrium(seed in 0u64..1_000_000, n in 2usize..7, ties in any::<bool>()) {
        let game = HighwayTraffic::new(n).game(seed, 4, cfg(if ties { 0.0 } else { 1e-6 }, seed)).unwrap();
        let sol = BestResponse::default().solve(&game).unwrap();
        prop_assert_eq!(sol.status, Status::Converged);
        prop_assert!(sol.ne_gaps.iter().all(|&g| g == 0.0), "{:?}", sol.ne_gaps);
        let cert = certificate::gaps(&game, &sol.profile, &LineSearch::default()).unwrap();
        prop_assert!(cert.iter().all(|&g| g < 1e-9), "{:?}", cert);
        assert_moves_descend(&game, &sol.trace.iter().map(|r| r.actions.clone()).collect::<Vec<_>>(), 0.0);
        prop_assert_eq!(sol.trace.len(), sol.iterations + 1);
    }
}

/// Replays a sweep trace move by move (agents move in index order within a sweep) and checks
/// that every move lowers F by more than `min_drop`.
fn assert_moves_descend(game: &Game, sweeps: &[Vec<Action>], min_drop: f64) {
    for w in sweeps.windows(2) {
        let mut cur = w[0].clone();
        for i in 0..game.n() {
            if w[1][i] != cur[i] {
                let before = game.potential(&cur);
                cur[i] = w[1][i];
                let after = game.potential(&cur);
                assert!(
                    after < before - min_drop,
                    "move of agent {i} raised F: {before} -> {after}"
                );
            }
        }
    }
}

#[test]
fn symmetric_agents_tie_exactly_and_break_like_brute_force() {
    // Two identical cars side by side in lanes 0 and 2, identical desired speeds, no
    // tie-breaking term: mirror-image profiles have equal potentials.
    let car = |id: u32, lane: usize| AgentSpec {
        id: AgentId(id),
        kinematics: Kinematics::Highway(VehicleState {
            x: 100.0,
            y: 2.5 + 5.0 * lane as f64,
            v: 25.0,
            phi: 0.0,
            beta: 0.0,
        }),
        desired_speed: 27.0,
        weights: Weights::default(),
        actions: ActionSpace::lane_change(),
        pair_term: PairTerm::TanhBox(TanhBox::default()),
        dims: BoxDims::default(),
    };
    let road = Environment::Highway(Arc::new(Highway::straight(3, 5.0, 2000.0).unwrap()));
    let mut front = car(3, 1);
    if let Kinematics::Highway(s) = &mut front.kinematics {
        s.x = 112.0;
        s.v = 22.0;
    }
    let game = Game::new(road, vec![car(1, 0), car(2, 2), front], cfg(0.0, 0)).unwrap();
    let t = FiniteTables::for_finite(&game).unwrap();
    let (idx, f) = BruteForce::default().minimise(&t).unwrap();
    // There really are several optimal profiles.
    let mut optimal = 0;
    let sizes = t.sizes();
    for a in 0..sizes[0] {
        for b in 0..sizes[1] {
            for c in 0..sizes[2] {
                if t.potential(&[a, b, c]) <= f + tie_tolerance(f) {
                    optimal += 1;
                }
            }
        }
    }
    assert!(
        optimal > 1,
        "the scenario should have ties, found {optimal}"
    );
    assert_matches_brute_force(&game);
    let sol = no_budget().solve(&game).unwrap();
    assert_eq!(sol.indices.unwrap(), idx);
}

#[test]
fn exact_is_deterministic_and_matches_on_larger_traffic() {
    // Twelve vehicles: far too many profiles for brute force; check determinism, the
    // certificate, and that best-response dynamics never beat the proven optimum.
    let game = HighwayTraffic::new(12)
        .game(7, 0, GameConfig::default())
        .unwrap();
    let a = no_budget().solve(&game).unwrap();
    let b = no_budget().solve(&game).unwrap();
    assert_eq!(a.status, Status::Optimal);
    assert_eq!(a.profile, b.profile);
    assert_eq!(a.potential, b.potential);
    assert!(a.ne_gaps.iter().all(|&g| g == 0.0));
    // BRD can only end at a profile no better than the proven optimum.
    let brd = BestResponse::default().solve(&game).unwrap();
    assert!(brd.potential >= a.potential - tie_tolerance(a.potential));
}

#[test]
fn budget_exhausted_returns_a_valid_lower_bound() {
    let game = HighwayTraffic::new(30)
        .game(3, 1, GameConfig::default())
        .unwrap();
    let quick = ExactPfo {
        time_budget: Some(Duration::ZERO),
        ..ExactPfo::default()
    }
    .solve(&game)
    .unwrap();
    assert_eq!(quick.status, Status::BudgetExhausted);
    assert!(quick.lower_bound.is_finite());
    assert!(quick.lower_bound <= quick.potential);
    assert!(quick.optimality_gap() >= 0.0);
    // The polished incumbent is still an equilibrium, and the bound is below the optimum.
    assert!(
        quick.ne_gaps.iter().all(|&g| g == 0.0),
        "{:?}",
        quick.ne_gaps
    );
    let full = ExactPfo {
        time_budget: Some(Duration::from_secs(20)),
        ..ExactPfo::default()
    }
    .solve(&game)
    .unwrap();
    assert!(full.lower_bound <= full.potential);
    assert!(quick.lower_bound <= full.potential + tie_tolerance(full.potential));
    assert!(full.potential <= quick.potential + tie_tolerance(quick.potential));
}

#[test]
fn continuous_pfo_matches_dense_reference() {
    for sample in 0..3 {
        let game = IntersectionTraffic::new(3)
            .game(11, sample, GameConfig::default())
            .unwrap();
        let sol = ContinuousPfo::default().solve(&game).unwrap();
        assert_eq!(sol.status, Status::LocalOptimum);
        assert!(close(sol.potential, game.potential(&sol.profile)));
        let (_, f_ref) = DenseReference::default().minimise(&game).unwrap();
        let excess = (sol.potential - f_ref) / (1.0 + f_ref.abs());
        assert!(
            excess <= 1e-6,
            "sample {sample}: F {} vs reference {f_ref}",
            sol.potential
        );
        // Near a minimiser of F no agent gains: an equilibrium to the search's resolution.
        let fine = LineSearch {
            grid: 241,
            ..LineSearch::default()
        };
        let gaps = certificate::gaps(&game, &sol.profile, &fine).unwrap();
        assert!(gaps.iter().all(|&g| g <= 1e-6), "{gaps:?}");
    }
}

#[test]
fn epsilon_brd_converges_to_an_epsilon_equilibrium() {
    let eps = 1e-4;
    for sample in 0..3 {
        let game = IntersectionTraffic::new(5)
            .game(5, sample, GameConfig::default())
            .unwrap();
        let sol = BestResponse::epsilon(eps).solve(&game).unwrap();
        assert_eq!(sol.status, Status::Converged);
        assert!(sol.max_ne_gap() < eps, "{:?}", sol.ne_gaps);
        // Each accepted move lowers F by at least epsilon (up to rounding).
        let sweeps: Vec<Vec<Action>> = sol.trace.iter().map(|r| r.actions.clone()).collect();
        assert_moves_descend(&game, &sweeps, eps * (1.0 - 1e-9));
        // An independent, finer certificate agrees (within the 1-D search's resolution).
        let fine = LineSearch {
            grid: 241,
            refine: 5,
            tol: 1e-10,
        };
        let gaps = certificate::gaps(&game, &sol.profile, &fine).unwrap();
        assert!(gaps.iter().all(|&g| g < eps + 1e-6), "{gaps:?}");
        // The gaps it reports (kept from each agent's last search) are the certificate's.
        let same = certificate::gaps(&game, &sol.profile, &BestResponse::default().search).unwrap();
        for (a, b) in sol.ne_gaps.iter().zip(&same) {
            assert!(
                (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
                "{:?} vs {same:?}",
                sol.ne_gaps
            );
        }
    }
}

#[test]
fn best_response_out_of_time_returns_the_profile_it_reached() {
    let fin = HighwayTraffic::new(20)
        .game(3, 2, GameConfig::default())
        .unwrap();
    let cont = IntersectionTraffic::new(5)
        .game(5, 1, GameConfig::default())
        .unwrap();
    for game in [&fin, &cont] {
        let cut = BestResponse {
            time_budget: Some(Duration::ZERO),
            ..BestResponse::default()
        }
        .solve(game)
        .unwrap();
        assert_eq!(cut.status, Status::BudgetExhausted);
        // Nothing was updated: the starting profile, with its potential and valid gaps.
        assert_eq!(cut.trace.len(), 2);
        assert_eq!(cut.profile, cut.trace[0].actions);
        assert!(close(cut.potential, game.potential(&cut.profile)));
        assert!(cut.ne_gaps.iter().all(|g| g.is_finite() && *g >= 0.0));
        let full = BestResponse {
            time_budget: Some(Duration::from_secs(20)),
            ..BestResponse::default()
        }
        .solve(game)
        .unwrap();
        assert_eq!(full.status, Status::Converged);
        assert!(full.potential <= cut.potential);
    }
}

#[test]
fn certificate_finds_the_best_unilateral_improvement() {
    let game = IntersectionTraffic::new(4)
        .game(9, 0, GameConfig::default())
        .unwrap();
    let prof: Vec<Action> = (0..4).map(|_| Action::keep(-3.0)).collect();
    let gaps = certificate::gaps(&game, &prof, &LineSearch::default()).unwrap();
    let frozen = Frozen::new(&game, &prof).unwrap();
    for (i, g) in gaps.iter().enumerate() {
        // Exhaustive check on a fine grid: nothing beats the certificate's best response.
        let now = frozen.cost_now(i);
        let best_grid = (0..=600)
            .map(|k| frozen.cost_with(i, &Action::keep(-3.0 + 0.01 * k as f64)))
            .fold(f64::INFINITY, f64::min);
        assert!(
            now - best_grid <= g + 1e-9,
            "agent {i}: grid gain {} > gap {g}",
            now - best_grid
        );
        assert!(
            *g > 0.0,
            "full braking is not a best response for agent {i}"
        );
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let cont = IntersectionTraffic::new(3)
        .game(1, 0, GameConfig::default())
        .unwrap();
    let fin = HighwayTraffic::new(3)
        .game(1, 0, GameConfig::default())
        .unwrap();
    let err = ExactPfo::default().solve(&cont).unwrap_err();
    assert!(matches!(err, SolveError::UnsupportedGame { .. }), "{err}");
    assert!(err.to_string().contains("continuous"), "{err}");
    let err = ContinuousPfo::default().solve(&fin).unwrap_err();
    assert!(matches!(err, SolveError::UnsupportedGame { .. }), "{err}");
    let err = BestResponse::epsilon(f64::NAN).solve(&cont).unwrap_err();
    assert!(err.to_string().contains("epsilon"), "{err}");
    let bad = ContinuousPfo {
        grid: 1,
        ..ContinuousPfo::default()
    };
    assert!(matches!(bad.solve(&cont), Err(SolveError::BadSettings(_))));
    let search = LineSearch::default();
    let err = certificate::gaps(&cont, &[Action::keep(0.0)], &search).unwrap_err();
    assert!(
        err.to_string().contains("1 actions but the game has 3"),
        "{err}"
    );
    let nan = vec![Action::keep(f64::NAN); 3];
    assert!(matches!(
        certificate::gaps(&cont, &nan, &search),
        Err(SolveError::BadProfile(_))
    ));
    let outside = vec![Action::keep(5.0); 3];
    let err = certificate::gaps(&cont, &outside, &search).unwrap_err();
    assert!(err.to_string().contains("outside [-3, 3]"), "{err}");
    let start = BestResponse {
        initial: Some(vec![Action::keep(0.5); 3]),
        ..BestResponse::default()
    };
    let err = start.solve(&fin).unwrap_err();
    assert!(err.to_string().contains("not in its strategy set"), "{err}");
    let brute = BruteForce { max_profiles: 10 };
    assert!(matches!(brute.solve(&fin), Err(SolveError::BadSettings(_))));
}

#[test]
fn exact_variants_agree_beyond_brute_force_sizes() {
    // Plain branch-and-bound, with diffusion, and with part-by-part splitting must find the
    // same optimum (values; profiles may differ only among ties).
    let plain = ExactPfo {
        time_budget: None,
        diffuse_above: usize::MAX,
        diffusion_after_nodes: u64::MAX,
        split_above: usize::MAX,
        ..ExactPfo::default()
    };
    let diffused = ExactPfo {
        time_budget: None,
        diffuse_above: 0,
        split_above: usize::MAX,
        ..ExactPfo::default()
    };
    let split = ExactPfo {
        time_budget: None,
        diffuse_above: 0,
        split_above: 3,
        ..ExactPfo::default()
    };
    for (n, sample) in [(6, 0), (8, 1), (9, 2), (10, 3), (12, 4)] {
        let game = HighwayTraffic::new(n)
            .game(21, sample, GameConfig::default())
            .unwrap();
        let a = plain.solve(&game).unwrap();
        for other in [&diffused, &split] {
            let b = other.solve(&game).unwrap();
            assert_eq!(b.status, Status::Optimal);
            assert!(
                (a.potential - b.potential).abs() <= tie_tolerance(a.potential),
                "n {n}: {} vs {}",
                a.potential,
                b.potential
            );
            assert!(b.ne_gaps.iter().all(|&g| g == 0.0));
        }
    }
}
