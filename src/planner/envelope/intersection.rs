//! The envelope on intersections: Responsibility-Sensitive Safety for crossings and for
//! vehicles sharing a lane (Shalev-Shwartz, Shammah, Shashua 2017, "On a formal model of safe
//! and scalable self-driving cars", sections 3.6 and 3.7: routes of different geometry, the
//! "stop before or clear before" response, and the longitudinal safe distance).
//!
//! # The pair rules
//! For each other vehicle whose route conflicts with the deciding vehicle's ("ego") route
//! ([`Intersection::conflict`]), the relation is one of:
//! - **crossing** (the routes cross): the *footprint conflict zone* is the interval of centre
//!   stations on each route at which the two footprints (each vehicle's own
//!   [`Observed::dims`], padded by [`FOOTPRINT_PAD`]) can overlap for some position of the
//!   other on its route ([`crossing_zone`]). The other's *reachable arrival interval* at its
//!   zone entry is `[t_early, t_late]`: `t_early` accelerating at `others_max_accel` from its
//!   current speed for `others_accel_time`, then holding the speed reached (no maximum speed
//!   is assumed). With `others_accel_time` at its default (60 s, beyond any crossing) the
//!   acceleration bound alone limits the reach, so the guarantee holds for any behaviour
//!   within the acceleration bounds; a value near the response time is RSS's "reasonable"
//!   other (it may do anything within its limits over its response time, then respond),
//!   weaker than RSS's, which brakes: here it only stops gaining speed, so a driver who never
//!   reacts and holds its speed stays covered (docs/safety-envelope.md, "Results at the
//!   intersection", gives the speeds and collisions of both). A vehicle the decision core
//!   believes, from what it did, to play the game ([`Observed::believed_player`]) gets the
//!   shorter `players_accel_time` (default: the response time): trust that is earned by
//!   observed play, and lost as soon as the beliefs stop explaining it by the equilibrium;
//!   `t_late`
//!   infinite when it can still stop before the zone at `others_max_brake`, and it may stop
//!   inside the zone, so nothing can be assumed about when it leaves. An ego action is safe
//!   iff, holding it over the response time, the ego can still either (a) stop before its
//!   zone entry minus `margin` braking at `ego_brake`, or (b) bring its centre past its zone
//!   exit plus `margin` (the zone already contains both footprints) strictly before
//!   `t_early`, accelerating at `ego_max_accel` after the response time
//!   ([`Rule::Crossing`]);
//! - **same lane** (a shared approach, or a merge into the same exit lane): positions are
//!   compared along the ego's route (the other projected onto it). If the other is ahead,
//!   the ego keeps the RSS longitudinal distance: holding its action over the response time
//!   and then braking at `ego_brake`, it stops behind where the other stops braking at
//!   `others_max_brake` from now, by half of both lengths plus `margin`
//!   ([`Rule::Longitudinal`]). If the other is behind on a merging route and the ego has not
//!   merged yet, the ego may merge only into a gap safe for that follower (the follower
//!   accelerating at `others_max_accel` over the response time, then braking at
//!   `others_min_brake`, stops behind the ego braking at `ego_brake`), or it must still be
//!   able to stop before the merge ([`Rule::LaneChange`], RSS's cut-in rule). A vehicle
//!   behind in a lane both already share is its own responsibility (a rear-end is the rear
//!   vehicle's fault).
//!
//! # Response time and continuations
//! The action is held until the next decision, so the hold time is the larger of
//! `response_time` and the game's step (the decision period). The continuations (a) and (b)
//! are applied with the braking / acceleration the action space can command (`ego_brake` no
//! stronger than its lowest acceleration, `ego_max_accel` no larger than its highest): if the
//! ego decides at every step, the continuation of a safe action is itself a safe action at the
//! next decision, so the envelope is invariant (the others' reachable sets only shrink).
//!
//! # Composing the pairs
//! "Stop before" and "clear before" must be one trajectory for all vehicles at once (clearing
//! the first zone and stopping before the second is one plan, stopping before the first and
//! clearing the second is none), so an action is safe iff one continuation plan satisfies
//! every pair: hold the action, then accelerate until the `m` nearest crossing zones are
//! cleared (`m = 0, 1, ...`), then brake to a stop that respects every remaining zone, leader
//! and merging follower.
//!
//! The safe set is a finite union of intervals. A finite set keeps its safe actions; for an
//! interval the predicate is evaluated on a 0.05 m/s^2 grid and each run of safe points is
//! widened by bisection towards its unsafe neighbours (every end is itself safe), and one
//! piece is kept ([`choose_piece`]). When no action is strictly safe but the strongest braking
//! is safe within a millimetre (the observation error of an ego that braked to the line,
//! `STATION_TOLERANCE`), that braking is kept as a safe action. With no safe action the set
//! is the minimal-risk action:
//! the strongest braking, unless the ego can no longer stop before a zone it has entered (its
//! own extent, not only the margin before it) and
//! can still clear it before the crosser arrives at its present speed (then the largest
//! acceleration: stopping would leave it in the crossing path, `committed`).

use super::{Binding, EnvelopeParams, Restriction, Rule};
use crate::game::{Action, ActionSpace, GameConfig, Kinematics};
use crate::planner::scene::Observed;
use crate::road::geometry::length;
use crate::road::{BoxDims, OrientedBox};
use crate::road::{Intersection, Route};

/// Padding added to each footprint's length and width when computing conflict zones, m: it
/// covers the 0.25 m station sampling of [`crossing_zone`].
pub const FOOTPRINT_PAD: f64 = 0.3;

/// Station step of the footprint zone sampling, m.
const ZONE_STEP: f64 = 0.25;

/// Bisection iterations on an acceleration interval (6 m/s^2 wide: ~1e-11 m/s^2).
const BISECTIONS: usize = 40;

/// Tolerance of the "stops at or before" comparisons when nothing is strictly safe, m. The
/// ends of a safe interval are found by bisection, so the action kept there stops the ego
/// *at* a zone entry or a leader's limit, and the state observed at the next decision stops
/// it there only up to the observation's own error (stations are projected from positions:
/// about 1e-6 m per decision, which accumulates while the ego brakes to the line). Strictly,
/// braking was then "unsafe", nothing was safe, and the ego, standing at the line, counted
/// itself committed to the zone. So when no action is strictly safe, the strongest braking
/// is kept as a safe action (not the minimal-risk one) if it is safe within this tolerance:
/// it is the continuation of the plan kept at the last decision. A millimetre is far below
/// the footprint pad (0.3 m) and the margin.
const STATION_TOLERANCE: f64 = 1e-3;

/// Interval of centre stations on each route where the two footprints can overlap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootprintZone {
    /// On the first (ego's) route, m.
    pub ego: (f64, f64),
    /// On the second (other's) route, m.
    pub other: (f64, f64),
}

/// How an other vehicle relates to the ego.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Relation {
    /// The routes cross; the footprint conflict zone.
    Crossing(FootprintZone),
    /// The other is ahead in the ego's lane, its centre at `station` along the ego's route.
    Leader { station: f64 },
    /// The other is behind on a route merging into the ego's lane (the ego has not merged
    /// yet): its centre projected at `station` along the ego's route; `merge` is the ego's
    /// footprint zone entry.
    MergingFollower { station: f64, merge: f64 },
    /// No constraint on the ego (no conflict, already cleared, or a follower in a shared lane).
    None,
}

/// The deciding vehicle's kinematic envelope parameters, resolved against its action space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EgoLimits {
    /// Time the action is held, s.
    pub hold: f64,
    /// Braking of the stop continuation, m/s^2 (> 0).
    pub brake: f64,
    /// Acceleration of the clearing continuation, m/s^2 (>= 0).
    pub go: f64,
    /// The speed at which the ego's positive accelerations stop (its desired speed when the
    /// game's strategies saturate there, [`GameConfig::saturate_at_desired`]): the held
    /// action and the clearing continuation are then capped as the game rolls them out and
    /// the simulator executes them, so the envelope never counts on a speed the ego's
    /// strategies cannot reach.
    pub cap: Option<f64>,
}

impl EgoLimits {
    /// The limits for the action space `space`.
    pub fn new(space: &ActionSpace, game: &GameConfig, p: &EnvelopeParams) -> Self {
        let (lo, hi) = accel_range(space);
        let dt = if game.horizon.dt.is_finite() && game.horizon.dt > 0.0 {
            game.horizon.dt
        } else {
            0.0
        };
        Self {
            hold: p.response_time.max(dt),
            brake: p.ego_brake.min(-lo).max(1e-3),
            go: p.ego_max_accel.min(hi).max(0.0),
            cap: None,
        }
    }

    /// The same limits for an ego whose positive accelerations stop at `cap` (m/s).
    pub fn capped(self, cap: Option<f64>) -> Self {
        Self { cap, ..self }
    }

    /// The held action over the hold time: station and speed after it.
    fn hold(&self, s: f64, v: f64, a: f64) -> (f64, f64) {
        crate::game::advance_1d_capped(s, v, a, self.cap, self.hold)
    }

    /// Time to cover `d` m from speed `v` accelerating at `go` (capped; infinite if never).
    fn time_to_cover_going(&self, d: f64, v: f64) -> f64 {
        match self.cap {
            Some(c) if self.go > 0.0 && v < c => {
                let t_reach = (c - v) / self.go;
                let d_reach = v * t_reach + 0.5 * self.go * t_reach * t_reach;
                if d <= d_reach {
                    time_to_cover(d, v, self.go)
                } else {
                    t_reach + (d - d_reach) / c
                }
            }
            Some(_) => time_to_cover(d, v, 0.0),
            None => time_to_cover(d, v, self.go),
        }
    }

    /// Squared speed after covering `d` m from speed `v` accelerating at `go` (capped).
    fn speed_sq_after_going(&self, d: f64, v: f64) -> f64 {
        let free = v * v + 2.0 * self.go * d.max(0.0);
        match self.cap {
            Some(c) if v >= c => v * v,
            Some(c) => free.min(c * c),
            None => free,
        }
    }
}

/// Lowest and highest acceleration of a space.
fn accel_range(space: &ActionSpace) -> (f64, f64) {
    match space {
        ActionSpace::Interval { lo, hi } => (*lo, *hi),
        ActionSpace::Finite(a) => a.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |r, x| {
            (r.0.min(x.accel), r.1.max(x.accel))
        }),
    }
}

/// Station and speed after `t` s at acceleration `a` (speed floored at 0, as the simulator).
fn advance(s: f64, v: f64, a: f64, t: f64) -> (f64, f64) {
    crate::game::advance_1d(s, v, a, t)
}

/// Time to cover `d` m from speed `v` at acceleration `a` (infinite if never).
fn time_to_cover(d: f64, v: f64, a: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    if a.abs() < 1e-12 {
        return if v > 0.0 { d / v } else { f64::INFINITY };
    }
    let disc = v * v + 2.0 * a * d;
    if disc < 0.0 {
        return f64::INFINITY;
    }
    let t = (-v + disc.sqrt()) / a;
    if t >= 0.0 {
        t
    } else {
        f64::INFINITY
    }
}

/// Where the ego stops: `a` held over the hold time, then braking.
pub fn stop_station(s: f64, v: f64, a: f64, lim: &EgoLimits) -> f64 {
    let (s1, v1) = lim.hold(s, v, a);
    s1 + v1 * v1 / (2.0 * lim.brake)
}

/// When the ego's centre reaches `target`: `a` held over the hold time, then accelerating at
/// `lim.go` (infinite if never).
pub fn arrival_time(s: f64, v: f64, a: f64, target: f64, lim: &EgoLimits) -> f64 {
    if target <= s {
        return 0.0;
    }
    let (s1, v1) = lim.hold(s, v, a);
    if s1 >= target {
        // Reached while holding `a` (v stays >= 0 up to that point); at most the hold time,
        // and no later than at the capped speed profile (which is slower than `a` alone).
        let mut probe = lim.hold;
        let (mut lo, mut hi) = (0.0, probe);
        for _ in 0..50 {
            probe = 0.5 * (lo + hi);
            let (sp, _) = crate::game::advance_1d_capped(s, v, a, lim.cap, probe);
            if sp >= target {
                hi = probe;
            } else {
                lo = probe;
            }
        }
        return hi;
    }
    lim.hold + lim.time_to_cover_going(target - s1, v1)
}

/// Earliest time to cover `d` m from speed `v` for a vehicle that accelerates at `accel` for
/// at most `accel_time` s and then no longer gains speed (no maximum speed otherwise).
fn earliest_arrival(d: f64, v: f64, accel: f64, accel_time: f64) -> f64 {
    let d_acc = v * accel_time + 0.5 * accel * accel_time * accel_time;
    if d <= d_acc {
        time_to_cover(d, v, accel)
    } else {
        accel_time + time_to_cover(d - d_acc, v + accel * accel_time, 0.0)
    }
}

/// The other's reachable arrival interval at station `entry` of its route, s: the earliest
/// (accelerating at `others_max_accel` for `others_accel_time`, then holding that speed; no
/// maximum speed) and the latest (infinite when it can stop before).
pub fn arrival_interval(s: f64, v: f64, entry: f64, p: &EnvelopeParams) -> (f64, f64) {
    if s >= entry {
        return (0.0, 0.0);
    }
    let early = earliest_arrival(entry - s, v, p.others_max_accel, p.others_accel_time);
    let stop = v * v / (2.0 * p.others_max_brake);
    let late = if s + stop < entry {
        f64::INFINITY
    } else {
        time_to_cover(entry - s, v, -p.others_max_brake)
    };
    (early, late)
}

fn padded(d: BoxDims) -> BoxDims {
    BoxDims {
        length: d.length + FOOTPRINT_PAD,
        width: d.width + FOOTPRINT_PAD,
    }
}

fn footprint(route: &Route, s: f64, dims: BoxDims) -> OrientedBox {
    let p = route.path.pose(s);
    OrientedBox {
        x: p.x,
        y: p.y,
        heading: p.heading,
        dims,
    }
}

fn half_diagonal(d: BoxDims) -> f64 {
    0.5 * d.length.hypot(d.width)
}

fn samples(lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    let n = ((hi - lo) / ZONE_STEP).ceil().max(0.0) as usize;
    (0..=n).map(move |k| (lo + k as f64 * ZONE_STEP).min(hi))
}

/// The footprint conflict zone of two routes: the hull of the ego's centre stations at which
/// its padded footprint overlaps the other's padded footprint at some station of the other's
/// route, and the same on the other's route. The search window is the centre-line conflict
/// zone of [`Intersection::conflict`] widened by three times the sum of both footprints'
/// half diagonals (footprints can only meet where the centres are that close; the factor
/// covers routes crossing at shallow angles). `None` when the footprints never meet.
pub fn crossing_zone(
    ix: &Intersection,
    ego: &Route,
    ego_dims: BoxDims,
    other: &Route,
    other_dims: BoxDims,
) -> Option<FootprintZone> {
    let coarse = ix.conflict(ego, other)?;
    let (da, db) = (padded(ego_dims), padded(other_dims));
    let reach = half_diagonal(da) + half_diagonal(db);
    let widen = 3.0 * reach;
    let wa = (
        (coarse.a.0 - widen).max(0.0),
        (coarse.a.1 + widen).min(ego.path.length()),
    );
    let wb = (
        (coarse.b.0 - widen).max(0.0),
        (coarse.b.1 + widen).min(other.path.length()),
    );
    let pb: Vec<(f64, OrientedBox)> = samples(wb.0, wb.1)
        .map(|s| (s, footprint(other, s, db)))
        .collect();
    let mut ze = (f64::INFINITY, f64::NEG_INFINITY);
    let mut zo = (f64::INFINITY, f64::NEG_INFINITY);
    let r2 = reach * reach;
    for sa in samples(wa.0, wa.1) {
        let ba = footprint(ego, sa, da);
        for (sb, bb) in &pb {
            if (ba.centre() - bb.centre()).norm_squared() <= r2 && ba.overlaps(bb) {
                ze = (ze.0.min(sa), ze.1.max(sa));
                zo = (zo.0.min(*sb), zo.1.max(*sb));
            }
        }
    }
    (ze.0 <= ze.1).then_some(FootprintZone { ego: ze, other: zo })
}

fn route_state(o: &Observed) -> Option<(&Route, f64, f64)> {
    match &o.kinematics {
        Kinematics::Route { route, s, v } => Some((route.as_ref(), *s, *v)),
        Kinematics::Highway(_) => None,
    }
}

/// Routes that end in the same exit lane: the centre-line conflict reaches both ends.
fn merges(ix: &Intersection, a: &Route, b: &Route) -> bool {
    ix.conflict(a, b).is_some_and(|z| {
        z.a.1 >= a.path.length() - 1.0 && z.b.1 >= b.path.length() - 1.0 && a.index() != b.index()
    })
}

/// How `other` relates to the ego `me` (both on intersection routes).
pub fn relation(ix: &Intersection, me: &Observed, other: &Observed) -> Relation {
    let (Some((ra, sa, _)), Some((rb, sb, _))) = (route_state(me), route_state(other)) else {
        return Relation::None;
    };
    let Some(coarse) = ix.conflict(ra, rb) else {
        return Relation::None;
    };
    let Some(zone) = crossing_zone(ix, ra, me.dims, rb, other.dims) else {
        return Relation::None;
    };
    if ra.approach == rb.approach {
        // A shared approach lane: both stations start at the same point of the same line.
        // While the other is ahead and its footprint still meets the ego's route it leads.
        return if sb > sa && sb <= zone.other.1 {
            Relation::Leader { station: sb }
        } else {
            Relation::None
        };
    }
    if merges(ix, ra, rb) {
        // Distances from the start of the merge on both routes are comparable.
        let station = coarse.a.0 + (sb - coarse.b.0);
        return if station > sa {
            Relation::Leader { station }
        } else if sa < zone.ego.0 {
            Relation::MergingFollower {
                station,
                merge: zone.ego.0,
            }
        } else {
            Relation::None
        };
    }
    if sa > zone.ego.1 || sb > zone.other.1 {
        // One of the two has left the zone: nothing left to meet.
        return Relation::None;
    }
    Relation::Crossing(zone)
}

/// The smallest station along the ego's route of `other`'s footprint with its centre at
/// station `at` of its own route (each corner projected onto the ego's route).
fn rear_on(me: &Observed, other: &Observed, at: f64) -> Option<f64> {
    let (ra, _, _) = route_state(me)?;
    let (rb, _, _) = route_state(other)?;
    let b = footprint(rb, at, other.dims);
    b.corners()
        .iter()
        .map(|&(x, y)| ra.path.project(x, y).s)
        .reduce(f64::min)
}

/// One vehicle's constraint on the ego, precomputed from the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Constraint {
    /// Stop before `entry` or clear `exit` before `early` (ego stations include `margin`);
    /// `nominal` is when the other reaches its zone holding its current speed, and `zone`
    /// the zone's own entry, without the margin (both only for the choice of the
    /// minimal-risk action, [`committed`]).
    Crossing {
        entry: f64,
        exit: f64,
        early: f64,
        nominal: f64,
        zone: f64,
    },
    /// Stop at or before `limit` (the leader's stopping point minus lengths and margin), and
    /// the current gap must be positive.
    Leader { limit: f64, gap_ok: bool },
    /// Stop before `merge`, or stop at or beyond `follower_limit` (the follower's stopping
    /// point plus lengths and margin) with a positive gap now.
    MergingFollower {
        merge: f64,
        follower_limit: f64,
        gap_ok: bool,
    },
}

fn constraint(
    me: &Observed,
    other: &Observed,
    rel: &Relation,
    lim: &EgoLimits,
    p: &EnvelopeParams,
) -> Option<Constraint> {
    let (_, s, _) = route_state(me)?;
    let (_, so, vo) = route_state(other)?;
    let half_lengths = 0.5 * (me.dims.length + other.dims.length);
    match *rel {
        Relation::None => None,
        Relation::Crossing(z) => Some(Constraint::Crossing {
            entry: z.ego.0 - p.margin,
            exit: z.ego.1 + p.margin,
            early: arrival_interval(so, vo, z.other.0, &p.for_vehicle(other)).0,
            nominal: time_to_cover(z.other.0 - so, vo, 0.0),
            zone: z.ego.0,
        }),
        Relation::Leader { station } => {
            // Where the leader's footprint begins along the ego's route, now and where it
            // stops: a leader turning off the shared lane is rotated, and its path's arc
            // length runs ahead of the ego's straight stations, so its centre station less
            // half its length would overstate the room (its corners are projected instead).
            let stop = so + vo * vo / (2.0 * p.others_max_brake);
            let rear = |at: f64| {
                rear_on(me, other, at).unwrap_or(station + (at - so) - 0.5 * other.dims.length)
            };
            let half_me = 0.5 * me.dims.length;
            let rear_now = rear(so).min(station - 0.5 * other.dims.length);
            let rear_stop = rear(stop).min(rear_now + (stop - so));
            Some(Constraint::Leader {
                limit: rear_stop - half_me - p.margin,
                gap_ok: rear_now - s > half_me,
            })
        }
        Relation::MergingFollower { station, merge } => {
            let (f1, fv1) = advance(station, vo, p.others_max_accel, lim.hold);
            let follower_stop = f1 + fv1 * fv1 / (2.0 * p.others_min_brake);
            Some(Constraint::MergingFollower {
                merge: merge - p.margin,
                follower_limit: follower_stop + half_lengths + p.margin,
                gap_ok: s - station > half_lengths,
            })
        }
    }
}

/// The ego's continuation plans: hold `a` over the hold time, then accelerate at `lim.go`
/// until the centre reaches `go_until` (if beyond), then brake at `lim.brake` to a stop.
/// Returns the stopping station.
fn plan_stop(s: f64, v: f64, a: f64, go_until: Option<f64>, lim: &EgoLimits) -> f64 {
    let (s1, v1) = lim.hold(s, v, a);
    match go_until {
        Some(x) if x > s1 => {
            let vx2 = lim.speed_sq_after_going(x - s1, v1);
            x + vx2 / (2.0 * lim.brake)
        }
        _ => s1 + v1 * v1 / (2.0 * lim.brake),
    }
}

/// Is `a` safe for the ego at `(s, v)` under the constraints `cs`?
///
/// Safe iff one continuation plan satisfies every constraint at once (a plan per pair would
/// not do: "clear the first zone" and "stop before the second" must be one trajectory). The
/// plans tried: brake right after the hold (stop before every zone), and for each `m`, go
/// until the `m` nearest crossing zones (by entry) are cleared, then brake before the rest.
///
/// `tol` (m) relaxes every "stops at or before" comparison (0 for the safe set, see
/// [`STATION_TOLERANCE`]).
fn safe_under(s: f64, v: f64, a: f64, cs: &[Constraint], lim: &EgoLimits, tol: f64) -> bool {
    let mut crossings: Vec<(f64, f64, f64)> = cs
        .iter()
        .filter_map(|c| match *c {
            Constraint::Crossing {
                entry, exit, early, ..
            } => Some((entry, exit, early)),
            _ => None,
        })
        .collect();
    crossings.sort_by(|x, y| x.0.total_cmp(&y.0));
    // A leader already within reach is a contact: nothing is safe any more.
    if cs
        .iter()
        .any(|c| matches!(c, Constraint::Leader { gap_ok: false, .. }))
    {
        return false;
    }
    (0..=crossings.len()).any(|m| {
        let go_until = crossings[..m]
            .iter()
            .map(|c| c.1)
            .fold(None, |acc: Option<f64>, x| {
                Some(acc.map_or(x, |y| y.max(x)))
            });
        let stop = plan_stop(s, v, a, go_until, lim);
        let cleared = crossings[..m]
            .iter()
            .all(|&(_, exit, early)| arrival_time(s, v, a, exit, lim) < early);
        let stopped = crossings[m..]
            .iter()
            .all(|&(entry, _, _)| stop <= entry + tol);
        cleared
            && stopped
            && cs.iter().all(|c| match *c {
                Constraint::Crossing { .. } => true,
                Constraint::Leader { limit, .. } => stop <= limit + tol,
                Constraint::MergingFollower {
                    merge,
                    follower_limit,
                    gap_ok,
                } => stop <= merge + tol || (gap_ok && stop >= follower_limit - tol),
            })
    })
}

/// The constraints of a scene on the ego, with the vehicle each comes from.
fn constraints(
    ix: &Intersection,
    me: &Observed,
    others: &[&Observed],
    lim: &EgoLimits,
    p: &EnvelopeParams,
) -> Vec<(usize, Constraint)> {
    others
        .iter()
        .enumerate()
        .flat_map(|(k, o)| route_hypotheses(ix, o, p).into_iter().map(move |h| (k, h)))
        .filter_map(|(k, h)| {
            let o = &h;
            let rel = relation(ix, me, o);
            if gives_way_to(ix, me, o, &rel, p) {
                // It waits for the ego: the ego may cross its path at any time, but must not
                // stop in it (that would block the junction for the vehicle giving way).
                return match rel {
                    Relation::Crossing(z) => Some((
                        k,
                        Constraint::Crossing {
                            entry: z.ego.0 - p.margin,
                            exit: z.ego.1 + p.margin,
                            early: f64::INFINITY,
                            nominal: f64::INFINITY,
                            zone: z.ego.0,
                        },
                    )),
                    _ => None,
                };
            }
            constraint(me, o, &rel, lim, p).map(|c| (k, c))
        })
        .collect()
}

/// The routes `other` may still take, as observed vehicles: with
/// [`EnvelopeParams::route_hypotheses`], every route of its approach while it has not passed
/// the approach's end (the routes share their path and stations up to there, so only the
/// route changes); else its own.
pub fn route_hypotheses(ix: &Intersection, other: &Observed, p: &EnvelopeParams) -> Vec<Observed> {
    let Some((route, s, _)) = route_state(other) else {
        return vec![other.clone()];
    };
    if !p.route_hypotheses || s > route.box_entry {
        return vec![other.clone()];
    }
    ix.routes()
        .iter()
        .filter(|r| r.approach == route.approach && s <= r.box_entry)
        .map(|r| {
            let mut h = other.clone();
            if let Kinematics::Route { route: hr, .. } = &mut h.kinematics {
                *hr = r.clone();
            }
            h
        })
        .collect()
}

/// The route the game predicts `other` on while its exit is unknown (see
/// [`route_hypotheses`]): the straightest of its approach (least heading change from start
/// to end), ties to the lowest index. Its own route once it has passed the approach's end.
pub fn route_prior(ix: &Intersection, other: &Observed, p: &EnvelopeParams) -> Observed {
    let Some((route, s, _)) = route_state(other) else {
        return other.clone();
    };
    if !p.route_hypotheses || s > route.box_entry {
        return other.clone();
    }
    let turn = |r: &Route| {
        let (a, b) = (
            r.path.pose(0.0).heading,
            r.path.pose(r.path.length()).heading,
        );
        crate::road::geometry::wrap_angle(b - a).abs()
    };
    let best = ix
        .routes()
        .iter()
        .filter(|r| r.approach == route.approach && s <= r.box_entry)
        .min_by(|a, b| turn(a).total_cmp(&turn(b)).then(a.index().cmp(&b.index())));
    let mut h = other.clone();
    if let (Some(b), Kinematics::Route { route: hr, .. }) = (best, &mut h.kinematics) {
        *hr = b.clone();
    }
    h
}

/// Observed acceleration at or below which a vehicle counts as slowing, m/s^2.
pub const SLOWING: f64 = -0.3;
pub use crate::road::WAITING;

/// Does `other`, which the junction's rules make give way to the ego at this crossing, give
/// way? RSS's rule for routes of different geometry with priority: right of way is given, not
/// taken, so the ego trusts it only while it is seen doing so: slowing (observed acceleration
/// at most [`SLOWING`]) or waiting (at most [`WAITING`] m/s), and still able to stop before
/// its footprint zone braking at `others_min_brake` after holding its acceleration over the
/// response time. Otherwise the crossing binds the ego as any other (stop before or clear
/// before). On a junction without rules (the paper's) nothing changes.
pub fn gives_way_to(
    ix: &Intersection,
    me: &Observed,
    other: &Observed,
    rel: &Relation,
    p: &EnvelopeParams,
) -> bool {
    let (Some((ra, _, _)), Some((rb, so, vo))) = (route_state(me), route_state(other)) else {
        return false;
    };
    if ix.gives_way(rb, ra) != Some(true) {
        return false;
    }
    // Where its body would enter the crossing (on a merge: the shared lane).
    let entry = match rel {
        Relation::Crossing(zone) => zone.other.0,
        Relation::Leader { .. } | Relation::MergingFollower { .. } if merges(ix, ra, rb) => {
            match ix.conflict(ra, rb) {
                Some(z) => z.b.0 - 0.5 * other.dims.length,
                None => return false,
            }
        }
        _ => return false,
    };
    let accel = other.accel.unwrap_or(0.0);
    let seen = vo <= WAITING || other.accel.is_some_and(|a| a <= SLOWING);
    if !seen {
        return false;
    }
    // Holding its acceleration over the response time (no harder than the braking it is
    // assumed to apply, no stronger than any vehicle's), then braking at that.
    let a = accel.clamp(-p.others_min_brake, p.others_max_accel);
    let t = p.response_time;
    let stop = if a < 0.0 && vo + a * t <= 0.0 {
        so + vo * vo / (-2.0 * a)
    } else {
        let v1 = vo + a * t;
        so + vo * t + 0.5 * a * t * t + v1 * v1 / (2.0 * p.others_min_brake)
    };
    stop <= entry - p.margin
}

/// Is acceleration `a` safe for the ego `me` with respect to every vehicle of `others`?
pub fn is_safe(
    ix: &Intersection,
    me: &Observed,
    others: &[&Observed],
    a: f64,
    lim: &EgoLimits,
    p: &EnvelopeParams,
) -> bool {
    let Some((_, s, v)) = route_state(me) else {
        return true;
    };
    let cs: Vec<Constraint> = constraints(ix, me, others, lim, p)
        .into_iter()
        .map(|x| x.1)
        .collect();
    safe_under(s, v, a, &cs, lim, 0.0)
}

/// Closed sub-intervals of an acceleration range (sorted, disjoint).
type Intervals = Vec<(f64, f64)>;

/// Grid step of the continuous safe-set search, m/s^2.
const GRID_STEP: f64 = 0.05;

/// The safe accelerations of `[lo, hi]` as intervals: the predicate on a grid, each run of
/// safe grid points widened by bisection towards its unsafe neighbours (every returned end
/// satisfies the predicate).
fn safe_intervals(lo: f64, hi: f64, ok: &dyn Fn(f64) -> bool) -> Intervals {
    if hi <= lo {
        return if ok(lo) { vec![(lo, lo)] } else { Vec::new() };
    }
    let n = ((hi - lo) / GRID_STEP).ceil().max(1.0) as usize;
    let grid: Vec<f64> = (0..=n)
        .map(|k| (lo + (hi - lo) * k as f64 / n as f64).min(hi))
        .collect();
    let safe: Vec<bool> = grid.iter().map(|&a| ok(a)).collect();
    let refine = |good: f64, bad: f64| {
        let (mut g, mut b) = (good, bad);
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (g + b);
            if ok(mid) {
                g = mid;
            } else {
                b = mid;
            }
        }
        g
    };
    let mut out = Vec::new();
    let mut k = 0;
    while k <= n {
        if !safe[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k < n && safe[k + 1] {
            k += 1;
        }
        let a = if start > 0 {
            refine(grid[start], grid[start - 1])
        } else {
            grid[0]
        };
        let b = if k < n {
            refine(grid[k], grid[k + 1])
        } else {
            grid[n]
        };
        out.push((a, b));
        k += 1;
    }
    out
}

/// The acceleration the ego would pick to track its desired speed over one hold time,
/// within `[lo, hi]`.
fn nominal_accel(me: &Observed, lim: &EgoLimits, (lo, hi): (f64, f64)) -> f64 {
    let v = route_state(me).map_or(me.desired_speed, |x| x.2);
    ((me.desired_speed - v) / lim.hold).clamp(lo, hi)
}

/// Chooses one connected piece of the safe set for a continuous game.
///
/// The continuous solvers need an interval, so when the safe set has two pieces (typically
/// "yield": brake enough to stop before a zone, and "go": accelerate enough to clear it before
/// the other can arrive), the ego keeps the piece nearest to the acceleration that tracks its
/// desired speed: the game's own speed cost pulls its choice there, so that piece holds the
/// choice the unrestricted game would most likely make, and the choice does not jump between
/// pieces unless the state does. On a tie the lower piece (yielding) is kept: it keeps the
/// stop option, which stays available at the next decision.
pub fn choose_piece(pieces: &[(f64, f64)], nominal: f64) -> Option<(f64, f64)> {
    let dist = |&(a, b): &(f64, f64)| {
        if nominal < a {
            a - nominal
        } else if nominal > b {
            nominal - b
        } else {
            0.0
        }
    };
    pieces
        .iter()
        .copied()
        .fold(None, |best: Option<(f64, f64)>, p| match best {
            Some(b) if dist(&b) <= dist(&p) => Some(b),
            _ => Some(p),
        })
}

/// Restricts `me`'s strategy set on an intersection (see the module documentation).
///
/// `binding` lists the vehicles that alone would make some action of the set unsafe (or, when
/// only their combination does, every vehicle that constrains the ego), nearest first.
pub fn restrict(
    road: &Intersection,
    me: &Observed,
    others: &[&Observed],
    space: &ActionSpace,
    game: &GameConfig,
    params: &EnvelopeParams,
) -> Restriction {
    let Some((ra, sa, va)) = route_state(me) else {
        return Restriction::unrestricted(space.clone());
    };
    let range = accel_range(space);
    if range.0 > range.1 {
        return Restriction::unrestricted(space.clone());
    }
    let p0 = ra.path.pose(sa);
    let lim = EgoLimits::new(space, game, params)
        .capped(game.saturate_at_desired.then_some(me.desired_speed));
    let cs = constraints(road, me, others, &lim, params);
    let all: Vec<Constraint> = cs.iter().map(|x| x.1).collect();
    let ok = |a: f64| safe_under(sa, va, a, &all, &lim, 0.0);
    // Nothing strictly safe, but the strongest braking within the observation's error.
    let braking_holds = || safe_under(sa, va, range.0, &all, &lim, STATION_TOLERANCE);
    // Vehicles that bind: some action of the set is unsafe with that vehicle alone.
    let probes: Vec<f64> = match space {
        ActionSpace::Finite(list) => list.iter().map(|a| a.accel).collect(),
        ActionSpace::Interval { lo, hi } => {
            let n = ((hi - lo) / GRID_STEP).ceil().max(1.0) as usize;
            (0..=n)
                .map(|k| lo + (hi - lo) * k as f64 / n as f64)
                .collect()
        }
    };
    let alone_binds = |c: &Constraint| {
        probes
            .iter()
            .any(|&a| !safe_under(sa, va, a, &[*c], &lim, 0.0))
    };
    // When no vehicle binds alone (only their combination does), every constraining vehicle
    // is listed.
    let any_alone = cs.iter().any(|(_, c)| alone_binds(c));
    let mut binding: Vec<(f64, Binding)> = cs
        .iter()
        .filter(|(_, c)| !any_alone || alone_binds(c))
        .map(|(k, c)| {
            let o = others[*k];
            let d = route_state(o).map_or(f64::INFINITY, |(r, s, _)| {
                length(&(r.path.pose(s).position() - p0.position()))
            });
            let rule = match c {
                Constraint::Crossing { .. } => Rule::Crossing,
                Constraint::Leader { .. } => Rule::Longitudinal,
                Constraint::MergingFollower { .. } => Rule::LaneChange,
            };
            (d, Binding { by: o.id, rule })
        })
        .collect();
    binding.sort_by(|a, b| a.0.total_cmp(&b.0));
    let evacuate = committed(sa, va, range, &all, &lim);
    let (actions, minimal_risk) = match space {
        ActionSpace::Finite(list) => {
            let keep: Vec<Action> = list.iter().copied().filter(|a| ok(a.accel)).collect();
            if keep.is_empty() && braking_holds() {
                (
                    ActionSpace::Finite(vec![minimal_risk_action(list, false)]),
                    false,
                )
            } else if keep.is_empty() {
                (
                    ActionSpace::Finite(vec![minimal_risk_action(list, evacuate)]),
                    true,
                )
            } else {
                (ActionSpace::Finite(keep), false)
            }
        }
        ActionSpace::Interval { lo, hi } => {
            let pieces = safe_intervals(*lo, *hi, &ok);
            match choose_piece(&pieces, nominal_accel(me, &lim, (*lo, *hi))) {
                Some((a, b)) => (ActionSpace::Interval { lo: a, hi: b }, false),
                None if braking_holds() => (ActionSpace::Interval { lo: *lo, hi: *lo }, false),
                None => {
                    let a = if evacuate { *hi } else { *lo };
                    (ActionSpace::Interval { lo: a, hi: a }, true)
                }
            }
        }
    };
    let bound = actions != *space;
    Restriction {
        actions,
        bound,
        binding: if bound {
            binding.into_iter().map(|x| x.1).collect()
        } else {
            Vec::new()
        },
        minimal_risk,
    }
}

/// Must the ego evacuate a conflict zone rather than brake, when no action is safe?
///
/// Yes when it has passed the point of no return of a crossing zone it has not cleared (even
/// the strongest braking `lowest`, held and then `lim.brake`, stops it beyond the zone's own
/// entry: inside the crossing path, not only inside the margin before it), no vehicle leads
/// it in its lane, and at the largest action `highest` it clears every such zone before the
/// vehicle crossing there arrives *holding its current speed*, while still able to stop
/// before every other zone it has not entered. Braking would then leave it standing in a
/// crossing path; otherwise braking is the lesser risk.
fn committed(
    s: f64,
    v: f64,
    (lowest, highest): (f64, f64),
    cs: &[Constraint],
    lim: &EgoLimits,
) -> bool {
    if cs.iter().any(|c| matches!(c, Constraint::Leader { .. })) {
        return false;
    }
    let stop = stop_station(s, v, lowest, lim);
    let crossings = cs.iter().filter_map(|c| match *c {
        Constraint::Crossing {
            entry,
            exit,
            nominal,
            zone,
            ..
        } => Some((entry, exit, nominal, zone)),
        _ => None,
    });
    let (inside, rest): (Vec<_>, Vec<_>) = crossings
        .filter(|&(_, exit, _, _)| s < exit)
        .partition(|&(_, _, _, zone)| stop > zone + STATION_TOLERANCE);
    let Some(go_until) = inside.iter().map(|c| c.1).reduce(f64::max) else {
        return false;
    };
    let clears = inside
        .iter()
        .all(|&(_, exit, nominal, _)| arrival_time(s, v, highest, exit, lim) < nominal);
    let then_stop = plan_stop(s, v, highest, Some(go_until), lim);
    clears
        && rest
            .iter()
            .all(|&(entry, _, _, _)| then_stop <= entry + STATION_TOLERANCE)
}

/// The minimal-risk action of a finite set: its strongest braking (lowest acceleration,
/// route kept), or its largest acceleration when the ego must evacuate a conflict zone
/// ([`committed`]).
fn minimal_risk_action(list: &[Action], evacuate: bool) -> Action {
    let pick = |a: &&Action, b: &&Action| a.accel.total_cmp(&b.accel);
    let found = if evacuate {
        list.iter().max_by(pick)
    } else {
        list.iter().min_by(pick)
    };
    found.copied().unwrap_or(Action::keep(0.0))
}

/// Is `accel` the envelope's proper response for the ego `me` with respect to `other` alone:
/// safe, or, when no action is safe with respect to it, the minimal-risk action (the strongest
/// braking, or the largest acceleration when the ego must evacuate `other`'s conflict zone)?
/// Used for blame.
pub fn proper_response(
    ix: &Intersection,
    me: &Observed,
    other: &Observed,
    accel: f64,
    space: &ActionSpace,
    game: &GameConfig,
    params: &EnvelopeParams,
) -> bool {
    let lim = EgoLimits::new(space, game, params);
    let Some((_, s, v)) = route_state(me) else {
        return true;
    };
    let cs: Vec<Constraint> = constraints(ix, me, &[other], &lim, params)
        .into_iter()
        .map(|x| x.1)
        .collect();
    let (lo, hi) = accel_range(space);
    if accel <= lo + 1e-9 || safe_under(s, v, accel, &cs, &lim, 0.0) {
        return true;
    }
    let nothing_safe = match space {
        ActionSpace::Finite(list) => list
            .iter()
            .all(|a| !safe_under(s, v, a.accel, &cs, &lim, 0.0)),
        ActionSpace::Interval { lo, hi } => {
            safe_intervals(*lo, *hi, &|a| safe_under(s, v, a, &cs, &lim, 0.0)).is_empty()
        }
    };
    nothing_safe && accel >= hi - 1e-9 && committed(s, v, (lo, hi), &cs, &lim)
}
