//! `pgame study --junction-map MAP`: the ego through a junction of a map among IDM drivers
//! obeying its rules, the planner and the IDM baseline over the same situations (see
//! `pgame::study::junction`).

use super::args::{prepare_out_dir, StudyArgs};
use anyhow::{bail, Context, Result};
use pgame::map::conflict::conflict_areas;
use pgame::map::junction::{junction, JunctionParams};
use pgame::sim::Scenario;
use pgame::study::junction::{
    paired_times, summarise, JunctionColumn, JunctionConfig, JunctionEgo, JunctionEpisode,
    JunctionStudy,
};
use serde::Serialize;
use std::fmt::Write as _;

#[derive(Serialize)]
struct Table<'a> {
    map: String,
    junction: usize,
    /// Junctions the map has (groups of lanelets meeting in conflict areas).
    junctions: usize,
    routes: Vec<String>,
    /// Pairs of routes whose order the map's rules fix.
    ruled_pairs: usize,
    /// Largest distance between a route's fitted path and the map's centreline, m.
    fit_error: f64,
    seed: u64,
    first: u64,
    episodes: usize,
    columns: &'a [JunctionColumn],
    /// Situations both egos got through, and their mean times through the junction, s.
    paired: (usize, f64, f64),
}

pub fn run(args: &StudyArgs) -> Result<()> {
    let Some(map) = args.junction_map.as_ref() else {
        bail!("--junction-map is required");
    };
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1 (got 0)");
    }
    let Some(out) = args.out.as_ref() else {
        bail!("--out is required");
    };
    let (graph, controls) = crate::maps::load_with_controls(map)?;
    let areas = conflict_areas(&graph, &controls)
        .with_context(|| format!("{}: conflict areas", map.display()))?;
    let j = junction(&graph, &areas, args.junction, &JunctionParams::default())
        .with_context(|| format!("{}: junction {}", map.display(), args.junction))?;
    let ix = &j.intersection;
    let ruled_pairs = ix
        .routes()
        .iter()
        .flat_map(|a| ix.routes().iter().map(move |b| (a, b)))
        .filter(|(a, b)| a.index() < b.index() && ix.gives_way(a, b).is_some())
        .count();
    let base_text = std::fs::read_to_string(&args.scenario)
        .with_context(|| format!("reading {}", args.scenario.display()))?;
    let base = Scenario::parse(&base_text)
        .with_context(|| format!("reading {}", args.scenario.display()))?;
    let mut cfg = JunctionConfig::default();
    if let Some(n) = args.vehicles {
        cfg.vehicles = n;
    }
    if let Some(d) = args.duration {
        cfg.duration = d;
    }
    if let Some(path) = &args.envelope {
        let t =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        cfg.envelope =
            serde_saphyr::from_str(&t).with_context(|| format!("reading {}", path.display()))?;
    }
    let routes: Vec<String> = j.intersection.routes().iter().map(|r| r.name()).collect();
    let study = JunctionStudy::new(j.intersection.clone(), &graph, &j.lanelets, base, cfg)?;
    prepare_out_dir(out)?;
    let egos = JunctionEgo::ALL;
    let (result, timing) = super::columns::run_with_progress(
        "junction",
        args.jobs,
        egos.len() * args.episodes,
        |progress| study.run(&egos, args.first, args.episodes, args.seed, progress),
    )?;
    let columns: Vec<JunctionColumn> = egos
        .iter()
        .zip(&result)
        .map(|(e, eps)| summarise(*e, eps))
        .collect();
    let table = Table {
        map: map.display().to_string(),
        junction: args.junction,
        junctions: j.junctions,
        routes,
        ruled_pairs,
        fit_error: j.fit_error,
        seed: args.seed,
        first: args.first,
        episodes: args.episodes,
        columns: &columns,
        paired: paired_times(&result[0], &result[1]),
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
        "Junction {} of {} ({} junctions), {} routes, {} pairs ordered by its rules, fit {:.2} m; seed {}, situations {}..{}\n",
        t.junction,
        t.map,
        t.junctions,
        t.routes.len(),
        t.ruled_pairs,
        t.fit_error,
        t.seed,
        t.first,
        t.first + t.episodes as u64
    );
    let _ = writeln!(s, "| ego | episodes | ego collisions | at fault (95 % CI) | traffic collisions | through | mean time through (SE) | hard brakes |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for c in t.columns {
        let ci = c
            .ego_at_fault_interval
            .map_or(String::new(), |i| format!(" [{:.4}, {:.4}]", i.low, i.high));
        let time = match (c.mean_time_through, c.time_through_std_error) {
            (Some(m), Some(se)) => format!("{m:.2} s ({se:.2})"),
            (Some(m), None) => format!("{m:.2} s"),
            _ => "-".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {}{} | {} | {} | {} | {} |",
            c.ego.name(),
            c.episodes,
            c.ego_collisions,
            c.ego_at_fault,
            ci,
            c.traffic_collisions,
            c.completed,
            time,
            c.hard_brakes
        );
    }
    let (n, a, b) = t.paired;
    let _ = writeln!(
        s,
        "\nSituations both got through: {n}; mean time through: planner {a:.2} s, idm {b:.2} s."
    );
    s
}

fn episodes_csv(result: &[Vec<JunctionEpisode>]) -> String {
    let mut s = String::from("ego,situation,route,time_through,collision_with,collision_time,ego_at_fault,traffic_collisions,ego_mean_speed,decisions,hard_brakes\n");
    for eps in result {
        for e in eps {
            let (with, time, fault) = e.collision.map_or(
                (String::new(), String::new(), String::new()),
                |(o, t, f)| (o.to_string(), format!("{t:.2}"), f.to_string()),
            );
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{:.3},{},{}",
                e.ego.name(),
                e.situation,
                e.ego_route,
                e.time_through.map_or(String::new(), |t| format!("{t:.2}")),
                with,
                time,
                fault,
                e.traffic_collisions,
                e.ego_mean_speed,
                e.decisions,
                e.hard_brakes
            );
        }
    }
    s
}
