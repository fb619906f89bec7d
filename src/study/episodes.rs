//! `episodes.csv`: one row per situation and column, everything a table is computed from, so
//! that a table can be rebuilt from its rows alone: after a resumed run ([`parse`] reads what
//! an interrupted run appended) and when shards merge (`pgame study merge`).
//!
//! Floats are written in Rust's shortest round-trip form, so a parsed row equals the outcome
//! it was written from bit for bit and a rebuilt table equals the one computed in memory. The
//! last two columns (`decision_ms_sum`, `decision_ms_max`) are wall-clock measurements; every
//! other column is a pure function of (configuration, seed, situation).

use super::metrics::{CollisionRecord, ColumnMetrics, EpisodeOutcome};
use super::runner::{Column, ColumnResult, Method, Surrounding, TableId, TableResult};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use thiserror::Error;

/// The header line of `episodes.csv` (without its newline).
pub const HEADER: &str = "method,surrounding,situation,ego_mean_speed,collision,ego_at_fault,\
collision_time_s,collision_ego,collision_other,relative_speed,ego_speed_at_collision,\
decisions,decision_ms_sum,decision_ms_max";

/// The columns of [`HEADER`] that are wall-clock measurements (the last ones).
pub const TIMING_COLUMNS: [&str; 2] = ["decision_ms_sum", "decision_ms_max"];

/// Why rows could not be read or do not make up a table.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum EpisodesError {
    #[error(
        "the header is not pgame's episodes.csv header (written by another version?): {found:?}"
    )]
    Header { found: String },
    #[error("line {line}: {reason}")]
    Row { line: usize, reason: String },
    #[error("{column}: situation {situation} appears twice")]
    Duplicate { column: String, situation: u64 },
    #[error("{column}: situation {situation} is outside the range {first}..{end}")]
    OutOfRange {
        column: String,
        situation: u64,
        first: u64,
        end: u64,
    },
    #[error("column {column} is not one of this study's columns")]
    UnknownColumn { column: String },
    #[error("{column}: {missing} of {episodes} situations missing (the first: {first_missing})")]
    Missing {
        column: String,
        missing: usize,
        episodes: usize,
        first_missing: u64,
    },
}

fn column_name(c: Column) -> String {
    format!("{}/{}", c.method.name(), c.surrounding.name())
}

/// One row (with its newline) of an outcome of `column`.
pub fn row(column: Column, o: &EpisodeOutcome) -> String {
    let mut s = format!(
        "{},{},{},{},{},{},",
        column.method.name(),
        column.surrounding.name(),
        o.situation,
        o.ego_mean_speed,
        o.collision.is_some(),
        o.collision.as_ref().is_some_and(|k| k.ego_at_fault),
    );
    match &o.collision {
        Some(k) => {
            let _ = write!(
                s,
                "{},{},{},{},{},",
                k.time, k.vehicles.0, k.vehicles.1, k.relative_speed, k.ego_speed
            );
        }
        None => s.push_str(",,,,,"),
    }
    let _ = writeln!(
        s,
        "{},{},{}",
        o.decisions, o.decision_ms_sum, o.decision_ms_max
    );
    s
}

/// The whole file of a table, rows in the table's column order, situations ascending.
pub fn csv(r: &TableResult) -> String {
    let mut s = format!("{HEADER}\n");
    for c in &r.columns {
        for o in &c.outcomes {
            s.push_str(&row(c.column, o));
        }
    }
    s
}

/// What [`parse`] read.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    pub rows: Vec<(Column, EpisodeOutcome)>,
    /// Length in bytes of the complete lines (header included): an interrupted writer may
    /// have left a last line without its newline, which is not a row and is cut off here.
    pub complete_len: usize,
}

/// Reads `episodes.csv` text. A last line without a newline (a write cut short) is dropped
/// ([`Parsed::complete_len`] ends before it); any other malformed line is an error.
pub fn parse(text: &str) -> Result<Parsed, EpisodesError> {
    let complete_len = text.rfind('\n').map_or(0, |i| i + 1);
    let complete = &text[..complete_len];
    let mut lines = complete.lines();
    let header = lines.next().unwrap_or_default();
    if header != HEADER {
        return Err(EpisodesError::Header {
            found: header.chars().take(200).collect(),
        });
    }
    let rows = lines
        .enumerate()
        .map(|(i, l)| {
            parse_row(l).map_err(|reason| EpisodesError::Row {
                line: i + 2,
                reason,
            })
        })
        .collect::<Result<_, _>>()?;
    Ok(Parsed { rows, complete_len })
}

fn parse_row(line: &str) -> Result<(Column, EpisodeOutcome), String> {
    let f: Vec<&str> = line.split(',').collect();
    let want = HEADER.split(',').count();
    if f.len() != want {
        return Err(format!("{} fields, expected {want}", f.len()));
    }
    let method = Method::from_name(f[0]).ok_or_else(|| format!("unknown method '{}'", f[0]))?;
    let surrounding =
        Surrounding::from_name(f[1]).ok_or_else(|| format!("unknown surrounding '{}'", f[1]))?;
    fn num<T: std::str::FromStr>(f: &[&str], i: usize) -> Result<T, String> {
        let name = HEADER.split(',').nth(i).unwrap_or("?");
        f[i].parse()
            .map_err(|_| format!("{name} '{}' is not a number", f[i]))
    }
    fn flag(f: &[&str], i: usize) -> Result<bool, String> {
        let name = HEADER.split(',').nth(i).unwrap_or("?");
        f[i].parse()
            .map_err(|_| format!("{name} '{}' is not true or false", f[i]))
    }
    let finite = |i: usize| -> Result<f64, String> {
        let v: f64 = num(&f, i)?;
        v.is_finite()
            .then_some(v)
            .ok_or_else(|| format!("{} is not finite", HEADER.split(',').nth(i).unwrap_or("?")))
    };
    let situation: u64 = num(&f, 2)?;
    let collided = flag(&f, 4)?;
    let at_fault = flag(&f, 5)?;
    let collision = if collided {
        Some(CollisionRecord {
            situation,
            time: finite(6)?,
            vehicles: (num(&f, 7)?, num(&f, 8)?),
            relative_speed: finite(9)?,
            ego_speed: finite(10)?,
            ego_at_fault: at_fault,
        })
    } else {
        if at_fault || f[6..=10].iter().any(|x| !x.is_empty()) {
            return Err("collision fields filled in a row without a collision".into());
        }
        None
    };
    Ok((
        Column {
            method,
            surrounding,
        },
        EpisodeOutcome {
            situation,
            ego_mean_speed: finite(3)?,
            collision,
            decisions: num(&f, 11)?,
            decision_ms_sum: finite(12)?,
            decision_ms_max: finite(13)?,
        },
    ))
}

/// Checks rows against a study's columns and range: every row of a known column, within the
/// range, no situation twice. Returns the rows by column (situations ascending).
pub fn by_column(
    columns: &[Column],
    first: u64,
    episodes: usize,
    rows: Vec<(Column, EpisodeOutcome)>,
) -> Result<Vec<BTreeMap<u64, EpisodeOutcome>>, EpisodesError> {
    let end = first + episodes as u64;
    let mut out: Vec<BTreeMap<u64, EpisodeOutcome>> = vec![BTreeMap::new(); columns.len()];
    for (column, o) in rows {
        let c = columns.iter().position(|c| *c == column).ok_or_else(|| {
            EpisodesError::UnknownColumn {
                column: column_name(column),
            }
        })?;
        if !(first..end).contains(&o.situation) {
            return Err(EpisodesError::OutOfRange {
                column: column_name(column),
                situation: o.situation,
                first,
                end,
            });
        }
        let k = o.situation;
        if out[c].insert(k, o).is_some() {
            return Err(EpisodesError::Duplicate {
                column: column_name(column),
                situation: k,
            });
        }
    }
    Ok(out)
}

/// The table of rows that cover `columns` x `first..first + episodes` exactly once, as the
/// runner would have computed it in one go.
pub fn table(
    table: TableId,
    seed: u64,
    columns: &[Column],
    first: u64,
    episodes: usize,
    rows: Vec<(Column, EpisodeOutcome)>,
) -> Result<TableResult, EpisodesError> {
    let grouped = by_column(columns, first, episodes, rows)?;
    let mut results = Vec::with_capacity(columns.len());
    for (column, outcomes) in columns.iter().zip(grouped) {
        if outcomes.len() != episodes {
            let first_missing = (first..first + episodes as u64)
                .find(|k| !outcomes.contains_key(k))
                .unwrap_or(first);
            return Err(EpisodesError::Missing {
                column: column_name(*column),
                missing: episodes - outcomes.len(),
                episodes,
                first_missing,
            });
        }
        let outcomes: Vec<EpisodeOutcome> = outcomes.into_values().collect();
        results.push(ColumnResult {
            column: *column,
            metrics: ColumnMetrics::from_outcomes(&outcomes),
            outcomes,
        });
    }
    Ok(TableResult {
        table,
        seed,
        first,
        episodes,
        columns: results,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn outcome(k: u64, collision: bool) -> EpisodeOutcome {
        EpisodeOutcome {
            situation: k,
            ego_mean_speed: 4.0 + 1.0 / (k as f64 + 3.0),
            collision: collision.then(|| CollisionRecord {
                situation: k,
                time: 3.1 + 0.1,
                vehicles: (0, 2),
                relative_speed: 7.0 / 3.0,
                ego_speed: 0.1 + 0.2,
                ego_at_fault: true,
            }),
            decisions: 24,
            decision_ms_sum: 1.0 / 7.0,
            decision_ms_max: 0.5,
        }
    }

    const COL: Column = Column {
        method: Method::FinitePfoRss,
        surrounding: Surrounding::Ne,
    };

    #[test]
    fn rows_round_trip_bit_for_bit() {
        let mut text = format!("{HEADER}\n");
        let rows: Vec<_> = (0..4).map(|k| (COL, outcome(k, k == 2))).collect();
        for (c, o) in &rows {
            text.push_str(&row(*c, o));
        }
        let parsed = parse(&text).unwrap();
        assert_eq!(parsed.rows, rows);
        assert_eq!(parsed.complete_len, text.len());
        let t = table(TableId::One, 1, &[COL], 0, 4, parsed.rows).unwrap();
        assert_eq!(csv(&t), text);
    }

    #[test]
    fn a_cut_last_line_is_dropped_and_bad_lines_refused() {
        let full = format!("{HEADER}\n{}", row(COL, &outcome(0, false)));
        let cut = format!("{full}finite_pfo_rss,ne,1,4.2");
        let parsed = parse(&cut).unwrap();
        assert_eq!(parsed.rows.len(), 1);
        assert_eq!(parsed.complete_len, full.len());
        let bad = format!("{full}finite_pfo_rss,ne,x,4.2,false,false,,,,,,24,1,1\n");
        assert!(matches!(
            parse(&bad),
            Err(EpisodesError::Row { line: 3, .. })
        ));
        assert!(matches!(
            parse("method,surrounding,situation\n"),
            Err(EpisodesError::Header { .. })
        ));
    }

    #[test]
    fn a_table_needs_every_situation_once() {
        let rows = vec![(COL, outcome(0, false)), (COL, outcome(2, false))];
        assert!(matches!(
            table(TableId::One, 1, &[COL], 0, 3, rows.clone()),
            Err(EpisodesError::Missing {
                first_missing: 1,
                ..
            })
        ));
        let twice = vec![(COL, outcome(0, false)), (COL, outcome(0, false))];
        assert!(matches!(
            table(TableId::One, 1, &[COL], 0, 2, twice),
            Err(EpisodesError::Duplicate { .. })
        ));
        assert!(matches!(
            table(TableId::One, 1, &[COL], 1, 2, rows),
            Err(EpisodesError::OutOfRange { situation: 0, .. })
        ));
    }
}
