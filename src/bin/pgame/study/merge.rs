//! `pgame study merge DIR... --out DIR`: the outputs of a table's shards joined into those of
//! the whole range (the checks and the table are `pgame::study::manifest::merge`'s; this
//! reads the directories and writes the result, replays copied from the shards).

use super::args::{prepare_out_dir, MergeArgs};
use super::outputs::{self, read_manifest, read_rows, MANIFEST};
use anyhow::{bail, Context, Result};
use pgame::study::manifest::{self, MergeInput};
use pgame::study::tables;
use std::path::Path;

pub fn run(args: &MergeArgs) -> Result<()> {
    let out = &args.out;
    let mut inputs = Vec::with_capacity(args.dirs.len());
    for dir in &args.dirs {
        let name = dir.display().to_string();
        let Some(m) = read_manifest(dir)? else {
            bail!("{name} is not a study output: it has no {MANIFEST}");
        };
        let Some(rows) = read_rows(dir)? else {
            bail!("{name} has a {MANIFEST} but no episodes.csv");
        };
        if same_dir(dir, out) {
            bail!(
                "--out {} is one of the inputs; merge into another directory",
                out.display()
            );
        }
        inputs.push(MergeInput {
            dir: name,
            manifest: m,
            rows: rows.rows,
        });
    }
    if out.exists() && read_manifest(out)?.is_none() && !is_empty_dir(out)? {
        bail!(
            "--out {} exists and is not a study output; merge into a new or empty directory",
            out.display()
        );
    }
    let (merged, result) = manifest::merge(inputs, std::env::args().collect(), outputs::now())?;
    prepare_out_dir(out)?;
    outputs::write_table(out, &result)?;
    // The replay scenarios the shards wrote (one per collision, or every situation with
    // --replay-all), replacing those of an earlier merge.
    let replays = out.join("replay");
    if replays.exists() {
        std::fs::remove_dir_all(&replays)
            .with_context(|| format!("removing the old {}", replays.display()))?;
    }
    let mut copied = 0;
    for dir in &args.dirs {
        let from = dir.join("replay");
        if !from.is_dir() {
            continue;
        }
        std::fs::create_dir_all(&replays)
            .with_context(|| format!("creating {}", replays.display()))?;
        for entry in
            std::fs::read_dir(&from).with_context(|| format!("reading {}", from.display()))?
        {
            let entry = entry?;
            let to = replays.join(entry.file_name());
            std::fs::copy(entry.path(), &to).with_context(|| {
                format!("copying {} to {}", entry.path().display(), to.display())
            })?;
            copied += 1;
        }
    }
    outputs::write_manifest(out, &merged)?;
    print!("{}", tables::markdown(&result));
    println!(
        "\n{} shards, situations {}..{}, {} replays: merged into {}",
        args.dirs.len(),
        merged.first,
        merged.end(),
        copied,
        out.display()
    );
    Ok(())
}

fn same_dir(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

fn is_empty_dir(p: &Path) -> Result<bool> {
    Ok(std::fs::read_dir(p)
        .with_context(|| format!("reading {}", p.display()))?
        .next()
        .is_none())
}
