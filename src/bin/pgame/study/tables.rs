//! `pgame study --table N`: one of the paper's Tables I–III over `--episodes` random
//! situations per column, and `--check-avoidable DIR`, the avoidability verdicts of a
//! table's collisions.

use super::args::{prepare_out_dir, StudyArgs};
use super::outputs::{self, Progress};
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use pgame::baselines::dqn::DqnPolicy;
use pgame::baselines::pcca::PccaParams;
use pgame::game::PAPER_ACCELERATIONS;
use pgame::planner::envelope::EnvelopeParams;
use pgame::sim::Scenario;
use pgame::study::avoidable::{self, Verdict};
use pgame::study::episodes;
use pgame::study::manifest::{Manifest, ShardOf, FORMAT};
use pgame::study::runner::{Column, Method, Study, StudyConfig, Surrounding, TableId};
use pgame::study::situations::SituationConfig;
use pgame::study::tables;
use std::collections::{BTreeMap, HashSet};
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

fn load_envelope(path: Option<&Path>) -> Result<EnvelopeParams> {
    let Some(path) = path else {
        return Ok(EnvelopeParams::default());
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading envelope parameters {}", path.display()))?;
    let p: EnvelopeParams = serde_saphyr::from_str(&text)
        .with_context(|| format!("parsing envelope parameters {}", path.display()))?;
    Ok(p)
}

fn build_study(args: &StudyArgs, dqn: Option<Arc<DqnPolicy>>) -> Result<Study> {
    let base = Scenario::load(&args.scenario)
        .with_context(|| format!("loading base scenario {}", args.scenario.display()))?;
    let mut pcca = PccaParams::default();
    pcca.safe_distance = args.pcca_safe_distance.unwrap_or(pcca.safe_distance);
    pcca.lambda = args.pcca_lambda.unwrap_or(pcca.lambda);
    pcca.speed_gain = args.pcca_speed_gain.unwrap_or(pcca.speed_gain);
    if args.pcca_centres {
        pcca.footprint = None;
    }
    let mut study = Study::new(StudyConfig {
        base,
        situations: SituationConfig::default(),
        duration: args.duration.unwrap_or(12.0),
        pcca,
        pcca_at_sim_rate: true,
        dqn,
    })?;
    study.set_envelope(load_envelope(args.envelope.as_deref())?)?;
    Ok(study)
}

/// The arguments besides the range, seed and methods that shape a table's results, as the
/// manifest records them (a resumed run and the shards of a merge must agree on them).
fn settings(args: &StudyArgs, dqn: bool) -> BTreeMap<String, String> {
    let mut s = BTreeMap::new();
    let mut put = |k: &str, v: String| {
        s.insert(k.to_string(), v);
    };
    put("scenario", args.scenario.display().to_string());
    put(
        "envelope",
        args.envelope
            .as_ref()
            .map_or("default".into(), |p| p.display().to_string()),
    );
    put(
        "duration",
        args.duration.map_or("default".into(), |d| d.to_string()),
    );
    let opt = |v: Option<f64>| v.map_or("default".into(), |x| x.to_string());
    put("pcca_safe_distance", opt(args.pcca_safe_distance));
    put("pcca_lambda", opt(args.pcca_lambda));
    put("pcca_speed_gain", opt(args.pcca_speed_gain));
    put("pcca_centres", args.pcca_centres.to_string());
    if dqn {
        put("weights", args.weights.display().to_string());
        put("hidden", args.hidden.to_string());
    }
    s
}

/// `--check-avoidable DIR`: a verdict for every collision of DIR/collisions.csv.
pub fn check_avoidable(args: &StudyArgs, dir: &Path) -> Result<()> {
    let list = dir.join("collisions.csv");
    let text =
        std::fs::read_to_string(&list).with_context(|| format!("reading {}", list.display()))?;
    let study = build_study(args, None)?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .with_context(|| format!("{} has no column {name}", list.display()))
    };
    let (im, is, ik) = (col("method")?, col("surrounding")?, col("situation")?);
    let ifault = header.iter().position(|h| *h == "ego_at_fault");
    let mut out = String::from("method,surrounding,situation,ego_at_fault,verdict,detail\n");
    let mut counts: std::collections::BTreeMap<(String, String, &'static str), usize> =
        Default::default();
    for line in lines.filter(|l| !l.trim().is_empty()) {
        let f: Vec<&str> = line.split(',').collect();
        let get = |i: usize| f.get(i).copied().unwrap_or_default();
        let method = Method::from_name(get(im))
            .with_context(|| format!("unknown method '{}' in {}", get(im), list.display()))?;
        let surrounding = Surrounding::from_name(get(is))
            .with_context(|| format!("unknown surrounding '{}' in {}", get(is), list.display()))?;
        let k: u64 = get(ik)
            .parse()
            .with_context(|| format!("bad situation '{}' in {}", get(ik), list.display()))?;
        let column = Column {
            method,
            surrounding,
        };
        let verdict = avoidable::check(&study, column, args.seed, k)?;
        let detail = match &verdict {
            Verdict::Avoidable { actions } => actions
                .iter()
                .map(|a| format!("{a}"))
                .collect::<Vec<_>>()
                .join(" "),
            Verdict::Unavoidable => String::new(),
            Verdict::NotFound { reason } => reason.clone(),
        };
        out.push_str(&format!(
            "{},{},{k},{},{},{detail}\n",
            method.name(),
            surrounding.name(),
            ifault.map_or("", |i| get(i)),
            verdict.name()
        ));
        *counts
            .entry((
                method.name().into(),
                surrounding.name().into(),
                verdict.name(),
            ))
            .or_default() += 1;
    }
    let path = dir.join("avoidability.csv");
    std::fs::write(&path, out).with_context(|| format!("writing {}", path.display()))?;
    for ((m, s, v), n) in &counts {
        println!("{m} / {s}: {n} {v}");
    }
    println!("verdicts in {}", path.display());
    Ok(())
}

/// One of Tables I–III (`--table`), into `--out`.
pub fn run(args: StudyArgs) -> Result<()> {
    let Some(table) = args.table else {
        bail!("--table is required (1, 2 or 3) unless --check-avoidable is given");
    };
    let table = TableId::from_number(table)?;
    let Some(out_dir) = args.out.clone() else {
        bail!("--out is required unless --check-avoidable is given");
    };
    if args.jobs == Some(0) {
        bail!("--jobs must be at least 1 (got 0)");
    }
    let mut columns = table.columns();
    if !args.methods.is_empty() {
        let known: Vec<&str> = columns.iter().map(|c| c.method.name()).collect();
        for m in &args.methods {
            if !known.contains(&m.as_str()) {
                bail!(
                    "--methods: table {} has no method '{m}' (it has: {})",
                    table.number(),
                    known.join(", ")
                );
            }
        }
        columns.retain(|c| args.methods.iter().any(|m| m == c.method.name()));
    }
    let (first, episodes, shard) = match args.shard {
        Some(s) => {
            let (first, episodes) = s.range(args.first, args.episodes)?;
            let of = ShardOf {
                index: s.index,
                count: s.count,
                range_first: args.first,
                range_episodes: args.episodes,
            };
            (first, episodes, Some(of))
        }
        None => (args.first, args.episodes, None),
    };
    if first.checked_add(episodes as u64).is_none() {
        bail!("--first {first} --episodes {episodes} runs past the last situation id");
    }
    prepare_out_dir(&out_dir)?;
    let needs_dqn = columns.iter().any(|c| c.method == Method::Dqn);
    let dqn = if needs_dqn {
        Some(Arc::new(
            DqnPolicy::load(&args.weights, args.hidden, PAPER_ACCELERATIONS.to_vec())
                .with_context(|| "loading the DQN weights (train them with `pgame train-rl`)")?,
        ))
    } else {
        None
    };
    let study = build_study(&args, dqn)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let mut manifest = Manifest {
        format: FORMAT,
        table: table.number(),
        columns: columns.clone(),
        seed: args.seed,
        first,
        episodes,
        shard,
        settings: settings(&args, needs_dqn),
        commit: env!("PGAME_COMMIT").into(),
        version: env!("CARGO_PKG_VERSION").into(),
        command: std::env::args().collect(),
        started: outputs::now(),
        finished: None,
        wall_time_s: None,
        resumed_rows: 0,
        counts: Vec::new(),
        merged_from: Vec::new(),
    };
    let progress = Progress::open(&out_dir, &mut manifest)?;
    let done: HashSet<(Column, u64)> = progress
        .done()
        .iter()
        .map(|(c, o)| (*c, o.situation))
        .collect();
    let pending: Vec<(usize, u64)> = (0..columns.len())
        .flat_map(|c| (first..first + episodes as u64).map(move |k| (c, k)))
        .filter(|(c, k)| !done.contains(&(columns[*c], *k)))
        .collect();
    if !done.is_empty() {
        println!(
            "resuming {}: {} of {} episodes already done, {} to run",
            out_dir.display(),
            done.len(),
            columns.len() * episodes,
            pending.len()
        );
    }
    let bar = ProgressBar::new(pending.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "table {msg} [{elapsed_precise}] {wide_bar} {pos}/{len} episodes (eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(format!("{}", table.number()));
    let start = Instant::now();
    pool.install(|| {
        study.run_episodes(&columns, &pending, args.seed, &|c, o| {
            progress.append(c, o)?;
            bar.inc(1);
            Ok(())
        })
    })?;
    bar.finish();
    let elapsed = start.elapsed().as_secs_f64();
    let rows = progress.into_rows();
    manifest.counts = Manifest::count(&columns, &rows);
    let result = episodes::table(table, args.seed, &columns, first, episodes, rows)
        .context("assembling the table from episodes.csv")?;
    let out = &out_dir;
    outputs::write_table(out, &result)?;
    // A scenario file per collision (per situation with --replay-all), for `pgame simulate
    // --scenario`.
    let mut replays = 0;
    for c in &result.columns {
        for o in &c.outcomes {
            if o.collision.is_some() || args.replay_all {
                let (sc, _) = study.scenario(c.column, args.seed, o.situation)?;
                let text = serde_saphyr::to_string(&sc).context("serialising a replay scenario")?;
                let path = out.join(tables::replay_name(c.column, o.situation));
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                let note = if matches!(c.column.method, Method::Pcca | Method::Dqn) {
                    format!(
                        "# The ego ran {} in the study; a scenario file cannot name that controller, so\n\
                         # `pgame simulate` replays the situation with the ego as `ne`.\n",
                        c.column.method.name()
                    )
                } else if c.column.method.uses_envelope() && c.column.surrounding == Surrounding::Ne
                {
                    "# In the study the NE vehicles played the envelope ego's restricted game; a\n\
                     # scenario file cannot say so, so `pgame simulate` replays them playing the\n\
                     # unrestricted game (`pgame study --check-avoidable` re-simulates the study's).\n"
                        .to_string()
                } else {
                    String::new()
                };
                std::fs::write(&path, format!("{note}{text}"))
                    .with_context(|| format!("writing {}", path.display()))?;
                replays += 1;
            }
        }
    }
    manifest.finished = Some(outputs::now());
    manifest.wall_time_s = Some(elapsed);
    outputs::write_manifest(out, &manifest)?;
    print!("{}", tables::markdown(&result));
    println!(
        "\n{} columns x {} situations ({} run now) in {:.1} s ({} threads); {} replays; outputs in {}",
        columns.len(),
        episodes,
        pending.len(),
        elapsed,
        pool.current_num_threads(),
        replays,
        out.display()
    );
    Ok(())
}
