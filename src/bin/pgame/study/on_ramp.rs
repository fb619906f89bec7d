//! `pgame study --on-ramp-map MAP`: the ego on an acceleration lane of a map merging into
//! motorway traffic before the lane ends, the planner and the IDM/MOBIL baseline over the
//! same situations (see `pgame::study::on_ramp`).

use super::args::{prepare_out_dir, StudyArgs};
use anyhow::{bail, Context, Result};
use pgame::study::on_ramp::{
    summarise, MergeColumn, MergeConfig, MergeEgo, MergeEpisode, MergeStudy,
};
use serde::Serialize;
use std::fmt::Write as _;

#[derive(Serialize)]
struct Table<'a> {
    map: String,
    on_ramp: usize,
    /// The acceleration lane's lanelets, and the lanelet it merges into.
    ramp_lanelets: Vec<i64>,
    target: i64,
    /// m
    ramp_length: f64,
    config: MergeConfig,
    seed: u64,
    first: u64,
    episodes: usize,
    columns: &'a [MergeColumn],
}

pub fn run(args: &StudyArgs) -> Result<()> {
    let Some(map) = args.on_ramp_map.as_ref() else {
        bail!("--on-ramp-map is required");
    };
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1 (got 0)");
    }
    let Some(out) = args.out.as_ref() else {
        bail!("--out is required");
    };
    let graph = crate::maps::load(map)?;
    let mut cfg = MergeConfig::default();
    if let Some(d) = args.duration {
        cfg.duration = d;
    }
    let study = MergeStudy::new(&graph, args.on_ramp, cfg)
        .with_context(|| format!("{}: on-ramp {}", map.display(), args.on_ramp))?;
    prepare_out_dir(out)?;
    let egos = MergeEgo::ALL;
    let (result, timing) = super::columns::run_with_progress(
        "on-ramp",
        args.jobs,
        egos.len() * args.episodes,
        |progress| study.run(&egos, args.first, args.episodes, args.seed, progress),
    )?;
    let columns: Vec<MergeColumn> = egos
        .iter()
        .zip(&result)
        .map(|(e, eps)| summarise(*e, eps))
        .collect();
    let ramp = study.ramp();
    let table = Table {
        map: map.display().to_string(),
        on_ramp: args.on_ramp,
        ramp_lanelets: ramp.lanelets.iter().map(|id| id.0).collect(),
        target: ramp.target.0,
        ramp_length: ramp.length,
        config: cfg,
        seed: args.seed,
        first: args.first,
        episodes: args.episodes,
        columns: &columns,
    };
    super::columns::write_outputs(
        out,
        &markdown(&table),
        &table,
        &episodes_csv(&result),
        (egos.len(), args.episodes),
        timing,
    )
}

fn markdown(t: &Table<'_>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "On-ramp {} of {}: acceleration lane {:?} ({:.0} m) into lanelet {}; traffic {}-{} veh/km/lane; seed {}, situations {}..{}\n",
        t.on_ramp,
        t.map,
        t.ramp_lanelets,
        t.ramp_length,
        t.target,
        t.config.density.0,
        t.config.density.1,
        t.seed,
        t.first,
        t.first + t.episodes as u64
    );
    let _ = writeln!(s, "| ego | episodes | merged before the lane ends (95 % CI) | mean time to merge (SE) | ego collisions | at fault (95 % CI) | traffic collisions | ego off-map steps | mean speed (SE) | hard brakes (minimal-risk) |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    let ci = |i: &Option<pgame::study::confidence::Interval>| {
        i.map_or(String::new(), |i| format!(" [{:.4}, {:.4}]", i.low, i.high))
    };
    for c in t.columns {
        let time = match (c.mean_merge_time, c.merge_time_std_error) {
            (Some(m), Some(se)) => format!("{m:.2} s ({se:.2})"),
            (Some(m), None) => format!("{m:.2} s"),
            _ => "-".into(),
        };
        let speed = c
            .mean_speed_std_error
            .map_or(format!("{:.2}", c.mean_speed), |se| {
                format!("{:.2} ({se:.2})", c.mean_speed)
            });
        let _ = writeln!(
            s,
            "| {} | {} | {}{} | {} | {} | {}{} | {} | {} | {} | {} ({}) |",
            c.ego.name(),
            c.episodes,
            c.merged,
            ci(&c.merged_interval),
            time,
            c.ego_collisions,
            c.ego_at_fault,
            ci(&c.ego_at_fault_interval),
            c.traffic_collisions,
            c.off_road_steps,
            speed,
            c.hard_brakes,
            c.hard_brakes_minimal_risk
        );
    }
    s
}

fn episodes_csv(result: &[Vec<MergeEpisode>]) -> String {
    let mut s = String::from("ego,situation,density,traffic_vehicles,merge_time,merge_margin,collision_time,collision_blame,ego_at_fault,traffic_collisions,off_road_steps,ego_mean_speed,route_completed,decisions,hard_brakes,hard_brakes_minimal_risk,hard_brake_causes\n");
    let opt = |v: Option<f64>| v.map_or(String::new(), |t| format!("{t:.2}"));
    for eps in result {
        for e in eps {
            let _ = writeln!(
                s,
                "{},{},{:.2},{},{},{},{},{},{},{},{},{:.3},{},{},{},{},{}",
                e.ego.name(),
                e.situation,
                e.density,
                e.traffic_vehicles,
                opt(e.merge_time),
                opt(e.merge_margin),
                opt(e.collision_time),
                e.collision_blame.unwrap_or(""),
                e.ego_at_fault,
                e.traffic_collisions,
                e.off_road_steps,
                e.ego_mean_speed,
                e.route_completed,
                e.decisions,
                e.hard_brakes,
                e.hard_brakes_minimal_risk,
                e.hard_brake_causes
            );
        }
    }
    s
}
