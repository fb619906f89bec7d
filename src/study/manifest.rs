//! `manifest.json`: what a study run (a whole range, or one shard of it) is, so that a
//! re-run can resume it and `pgame study merge` can tell which outputs belong together.
//!
//! A manifest names the study (table, columns, seed, the settings that shape its results,
//! the commit and version of the binary), the run's situations (`first..first + episodes`,
//! and the shard of which whole range), the command and its start and end (UTC, RFC 3339),
//! and per-column counts. [`merge`] checks a set of finished shard outputs against each
//! other and rebuilds the table of their union from their `episodes.csv` rows
//! ([`super::episodes`]).

use super::episodes::{self, EpisodesError};
use super::metrics::EpisodeOutcome;
use super::runner::{Column, TableId, TableResult};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use thiserror::Error;

/// The manifest format this version writes and reads.
pub const FORMAT: u32 = 1;

/// The shard a run is, of which whole range.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardOf {
    pub index: u64,
    pub count: u64,
    /// The whole range the shards split: `range_first..range_first + range_episodes`.
    pub range_first: u64,
    pub range_episodes: usize,
}

/// A column's counts so far.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnCounts {
    pub method: String,
    pub surrounding: String,
    /// Situations finished.
    pub episodes: usize,
    pub collisions: usize,
    pub ego_at_fault_collisions: usize,
}

/// One input of a merged output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MergedInput {
    pub dir: String,
    pub first: u64,
    pub episodes: usize,
    pub shard: Option<ShardOf>,
    pub started: String,
    pub finished: Option<String>,
}

/// The contents of `manifest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: u32,
    /// Which table of the paper (1, 2 or 3).
    pub table: u32,
    pub columns: Vec<Column>,
    pub seed: u64,
    /// This run's situations: `first..first + episodes`.
    pub first: u64,
    pub episodes: usize,
    pub shard: Option<ShardOf>,
    /// Everything else that shapes the results (scenario, envelope and baseline parameters,
    /// episode length), by option name; equal settings are required to resume or merge.
    pub settings: BTreeMap<String, String>,
    /// The commit the binary was built from (`unknown` outside a git checkout).
    pub commit: String,
    pub version: String,
    /// The command line of the run (or of the merge).
    pub command: Vec<String>,
    /// UTC, RFC 3339. A resumed run keeps its first start.
    pub started: String,
    /// `None` until every situation of every column is done.
    pub finished: Option<String>,
    /// Wall time of the last (resumed) run, s.
    pub wall_time_s: Option<f64>,
    /// Situations found done in `episodes.csv` when the last run started.
    pub resumed_rows: usize,
    pub counts: Vec<ColumnCounts>,
    /// The inputs of a merged output (empty for a run).
    #[serde(default)]
    pub merged_from: Vec<MergedInput>,
}

impl Manifest {
    /// Counts per column of `rows` (in the manifest's column order).
    pub fn count(columns: &[Column], rows: &[(Column, EpisodeOutcome)]) -> Vec<ColumnCounts> {
        columns
            .iter()
            .map(|c| {
                let mine = rows.iter().filter(|(rc, _)| rc == c).map(|(_, o)| o);
                let (mut episodes, mut collisions, mut at_fault) = (0, 0, 0);
                for o in mine {
                    episodes += 1;
                    collisions += usize::from(o.collision.is_some());
                    at_fault += usize::from(o.collision.as_ref().is_some_and(|k| k.ego_at_fault));
                }
                ColumnCounts {
                    method: c.method.name().into(),
                    surrounding: c.surrounding.name().into(),
                    episodes,
                    collisions,
                    ego_at_fault_collisions: at_fault,
                }
            })
            .collect()
    }

    /// The fields that make two outputs parts of one study, as (name, value) pairs.
    fn study_identity(&self) -> Vec<(&'static str, String)> {
        let columns: Vec<String> = self
            .columns
            .iter()
            .map(|c| format!("{}/{}", c.method.name(), c.surrounding.name()))
            .collect();
        vec![
            ("format", self.format.to_string()),
            ("table", self.table.to_string()),
            ("methods", columns.join(",")),
            ("seed", self.seed.to_string()),
            ("settings", format!("{:?}", self.settings)),
            ("commit", self.commit.clone()),
            ("version", self.version.clone()),
        ]
    }

    /// Where a run described by `self` differs from `other` as a study or in its
    /// situations: empty when `other` can resume `self`.
    pub fn resume_conflicts(&self, other: &Manifest) -> Vec<String> {
        let mut a = self.study_identity();
        let mut b = other.study_identity();
        a.push(("situations", range(self.first, self.episodes)));
        b.push(("situations", range(other.first, other.episodes)));
        a.push(("shard", shard_name(&self.shard)));
        b.push(("shard", shard_name(&other.shard)));
        a.iter()
            .zip(&b)
            .filter(|(x, y)| x.1 != y.1)
            .map(|(x, y)| format!("{}: {} here, {} in the new run", x.0, x.1, y.1))
            .collect()
    }

    pub fn end(&self) -> u64 {
        self.first + self.episodes as u64
    }
}

fn range(first: u64, episodes: usize) -> String {
    format!("{first}..{}", first + episodes as u64)
}

fn shard_name(s: &Option<ShardOf>) -> String {
    s.as_ref().map_or("none".into(), |s| {
        format!(
            "{}/{} of {}",
            s.index,
            s.count,
            range(s.range_first, s.range_episodes)
        )
    })
}

/// One output to merge: its directory (to name it in messages), its manifest and its rows.
#[derive(Debug, Clone)]
pub struct MergeInput {
    pub dir: String,
    pub manifest: Manifest,
    pub rows: Vec<(Column, EpisodeOutcome)>,
}

/// Why outputs do not merge.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum MergeError {
    #[error("nothing to merge")]
    Empty,
    #[error("{dir} has manifest format {found}; this version reads format {FORMAT}")]
    Format { dir: String, found: u32 },
    #[error(
        "{dir} is unfinished ({done} of {of} rows): re-run its command ({command}) to resume it"
    )]
    Unfinished {
        dir: String,
        done: usize,
        of: usize,
        command: String,
    },
    #[error("{a} and {b} are not one study: {field} is {a_value} in {a} and {b_value} in {b}")]
    Mixed {
        field: &'static str,
        a: String,
        a_value: String,
        b: String,
        b_value: String,
    },
    #[error("{a} (situations {a_range}) and {b} (situations {b_range}) overlap")]
    Overlap {
        a: String,
        a_range: String,
        b: String,
        b_range: String,
    },
    #[error("situations {missing} are missing: between {a} and {b}")]
    Gap {
        missing: String,
        a: String,
        b: String,
    },
    #[error("the shards split situations {whole}; situations {missing} are missing{shards}")]
    MissingShards {
        whole: String,
        missing: String,
        shards: String,
    },
    #[error("{dir}: episodes.csv: {source}")]
    Rows {
        dir: String,
        #[source]
        source: EpisodesError,
    },
    #[error("{dir} names table {table}: the paper has tables 1, 2 and 3")]
    UnknownTable { dir: String, table: u32 },
    #[error("{0}")]
    Table(#[source] EpisodesError),
}

/// The table of the union of finished outputs of one study, with the manifest of the merged
/// output (`command`, `finished`: the merge's). Refuses outputs of different studies,
/// overlapping or missing ranges, and unfinished ones, naming them. The order of `inputs`
/// does not matter.
pub fn merge(
    mut inputs: Vec<MergeInput>,
    command: Vec<String>,
    finished: String,
) -> Result<(Manifest, TableResult), MergeError> {
    if inputs.is_empty() {
        return Err(MergeError::Empty);
    }
    for i in &inputs {
        let m = &i.manifest;
        if m.format != FORMAT {
            return Err(MergeError::Format {
                dir: i.dir.clone(),
                found: m.format,
            });
        }
        if TableId::from_number(m.table).is_err() {
            return Err(MergeError::UnknownTable {
                dir: i.dir.clone(),
                table: m.table,
            });
        }
        if m.finished.is_none() {
            return Err(MergeError::Unfinished {
                dir: i.dir.clone(),
                done: i.rows.len(),
                of: m.columns.len() * m.episodes,
                command: m.command.join(" "),
            });
        }
    }
    let first = &inputs[0];
    let identity = first.manifest.study_identity();
    for other in &inputs[1..] {
        for ((field, a_value), (_, b_value)) in identity.iter().zip(other.manifest.study_identity())
        {
            if *a_value != b_value {
                return Err(MergeError::Mixed {
                    field,
                    a: first.dir.clone(),
                    a_value: a_value.clone(),
                    b: other.dir.clone(),
                    b_value,
                });
            }
        }
    }
    inputs.sort_by_key(|i| (i.manifest.first, i.manifest.episodes));
    for w in inputs.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if b.manifest.first < a.manifest.end() {
            return Err(MergeError::Overlap {
                a: a.dir.clone(),
                a_range: range(a.manifest.first, a.manifest.episodes),
                b: b.dir.clone(),
                b_range: range(b.manifest.first, b.manifest.episodes),
            });
        }
        if b.manifest.first > a.manifest.end() {
            return Err(MergeError::Gap {
                missing: format!("{}..{}", a.manifest.end(), b.manifest.first),
                a: a.dir.clone(),
                b: b.dir.clone(),
            });
        }
    }
    let start = inputs[0].manifest.first;
    let end = inputs[inputs.len() - 1].manifest.end();
    check_whole_range(&inputs, start, end)?;
    let m0 = inputs[0].manifest.clone();
    let table_id = TableId::from_number(m0.table).map_err(|_| MergeError::UnknownTable {
        dir: inputs[0].dir.clone(),
        table: m0.table,
    })?;
    let mut rows = Vec::new();
    let mut merged_from = Vec::with_capacity(inputs.len());
    for i in inputs {
        let m = &i.manifest;
        // Each input's rows must be its own range, complete: the error names the input.
        episodes::table(
            table_id,
            m.seed,
            &m.columns,
            m.first,
            m.episodes,
            i.rows.clone(),
        )
        .map_err(|source| MergeError::Rows {
            dir: i.dir.clone(),
            source,
        })?;
        merged_from.push(MergedInput {
            dir: i.dir,
            first: m.first,
            episodes: m.episodes,
            shard: m.shard.clone(),
            started: m.started.clone(),
            finished: m.finished.clone(),
        });
        rows.extend(i.rows);
    }
    let episodes = (end - start) as usize;
    let counts = Manifest::count(&m0.columns, &rows);
    let table = episodes::table(table_id, m0.seed, &m0.columns, start, episodes, rows)
        .map_err(MergeError::Table)?;
    let started = merged_from
        .iter()
        .map(|i| i.started.clone())
        .min()
        .unwrap_or_default();
    let manifest = Manifest {
        format: FORMAT,
        first: start,
        episodes,
        shard: None,
        command,
        started,
        finished: Some(finished),
        wall_time_s: None,
        resumed_rows: 0,
        counts,
        merged_from,
        ..m0
    };
    Ok((manifest, table))
}

/// Shards that all name the same whole range must cover it.
fn check_whole_range(inputs: &[MergeInput], start: u64, end: u64) -> Result<(), MergeError> {
    let wholes: Vec<Option<(u64, usize, u64)>> = inputs
        .iter()
        .map(|i| {
            i.manifest
                .shard
                .as_ref()
                .map(|s| (s.range_first, s.range_episodes, s.count))
        })
        .collect();
    let Some(Some((wf, we, count))) = wholes.first().copied() else {
        return Ok(());
    };
    if wholes.iter().any(|w| *w != Some((wf, we, count))) {
        return Ok(());
    }
    let wend = wf + we as u64;
    if (start, end) == (wf, wend) {
        return Ok(());
    }
    let mut missing = Vec::new();
    if start > wf {
        missing.push(format!("{wf}..{start}"));
    }
    if end < wend {
        missing.push(format!("{end}..{wend}"));
    }
    let present: Vec<u64> = inputs
        .iter()
        .filter_map(|i| i.manifest.shard.as_ref().map(|s| s.index))
        .collect();
    let absent: Vec<String> = (0..count)
        .filter(|k| !present.contains(k))
        .map(|k| format!("{k}/{count}"))
        .collect();
    Err(MergeError::MissingShards {
        whole: range(wf, we),
        missing: missing.join(" and "),
        shards: if absent.is_empty() {
            String::new()
        } else {
            format!(" (shards {} not given)", absent.join(", "))
        },
    })
}
