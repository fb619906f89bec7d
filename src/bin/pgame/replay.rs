//! `pgame replay`: a CommonRoad scenario's planning problem driven through its recorded
//! traffic; writes result.json, log.csv, the CommonRoad solution file, the simulator scenario
//! it ran and figures.

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use pgame::map::commonroad;
use pgame::sim::recorded::EgoDriver;
use pgame::sim::Episode;
use pgame::study::recorded::{replay, solution_xml};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum EgoArg {
    /// The planner: the potential game with the safety envelope.
    Planner,
    /// The IDM/MOBIL driver, the baseline.
    IdmMobil,
}

#[derive(Args)]
pub struct ReplayArgs {
    /// CommonRoad scenario (2018b or 2020a XML) with a planning problem.
    scenario: PathBuf,
    /// Output directory (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Who drives the ego.
    #[arg(long, value_enum, default_value = "planner")]
    ego: EgoArg,
    /// Skip the PNG figures.
    #[arg(long)]
    no_figures: bool,
}

pub fn run(args: ReplayArgs) -> Result<()> {
    let text = std::fs::read_to_string(&args.scenario)
        .with_context(|| format!("reading {}", args.scenario.display()))?;
    let cr = commonroad::parse(&text).with_context(|| format!("{}", args.scenario.display()))?;
    for d in &cr.dropped {
        log::warn!(
            "{}: line {}: <{}> not read: {}",
            args.scenario.display(),
            d.line,
            d.element,
            d.reason
        );
    }
    let driver = match args.ego {
        EgoArg::Planner => EgoDriver::Planner,
        EgoArg::IdmMobil => EgoDriver::IdmMobil,
    };
    let run = replay(&cr, driver).with_context(|| format!("replaying {}", cr.benchmark_id))?;
    for l in &run.recorded.left_out {
        log::info!("obstacle {} ({}) left out: {}", l.id, l.kind, l.reason);
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let write = |name: &str, text: String| -> Result<()> {
        let p = args.out.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))
    };
    write(
        "result.json",
        serde_json::to_string_pretty(&run.result)? + "\n",
    )?;
    write("solution.xml", solution_xml(&cr, &run))?;
    write(
        "scenario.yaml",
        serde_saphyr::to_string(&run.recorded.scenario).context("writing the scenario as YAML")?,
    )?;
    let episode = Episode {
        ego: pgame::game::AgentId(run.recorded.scenario.ego),
        sim_dt: run.recorded.scenario.sim_dt,
        steps: run.steps.clone(),
    };
    write("log.csv", episode.to_csv())?;
    if !args.no_figures {
        let env = run
            .recorded
            .scenario
            .environment()
            .context("the replay's road")?;
        let figs = pgame::plot::figures(&env, &episode, &args.out).context("drawing figures")?;
        for f in figs {
            log::info!("wrote {}", f.display());
        }
    }
    let r = &run.result;
    println!(
        "{} ({}): {} collisions ({} ego at fault), off road {}, goal {}, ego mean speed {:.2} m/s, \
         {} replayed, {} left out, {} hard brakes ({} minimal-risk)",
        r.scenario,
        r.ego,
        r.collision_count,
        r.ego_at_fault_collisions,
        r.off_road,
        match r.goal_time {
            Some(t) => format!("reached at {t:.2} s"),
            None => "not reached".into(),
        },
        r.ego_mean_speed,
        r.replayed_vehicles,
        r.left_out.len(),
        r.hard_brakes,
        r.hard_brakes_minimal_risk,
    );
    Ok(())
}
