//! `pgame bench`: decision time and solution quality of the solvers on random situations of
//! the paper's kind (see `pgame::solve::bench_gen`). Timing covers the whole `Solver::solve`
//! call (tables, search, certificate); generating the situation is not timed.
//!
//! `--decision` times a whole highway decision of one vehicle instead, through the decision
//! core the node and the simulator use (`pgame::planner::decider::Decider::decide`): with
//! pgame's planner (`PlannerConfig::highway_safe`) the belief update from tracks, the safety
//! envelope, building the restricted game with the vehicles believed not to play held to their
//! predictions, solving it, and recording each hypothesis's prediction (best responses for the
//! held vehicles); with `--paper-planner`, the paper's (no tracks, no envelope). Each sample is
//! a second decision: the scene 0.5 s earlier (every vehicle at its speed) was observed and
//! decided first, untimed, so the beliefs have something to update.

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use pgame::game::{GameConfig, GameKind};
use pgame::solve::bench_gen::{HighwayTraffic, IntersectionTraffic};
use pgame::solve::brute::BruteForce;
use pgame::solve::reference::DenseReference;
use pgame::solve::tables::{tie_tolerance, FiniteTables};
use pgame::solve::{BestResponse, ContinuousPfo, ExactPfo, Solver, Status};
use serde_json::json;
use std::time::{Duration, Instant};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BenchGame {
    /// Finite lane-change game on a 3-lane highway.
    LaneChange,
    /// Continuous accelerations along routes through a 4-way intersection.
    Intersection,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BenchSolver {
    /// Potential-function optimisation (exact finite / continuous).
    Pfo,
    /// Best-response dynamics (epsilon-BRD for continuous games).
    Brd,
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    #[arg(long, value_enum, default_value = "lane-change")]
    game: BenchGame,
    #[arg(long, value_enum, default_value = "pfo")]
    solver: BenchSolver,
    #[arg(long, default_value_t = 5)]
    vehicles: usize,
    #[arg(long, default_value_t = 200)]
    samples: usize,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of a summary line.
    #[arg(long)]
    json: bool,
    /// Finite games: also enumerate every profile and count samples whose F differs.
    #[arg(long)]
    check_brute_force: bool,
    /// Continuous games: also minimise F by the slow dense reference and report the excess.
    #[arg(long)]
    check_reference: bool,
    /// Exact-solver scaling on highway traffic, N = 2..50 (uses --samples per N).
    #[arg(long)]
    scaling: bool,
    /// Time budget of the exact solver, ms (the planning cycle is 500 ms).
    #[arg(long, default_value_t = 500)]
    budget_ms: u64,
    /// Time a whole highway decision of vehicle 1 (envelope, game building, exact solve)
    /// among --vehicles vehicles, 20% of them trucks.
    #[arg(long)]
    decision: bool,
    /// With --decision: the paper's planner (no envelope, paper's pair term and strategies).
    #[arg(long, requires = "decision")]
    paper_planner: bool,
    /// Time loading the map FILE (.xml CommonRoad, .osm Lanelet2, .xodr OpenDRIVE) and matching
    /// --samples vehicle poses to it (points on its lane centrelines, moved sideways by up to
    /// half a lane, with the lane's heading). With --decision: time the ego's decision on
    /// --samples drawn routes of the map (`pgame simulate --map`'s traffic), among the
    /// --vehicles vehicles nearest to it, in map coordinates.
    #[arg(long, value_name = "FILE")]
    map: Option<std::path::PathBuf>,
}

/// CPU time consumed by the calling thread, s (NaN if the clock is unavailable).
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the timespec passed to it, which lives on this frame.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc == 0 {
        ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
    } else {
        f64::NAN
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[k.min(sorted.len() - 1)]
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

pub fn run(args: BenchArgs) -> Result<()> {
    if args.samples == 0 {
        bail!("--samples must be >= 1");
    }
    if args.scaling {
        return scaling(&args);
    }
    if args.decision {
        if let Some(path) = &args.map {
            return map_decision(path, &args);
        }
        return decision(&args);
    }
    if let Some(path) = &args.map {
        return map_matching(path, &args);
    }
    if args.vehicles == 0 {
        bail!("--vehicles must be >= 1");
    }
    let exact = ExactPfo {
        time_budget: Some(Duration::from_millis(args.budget_ms)),
        ..ExactPfo::default()
    };
    let solver: Box<dyn Solver> = match (args.game, args.solver) {
        (BenchGame::LaneChange, BenchSolver::Pfo) => Box::new(exact),
        (BenchGame::Intersection, BenchSolver::Pfo) => Box::new(ContinuousPfo {
            exact,
            ..ContinuousPfo::default()
        }),
        (_, BenchSolver::Brd) => Box::new(BestResponse::default()),
    };
    let config = GameConfig::default();
    let mut times = Vec::with_capacity(args.samples);
    let mut cpu = Vec::with_capacity(args.samples);
    let mut max_gap: f64 = 0.0;
    let mut iterations = Vec::new();
    let mut bf_mismatch = 0usize;
    let mut bf_profile_mismatch = 0usize;
    let mut excess_rel: f64 = 0.0;
    let mut excess_abs: f64 = 0.0;
    let mut not_converged = 0usize;
    for k in 0..args.samples as u64 {
        let game = match args.game {
            BenchGame::LaneChange => HighwayTraffic::new(args.vehicles).game(args.seed, k, config),
            BenchGame::Intersection => {
                IntersectionTraffic::new(args.vehicles).game(args.seed, k, config)
            }
        }
        .with_context(|| format!("generating sample {k}"))?;
        let cpu0 = thread_cpu_seconds();
        let sol = solver
            .solve(&game)
            .with_context(|| format!("solving sample {k}"))?;
        cpu.push((thread_cpu_seconds() - cpu0) * 1e3);
        times.push(sol.elapsed.as_secs_f64() * 1e3);
        max_gap = max_gap.max(sol.max_ne_gap());
        iterations.push(sol.iterations as f64);
        if !matches!(
            sol.status,
            Status::Optimal | Status::Converged | Status::LocalOptimum
        ) {
            not_converged += 1;
        }
        if args.check_brute_force {
            if game.kind() != GameKind::Finite {
                bail!("--check-brute-force needs a finite game");
            }
            let t = FiniteTables::for_finite(&game)?;
            let (idx, f) = BruteForce::default().minimise(&t)?;
            if (sol.potential - f).abs() > tie_tolerance(f) {
                bf_mismatch += 1;
            }
            if sol.indices.as_deref() != Some(&idx[..]) {
                bf_profile_mismatch += 1;
            }
        }
        if args.check_reference {
            if game.kind() != GameKind::Continuous {
                bail!("--check-reference needs a continuous game");
            }
            let (_, f_ref) = DenseReference::default().minimise(&game)?;
            let ex = (sol.potential - f_ref).max(0.0);
            excess_abs = excess_abs.max(ex);
            excess_rel = excess_rel.max(ex / (1.0 + f_ref.abs()));
        }
    }
    let t = sorted(times);
    let c = sorted(cpu);
    let it = sorted(iterations);
    let mut out = json!({
        "game": match args.game { BenchGame::LaneChange => "lane-change", BenchGame::Intersection => "intersection" },
        "solver": solver.name(),
        "vehicles": args.vehicles,
        "samples": args.samples,
        "seed": args.seed,
        "median_ms": percentile(&t, 0.5),
        "p99_ms": percentile(&t, 0.99),
        "max_ms": t.last().copied().unwrap_or(f64::NAN),
        "max_ne_gap": max_gap,
        "cpu_median_ms": percentile(&c, 0.5),
        "cpu_p99_ms": percentile(&c, 0.99),
        "cpu_max_ms": c.last().copied().unwrap_or(f64::NAN),
        "median_iterations": percentile(&it, 0.5),
        "max_iterations": it.last().copied().unwrap_or(f64::NAN),
        "not_optimal_or_converged": not_converged,
    });
    if args.check_brute_force {
        out["brute_force_mismatches"] = json!(bf_mismatch);
        out["brute_force_profile_mismatches"] = json!(bf_profile_mismatch);
    }
    if args.check_reference {
        out["max_potential_excess"] = json!(excess_rel);
        out["max_potential_excess_abs"] = json!(excess_abs);
    }
    if args.json {
        println!("{out}");
    } else {
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

fn scaling(args: &BenchArgs) -> Result<()> {
    let budget = Duration::from_millis(args.budget_ms);
    let solver = ExactPfo {
        time_budget: Some(budget),
        ..ExactPfo::default()
    };
    let sizes = [
        2usize, 3, 4, 5, 6, 7, 8, 10, 12, 15, 20, 25, 30, 35, 40, 45, 50,
    ];
    let mut rows = Vec::new();
    for &n in &sizes {
        let mut times = Vec::new();
        let mut cpus = Vec::new();
        let mut proven = 0usize;
        let mut worst_gap: f64 = 0.0;
        let mut worst_rel: f64 = 0.0;
        let mut max_ne: f64 = 0.0;
        for k in 0..args.samples as u64 {
            let game = HighwayTraffic::new(n).game(args.seed, k, GameConfig::default())?;
            let cpu0 = thread_cpu_seconds();
            let sol = solver.solve(&game)?;
            cpus.push((thread_cpu_seconds() - cpu0) * 1e3);
            let ms = sol.elapsed.as_secs_f64() * 1e3;
            times.push(ms);
            if sol.status == Status::Optimal && sol.elapsed <= Duration::from_millis(500) {
                proven += 1;
            }
            let gap = sol.optimality_gap().max(0.0);
            worst_gap = worst_gap.max(gap);
            worst_rel = worst_rel.max(gap / (1.0 + sol.potential.abs()));
            max_ne = max_ne.max(sol.max_ne_gap());
        }
        let t = sorted(times);
        let c = sorted(cpus);
        let row = json!({
            "vehicles": n,
            "samples": args.samples,
            "median_ms": percentile(&t, 0.5),
            "p99_ms": percentile(&t, 0.99),
            "max_ms": t.last().copied().unwrap_or(f64::NAN),
            "cpu_max_ms": c.last().copied().unwrap_or(f64::NAN),
            "proven_optimal_within_500ms": proven as f64 / args.samples as f64,
            "worst_gap": worst_gap,
            "worst_gap_rel": worst_rel,
            "max_ne_gap": max_ne,
        });
        if !args.json {
            println!("{row}");
        }
        rows.push(row);
    }
    let out = json!({
        "game": "lane-change",
        "solver": "pfo",
        "scaling": rows,
        "budget_ms": args.budget_ms,
        "seed": args.seed,
    });
    if args.json {
        println!("{out}");
    }
    Ok(())
}

/// `--decision`: the deciding vehicle's whole decision, timed end to end.
fn decision(args: &BenchArgs) -> Result<()> {
    use pgame::game::{AgentId, Kinematics};
    use pgame::planner::decider::{DecideRequest, Decider};
    use pgame::planner::intentions::Intentions;
    use pgame::planner::Observed;
    use pgame::sim::PlannerConfig;
    if args.vehicles == 0 {
        bail!("--vehicles must be >= 1");
    }
    let cfg = if args.paper_planner {
        PlannerConfig::paper()
    } else {
        PlannerConfig::highway_safe()
    };
    let solver = ExactPfo {
        time_budget: Some(Duration::from_millis(args.budget_ms)),
        ..ExactPfo::default()
    };
    let mut traffic = HighwayTraffic::new(args.vehicles);
    traffic.truck_share = 0.2;
    traffic.tanh_box = cfg.tanh_box;
    let (mut total, mut cpu, mut solve) = (Vec::new(), Vec::new(), Vec::new());
    let (mut bound, mut minimal_risk, mut not_optimal) = (0usize, 0usize, 0usize);
    let mut held = 0usize;
    let mut max_gap: f64 = 0.0;
    // The exact solver returns the first profile within the tie tolerance of the optimum, so
    // NE gaps up to that tolerance are ties, not approximation: report their ratio.
    let mut max_gap_over_tie: f64 = 0.0;
    for k in 0..args.samples as u64 {
        let scene = traffic
            .game(args.seed, k, cfg.game)
            .with_context(|| format!("generating sample {k}"))?;
        let vehicles: Vec<Observed> = scene
            .agents()
            .iter()
            .map(|a| Observed {
                id: a.id,
                kinematics: a.kinematics.clone(),
                desired_speed: a.desired_speed,
                weights: a.weights,
                dims: a.dims,
                believed_player: false,
                accel: None,
            })
            .collect();
        let me = AgentId(1);
        let period = cfg.game.horizon.dt;
        let earlier: Vec<Observed> = vehicles
            .iter()
            .map(|v| {
                let mut o = v.clone();
                if let Kinematics::Highway(st) = &mut o.kinematics {
                    st.x -= st.v * st.phi.cos() * period;
                    st.y -= st.v * st.phi.sin() * period;
                }
                o
            })
            .collect();
        let env = scene.env();
        let mut decider = Decider::new((!args.paper_planner).then(Intentions::default));
        let announced = |_| false;
        let observe = |decider: &mut Decider, t: f64, scene_at: &[Observed]| -> Result<()> {
            for v in scene_at {
                decider
                    .observe(t, env, v)
                    .with_context(|| format!("observing sample {k}"))?;
            }
            Ok(())
        };
        observe(&mut decider, 0.0, &earlier)?;
        decider
            .decide(&DecideRequest {
                given: &announced,
                ..DecideRequest::new(env, &cfg, 0.0, me, &earlier, &solver)
            })
            .with_context(|| format!("first decision of sample {k}"))?;
        observe(&mut decider, period, &vehicles)?;
        let cpu0 = thread_cpu_seconds();
        let start = std::time::Instant::now();
        let decided = decider
            .decide(&DecideRequest {
                given: &announced,
                ..DecideRequest::new(env, &cfg, period, me, &vehicles, &solver)
            })
            .with_context(|| format!("deciding sample {k}"))?;
        let (plan, restriction) = (&decided.plan, decided.plan.envelope.clone());
        held += decided.predicted.len();
        total.push(start.elapsed().as_secs_f64() * 1e3);
        cpu.push((thread_cpu_seconds() - cpu0) * 1e3);
        solve.push(plan.solution.elapsed.as_secs_f64() * 1e3);
        max_gap = max_gap.max(plan.solution.max_ne_gap());
        if plan.solution.status == Status::Optimal {
            max_gap_over_tie = max_gap_over_tie
                .max(plan.solution.max_ne_gap() / tie_tolerance(plan.solution.potential));
        }
        if plan.solution.status != Status::Optimal {
            not_optimal += 1;
        }
        if let Some(r) = restriction {
            bound += usize::from(r.bound);
            minimal_risk += usize::from(r.minimal_risk);
        }
    }
    let (t, c, s) = (sorted(total), sorted(cpu), sorted(solve));
    let out = json!({
        "game": "lane-change",
        "decision": if args.paper_planner { "paper" } else { "highway_safe" },
        "intentions": !args.paper_planner,
        "mean_held_to_prediction": held as f64 / args.samples.max(1) as f64,
        "vehicles": args.vehicles,
        "truck_share": traffic.truck_share,
        "samples": args.samples,
        "seed": args.seed,
        "median_ms": percentile(&t, 0.5),
        "p99_ms": percentile(&t, 0.99),
        "max_ms": t.last().copied().unwrap_or(f64::NAN),
        "cpu_median_ms": percentile(&c, 0.5),
        "cpu_p99_ms": percentile(&c, 0.99),
        "solve_median_ms": percentile(&s, 0.5),
        "solve_p99_ms": percentile(&s, 0.99),
        "envelope_bound": bound,
        "minimal_risk": minimal_risk,
        "not_optimal": not_optimal,
        "max_ne_gap": max_gap,
        "optimal_max_ne_gap_over_tie_tolerance": max_gap_over_tie,
    });
    if args.json {
        println!("{out}");
    } else {
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

/// `--map FILE`: load time and the time to match one pose to the map.
fn map_matching(path: &std::path::Path, args: &BenchArgs) -> Result<()> {
    use pgame::road::geometry::Point2;
    use rand::{Rng, SeedableRng};
    let t0 = Instant::now();
    let (graph, controls) = crate::maps::load_with_controls(path)?;
    let load_ms = t0.elapsed().as_secs_f64() * 1e3;
    let t1 = Instant::now();
    let conflicts = pgame::map::conflict::conflict_areas(&graph, &controls)
        .with_context(|| format!("{}", path.display()))?;
    let conflicts_ms = t1.elapsed().as_secs_f64() * 1e3;
    let lanelets = graph.lanelets();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(args.seed);
    let poses: Vec<(Point2<f64>, f64)> = (0..args.samples)
        .map(|_| {
            let l = &lanelets[rng.gen_range(0..lanelets.len())];
            let s = rng.gen_range(0.0..=l.length());
            let (p, h) = l.centre.at(s);
            let side = rng.gen_range(-0.5..=0.5) * l.width_at(s);
            (
                p + pgame::road::geometry::heading_vector(h + std::f64::consts::FRAC_PI_2) * side,
                h,
            )
        })
        .collect();
    let mut times_us = Vec::with_capacity(poses.len());
    let mut matched = 0usize;
    for (p, h) in &poses {
        let t = Instant::now();
        let m = graph.locate(*p, Some(*h), 0.5);
        times_us.push(t.elapsed().as_secs_f64() * 1e6);
        matched += usize::from(std::hint::black_box(m).is_some());
    }
    times_us.sort_by(f64::total_cmp);
    let q = |f: f64| times_us[((times_us.len() - 1) as f64 * f).round() as usize];
    let row = json!({
        "map": path.display().to_string(),
        "lanelets": lanelets.len(),
        "load_ms": load_ms,
        "conflict_areas": conflicts.len(),
        "conflict_areas_ms": conflicts_ms,
        "samples": poses.len(),
        "matched": matched,
        "locate_us_median": q(0.5),
        "locate_us_p99": q(0.99),
        "locate_us_max": q(1.0),
    });
    if args.json {
        println!("{row}");
    } else {
        println!(
            "{}: {} lanelets, loaded in {load_ms:.1} ms; {} conflict areas in {conflicts_ms:.1} ms; {} poses, {matched} matched, locate median {:.2} us, p99 {:.2} us, max {:.2} us",
            path.display(), lanelets.len(), conflicts.len(), poses.len(), q(0.5), q(0.99), q(1.0)
        );
    }
    Ok(())
}

/// `--decision --map FILE`: the ego's whole decision (envelope, game building, exact solve) on
/// a drawn route of the map, among the `--vehicles` vehicles nearest to it (the ego counted),
/// each sample a route and its traffic drawn from `--seed` + sample.
fn map_decision(path: &std::path::Path, args: &BenchArgs) -> Result<()> {
    use pgame::planner::decider::{DecideRequest, Decider};
    use pgame::planner::intentions::Intentions;
    use pgame::sim::map_traffic::{on_map, MapTraffic, RouteChoice};
    use pgame::sim::recorded::EgoDriver;
    use pgame::sim::PlannerConfig;
    if args.vehicles == 0 {
        bail!("--vehicles must be >= 1");
    }
    let graph = crate::maps::load(path)?;
    let cfg = PlannerConfig::highway_safe();
    let solver = ExactPfo {
        time_budget: Some(Duration::from_millis(args.budget_ms)),
        ..ExactPfo::default()
    };
    let (mut total, mut cpu) = (Vec::new(), Vec::new());
    let mut in_game = Vec::new();
    for k in 0..args.samples as u64 {
        let spec = MapTraffic {
            route: RouteChoice::Random,
            // Dense enough that the route holds --vehicles vehicles near the ego.
            density: 60.0,
            duration: 30.0,
            seed: args.seed.wrapping_add(k),
            driver: EgoDriver::Planner,
        };
        let run = on_map(&graph, &spec, &cfg).with_context(|| format!("sample {k}"))?;
        let world = run
            .scenario
            .build_world(Default::default())
            .with_context(|| format!("sample {k}"))?;
        let me = world.ego();
        let mut observed = world.observed();
        let ego_at = observed
            .iter()
            .find(|o| o.id == me)
            .map(|o| pgame::planner::scene::position(&o.kinematics))
            .context("the ego is in its world")?;
        let dist = |o: &pgame::planner::Observed| {
            let (x, y) = pgame::planner::scene::position(&o.kinematics);
            (x - ego_at.0).hypot(y - ego_at.1)
        };
        observed.sort_by(|a, b| dist(a).total_cmp(&dist(b)));
        observed.truncate(args.vehicles);
        let env = world.env();
        let mut decider = Decider::new(Some(Intentions::default()));
        for v in &observed {
            decider
                .observe(0.0, env, v)
                .with_context(|| format!("sample {k}"))?;
        }
        let announced = |_| false;
        let cpu0 = thread_cpu_seconds();
        let start = Instant::now();
        let decided = decider
            .decide(&DecideRequest {
                given: &announced,
                ..DecideRequest::new(env, &cfg, 0.0, me, &observed, &solver)
            })
            .with_context(|| format!("deciding sample {k}"))?;
        total.push(start.elapsed().as_secs_f64() * 1e3);
        cpu.push((thread_cpu_seconds() - cpu0) * 1e3);
        in_game.push(observed.len());
        std::hint::black_box(decided);
    }
    let (t, c) = (sorted(total), sorted(cpu));
    let out = json!({
        "map": path.display().to_string(),
        "decision": "highway_safe",
        "vehicles": args.vehicles,
        "mean_vehicles_present": in_game.iter().sum::<usize>() as f64 / in_game.len().max(1) as f64,
        "samples": args.samples,
        "seed": args.seed,
        "median_ms": percentile(&t, 0.5),
        "p99_ms": percentile(&t, 0.99),
        "max_ms": t.last().copied().unwrap_or(f64::NAN),
        "cpu_median_ms": percentile(&c, 0.5),
        "cpu_p99_ms": percentile(&c, 0.99),
    });
    if args.json {
        println!("{out}");
    } else {
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}
