//! `pgame study --highway`: the ego among IDM/MOBIL traffic on a 3-lane highway, methods
//! `pfo`, `pfo_paper` and `idm_mobil` over the same situations (see
//! `pgame::study::highway` for the traffic, the spawning and the blame rule).

use super::args::{prepare_out_dir, StudyArgs};
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use pgame::study::highway::{self, HighwayConfig, HighwayMethod, HighwayStudy};
use std::time::Instant;

pub fn run(args: &StudyArgs) -> Result<()> {
    let Some(density) = args.density else {
        bail!("--highway needs --density VEH_PER_HOUR");
    };
    if args.episodes == 0 {
        bail!("--episodes must be at least 1 (got 0)");
    }
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1 (got 0)");
    }
    let methods: Vec<HighwayMethod> = if args.methods.is_empty() {
        HighwayMethod::ALL.to_vec()
    } else {
        args.methods
            .iter()
            .map(|m| {
                HighwayMethod::from_name(m).with_context(|| {
                    format!("--methods: the highway study has no method '{m}' (it has: pfo, pfo_paper, idm_mobil)")
                })
            })
            .collect::<Result<_>>()?
    };
    let mut cfg = HighwayConfig::new(density);
    if let Some(d) = args.duration {
        cfg.duration = d;
    }
    if let Some(w) = args.lane_width {
        cfg.lane_width = w;
    }
    if let Some(p) = args.inattentive_share {
        cfg.mix.inattentive_share = p;
    }
    let study = HighwayStudy::new(cfg)?;
    let Some(out) = args.out.as_ref() else {
        bail!("--out is required");
    };
    prepare_out_dir(out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let bar = ProgressBar::new((methods.len() * args.episodes) as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "highway {msg} veh/h [{elapsed_precise}] {wide_bar} {pos}/{len} episodes (eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(format!("{density}"));
    let start = Instant::now();
    let result = pool.install(|| {
        study.run(&methods, args.first, args.episodes, args.seed, &|| {
            bar.inc(1)
        })
    })?;
    bar.finish();
    let elapsed = start.elapsed().as_secs_f64();
    let write = |name: &str, text: &str| -> Result<()> {
        std::fs::write(out.join(name), text)
            .with_context(|| format!("writing {}", out.join(name).display()))
    };
    write("table.md", &highway::markdown(&result))?;
    write("table.json", &highway::json(&result)?)?;
    write("collisions.csv", &highway::collisions_csv(&result))?;
    write("hard_brakes.csv", &highway::hard_brakes_csv(&result))?;
    // A scenario file per collision and per episode that left the road, for
    // `pgame simulate --scenario`.
    let mut replays = 0;
    for c in &result.columns {
        for o in &c.outcomes {
            if o.collision.is_some() || o.off_road {
                let sc = study.scenario(c.method, args.seed, o.situation);
                let text = serde_saphyr::to_string(&sc).context("serialising a replay scenario")?;
                let path = out.join(highway::replay_name(c.method, o.situation));
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                std::fs::write(&path, text)
                    .with_context(|| format!("writing {}", path.display()))?;
                replays += 1;
            }
        }
    }
    print!("{}", highway::markdown(&result));
    println!(
        "\n{} methods x {} episodes in {:.1} s ({} threads); {} replays (collisions, off road); outputs in {}",
        methods.len(),
        args.episodes,
        elapsed,
        pool.current_num_threads(),
        replays,
        out.display()
    );
    Ok(())
}
