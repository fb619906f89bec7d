//! Replayed traffic: vehicles that drive a given trajectory (a recording such as NGSIM or
//! highD, or a script) and react to nothing, so that a planner meets traffic that does
//! exactly what was recorded, whatever the ego does.
//!
//! A trajectory is a list of [`ReplaySample`]s in the road frame: time `t` (s from the
//! episode start), station `s` (m; on highways along the right edge, at intersections along
//! the vehicle's route), lateral offset `d` (m from the right edge, highways only; absent: the
//! vehicle's lane centre) and speed `v` (m/s). At every integration step the world sets the
//! vehicle's state from the trajectory at the step's end time ([`Trajectory::at`]): `s`, `d`
//! and `v` interpolated linearly, the heading the road's turned by the direction of the
//! lateral motion, so that a recorded lane change shows the heading and lateral velocity
//! other vehicles observe of a real one. Before the first sample the vehicle drives towards
//! it at its speed and offset (it arrives there at the sample's time); after the last one it
//! keeps the last speed and offset.
//!
//! [`tracks_from_log`] turns a run's `log.csv` into trajectories and [`samples_to_csv`]
//! writes one as the file a scenario's `replay: {file: ...}` reads, so recorded traffic can be
//! replayed with a different ego.

use crate::game::{Action, Environment};
use crate::road::Highway;
use crate::vehicle::{BicycleParams, LaneChoice, LaneDriver, VehicleState};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;
use std::sync::Arc;
use thiserror::Error;

/// One sample of a replayed trajectory, in the road frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplaySample {
    /// Time from the episode start, s.
    pub t: f64,
    /// Station, m: along the right road edge (highways) or the vehicle's route.
    pub s: f64,
    /// Lateral offset from the right road edge, m (highways only; absent: the vehicle's lane
    /// centre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d: Option<f64>,
    /// Speed, m/s.
    pub v: f64,
}

/// Where a sample was given, so that an error points at it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// Index in an inline `samples` list (from 0, as the list's entries are counted in the
    /// scenario's other messages).
    Sample(usize),
    /// Line of a CSV file (from 1, the header being line 1), as an editor shows it.
    Line(usize),
}

impl fmt::Display for Row {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Row::Sample(k) => write!(f, "samples[{k}]"),
            Row::Line(n) => write!(f, "line {n}"),
        }
    }
}

/// Why a trajectory (or a log to convert) was refused.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ReplayError {
    #[error("no samples (a replayed trajectory needs at least one)")]
    Empty,
    #[error("{at}: {field} must be finite, got {value}")]
    NotFinite {
        at: Row,
        field: &'static str,
        value: f64,
    },
    #[error(
        "{at}: t = {t} s does not come after the previous sample's t = {previous} s \
         (times must increase strictly)"
    )]
    TimeOrder { at: Row, t: f64, previous: f64 },
    #[error("{at}: speed v = {v} m/s is negative")]
    NegativeSpeed { at: Row, v: f64 },
    #[error("{at}: s = {s} m lies outside the {what} (stations {min} to {max} m)")]
    OutsideRoad {
        at: Row,
        s: f64,
        what: &'static str,
        min: f64,
        max: f64,
    },
    #[error(
        "the first sample's speed puts the vehicle at s = {s} m at t = 0, outside the {what} \
         (stations {min} to {max} m): add a sample at t = 0"
    )]
    StartOutsideRoad {
        s: f64,
        what: &'static str,
        min: f64,
        max: f64,
    },
    #[error("{at}: d is given, but an intersection vehicle's lateral position is its route's")]
    LateralOnRoute { at: Row },
    #[error("{at}: {reason}")]
    Csv { at: Row, reason: String },
    #[error("cannot read {path}: {reason}")]
    Io { path: String, reason: String },
    #[error("{0}")]
    Source(&'static str),
}

/// The road frame a trajectory is replayed in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frame {
    /// A highway of `length` m; samples without `d` keep `default_d` (the vehicle's lane
    /// centre).
    Highway { default_d: f64, length: f64 },
    /// A route of `length` m: samples have no `d`.
    Route { length: f64 },
}

impl Frame {
    /// The stations a sample may have, and what they lie on: the road or route, and the
    /// straight extensions beyond its ends on which the simulator keeps driving vehicles (the
    /// paper's scenarios start cars behind the road's start, traffic leaves an intersection
    /// past its exits), up to the road's length or 1 km beyond them, whichever is more. On a
    /// route, as for any route vehicle's `s`, not before its start. Further away is a
    /// station in another frame or unit, not traffic.
    fn bounds(self) -> (f64, f64, &'static str) {
        let margin = |length: f64| length.max(1000.0);
        match self {
            Frame::Highway { length, .. } => (
                -margin(length),
                length + margin(length),
                "road and its extensions",
            ),
            Frame::Route { length } => (0.0, length + margin(length), "route and its extension"),
        }
    }
}

/// Longest lane change, s: a lateral motion is looked for this far around an instant, which
/// keeps the search short on a trajectory that drifts sideways for its whole length.
const LANE_CHANGE_SPAN: f64 = 10.0;

/// A validated trajectory: at least one sample, times strictly increasing, finite values,
/// non-negative speeds, stations on the road.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// `(t, s, d, v)`, never empty.
    points: Vec<[f64; 4]>,
}

/// A trajectory at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Station, m.
    pub s: f64,
    /// Lateral offset from the right road edge, m (0 on routes).
    pub d: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Rate of the station, m/s (the slope of the piece the instant lies on).
    pub s_rate: f64,
    /// Rate of the lateral offset, m/s (positive: to the left).
    pub d_rate: f64,
}

impl Trajectory {
    /// The trajectory of inline `samples` in `frame`.
    pub fn new(samples: &[ReplaySample], frame: Frame) -> Result<Self, ReplayError> {
        Self::build(samples, frame, Row::Sample)
    }

    /// The trajectory of a CSV file's text (header `t,s,d,v` or `t,s,v`, any column order,
    /// an empty `d` cell keeping the default offset) in `frame`.
    pub fn from_csv(text: &str, frame: Frame) -> Result<Self, ReplayError> {
        let (samples, lines) = parse_csv(text)?;
        Self::build(&samples, frame, |k| {
            Row::Line(lines.get(k).copied().unwrap_or_default())
        })
    }

    fn build(
        samples: &[ReplaySample],
        frame: Frame,
        row: impl Fn(usize) -> Row,
    ) -> Result<Self, ReplayError> {
        if samples.is_empty() {
            return Err(ReplayError::Empty);
        }
        let (min, max, what) = frame.bounds();
        let mut points: Vec<[f64; 4]> = Vec::with_capacity(samples.len());
        for (k, p) in samples.iter().enumerate() {
            let at = row(k);
            for (field, value) in [
                ("t", Some(p.t)),
                ("s", Some(p.s)),
                ("d", p.d),
                ("v", Some(p.v)),
            ] {
                if let Some(value) = value.filter(|x| !x.is_finite()) {
                    return Err(ReplayError::NotFinite { at, field, value });
                }
            }
            if let Some(previous) = points.last().map(|q| q[0]).filter(|&q| p.t <= q) {
                return Err(ReplayError::TimeOrder {
                    at,
                    t: p.t,
                    previous,
                });
            }
            if p.v < 0.0 {
                return Err(ReplayError::NegativeSpeed { at, v: p.v });
            }
            if !(min..=max).contains(&p.s) {
                return Err(ReplayError::OutsideRoad {
                    at,
                    s: p.s,
                    what,
                    min,
                    max,
                });
            }
            let d = match (frame, p.d) {
                (Frame::Highway { .. }, Some(d)) => d,
                (Frame::Highway { default_d, .. }, None) => default_d,
                (Frame::Route { .. }, None) => 0.0,
                (Frame::Route { .. }, Some(_)) => return Err(ReplayError::LateralOnRoute { at }),
            };
            points.push([p.t, p.s, d, p.v]);
        }
        let track = Self { points };
        let start = track.at(0.0).s;
        if !(min..=max).contains(&start) {
            return Err(ReplayError::StartOutsideRoad {
                s: start,
                what,
                min,
                max,
            });
        }
        Ok(track)
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Always false: a trajectory has at least one sample.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The trajectory at time `t` (s from the episode start): linear between samples; before
    /// the first sample, its offset and speed, at the station driving at that speed reaches
    /// the sample's at its time; after the last, its offset and speed from its station on.
    pub fn at(&self, t: f64) -> TrackPoint {
        let p = &self.points;
        let k = p.partition_point(|q| q[0] <= t);
        let hold = |[t0, s, d, v]: [f64; 4]| TrackPoint {
            s: s + v * (t - t0),
            d,
            v,
            s_rate: v,
            d_rate: 0.0,
        };
        match (k.checked_sub(1).and_then(|i| p.get(i)), p.get(k)) {
            (Some(&a), Some(&b)) => {
                let span = b[0] - a[0];
                let f = (t - a[0]) / span;
                let lerp = |i: usize| a[i] + f * (b[i] - a[i]);
                TrackPoint {
                    s: lerp(1),
                    d: lerp(2),
                    v: lerp(3),
                    s_rate: (b[1] - a[1]) / span,
                    d_rate: (b[2] - a[2]) / span,
                }
            }
            (Some(&a), None) => hold(a),
            (None, Some(&b)) => hold(b),
            // Never empty (see `build`); a vehicle at rest at the origin is the harmless
            // answer if it were.
            (None, None) => TrackPoint {
                s: 0.0,
                d: 0.0,
                v: 0.0,
                s_rate: 0.0,
                d_rate: 0.0,
            },
        }
    }

    /// The offsets where the lateral motion under way at `t` started and where it ends (the
    /// samples over which the offset moves the same way, within [`LANE_CHANGE_SPAN`] of
    /// `t`), if the offset is moving.
    fn lateral_run(&self, t: f64) -> Option<(f64, f64)> {
        let p = &self.points;
        // The direction of the offset's motion from sample j to j + 1 (0: none).
        let moving = |j: usize| match (p.get(j), p.get(j + 1)) {
            (Some(a), Some(b)) if b[2] != a[2] => (b[2] - a[2]).signum(),
            _ => 0.0,
        };
        let near = |j: usize| {
            p.get(j)
                .is_some_and(|q| (q[0] - t).abs() <= LANE_CHANGE_SPAN)
        };
        let k = p.partition_point(|q| q[0] <= t).checked_sub(1)?;
        let sign = moving(k);
        if sign == 0.0 {
            return None;
        }
        let mut end = k + 1;
        while near(end) && moving(end) == sign {
            end += 1;
        }
        let mut start = k;
        while start > 0 && near(start) && moving(start - 1) == sign {
            start -= 1;
        }
        Some((p.get(start)?[2], p.get(end)?[2]))
    }

    /// The lane change under way at `t`, as `(target lane, +1 left / -1 right)`: a lateral
    /// motion that ends in another lane than it started (a correction within the lane is
    /// none). The others see it as a signalling driver's target lane.
    fn lane_change(&self, road: &Highway, t: f64) -> Option<(i64, i8)> {
        let (from, to) = self.lateral_run(t)?;
        let (from, to) = (road.lane_of(from), road.lane_of(to));
        (from != to).then_some((to, if to > from { 1 } else { -1 }))
    }

    /// The lane choice the lateral motion at `t` amounts to (what the log records and
    /// planners' decisions report for the vehicle).
    pub fn lane_choice(&self, road: &Highway, t: f64) -> LaneChoice {
        match self.lane_change(road, t) {
            Some((_, 1)) => LaneChoice::Left,
            Some(_) => LaneChoice::Right,
            None => LaneChoice::Keep,
        }
    }

    /// The bicycle state and lane-driver state of the trajectory at `t` on `road`: heading
    /// the road's turned by the direction of the motion in the road frame, no slip.
    pub fn highway_state(&self, road: &Highway, t: f64) -> (VehicleState, LaneDriver) {
        let q = self.at(t);
        let (p, road_heading) = road.to_global_point(q.s, q.d);
        // Speed along the offset line: the station runs along the right edge.
        let along = q.s_rate.abs() * (1.0 - road.curvature_at(q.s) * q.d).max(0.0);
        let lateral = if along == 0.0 && q.d_rate == 0.0 {
            0.0
        } else {
            q.d_rate.atan2(along)
        };
        let state = VehicleState {
            x: p.x,
            y: p.y,
            v: q.v,
            phi: road_heading + lateral,
            beta: 0.0,
        };
        let driver = match self.lane_change(road, t) {
            Some((target_lane, changing)) => LaneDriver {
                target_lane,
                changing,
                hint: Default::default(),
            },
            None => LaneDriver {
                target_lane: road.lane_of(q.d),
                changing: 0,
                hint: Default::default(),
            },
        };
        (state, driver)
    }

    /// What the vehicle "decides" at `time`: the trajectory's acceleration over the next
    /// integration step from its current `speed`, and the lane choice of its lateral motion.
    pub fn action(&self, env: &Environment, speed: f64, time: f64, dt: f64) -> Action {
        Action {
            accel: (self.at(time + dt).v - speed) / dt,
            lane: match env {
                Environment::Highway(road) => self.lane_choice(road, time),
                Environment::Intersection(_) => LaneChoice::Keep,
            },
        }
    }
}

/// The front steering a kinematic bicycle of `bicycle`'s geometry needs to turn at
/// `yaw_rate` (rad/s) at `speed` (m/s): what a replayed vehicle's log records as its steering
/// (0 below 0.1 m/s, where a turn says nothing about steering).
pub fn equivalent_steer(bicycle: &BicycleParams, speed: f64, yaw_rate: f64) -> f64 {
    if speed > 0.1 {
        // The bicycle turns at v / lr sin(beta).
        let slip = (yaw_rate * bicycle.lr / speed).clamp(-1.0, 1.0).asin();
        bicycle.steer_for_slip(slip)
    } else {
        0.0
    }
}

/// A vehicle's replayed trajectory in a scenario file: inline `samples` or a CSV `file`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplaySpec {
    /// Inline samples, in time order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<Vec<ReplaySample>>,
    /// CSV file (header `t,s,d,v` or `t,s,v`), relative to the scenario file's directory when
    /// the scenario is loaded from a file, else to the working directory.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// The file's text once read ([`ReplaySpec::read_file`]); not part of the file format.
    #[serde(skip)]
    text: Option<Arc<str>>,
}

impl ReplaySpec {
    /// Inline samples.
    pub fn from_samples(samples: Vec<ReplaySample>) -> Self {
        Self {
            samples: Some(samples),
            ..Self::default()
        }
    }

    /// A CSV file, read by [`ReplaySpec::read_file`].
    pub fn from_file(path: impl Into<String>) -> Self {
        Self {
            file: Some(path.into()),
            ..Self::default()
        }
    }

    /// Reads the CSV file (relative to `base` when given, else to the working directory);
    /// nothing to do for inline samples.
    pub fn read_file(&mut self, base: Option<&Path>) -> Result<(), ReplayError> {
        let Some(file) = &self.file else {
            return Ok(());
        };
        let path = match base {
            Some(dir) => dir.join(file),
            None => Path::new(file).to_path_buf(),
        };
        let text = std::fs::read_to_string(&path).map_err(|e| ReplayError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        self.text = Some(text.into());
        Ok(())
    }

    /// Where the samples come from, for messages: `samples` or `file 'NAME'`.
    pub fn origin(&self) -> String {
        match &self.file {
            Some(f) => format!("file '{f}'"),
            None => "samples".into(),
        }
    }

    /// The validated trajectory in `frame`.
    pub fn trajectory(&self, frame: Frame) -> Result<Trajectory, ReplayError> {
        match (&self.samples, &self.file, &self.text) {
            (Some(samples), None, _) => Trajectory::new(samples, frame),
            (None, Some(_), Some(text)) => Trajectory::from_csv(text, frame),
            (None, Some(_), None) => Err(ReplayError::Source(
                "the file has not been read (Scenario::load and Scenario::parse read it, \
                 else ReplaySpec::read_file)",
            )),
            (Some(_), Some(_), _) => Err(ReplayError::Source(
                "give either `samples` or `file`, not both",
            )),
            (None, None, _) => Err(ReplayError::Source("needs `samples` or `file`")),
        }
    }
}

/// Splits a line of comma-separated cells, trimmed.
fn cells(line: &str) -> Vec<&str> {
    line.split(',').map(str::trim).collect()
}

/// Samples and their line numbers of a replay CSV file.
fn parse_csv(text: &str) -> Result<(Vec<ReplaySample>, Vec<usize>), ReplayError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let Some((header_line, header)) = lines.next() else {
        return Err(ReplayError::Empty);
    };
    let names = cells(header);
    let csv = |at: usize, reason: String| ReplayError::Csv {
        at: Row::Line(at),
        reason,
    };
    // Column of t, s, d, v.
    let mut col: [Option<usize>; 4] = [None; 4];
    for (k, name) in names.iter().enumerate() {
        let slot = match name.to_ascii_lowercase().as_str() {
            "t" => 0,
            "s" => 1,
            "d" => 2,
            "v" => 3,
            _ => {
                return Err(csv(
                    header_line,
                    format!("unknown column '{name}' (the header is t,s,d,v or t,s,v)"),
                ))
            }
        };
        if col[slot].replace(k).is_some() {
            return Err(csv(header_line, format!("column '{name}' appears twice")));
        }
    }
    for (slot, name) in [(0, "t"), (1, "s"), (3, "v")] {
        if col[slot].is_none() {
            return Err(csv(
                header_line,
                format!("no column '{name}' (the header is t,s,d,v or t,s,v)"),
            ));
        }
    }
    let mut samples = Vec::new();
    let mut numbers = Vec::new();
    for (line, l) in lines {
        let row = cells(l);
        if row.len() != names.len() {
            return Err(csv(
                line,
                format!("expected {} columns, found {}", names.len(), row.len()),
            ));
        }
        let cell = |slot: usize, name: &str| -> Result<Option<f64>, ReplayError> {
            match col[slot].and_then(|k| row.get(k)) {
                None | Some(&"") => Ok(None),
                Some(c) => c
                    .parse::<f64>()
                    .map(Some)
                    .map_err(|_| csv(line, format!("{name} = '{c}' is not a number"))),
            }
        };
        let required = |slot: usize, name: &str| {
            cell(slot, name)?.ok_or_else(|| csv(line, format!("{name} is empty")))
        };
        samples.push(ReplaySample {
            t: required(0, "t")?,
            s: required(1, "s")?,
            d: cell(2, "d")?,
            v: required(3, "v")?,
        });
        numbers.push(line);
    }
    Ok((samples, numbers))
}

/// The name [`samples_to_csv`]'s files get for vehicle `id` (`pgame simulate
/// --record-replay`).
pub fn file_name(id: u32) -> String {
    format!("vehicle_{id}.csv")
}

/// A trajectory as a replay CSV file: header `t,s,d,v` (`t,s,v` when no sample has `d`),
/// numbers in their shortest exact decimal form, so that reading the file gives the same
/// samples.
pub fn samples_to_csv(samples: &[ReplaySample]) -> String {
    let lateral = samples.iter().any(|p| p.d.is_some());
    let mut out = String::from(if lateral { "t,s,d,v\n" } else { "t,s,v\n" });
    for p in samples {
        let line = match (lateral, p.d) {
            (true, Some(d)) => format!("{},{},{},{}\n", p.t, p.s, d, p.v),
            (true, None) => format!("{},{},,{}\n", p.t, p.s, p.v),
            (false, _) => format!("{},{},{}\n", p.t, p.s, p.v),
        };
        out.push_str(&line);
    }
    out
}

/// Every vehicle's trajectory in a run's `log.csv` ([`super::Episode::to_csv`]), by id: at
/// each logged step its time, station, speed and, on highways (rows with a lane), its lateral
/// offset. Pure: the caller reads the file and picks the vehicles to replay (typically all
/// but the ego). Columns are found by name in the header, so added columns do not matter.
pub fn tracks_from_log(csv: &str) -> Result<BTreeMap<u32, Vec<ReplaySample>>, ReplayError> {
    let mut lines = csv
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let Some((header_line, header)) = lines.next() else {
        return Err(ReplayError::Empty);
    };
    let names = cells(header);
    let bad = |at: usize, reason: String| ReplayError::Csv {
        at: Row::Line(at),
        reason,
    };
    let column = |name: &str| {
        names.iter().position(|n| *n == name).ok_or_else(|| {
            bad(
                header_line,
                format!("no column '{name}': not a log.csv of `pgame simulate`"),
            )
        })
    };
    let [time, id, s, d, v, lane] = [
        column("time")?,
        column("id")?,
        column("s")?,
        column("d")?,
        column("v")?,
        column("lane")?,
    ];
    let mut tracks: BTreeMap<u32, Vec<ReplaySample>> = BTreeMap::new();
    for (line, l) in lines {
        let row = cells(l);
        if row.len() != names.len() {
            return Err(bad(
                line,
                format!("expected {} columns, found {}", names.len(), row.len()),
            ));
        }
        let text = |k: usize| row.get(k).copied().unwrap_or_default();
        let number = |k: usize, field: &'static str| -> Result<f64, ReplayError> {
            let c = text(k);
            let x: f64 = c
                .parse()
                .map_err(|_| bad(line, format!("{field} = '{c}' is not a number")))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(ReplayError::NotFinite {
                    at: Row::Line(line),
                    field,
                    value: x,
                })
            }
        };
        let who: u32 = text(id)
            .parse()
            .map_err(|_| bad(line, format!("id = '{}' is not a vehicle id", text(id))))?;
        let sample = ReplaySample {
            t: number(time, "time")?,
            s: number(s, "s")?,
            d: if text(lane).is_empty() {
                None
            } else {
                Some(number(d, "d")?)
            },
            v: number(v, "v")?,
        };
        let track = tracks.entry(who).or_default();
        if let Some(previous) = track.last().map(|p| p.t).filter(|&p| sample.t <= p) {
            return Err(ReplayError::TimeOrder {
                at: Row::Line(line),
                t: sample.t,
                previous,
            });
        }
        track.push(sample);
    }
    Ok(tracks)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HIGHWAY: Frame = Frame::Highway {
        default_d: 2.5,
        length: 1000.0,
    };

    fn sample(t: f64, s: f64, d: Option<f64>, v: f64) -> ReplaySample {
        ReplaySample { t, s, d, v }
    }

    #[test]
    fn interpolates_between_samples_and_holds_the_speed_outside_them() {
        let tr = Trajectory::new(
            &[
                sample(1.0, 20.0, None, 10.0),
                sample(3.0, 40.0, Some(7.5), 12.0),
            ],
            HIGHWAY,
        )
        .expect("valid");
        let before = tr.at(0.0);
        assert_eq!((before.s, before.d, before.v), (10.0, 2.5, 10.0));
        let mid = tr.at(2.0);
        assert_eq!((mid.s, mid.d, mid.v), (30.0, 5.0, 11.0));
        assert_eq!((mid.s_rate, mid.d_rate), (10.0, 2.5));
        let after = tr.at(4.0);
        assert_eq!(
            (after.s, after.d, after.v, after.d_rate),
            (52.0, 7.5, 12.0, 0.0)
        );
        // A sample's own time gives the sample.
        let at = tr.at(3.0);
        assert_eq!((at.s, at.d, at.v), (40.0, 7.5, 12.0));
    }

    #[test]
    fn a_lane_change_is_the_lateral_motion_into_another_lane() {
        let tr = Trajectory::new(
            &[
                sample(0.0, 0.0, Some(2.5), 10.0),
                sample(1.0, 10.0, Some(4.0), 10.0),
                sample(2.0, 20.0, Some(7.5), 10.0),
                sample(3.0, 30.0, Some(7.5), 10.0),
            ],
            HIGHWAY,
        )
        .expect("valid");
        assert_eq!(tr.lateral_run(0.5), Some((2.5, 7.5)));
        assert_eq!(tr.lateral_run(1.5), Some((2.5, 7.5)));
        assert_eq!(tr.lateral_run(2.5), None);
        let road = Highway::straight(3, 5.0, 1000.0).expect("road");
        assert_eq!(tr.lane_choice(&road, 0.5), LaneChoice::Left);
        // Across the lane line, the change is still under way until the motion ends.
        assert_eq!(tr.lane_change(&road, 1.5), Some((1, 1)));
        assert_eq!(tr.lane_choice(&road, 2.5), LaneChoice::Keep);
        // Moving within a lane is no lane change.
        let wobble = Trajectory::new(
            &[
                sample(0.0, 0.0, Some(2.5), 10.0),
                sample(1.0, 10.0, Some(3.5), 10.0),
            ],
            HIGHWAY,
        )
        .expect("valid");
        assert_eq!(wobble.lane_change(&road, 0.5), None);
        // A drift over the whole recording is searched 10 s around the instant only.
        let drift: Vec<ReplaySample> = (0..=100)
            .map(|k| sample(k as f64, 10.0 * k as f64, Some(2.5 + 0.1 * k as f64), 10.0))
            .collect();
        let drift = Trajectory::new(&drift, HIGHWAY).expect("valid");
        assert_eq!(
            drift.lateral_run(50.5),
            Some((2.5 + 0.1 * 40.0, 2.5 + 0.1 * 61.0))
        );
        let (state, driver) = tr.highway_state(&road, 0.5);
        assert_eq!((driver.target_lane, driver.changing), (1, 1));
        assert!((state.phi - 1.5f64.atan2(10.0)).abs() < 1e-12);
    }

    #[test]
    fn bad_samples_name_their_row() {
        let err = |s: &[ReplaySample]| Trajectory::new(s, HIGHWAY).expect_err("refused");
        assert_eq!(err(&[]), ReplayError::Empty);
        assert!(matches!(
            err(&[sample(0.0, 0.0, None, 1.0), sample(0.0, 1.0, None, 1.0)]),
            ReplayError::TimeOrder {
                at: Row::Sample(1),
                ..
            }
        ));
        assert!(matches!(
            err(&[sample(0.0, f64::NAN, None, 1.0)]),
            ReplayError::NotFinite {
                at: Row::Sample(0),
                field: "s",
                ..
            }
        ));
        assert!(matches!(
            err(&[sample(0.0, 0.0, None, -1.0)]),
            ReplayError::NegativeSpeed { .. }
        ));
        // Behind the start and beyond the end, the road extends straight.
        Trajectory::new(&[sample(0.0, -30.0, None, 1.0)], HIGHWAY).expect("behind the start");
        Trajectory::new(&[sample(0.0, 1900.0, None, 1.0)], HIGHWAY).expect("past the end");
        assert!(matches!(
            err(&[sample(0.0, 2001.0, None, 1.0)]),
            ReplayError::OutsideRoad { .. }
        ));
        assert!(matches!(
            err(&[sample(0.0, -1001.0, None, 1.0)]),
            ReplayError::OutsideRoad { .. }
        ));
        let route = Frame::Route { length: 90.0 };
        assert!(matches!(
            Trajectory::new(&[sample(5.0, 10.0, None, 10.0)], route),
            Err(ReplayError::StartOutsideRoad { .. })
        ));
        assert!(matches!(
            Trajectory::new(&[sample(0.0, -1.0, None, 1.0)], route),
            Err(ReplayError::OutsideRoad { .. })
        ));
        assert!(matches!(
            Trajectory::new(
                &[sample(0.0, 0.0, Some(1.0), 1.0)],
                Frame::Route { length: 50.0 }
            ),
            Err(ReplayError::LateralOnRoute { .. })
        ));
    }

    #[test]
    fn csv_files_parse_with_or_without_d_and_report_lines() {
        let tr = Trajectory::from_csv("t,s,v\n0,0,10\n\n1,10,10\n", HIGHWAY).expect("valid");
        assert_eq!(tr.len(), 2);
        assert_eq!(tr.at(0.5).d, 2.5);
        let tr = Trajectory::from_csv("\u{feff}v, t, d, s\r\n10,0,,0\r\n10,1,3,10\r\n", HIGHWAY)
            .expect("valid");
        assert_eq!(tr.at(1.0).d, 3.0);
        let err = |text: &str| Trajectory::from_csv(text, HIGHWAY).expect_err("refused");
        assert_eq!(err(""), ReplayError::Empty);
        assert_eq!(err("t,s,v\n"), ReplayError::Empty);
        assert!(matches!(
            err("t,s,x\n"),
            ReplayError::Csv {
                at: Row::Line(1),
                ..
            }
        ));
        assert!(matches!(
            err("t,s\n"),
            ReplayError::Csv {
                at: Row::Line(1),
                ..
            }
        ));
        assert!(matches!(
            err("t,s,v\n0,0\n"),
            ReplayError::Csv {
                at: Row::Line(2),
                ..
            }
        ));
        assert!(matches!(
            err("t,s,v\n0,0,1\n\nx,1,1\n"),
            ReplayError::Csv {
                at: Row::Line(4),
                ..
            }
        ));
        assert!(matches!(
            err("t,s,v\n0,0,NaN\n"),
            ReplayError::NotFinite {
                at: Row::Line(2),
                field: "v",
                ..
            }
        ));
        assert!(matches!(
            err("t,s,v\n1,0,1\n0,1,1\n"),
            ReplayError::TimeOrder {
                at: Row::Line(3),
                ..
            }
        ));
    }

    #[test]
    fn written_files_read_back_as_the_same_samples() {
        let samples = vec![
            sample(0.0, 0.1, Some(2.345678), 25.000001),
            sample(0.05, 1.351234, Some(2.5), 24.9),
        ];
        let text = samples_to_csv(&samples);
        assert!(text.starts_with("t,s,d,v\n"), "{text}");
        let (back, _) = parse_csv(&text).expect("parse");
        assert_eq!(back, samples);
        let no_d = [sample(0.0, 1.0, None, 2.0)];
        assert_eq!(samples_to_csv(&no_d), "t,s,v\n0,1,2\n");
    }

    #[test]
    fn log_rows_become_tracks_by_vehicle() {
        let log = "time,id,x,y,v,heading,beta,s,d,lane,accel,steer,lane_choice,off_road,decision\n\
                   0.000,1,0,2.5,25,0,0,0,2.5,1,0,0,keep,0,1\n\
                   0.000,2,5,0,8,0,0,5,0,,0,0,keep,0,1\n\
                   0.050,1,1.25,2.5,25,0,0,1.25,2.5,1,0,0,keep,0,0\n";
        let tracks = tracks_from_log(log).expect("log");
        assert_eq!(
            tracks[&1],
            vec![
                sample(0.0, 0.0, Some(2.5), 25.0),
                sample(0.05, 1.25, Some(2.5), 25.0)
            ]
        );
        assert_eq!(tracks[&2], vec![sample(0.0, 5.0, None, 8.0)]);
        assert!(matches!(
            tracks_from_log("time,id\n"),
            Err(ReplayError::Csv {
                at: Row::Line(1),
                ..
            })
        ));
        let repeated = format!("{}0.000,1,0,2.5,25,0,0,0,2.5,1,0,0,keep,0,1\n", log);
        assert!(matches!(
            tracks_from_log(&repeated),
            Err(ReplayError::TimeOrder {
                at: Row::Line(5),
                ..
            })
        ));
    }
}
