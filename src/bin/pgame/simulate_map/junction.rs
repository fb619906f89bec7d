//! `pgame simulate --map FILE --junction N`: one episode of the junction study
//! (`pgame::study::junction`) on junction N of the map; writes summary.json, log.csv and
//! figures.

use super::MapArgs;
use crate::replay::EgoArg;
use anyhow::{Context, Result};
use pgame::map::conflict::conflict_areas;
use pgame::map::junction::{junction as map_junction, JunctionParams};
use pgame::road::geometry::Point2;
use pgame::sim::{Episode, Scenario};
use pgame::study::junction::{JunctionConfig, JunctionEgo, JunctionStudy};
use serde::Serialize;
use std::path::Path;

/// The game settings of the paper's intersection scenario, which the junction study plays.
const INTERSECTION_SCENARIO: &str = include_str!("../../../../params/scenarios/intersection.yaml");
/// A vehicle's centre this far outside every lanelet of the map still counts as on it, m.
const ON_MAP_TOLERANCE: f64 = 0.3;

/// `summary.json` of a junction run.
#[derive(Serialize)]
struct JunctionSummary {
    map: String,
    junction: usize,
    /// `planner` or `idm`.
    ego: &'static str,
    seed: u64,
    situation: u64,
    route: String,
    route_lanelets: Vec<i64>,
    /// s
    duration: f64,
    /// Collisions of the ego (the run stops at the first) and between two other vehicles.
    collision_count: usize,
    ego_collisions: usize,
    ego_at_fault_collisions: usize,
    traffic_collisions: usize,
    /// Ego steps with its centre on no lanelet of the map (its route's lanelets are the map's
    /// centrelines fitted to 0.1 m).
    off_road_steps: usize,
    ego_mean_speed: f64,
    junctions_crossed: usize,
    ego_route_completed: bool,
    /// s
    time_through: Option<f64>,
    decisions: usize,
    /// Decisions braking at the action set's strongest while moving.
    hard_brakes: usize,
}

#[allow(clippy::too_many_arguments)]
pub fn run(
    path: &Path,
    n: usize,
    args: &MapArgs,
    out: &Path,
    seed: Option<u64>,
    duration: Option<f64>,
    no_figures: bool,
) -> Result<()> {
    let (graph, controls) = crate::maps::load_with_controls(path)?;
    let areas = conflict_areas(&graph, &controls)
        .with_context(|| format!("{}: conflict areas", path.display()))?;
    let j = map_junction(&graph, &areas, n, &JunctionParams::default())
        .with_context(|| format!("{}: junction {n}", path.display()))?;
    let base = Scenario::parse(INTERSECTION_SCENARIO).context("the built-in intersection game")?;
    let mut cfg = JunctionConfig::default();
    if let Some(d) = duration {
        cfg.duration = d;
    }
    let study = JunctionStudy::new(j.intersection.clone(), &graph, &j.lanelets, base, cfg)?;
    let ego = match args.ego {
        EgoArg::Planner => JunctionEgo::Planner,
        EgoArg::IdmMobil => JunctionEgo::Idm,
    };
    let seed = seed.unwrap_or(0);
    let (ep, steps) = study.episode_with_steps(ego, seed, args.situation)?;
    let sc = study.scenario(ego, seed, args.situation)?;
    let ego_id = pgame::game::AgentId(sc.ego);
    let off_road_steps = steps
        .iter()
        .filter_map(|r| r.vehicles.iter().find(|v| v.id == ego_id))
        .filter(|v| {
            graph
                .locate(Point2::new(v.x, v.y), Some(v.heading), ON_MAP_TOLERANCE)
                .is_none()
        })
        .count();
    let route = study
        .intersection()
        .route_by_name(&ep.ego_route)
        .context("the ego's route")?;
    let summary = JunctionSummary {
        map: path.display().to_string(),
        junction: n,
        ego: ego.name(),
        seed,
        situation: args.situation,
        route: ep.ego_route.clone(),
        route_lanelets: j
            .lanelets
            .get(route.index())
            .map(|ids| ids.iter().map(|id| id.0).collect())
            .unwrap_or_default(),
        duration: steps.last().map_or(0.0, |r| r.time + sc.sim_dt),
        collision_count: usize::from(ep.collision.is_some()) + ep.traffic_collisions,
        ego_collisions: usize::from(ep.collision.is_some()),
        ego_at_fault_collisions: usize::from(ep.collision.is_some_and(|c| c.2)),
        traffic_collisions: ep.traffic_collisions,
        off_road_steps,
        ego_mean_speed: ep.ego_mean_speed,
        junctions_crossed: usize::from(ep.time_through.is_some()),
        ego_route_completed: ep.time_through.is_some(),
        time_through: ep.time_through,
        decisions: ep.decisions,
        hard_brakes: ep.hard_brakes,
    };
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let write = |name: &str, text: String| -> Result<()> {
        let p = out.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))
    };
    write(
        "summary.json",
        serde_json::to_string_pretty(&summary)? + "\n",
    )?;
    let episode = Episode {
        ego: ego_id,
        sim_dt: sc.sim_dt,
        steps,
    };
    write("log.csv", episode.to_csv())?;
    if !no_figures {
        let env = pgame::game::Environment::Intersection(study.intersection().clone());
        for f in pgame::plot::figures(&env, &episode, out).context("drawing figures")? {
            log::info!("wrote {}", f.display());
        }
    }
    println!(
        "{} junction {n} ({}, seed {seed}, situation {}): route {}; {} collisions ({} ego at \
         fault), {} ego off-map steps, ego mean speed {:.2} m/s, {}",
        path.display(),
        summary.ego,
        args.situation,
        summary.route,
        summary.collision_count,
        summary.ego_at_fault_collisions,
        summary.off_road_steps,
        summary.ego_mean_speed,
        match summary.time_through {
            Some(t) => format!("through the junction in {t:.1} s"),
            None => "not through the junction".into(),
        },
    );
    Ok(())
}
