//! `pgame simulate`: run one scenario episode and write its summary, log and figures.

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use pgame::game::Environment;
use pgame::planner::control::{ActuatorParams, PurePursuitParams};
use pgame::sim::replay::{file_name, samples_to_csv, tracks_from_log};
use pgame::sim::scenario::RunOptions;
use pgame::sim::world::CommandPlant;
use pgame::sim::{run_episode, Scenario, SolverKind};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, ValueEnum)]
pub enum SolverArg {
    /// Potential function optimisation.
    Pfo,
    /// Best-response dynamics.
    Brd,
}

/// How the ego follows its decisions.
#[derive(Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum EgoPlantArg {
    /// The lane driver executes the lane choice (the paper's law).
    LaneDriver,
    /// A kinematic bicycle applying the planner's control-rate commands (pure pursuit on the
    /// planned path at 20 Hz) through an actuator with latency, clamps and a rate limit.
    Command,
}

#[derive(Args)]
pub struct SimulateArgs {
    /// How the ego moves: `lane-driver` (default) or `command`.
    #[arg(
        long,
        value_enum,
        default_value = "lane-driver",
        conflicts_with = "map"
    )]
    ego_plant: EgoPlantArg,
    /// `--ego-plant command`: delay from command to effect, s.
    #[arg(long, default_value_t = 0.0, conflicts_with = "map")]
    command_latency: f64,
    /// The ego's centre of mass to front axle, m (default: the scenario's game bicycle): the
    /// command plant's and the game's model (as `vehicle.lf` on both ROS nodes).
    #[arg(long, conflicts_with = "map")]
    vehicle_lf: Option<f64>,
    /// The ego's centre of mass to rear axle, m (default: the scenario's game bicycle): the
    /// command plant's and the game's model (as `vehicle.lr` on both ROS nodes).
    #[arg(long, conflicts_with = "map")]
    vehicle_lr: Option<f64>,
    /// Scenario file (params/scenarios/*.yaml).
    #[arg(long, required_unless_present = "map", conflicts_with = "map")]
    scenario: Option<PathBuf>,
    /// Simulate on a map instead (`.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE): the
    /// ego on a route of the map among IDM/MOBIL traffic; writes summary.json, log.csv,
    /// scenario.yaml and figures.
    #[command(flatten)]
    pub map: crate::simulate_map::MapArgs,
    /// Output directory (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Equilibrium seeker of the `ne` vehicles (default: the scenario's `solver`).
    #[arg(long, value_enum, conflicts_with = "map")]
    solver: Option<SolverArg>,
    /// Seed of the random behaviours (default: the scenario's `seed`).
    #[arg(long)]
    seed: Option<u64>,
    /// Simulated time in seconds (default: the scenario's `duration`).
    #[arg(long)]
    duration: Option<f64>,
    /// Also write animation.gif of the whole episode.
    #[arg(long, conflicts_with = "map")]
    animate: bool,
    /// Leave the wall-clock decision times out of summary.json (they stay in timing.json), so
    /// that summary.json is byte-identical between runs.
    #[arg(long)]
    reproducible: bool,
    /// Skip the PNG figures.
    #[arg(long)]
    no_figures: bool,
    /// Also write the run's traffic as replay files into DIR (created if missing): one
    /// `vehicle_<id>.csv` per vehicle but the ego, for `behaviour: {replay: {file: ...}}`,
    /// so that the recorded traffic can meet a different ego.
    #[arg(long, value_name = "DIR", conflicts_with = "map")]
    record_replay: Option<PathBuf>,
    /// Also write the run as an MCAP file (ROS 2 schemas, CDR messages: /clock, /ego/state,
    /// /traffic/vehicles) for `ros2 bag play` and Foxglove.
    #[cfg(feature = "mcap")]
    #[arg(long, value_name = "FILE", conflicts_with = "map")]
    mcap: Option<PathBuf>,
    /// Also serve the run as it goes on the live view (the planner node's: Foxglove WebSocket
    /// protocol, channels /live/scene, /live/status, /live/command), stepping at wall-clock
    /// rate (`--live-rate`). Needs the cargo feature `live`.
    #[arg(long, conflicts_with = "map")]
    live: bool,
    /// `--live`: TCP port of the live view (0: any free port, printed).
    #[arg(long, default_value_t = 8765, requires = "live")]
    live_port: u16,
    /// `--live`: address the live view listens on (0.0.0.0 for every interface).
    #[arg(long, default_value = "127.0.0.1", requires = "live")]
    live_host: String,
    /// `--live`: simulated seconds per wall-clock second (1 = real time).
    #[arg(long, default_value_t = 1.0, requires = "live")]
    live_rate: f64,
}

/// The episode, stepped at `rate` simulated seconds per wall-clock second, each step served
/// on the live view on `host:port` (src/ros/live_sim.rs).
#[cfg(feature = "live")]
fn run_live(
    world: &mut pgame::sim::World,
    duration: f64,
    solver: &str,
    (host, port, rate): (&str, u16, f64),
) -> Result<pgame::sim::Episode> {
    use pgame::ros::live::LiveView;
    use pgame::ros::live_sim::step_messages;
    use std::time::{Duration, Instant};
    if !(rate.is_finite() && rate > 0.0 && rate <= 1000.0) {
        anyhow::bail!("--live-rate must be in (0, 1000] simulated seconds per second, got {rate}");
    }
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()?;
    let view = rt
        .block_on(LiveView::start("pgame simulate", host, port))
        .map_err(|e| anyhow::anyhow!("--live: {e}"))?;
    log::info!(
        "live view: Foxglove WebSocket on ws://{host}:{} (/live/scene, /live/status, /live/command), {rate}x real time",
        view.port()
    );
    let dt = world.config().sim_dt;
    let n = (duration / dt).round() as u64;
    let (start, mut decisions) = (Instant::now(), 0u64);
    let mut steps = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let record = world.step()?;
        let m = step_messages(world, &record, decisions, solver);
        if let Some((markers, path, status)) = &m.decision {
            view.decision(markers, path, status);
            decisions += 1;
        }
        view.command(&m.command);
        steps.push(record);
        let due = start + Duration::from_secs_f64(world.time() / rate);
        std::thread::sleep(due.saturating_duration_since(Instant::now()));
    }
    drop(view);
    rt.shutdown_timeout(Duration::from_millis(300));
    Ok(pgame::sim::Episode {
        ego: world.ego(),
        sim_dt: dt,
        steps,
    })
}

/// The simulator's command-driven ego: the game's bicycle (the vehicle the planner knows),
/// the default actuator with `latency`, pure pursuit every integration step (20 Hz at
/// 0.05 s).
pub fn command_plant(world: &pgame::sim::World, latency: f64) -> Result<CommandPlant> {
    let bicycle = world.config().planner.game.bicycle;
    let actuator = ActuatorParams {
        latency,
        ..ActuatorParams::default()
    };
    if let Some((name, why)) = actuator.invalid_field() {
        anyhow::bail!("--command-{name}: {why}");
    }
    let steps = (0.05 / world.config().sim_dt).round().max(1.0) as u64;
    Ok(CommandPlant::tracking(
        bicycle,
        actuator,
        PurePursuitParams::default(),
        steps,
    ))
}

/// Writes every vehicle of `log` (a `log.csv`) but the ego as a replay file into `dir`;
/// returns how many.
fn record_replay(log: &str, ego: u32, dir: &Path) -> Result<usize> {
    let tracks = tracks_from_log(log).context("converting log.csv to replay files")?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut n = 0;
    for (id, samples) in tracks.iter().filter(|(id, _)| **id != ego) {
        let p = dir.join(file_name(*id));
        std::fs::write(&p, samples_to_csv(samples))
            .with_context(|| format!("writing {}", p.display()))?;
        n += 1;
    }
    Ok(n)
}

pub fn run(args: SimulateArgs) -> Result<()> {
    let Some(scenario_path) = &args.scenario else {
        return crate::simulate_map::run(
            &args.map,
            &args.out,
            args.seed,
            args.duration,
            args.no_figures,
        );
    };
    let mut scenario = Scenario::load(scenario_path)?;
    // The planner knows its vehicle: the game models the ego (and, the model being common,
    // every agent) with the given geometry, as the ROS planner's `vehicle.*` do.
    for (name, v) in [
        ("--vehicle-lf", args.vehicle_lf),
        ("--vehicle-lr", args.vehicle_lr),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0 && v <= 10.0) {
                anyhow::bail!("{name} must be in (0, 10] m, got {v}");
            }
        }
    }
    let bicycle = &mut scenario.game.bicycle;
    bicycle.lf = args.vehicle_lf.unwrap_or(bicycle.lf);
    bicycle.lr = args.vehicle_lr.unwrap_or(bicycle.lr);
    let opts = RunOptions {
        solver: args.solver.map(|s| match s {
            SolverArg::Pfo => SolverKind::Pfo,
            SolverArg::Brd => SolverKind::Brd,
        }),
        seed: args.seed,
    };
    let duration = args.duration.unwrap_or(scenario.duration);
    if !(duration.is_finite() && duration > 0.0) {
        anyhow::bail!("--duration must be a positive number of seconds, got {duration}");
    }
    #[cfg(feature = "live")]
    let solver = opts.solver.unwrap_or(scenario.solver).name();
    let mut world = scenario.build_world(opts)?;
    if args.ego_plant == EgoPlantArg::Command {
        let plant = command_plant(&world, args.command_latency)?;
        world.set_ego_plant(plant);
    }
    let env = world.env().clone();
    let episode = if args.live {
        #[cfg(feature = "live")]
        {
            let live = (args.live_host.as_str(), args.live_port, args.live_rate);
            run_live(&mut world, duration, solver, live)
                .with_context(|| format!("simulating scenario '{}'", scenario.name))?
        }
        #[cfg(not(feature = "live"))]
        anyhow::bail!(
            "--live: this pgame is built without the cargo feature `live` (the live view); \
             build it with: cargo build --release --locked --features live --bin pgame"
        )
    } else {
        run_episode(&mut world, duration)
            .with_context(|| format!("simulating scenario '{}'", scenario.name))?
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let timing = episode.timing();
    let mut summary = episode.summary();
    if !args.reproducible {
        summary = summary.with_timing(&timing);
    }
    let write = |name: &str, text: String| -> Result<()> {
        let p = args.out.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))
    };
    write(
        "summary.json",
        serde_json::to_string_pretty(&summary)? + "\n",
    )?;
    write("timing.json", serde_json::to_string_pretty(&timing)? + "\n")?;
    let log = episode.to_csv();
    if let Some(dir) = &args.record_replay {
        let n = record_replay(&log, episode.ego.0, dir)?;
        log::info!("wrote {n} replay files to {}", dir.display());
    }
    write("log.csv", log)?;
    if episode.has_beliefs() {
        write("beliefs.csv", episode.beliefs_csv())?;
    }
    if episode.has_envelope() {
        write("envelope.csv", episode.envelope_csv())?;
    }
    #[cfg(feature = "mcap")]
    if let Some(p) = &args.mcap {
        let f = std::fs::File::create(p).with_context(|| format!("creating {}", p.display()))?;
        let n = pgame::ros::mcap_log::write_episode(
            std::io::BufWriter::new(f),
            &episode,
            world.vehicles(),
        )
        .with_context(|| format!("writing {}", p.display()))?;
        log::info!("wrote {} ({n} messages)", p.display());
    }
    if !args.no_figures {
        let figs = pgame::plot::figures(&env, &episode, &args.out).context("drawing figures")?;
        for f in figs {
            log::info!("wrote {}", f.display());
        }
    }
    if args.animate {
        let p = args.out.join("animation.gif");
        pgame::plot::animation(&env, &episode, &p).context("writing animation.gif")?;
        log::info!("wrote {}", p.display());
    }
    let lane = match env {
        Environment::Highway(_) => format!(
            ", lane changes {:?}, final lane {:?}",
            summary
                .ego_lane_changes
                .iter()
                .map(|c| format!("{}->{} at {:.2} s", c.from_lane, c.to_lane, c.time))
                .collect::<Vec<_>>(),
            summary.ego_final_lane
        ),
        Environment::Intersection(_) => String::new(),
    };
    println!(
        "{}: {} collisions, {} off-road steps, ego mean speed {:.2} m/s{}, decision ms median {:.3} max {:.3}",
        scenario.name,
        summary.collision_count,
        summary.off_road_steps,
        summary.ego_mean_speed,
        lane,
        timing.decision_ms_median.unwrap_or(f64::NAN),
        timing.decision_ms_max.unwrap_or(f64::NAN),
    );
    Ok(())
}
