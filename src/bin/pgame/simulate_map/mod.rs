//! `pgame simulate --map FILE`: the ego on a route of a map among IDM/MOBIL traffic; writes
//! summary.json, log.csv, the simulator scenario it ran and figures.

use crate::replay::EgoArg;
use anyhow::{Context, Result};
use clap::Args;
use pgame::road::geometry::Point2;
use pgame::sim::map_traffic::{MapTraffic, RouteChoice};
use pgame::sim::recorded::EgoDriver;
use pgame::sim::Episode;
use pgame::study::on_map::simulate;
use std::path::{Path, PathBuf};

mod junction;

/// Simulated time of a map run unless `--duration` says otherwise, s.
const DEFAULT_DURATION: f64 = 60.0;

#[derive(Args)]
pub struct MapArgs {
    /// Map file: `.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE.
    #[arg(long, value_name = "FILE")]
    pub map: Option<PathBuf>,
    /// `--map`: traffic density, vehicles per km and lane.
    #[arg(
        long,
        default_value_t = 20.0,
        requires = "map",
        allow_negative_numbers = true
    )]
    traffic_density: f64,
    /// `--map`: who drives the ego.
    #[arg(long, value_enum, default_value = "planner", requires = "map")]
    ego: EgoArg,
    /// `--map`: the ego's route starts on the lanelet under this point (map coordinates, m;
    /// with --start-y, --goal-x, --goal-y; default: a route drawn from --seed).
    #[arg(long, requires_all = ["start_y", "goal_x", "goal_y", "map"], allow_negative_numbers = true)]
    start_x: Option<f64>,
    #[arg(long, requires = "start_x", allow_negative_numbers = true)]
    start_y: Option<f64>,
    /// `--map`: the ego's route ends on the lanelet under this point (with --goal-y).
    #[arg(long, requires = "start_x", allow_negative_numbers = true)]
    goal_x: Option<f64>,
    #[arg(long, requires = "start_x", allow_negative_numbers = true)]
    goal_y: Option<f64>,
    /// `--map`: drive one junction of the map instead of a route's carriageway: junction N
    /// (0: the one with the most lanelets), the ego and four IDM drivers obeying its rules
    /// placed as situation --situation of --seed of `pgame study --junction-map`.
    #[arg(long, value_name = "N", requires = "map", conflicts_with_all = ["start_x", "traffic_density"])]
    junction: Option<usize>,
    /// `--junction`: which situation of the seed.
    #[arg(long, default_value_t = 0, requires = "junction")]
    situation: u64,
}

pub fn run(
    args: &MapArgs,
    out: &Path,
    seed: Option<u64>,
    duration: Option<f64>,
    no_figures: bool,
) -> Result<()> {
    let Some(path) = &args.map else {
        anyhow::bail!("give --scenario FILE or --map FILE");
    };
    if let Some(n) = args.junction {
        return junction::run(path, n, args, out, seed, duration, no_figures);
    }
    let graph = crate::maps::load(path)?;
    let route = match (args.start_x, args.start_y, args.goal_x, args.goal_y) {
        (Some(sx), Some(sy), Some(gx), Some(gy)) => RouteChoice::Between {
            start: Point2::new(sx, sy),
            goal: Point2::new(gx, gy),
        },
        _ => RouteChoice::Random,
    };
    let spec = MapTraffic {
        route,
        density: args.traffic_density,
        duration: duration.unwrap_or(DEFAULT_DURATION),
        seed: seed.unwrap_or(0),
        driver: match args.ego {
            EgoArg::Planner => EgoDriver::Planner,
            EgoArg::IdmMobil => EgoDriver::IdmMobil,
        },
    };
    let sim =
        simulate(&graph, &spec).with_context(|| format!("simulating on {}", path.display()))?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let write = |name: &str, text: String| -> Result<()> {
        let p = out.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))
    };
    write(
        "summary.json",
        serde_json::to_string_pretty(&sim.summary)? + "\n",
    )?;
    write(
        "scenario.yaml",
        serde_saphyr::to_string(&sim.run.scenario).context("writing the scenario as YAML")?,
    )?;
    let episode = Episode {
        ego: pgame::game::AgentId(sim.run.scenario.ego),
        sim_dt: sim.run.scenario.sim_dt,
        steps: sim.steps.clone(),
    };
    write("log.csv", episode.to_csv())?;
    if !no_figures {
        let env = sim.run.scenario.environment().context("the run's road")?;
        let figs = pgame::plot::figures(&env, &episode, out).context("drawing figures")?;
        for f in figs {
            log::info!("wrote {}", f.display());
        }
    }
    let s = &sim.summary;
    println!(
        "{} ({}, seed {}): route of {:.0} m over {} lanelets, {} traffic vehicles; {} collisions \
         ({} ego at fault), {} ego off-map steps, ego mean speed {:.2} m/s, {} forks crossed, \
         route {}, {} hard brakes ({} minimal-risk)",
        path.display(),
        s.ego,
        s.seed,
        s.route_length,
        s.route.len(),
        s.traffic_vehicles,
        s.collision_count,
        s.ego_at_fault_collisions,
        s.off_road_steps,
        s.ego_mean_speed,
        s.junctions_crossed,
        match s.route_completed_time {
            Some(t) => format!("completed at {t:.1} s"),
            None => "not completed".into(),
        },
        s.hard_brakes,
        s.hard_brakes_minimal_risk,
    );
    Ok(())
}
