//! What the studies on a map (`junction.rs`, `on_ramp.rs`) share: the worker pool and
//! progress bar over their columns, and their output files.

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// How a study ran: wall time, s, and worker threads.
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    pub seconds: f64,
    pub threads: usize,
}

/// Runs `run` (given a progress callback, called once per episode) on `jobs` threads (all
/// cores by default) under a progress bar of `episodes` episodes labelled `label`; returns its
/// result and how it ran.
pub fn run_with_progress<T: Send>(
    label: &str,
    jobs: Option<usize>,
    episodes: usize,
    run: impl FnOnce(&(dyn Fn() + Sync)) -> Result<T, pgame::study::StudyError> + Send,
) -> Result<(T, Timing)> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .context("starting the worker threads")?;
    let bar = ProgressBar::new(episodes as u64);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{label} [{{elapsed_precise}}] {{wide_bar}} {{pos}}/{{len}} episodes (eta {{eta}})"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let start = Instant::now();
    let result = pool.install(|| run(&|| bar.inc(1)))?;
    bar.finish();
    let timing = Timing {
        seconds: start.elapsed().as_secs_f64(),
        threads: pool.current_num_threads(),
    };
    Ok((result, timing))
}

/// Writes `table.md`, `table.json` and `episodes.csv` into `out` and prints the table with a
/// line on how long `columns` x `episodes` episodes took.
pub fn write_outputs(
    out: &Path,
    md: &str,
    table: &impl Serialize,
    episodes_csv: &str,
    (columns, episodes): (usize, usize),
    timing: Timing,
) -> Result<()> {
    let write = |name: &str, text: &str| -> Result<()> {
        std::fs::write(out.join(name), text)
            .with_context(|| format!("writing {}", out.join(name).display()))
    };
    write("table.md", md)?;
    write("table.json", &serde_json::to_string_pretty(table)?)?;
    write("episodes.csv", episodes_csv)?;
    print!("{md}");
    println!(
        "\n{columns} egos x {episodes} episodes in {:.1} s ({} threads); outputs in {}",
        timing.seconds,
        timing.threads,
        out.display()
    );
    Ok(())
}
