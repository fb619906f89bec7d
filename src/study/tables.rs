//! Writers of a table's outputs (pure: they return text; the CLI writes the files).
//!
//! `table.md` has the paper's layout with pgame's value (bold) beside the paper's (in
//! parentheses) in every cell, `table.csv` and `table.json` one record per column,
//! `collisions.csv` one row per ego collision, `episodes.csv` one row per situation and column
//! ([`super::episodes`]). Rates carry their 95 % Clopper-Pearson interval and the average
//! speed its standard error ([`super::confidence`]).

use super::confidence::{clopper_pearson, Interval, LEVEL};
use super::metrics::AvgMax;
use super::runner::{Column, Method, Surrounding, TableId, TableResult};
use serde::Serialize;
use std::fmt::Write as _;

/// The paper's figures for one column (Tables I–III), for the "paper" value of every cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperColumn {
    pub collisions: u32,
    pub episodes: u32,
    pub avg_ego_speed: f64,
    pub rel_collision_speed: Option<(f64, f64)>,
    pub ego_collision_speed: Option<(f64, f64)>,
    /// Average / maximum decision time, s, as printed (`None` for "<0.01").
    pub decision_s: Option<(f64, f64)>,
}

/// The paper's value of `column` in `table`.
pub fn paper(table: TableId, column: Column) -> Option<PaperColumn> {
    use Method::*;
    use Surrounding::*;
    let c = |collisions, avg, rel, ego, time| PaperColumn {
        collisions,
        episodes: 5000,
        avg_ego_speed: avg,
        rel_collision_speed: rel,
        ego_collision_speed: ego,
        decision_s: time,
    };
    let t1f = Some((0.05, 0.10));
    let t1c = Some((0.07, 0.28));
    let brd = Some((0.24, 0.93));
    // An envelope ego is compared with the paper's figures for the method it restricts.
    Some(
        match (table, column.method.paper_method(), column.surrounding) {
            (TableId::One, FinitePfo, Ne) => c(0, 3.78, None, None, t1f),
            (TableId::One, FinitePfo, ConstantSpeed) => c(0, 3.05, None, None, t1f),
            (TableId::One, FinitePfo, RandomAcceleration) => {
                c(21, 3.01, Some((10.16, 13.56)), Some((8.06, 9.50)), t1f)
            }
            (TableId::One | TableId::Two, ContinuousPfo, Ne) => c(0, 3.93, None, None, t1c),
            (TableId::One | TableId::Two, ContinuousPfo, ConstantSpeed) => {
                c(0, 3.21, None, None, t1c)
            }
            (TableId::One | TableId::Two, ContinuousPfo, RandomAcceleration) => {
                c(14, 3.09, Some((10.54, 14.68)), Some((8.06, 9.61)), t1c)
            }
            (TableId::Two, ContinuousBrd, Ne) => c(0, 4.18, None, None, brd),
            (TableId::Two, ContinuousBrd, ConstantSpeed) => {
                c(61, 3.70, Some((8.84, 9.62)), Some((7.19, 8.36)), brd)
            }
            (TableId::Two, ContinuousBrd, RandomAcceleration) => {
                c(106, 3.58, Some((9.62, 12.88)), Some((6.67, 8.70)), brd)
            }
            (TableId::Three, FinitePfo, Ne) => c(0, 3.78, None, None, t1f),
            (TableId::Three, FinitePfo, ConstantSpeed) => c(0, 3.05, None, None, t1f),
            (TableId::Three, Pcca, Ne) => c(0, 5.00, None, None, None),
            (TableId::Three, Pcca, ConstantSpeed) => {
                c(2229, 4.19, Some((5.23, 7.07)), Some((0.72, 5.00)), None)
            }
            (TableId::Three, Dqn, Ne) => c(0, 4.57, None, None, None),
            (TableId::Three, Dqn, ConstantSpeed) => {
                c(2403, 4.89, Some((6.82, 7.07)), Some((4.63, 5.00)), None)
            }
            _ => return None,
        },
    )
}

fn method_label(m: Method) -> &'static str {
    match m {
        Method::FinitePfo => "Finite potential game (PFO)",
        Method::ContinuousPfo => "Continuous potential game (PFO)",
        Method::ContinuousBrd => "Best response dynamics (continuous)",
        Method::Pcca => "Control barrier function (PCCA)",
        Method::Dqn => "Reinforcement learning (double DQN)",
        Method::FinitePfoRss => "Finite potential game (PFO) + RSS envelope",
        Method::ContinuousPfoRss => "Continuous potential game (PFO) + RSS envelope",
        Method::ContinuousBrdRss => "Best response dynamics (continuous) + RSS envelope",
    }
}

fn surrounding_label(s: Surrounding) -> &'static str {
    match s {
        Surrounding::Ne => "NE",
        Surrounding::ConstantSpeed => "Constant speed",
        Surrounding::RandomAcceleration => "Random acceleration",
    }
}

fn title(t: TableId) -> &'static str {
    match t {
        TableId::One => "Table I — Finite potential game vs. continuous potential game",
        TableId::Two => "Table II — Best response dynamics vs. potential function optimization",
        TableId::Three => {
            "Table III — Potential game vs. control barrier function vs. reinforcement learning"
        }
    }
}

fn avgmax(a: Option<AvgMax>) -> String {
    a.map_or("N/A".into(), |a| format!("{:.2}/{:.2}", a.avg, a.max))
}

fn paper_avgmax(a: Option<(f64, f64)>) -> String {
    a.map_or("N/A".into(), |(x, y)| format!("{x:.2}/{y:.2}"))
}

/// Renders one cell from pgame's column and the paper's.
type CellFn = dyn Fn(&super::runner::ColumnResult, Option<PaperColumn>) -> String;

/// `table.md`: the paper's layout, pgame's value (bold) and the paper's (in parentheses) in
/// every cell.
pub fn markdown(r: &TableResult) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# {}\n", title(r.table));
    let range = if r.first == 0 {
        String::new()
    } else {
        format!(" (situations {}..{})", r.first, r.first + r.episodes as u64)
    };
    let _ = writeln!(
        s,
        "{} situations per column{range}, seed {}. Every cell: **ours** (paper). Rates: the \
         95 % Clopper-Pearson interval of ours in brackets, in %; average speed: ours ± its \
         standard error. Decision times: ours in ms on this machine (Rust), the paper's in s \
         (MATLAB, i7-10750H).\n",
        r.episodes, r.seed
    );
    // Header: one group per method.
    let _ = write!(s, "| |");
    for c in &r.columns {
        let _ = write!(s, " {} |", method_label(c.column.method));
    }
    let _ = write!(s, "\n|---|");
    for _ in &r.columns {
        let _ = write!(s, "---|");
    }
    let _ = write!(s, "\n| Surrounding vehicles' strategies |");
    for c in &r.columns {
        let _ = write!(s, " {} |", surrounding_label(c.column.surrounding));
    }
    let rows: [(&str, &CellFn); 6] = [
        ("Collision rate", &|c, p| {
            format!(
                "**{}/{}** {} ({})",
                c.metrics.collisions,
                c.metrics.episodes,
                interval_percent(clopper_pearson(
                    c.metrics.collisions,
                    c.metrics.episodes,
                    LEVEL
                )),
                p.map_or("—".into(), |p| format!("{}/{}", p.collisions, p.episodes))
            )
        }),
        ("Ego-at-fault collisions (RSS blame)", &|c, _| {
            format!(
                "**{}/{}** {} (—)",
                c.metrics.ego_at_fault_collisions,
                c.metrics.episodes,
                interval_percent(clopper_pearson(
                    c.metrics.ego_at_fault_collisions,
                    c.metrics.episodes,
                    LEVEL
                )),
            )
        }),
        ("Average ego speed (m/s)", &|c, p| {
            format!(
                "**{:.2}{}** ({})",
                c.metrics.avg_ego_speed,
                c.metrics
                    .avg_ego_speed_std_error
                    .map_or(String::new(), |e| format!(" ± {e:.3}")),
                p.map_or("—".into(), |p| format!("{:.2}", p.avg_ego_speed))
            )
        }),
        ("Avg/Max relative collision speed (m/s)", &|c, p| {
            format!(
                "**{}** ({})",
                avgmax(c.metrics.rel_collision_speed),
                p.map_or("—".into(), |p| paper_avgmax(p.rel_collision_speed))
            )
        }),
        ("Avg/Max ego speed at collision (m/s)", &|c, p| {
            format!(
                "**{}** ({})",
                avgmax(c.metrics.ego_collision_speed),
                p.map_or("—".into(), |p| paper_avgmax(p.ego_collision_speed))
            )
        }),
        ("Avg/Max decision time", &|c, p| {
            let ours = c
                .metrics
                .decision_ms
                .map_or("N/A".into(), |d| format!("{:.3}/{:.3} ms", d.avg, d.max));
            let theirs = p.map_or("—".into(), |p| {
                p.decision_s
                    .map_or("<0.01/<0.01 s".into(), |(a, m)| format!("{a:.2}/{m:.2} s"))
            });
            format!("**{ours}** ({theirs})")
        }),
    ];
    for (label, f) in rows {
        let _ = write!(s, "\n| {label} |");
        for c in &r.columns {
            let _ = write!(s, " {} |", f(c, paper(r.table, c.column)));
        }
    }
    s.push('\n');
    s
}

/// A rate as a percentage with three significant digits (`0` for none).
pub fn percent(rate: f64) -> String {
    let p = 100.0 * rate;
    if p == 0.0 {
        return "0".into();
    }
    let digits = (2 - p.abs().log10().floor() as i32).clamp(0, 9) as usize;
    format!("{p:.digits$}")
}

/// `[low, high] %` of an interval (`[N/A]` without one).
pub fn interval_percent(i: Option<Interval>) -> String {
    i.map_or("[N/A]".into(), |i| {
        format!("[{}, {}] %", percent(i.low), percent(i.high))
    })
}

/// One record of `table.json` / `table.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ColumnRecord {
    pub method: String,
    pub surrounding: String,
    pub episodes: usize,
    pub collisions: usize,
    pub ego_at_fault_collisions: usize,
    pub avg_ego_speed: f64,
    pub avg_rel_collision_speed: Option<f64>,
    pub max_rel_collision_speed: Option<f64>,
    pub avg_ego_collision_speed: Option<f64>,
    pub max_ego_collision_speed: Option<f64>,
    pub avg_decision_ms: Option<f64>,
    pub max_decision_ms: Option<f64>,
    pub paper_collisions: Option<u32>,
    pub paper_avg_ego_speed: Option<f64>,
    /// 95 % Clopper-Pearson interval of the collision rate (`collisions / episodes`).
    pub collision_rate_ci95_low: Option<f64>,
    pub collision_rate_ci95_high: Option<f64>,
    /// 95 % Clopper-Pearson interval of the at-fault rate (`ego_at_fault_collisions /
    /// episodes`).
    pub ego_at_fault_rate_ci95_low: Option<f64>,
    pub ego_at_fault_rate_ci95_high: Option<f64>,
    /// Standard error of `avg_ego_speed`, m/s.
    pub avg_ego_speed_std_error: Option<f64>,
}

/// One record per column.
pub fn records(r: &TableResult) -> Vec<ColumnRecord> {
    r.columns
        .iter()
        .map(|c| {
            let m = &c.metrics;
            let p = paper(r.table, c.column);
            let collisions = clopper_pearson(m.collisions, m.episodes, LEVEL);
            let at_fault = clopper_pearson(m.ego_at_fault_collisions, m.episodes, LEVEL);
            ColumnRecord {
                method: c.column.method.name().into(),
                surrounding: c.column.surrounding.name().into(),
                episodes: m.episodes,
                collisions: m.collisions,
                ego_at_fault_collisions: m.ego_at_fault_collisions,
                avg_ego_speed: m.avg_ego_speed,
                avg_rel_collision_speed: m.rel_collision_speed.map(|a| a.avg),
                max_rel_collision_speed: m.rel_collision_speed.map(|a| a.max),
                avg_ego_collision_speed: m.ego_collision_speed.map(|a| a.avg),
                max_ego_collision_speed: m.ego_collision_speed.map(|a| a.max),
                avg_decision_ms: m.decision_ms.map(|a| a.avg),
                max_decision_ms: m.decision_ms.map(|a| a.max),
                paper_collisions: p.map(|p| p.collisions),
                paper_avg_ego_speed: p.map(|p| p.avg_ego_speed),
                collision_rate_ci95_low: collisions.map(|i| i.low),
                collision_rate_ci95_high: collisions.map(|i| i.high),
                ego_at_fault_rate_ci95_low: at_fault.map(|i| i.low),
                ego_at_fault_rate_ci95_high: at_fault.map(|i| i.high),
                avg_ego_speed_std_error: m.avg_ego_speed_std_error,
            }
        })
        .collect()
}

/// `table.json`.
pub fn json(r: &TableResult) -> Result<String, serde_json::Error> {
    serde_json::to_string_pretty(&records(r))
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:.6}"))
}

/// A rate in scientific notation (bounds of small rates would round to 0 at 6 decimals).
fn exp(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:.6e}"))
}

/// `table.csv`.
pub fn csv(r: &TableResult) -> String {
    let mut s = String::from(
        "method,surrounding,episodes,collisions,ego_at_fault_collisions,avg_ego_speed,avg_rel_collision_speed,\
         max_rel_collision_speed,avg_ego_collision_speed,max_ego_collision_speed,\
         avg_decision_ms,max_decision_ms,paper_collisions,paper_avg_ego_speed,\
         collision_rate_ci95_low,collision_rate_ci95_high,ego_at_fault_rate_ci95_low,\
         ego_at_fault_rate_ci95_high,avg_ego_speed_std_error\n",
    );
    for c in records(r) {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.6},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            c.method,
            c.surrounding,
            c.episodes,
            c.collisions,
            c.ego_at_fault_collisions,
            c.avg_ego_speed,
            opt(c.avg_rel_collision_speed),
            opt(c.max_rel_collision_speed),
            opt(c.avg_ego_collision_speed),
            opt(c.max_ego_collision_speed),
            opt(c.avg_decision_ms),
            opt(c.max_decision_ms),
            c.paper_collisions.map_or(String::new(), |x| x.to_string()),
            opt(c.paper_avg_ego_speed),
            exp(c.collision_rate_ci95_low),
            exp(c.collision_rate_ci95_high),
            exp(c.ego_at_fault_rate_ci95_low),
            exp(c.ego_at_fault_rate_ci95_high),
            opt(c.avg_ego_speed_std_error),
        );
    }
    s
}

/// `collisions.csv`: every ego collision, with the scenario file that replays it.
pub fn collisions_csv(r: &TableResult) -> String {
    let mut s = String::from(
        "method,surrounding,situation,time_s,ego,other,relative_speed,ego_speed,ego_at_fault,replay\n",
    );
    for c in &r.columns {
        for o in &c.outcomes {
            if let Some(k) = &o.collision {
                let _ = writeln!(
                    s,
                    "{},{},{},{:.2},{},{},{:.4},{:.4},{},{}",
                    c.column.method.name(),
                    c.column.surrounding.name(),
                    k.situation,
                    k.time,
                    k.vehicles.0,
                    k.vehicles.1,
                    k.relative_speed,
                    k.ego_speed,
                    k.ego_at_fault,
                    replay_name(c.column, k.situation),
                );
            }
        }
    }
    s
}

/// `episodes.csv`: one row per situation and column ([`super::episodes`]), so two columns
/// can be compared situation by situation and the table rebuilt from its rows.
pub fn episodes_csv(r: &TableResult) -> String {
    super::episodes::csv(r)
}

/// File name (under `DIR/replay/`) of the scenario that replays a situation of a column.
pub fn replay_name(column: Column, situation: u64) -> String {
    format!(
        "replay/{}_{}_{}.yaml",
        column.method.name(),
        column.surrounding.name(),
        situation
    )
}

/// The timing-free part of a table (what must not depend on the number of threads).
pub fn reproducible_fingerprint(r: &TableResult) -> String {
    let mut s = String::new();
    for c in &r.columns {
        for o in &c.outcomes {
            let _ = writeln!(
                s,
                "{} {} {} {:.12} {:?} {}",
                c.column.method.name(),
                c.column.surrounding.name(),
                o.situation,
                o.ego_mean_speed,
                o.collision,
                o.decisions
            );
        }
    }
    s
}
