//! A table study's output directory: `manifest.json`, the append-only `episodes.csv` that a
//! re-run of the same command resumes from, and the table files, written from the rows.
//!
//! Each finished episode is appended to `episodes.csv` as one line in one write, so a run
//! that is killed keeps every episode it finished (a line cut short by the kill is dropped on
//! the next start). At the end the file is rewritten in table order (columns, then
//! situations), which is the order a run that was never interrupted writes.

use anyhow::{bail, Context, Result};
use pgame::study::episodes::{self, Parsed};
use pgame::study::manifest::Manifest;
use pgame::study::metrics::EpisodeOutcome;
use pgame::study::runner::{Column, TableResult};
use pgame::study::tables;
use std::fs::{File, OpenOptions};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

pub const MANIFEST: &str = "manifest.json";
pub const EPISODES: &str = "episodes.csv";

/// The current UTC time, RFC 3339, to the second.
pub fn now() -> String {
    jiff::Timestamp::now()
        .strftime("%Y-%m-%dT%H:%M:%SZ")
        .to_string()
}

/// Writes `text` to `dir/name` through a temporary file and a rename, so that a reader (or
/// a kill) never sees half a file.
pub fn write_atomic(dir: &Path, name: &str, text: &str) -> Result<()> {
    let tmp = dir.join(format!(".{name}.tmp"));
    std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, dir.join(name))
        .with_context(|| format!("writing {}", dir.join(name).display()))
}

/// `dir/manifest.json`, if there is one.
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>> {
    let path = dir.join(MANIFEST);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e).with_context(|| format!("reading {}", path.display())),
    };
    let m = serde_json::from_str(&text)
        .with_context(|| format!("{} is not a pgame study manifest", path.display()))?;
    Ok(Some(m))
}

pub fn write_manifest(dir: &Path, m: &Manifest) -> Result<()> {
    let text = serde_json::to_string_pretty(m).context("serialising manifest.json")?;
    write_atomic(dir, MANIFEST, &format!("{text}\n"))
}

/// `dir/episodes.csv`, if there is one.
pub fn read_rows(dir: &Path) -> Result<Option<Parsed>> {
    let path = dir.join(EPISODES);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e).with_context(|| format!("reading {}", path.display())),
    };
    let parsed = episodes::parse(&text).with_context(|| format!("reading {}", path.display()))?;
    Ok(Some(parsed))
}

/// A run's `episodes.csv`, open for appending finished episodes.
pub struct Progress {
    path: PathBuf,
    file: Mutex<File>,
    rows: Mutex<Vec<(Column, EpisodeOutcome)>>,
}

impl Progress {
    /// Opens `dir` for the run `manifest` describes: a directory holding an unfinished (or
    /// finished) run of the same command resumes it, one holding anything else is refused.
    /// Writes the manifest (unfinished, with the rows already done) and returns the rows done.
    pub fn open(dir: &Path, manifest: &mut Manifest) -> Result<Self> {
        let path = dir.join(EPISODES);
        let existing = read_manifest(dir)?;
        let parsed = read_rows(dir)?;
        match (&existing, &parsed) {
            (None, Some(_)) => bail!(
                "{} exists but {} does not: the directory holds another program's or an older \
                 pgame's output, which cannot be resumed; choose another --out or remove it",
                path.display(),
                dir.join(MANIFEST).display()
            ),
            (Some(old), _) => {
                let conflicts = old.resume_conflicts(manifest);
                if !conflicts.is_empty() {
                    bail!(
                        "{} holds another run, which this command would not resume:\n  {}\n\
                         (choose another --out, or re-run that run's command: {})",
                        dir.display(),
                        conflicts.join("\n  "),
                        old.command.join(" ")
                    );
                }
                manifest.started = old.started.clone();
            }
            (None, None) => {}
        }
        let rows = match parsed {
            Some(p) => {
                // The rows must be this run's (known columns, its range, no situation twice).
                episodes::by_column(
                    &manifest.columns,
                    manifest.first,
                    manifest.episodes,
                    p.rows.clone(),
                )
                .with_context(|| format!("resuming from {}", path.display()))?;
                // Cut off a last line that a kill left without its newline.
                let f = OpenOptions::new()
                    .write(true)
                    .open(&path)
                    .with_context(|| format!("opening {}", path.display()))?;
                f.set_len(p.complete_len as u64)
                    .with_context(|| format!("truncating {}", path.display()))?;
                p.rows
            }
            None => Vec::new(),
        };
        let mut file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .with_context(|| format!("opening {}", path.display()))?;
        if file.metadata().map(|m| m.len()).unwrap_or(0) == 0 {
            writeln!(file, "{}", episodes::HEADER)
                .with_context(|| format!("writing {}", path.display()))?;
        }
        manifest.resumed_rows = rows.len();
        manifest.counts = Manifest::count(&manifest.columns, &rows);
        manifest.finished = None;
        write_manifest(dir, manifest)?;
        Ok(Self {
            path,
            file: Mutex::new(file),
            rows: Mutex::new(rows),
        })
    }

    /// The rows done so far.
    pub fn done(&self) -> Vec<(Column, EpisodeOutcome)> {
        self.rows.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// Appends a finished episode (one line, one write).
    pub fn append(&self, column: Column, o: &EpisodeOutcome) -> Result<(), String> {
        let line = episodes::row(column, o);
        {
            let mut f = self.file.lock().unwrap_or_else(|e| e.into_inner());
            f.write_all(line.as_bytes())
                .map_err(|e| format!("appending to {}: {e}", self.path.display()))?;
        }
        self.rows
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push((column, o.clone()));
        Ok(())
    }

    pub fn into_rows(self) -> Vec<(Column, EpisodeOutcome)> {
        self.rows.into_inner().unwrap_or_else(|e| e.into_inner())
    }
}

/// The table files of `r` in `dir`: table.md/csv/json, collisions.csv and episodes.csv (in
/// table order).
pub fn write_table(dir: &Path, r: &TableResult) -> Result<()> {
    let json = tables::json(r).context("serialising table.json")?;
    write_atomic(dir, "table.md", &tables::markdown(r))?;
    write_atomic(dir, "table.csv", &tables::csv(r))?;
    write_atomic(dir, "table.json", &json)?;
    write_atomic(dir, "collisions.csv", &tables::collisions_csv(r))?;
    write_atomic(dir, EPISODES, &tables::episodes_csv(r))?;
    Ok(())
}
