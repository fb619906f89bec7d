//! The envelope on highways: Responsibility-Sensitive Safety (Shalev-Shwartz, Shammah and
//! Shashua 2017) evaluated on each action's own rollout.
//!
//! # What "safe" means for a held action
//!
//! An action `u` (acceleration x lane choice) is held until the next decision, one response
//! time `rho` later. It is **safe** if the *fallback trajectory* "hold `u` for `rho` (its
//! acceleration capped at the desired speed as in the game, its lane choice steered by the
//! game's lane driver), then brake at `ego_brake` until standstill, still steering the same
//! lane choice" keeps, at every instant until every vehicle involved has stopped, a
//! longitudinal gap of at least `margin` between footprints to every other vehicle `j` whose
//! lateral interval it overlaps at that instant, where `j` does its worst within RSS bounds:
//!
//! - `j` ahead (centre in front of the ego's now) brakes at `others_max_brake` from now:
//!   the RSS longitudinal safe distance to the vehicle ahead, in the ego's lane and, for a
//!   lane change, in the target lane ([`Rule::Longitudinal`], [`Rule::LaneChange`]);
//! - `j` behind accelerates at `others_max_accel` for `rho`, then brakes at
//!   `others_min_brake` (the responding follower of RSS). Followers already in the ego's lane
//!   now are their own responsibility and are not checked; a follower in a lane the ego
//!   enters is: the gap must be safe for the new follower ([`Rule::LaneChange`]). RSS judges
//!   a cut-in at the moment the ego enters the new lane, the follower's response time
//!   counting from there: so, in addition, along the action *held* (no fallback braking
//!   before the cut-in: an ego that has to brake before it enters aborts the lane change
//!   instead), the gap at the first instant the ego's footprint overlaps the follower's
//!   lateral interval must be at least `d_min` ([`rss_longitudinal_distance`]) plus
//!   `margin`, the follower having accelerated at `others_max_accel` until then (it owes
//!   the ego nothing before the cut-in). This is the distance the study's blame judges a
//!   cut-in by;
//! - a vehicle alongside (footprints overlapping in station now) bounds the ego laterally:
//!   any lateral overlap while the footprints still overlap in station is a contact
//!   ([`Rule::Lateral`]).
//!
//! Lateral intervals: the ego's own footprint on its fallback trajectory; every other
//! vehicle's footprint widened by `lateral_margin` on each side (the RSS lateral safe distance
//! for vehicles without lateral velocity), and, if it moves laterally faster than
//! `lateral_motion`, widened by one lane width towards the lane it is moving into.
//!
//! The check is continuous in time: the fallback is sampled at the game's integration step
//! (0.1 s by default), a lateral overlap at either end of a sample interval counts for the
//! whole interval, and within an interval where the gap's rate changes sign its minimum is
//! taken from the constant-acceleration parabola through the two ends.
//!
//! Why the fallback makes the held action safe: at the next decision the ego can again brake
//! at `ego_brake` along the same path (the lane choice that continues the manoeuvre), and
//! RSS distances that held for the whole fallback still hold for it. The braking `ego_brake`
//! must therefore always be available, but only as the last resort: when no action of the
//! game's own set is safe, the restriction is the minimal-risk action alone, `keep lane at
//! -ego_brake` when the set has no braking that strong (the paper's stops at -3 m/s^2). It is
//! never offered to the game as one more choice beside safe ones, so the ego brakes harder
//! than its set allows only when every action of the set is unsafe, and the restriction
//! then says which vehicles and rules made them so (on a real road a hard brake with nothing
//! binding is phantom braking, and invites the follower into the ego's rear).
//! The longitudinal part is the RSS safe distance
//! `d_min = v_r rho + a rho^2 / 2 + (v_r + a rho)^2 / (2 b_r) - v_f^2 / (2 b_f)` exactly when
//! both stay in one lane and nobody stops within `rho` (the stopping positions bound the
//! gap); it is [`rss_longitudinal_distance`].
//!
//! A lane change towards a lane the road does not have (left of the leftmost, right of the
//! rightmost lane, or one that does not exist where the change starts, such as an
//! acceleration lane that begins ahead) is never safe: the drivable area ends there. (The
//! game's off-road cost makes it expensive, but when the envelope has removed everything else
//! it would be the game's only choice; the minimal-risk action must win then.) Keeping the
//! lane is never removed on those grounds, even when the ego's centre is beside the road's
//! edge: only other vehicles and lane ends bind it, so every minimal-risk brake has a cause.
//!
//! Where a lane ends ahead (a map's on-ramp, [`Highway::lane_end`]), its end is a standing
//! wall across the lane ([`Rule::LaneEnd`], bound by the ego itself): a fallback that keeps
//! the lane stops the room its lane change out of the lane needs ([`lane_end_room`]) plus the
//! margin short of it, and no fallback carries the
//! footprint past the end while it overlaps the lane.
//!
//! If no action is safe, the restriction is the minimal-risk action alone: the strongest
//! braking available (the set's, or `ego_brake` if stronger), keeping the lane.
//!
//! A continuous (interval) strategy set is restricted to `[lo, a*]` with `a*` the largest
//! safe keep-lane acceleration (found by bisection; safety against leaders is monotone in
//! the acceleration), or to `[lo, lo]` if `lo` itself is unsafe.

use super::{Binding, EnvelopeParams, Restriction, Rule};
use crate::game::{
    advance_1d_capped, highway_step_from, Action, ActionSpace, AgentId, BoxDims, GameConfig,
    Kinematics,
};
use crate::planner::scene::Observed;
use crate::road::geometry::heading_vector;
use crate::road::Highway;
use crate::vehicle::{LaneChoice, LaneDriver, VehicleState};

/// The RSS safe longitudinal distance (m, between the rear of the front vehicle and the front
/// of the rear one) for a rear vehicle at `v_rear` that accelerates at `accel` for `rho` then
/// brakes at `brake_rear`, behind a front vehicle at `v_front` braking at `brake_front` (all
/// magnitudes > 0 except `accel`, which may be negative; stops are not reversed).
pub fn rss_longitudinal_distance(
    v_rear: f64,
    v_front: f64,
    rho: f64,
    accel: f64,
    brake_rear: f64,
    brake_front: f64,
) -> f64 {
    let rear = travel(v_rear, accel, rho, brake_rear);
    let front = travel(v_front, -brake_front, 0.0, brake_front);
    (rear - front).max(0.0)
}

/// Distance covered until standstill by a vehicle at `v` that applies `accel` for `t1`, then
/// brakes at `brake` (exact constant-acceleration kinematics, no reversing).
pub fn travel(v: f64, accel: f64, t1: f64, brake: f64) -> f64 {
    let (s1, v1) = crate::game::advance_1d(0.0, v, accel, t1);
    s1 + v1 * v1 / (2.0 * brake)
}

/// Worst-case longitudinal motion of an other vehicle: `accel` for `t1`, then `-brake`.
#[derive(Debug, Clone, Copy)]
struct Profile {
    v0: f64,
    accel: f64,
    t1: f64,
    brake: f64,
}

impl Profile {
    /// Displacement and speed at time `t`.
    fn at(&self, t: f64) -> (f64, f64) {
        let first = t.min(self.t1);
        let (s1, v1) = crate::game::advance_1d(0.0, self.v0, self.accel, first);
        if t <= self.t1 {
            return (s1, v1);
        }
        crate::game::advance_1d(s1, v1, -self.brake, t - self.t1)
    }
    fn stop_time(&self) -> f64 {
        let v1 = (self.v0 + self.accel * self.t1).max(0.0);
        self.t1 + v1 / self.brake
    }
}

/// One other vehicle as the envelope sees it.
#[derive(Debug, Clone, Copy)]
struct Other {
    id: AgentId,
    s0: f64,
    /// Lateral interval it may occupy (footprint, margins, lane it moves into).
    lat: (f64, f64),
    half_len: f64,
    /// In front of the ego now (else behind).
    ahead: bool,
    /// Rule charged when it removes an action.
    rule: Rule,
    profile: Profile,
    /// Binds only actions that keep the lane (the stop short of a lane's end, see
    /// [`LANE_END_ROOM`]).
    keep_only: bool,
}

/// Least room kept before the end of a lane the ego may have to leave, m: a fallback that keeps
/// the lane stops this far short of the end (plus the margin), or, in the lane the ego is in,
/// as far as its lane change out of the lane needs ([`lane_end_room`]), so that a vehicle that
/// had to stop there can still steer out of the lane. A lane change may use that room; the
/// end itself binds every action.
pub const LANE_END_ROOM: f64 = 10.0;

/// A lane change's path is measured at no less than this speed, m/s: at walking pace the lane
/// driver's path is longer, above it its length hardly depends on the speed (it steers by
/// distance travelled), so a vehicle that stopped accelerates out along this path.
pub const MIN_CHANGE_SPEED: f64 = 5.0;

/// The room a keep-lane fallback leaves before the end of the ego's lane, m (without the
/// margin): the distance along the road the ego's lane change out of it takes (the envelope's
/// own path, [`lane_change_distances`], measured at no less than [`MIN_CHANGE_SPEED`]) until
/// its footprint has left the lane, and at least [`LANE_END_ROOM`]. Only [`LANE_END_ROOM`]
/// where no neighbouring lane goes on past the end.
pub fn lane_end_room(
    road: &Highway,
    game: &GameConfig,
    state: VehicleState,
    dims: BoxDims,
    p: &EnvelopeParams,
) -> f64 {
    let f = road.to_frenet(state.x, state.y);
    let lane = road.lane_of(f.d);
    let Some(end) = road.lane_end(lane, f.s) else {
        return LANE_END_ROOM;
    };
    let w = road.lane_width();
    let Some(choice) = way_out(road, lane, f.s, end) else {
        return LANE_END_ROOM;
    };
    let edge = if choice == LaneChoice::Left {
        (lane + 1) as f64 * w
    } else {
        lane as f64 * w
    };
    let moving = VehicleState {
        v: state.v.max(MIN_CHANGE_SPEED),
        ..state
    };
    let (_, leave) = lane_change_distances(road, game, moving, dims, choice, p, (edge, edge), 20.0);
    leave.map_or(LANE_END_ROOM, |d| d.max(LANE_END_ROOM))
}

/// The change out of `lane` (which ends at `end`) into the neighbouring lane that exists at
/// station `s` and goes on past the end: left if that lane does, else right; None if neither.
pub fn way_out(road: &Highway, lane: i64, s: f64, end: f64) -> Option<LaneChoice> {
    [LaneChoice::Left, LaneChoice::Right].into_iter().find(|c| {
        let target = lane + c.delta();
        road.lane_exists(target, end + 1.0) && road.lane_exists(target, s)
    })
}

/// The deciding vehicle.
struct Ego<'a> {
    road: &'a Highway,
    game: &'a GameConfig,
    state: VehicleState,
    d0: f64,
    s0: f64,
    dims: BoxDims,
    cap: Option<f64>,
}

impl<'a> Ego<'a> {
    fn new(
        road: &'a Highway,
        game: &'a GameConfig,
        state: VehicleState,
        dims: BoxDims,
        cap: Option<f64>,
    ) -> Self {
        let f = road.to_frenet(state.x, state.y);
        Self {
            road,
            game,
            state,
            d0: f.d,
            s0: f.s,
            dims,
            cap,
        }
    }
}

/// Restricts `me`'s strategy set on a highway (see the module documentation).
pub fn restrict(
    road: &Highway,
    me: &Observed,
    others: &[&Observed],
    space: &ActionSpace,
    game: &GameConfig,
    params: &EnvelopeParams,
) -> Restriction {
    let Kinematics::Highway(state) = me.kinematics else {
        return Restriction::unrestricted(space.clone());
    };
    let cap = game.saturate_at_desired.then_some(me.desired_speed);
    let ego = Ego::new(road, game, state, me.dims, cap);
    let mut scene: Vec<Other> = others
        .iter()
        .filter_map(|o| other(road, &ego, o, params))
        .collect();
    if road.has_lane_extents() {
        scene.extend(lane_ends(road, &ego, me.id, params));
    }
    match space {
        ActionSpace::Finite(actions) => restrict_finite(&ego, &scene, actions, params),
        ActionSpace::Interval { lo, hi } => restrict_interval(&ego, &scene, *lo, *hi, params),
    }
}

fn other(road: &Highway, ego: &Ego, o: &Observed, p: &EnvelopeParams) -> Option<Other> {
    let Kinematics::Highway(s) = o.kinematics else {
        return None;
    };
    let f = road.to_frenet_point(&s.position());
    // The velocity in the road frame (along, left), from the course relative to the road.
    let v_road = heading_vector(s.phi + s.beta - f.road_heading) * s.v;
    let (v_long, v_lat) = (v_road.x, v_road.y);
    let half_w = 0.5 * o.dims.width + p.lateral_margin;
    let mut lat = (f.d - half_w, f.d + half_w);
    if v_lat > p.lateral_motion {
        lat.1 += road.lane_width();
    } else if v_lat < -p.lateral_motion {
        lat.0 -= road.lane_width();
    }
    let ahead = f.s > ego.s0;
    let half_len = 0.5 * o.dims.length;
    let ego_lat = (ego.d0 - 0.5 * ego.dims.width, ego.d0 + 0.5 * ego.dims.width);
    let overlaps_now = overlap(ego_lat, lat);
    let alongside = (f.s - ego.s0).abs() < half_len + 0.5 * ego.dims.length;
    // A follower already in the ego's lane keeps its own distance (RSS: the rear vehicle is
    // responsible); only followers in a lane the ego enters are checked.
    if !ahead && overlaps_now && !alongside {
        return None;
    }
    let rule = if alongside {
        Rule::Lateral
    } else if overlaps_now {
        Rule::Longitudinal
    } else {
        Rule::LaneChange
    };
    // Vehicles that cannot bind whatever the ego does (too far ahead or behind for any
    // fallback, or laterally beyond the adjacent lanes) are left out.
    let lens = half_len + 0.5 * ego.dims.length + p.margin;
    // (10 m of slack for actions above `ego_max_accel` and the lateral path's length.)
    let ego_reach = travel(ego.state.v, p.ego_max_accel, p.response_time, p.ego_brake) + 10.0;
    let lateral_reach = (
        ego.d0 - 1.5 * road.lane_width() - ego.dims.width,
        ego.d0 + 1.5 * road.lane_width() + ego.dims.width,
    );
    let far = if ahead {
        f.s - ego.s0 - lens > ego_reach
    } else {
        // The ego enters the follower's lane at the latest when its fallback stops.
        let latest_entry = ego_stop_time(ego, p);
        let follower_reach = travel(
            v_long.max(0.0),
            p.others_max_accel,
            latest_entry + p.response_time,
            p.others_min_brake,
        );
        ego.s0 - f.s - lens > follower_reach
    };
    if far || !overlap(lat, lateral_reach) {
        return None;
    }
    let profile = if ahead {
        Profile {
            v0: v_long.max(0.0),
            accel: -p.others_max_brake,
            t1: 0.0,
            brake: p.others_max_brake,
        }
    } else {
        Profile {
            v0: v_long.max(0.0),
            accel: p.others_max_accel,
            t1: p.response_time,
            brake: p.others_min_brake,
        }
    };
    Some(Other {
        id: o.id,
        s0: f.s,
        lat,
        half_len,
        ahead,
        rule,
        profile,
        keep_only: false,
    })
}

/// The ends ahead of the lanes the ego occupies or may enter (its lane and the adjacent ones)
/// within its reach, each as a standing wall across its lane just past the end: the fallback
/// must not carry any part of the ego's footprint beyond a lane's end while it still overlaps
/// that lane. A wall does not move, so the RSS distance to it is the ego's stopping distance.
fn lane_ends(road: &Highway, ego: &Ego, me: AgentId, p: &EnvelopeParams) -> Vec<Other> {
    let lane = road.lane_of(ego.d0);
    let mut own_room = None;
    let reach = travel(ego.state.v, p.ego_max_accel, p.response_time, p.ego_brake) + 10.0;
    let w = road.lane_width();
    let mut walls = Vec::new();
    for l in lane - 1..=lane + 1 {
        let Some(end) = road.lane_end(l, ego.s0) else {
            continue;
        };
        let within_reach = |at: f64| at - ego.s0 <= reach + 0.5 * ego.dims.length + p.margin;
        // (The room is at most the lookahead of its measurement: 20 s at the change's speed.)
        if !within_reach(end - 20.0 * ego.state.v.max(MIN_CHANGE_SPEED)) {
            continue;
        }
        let room = if l == lane {
            *own_room.get_or_insert_with(|| lane_end_room(road, ego.game, ego.state, ego.dims, p))
        } else {
            LANE_END_ROOM
        };
        for (at, keep_only) in [(end, false), (end - room, true)] {
            if !within_reach(at) {
                continue;
            }
            walls.push(Other {
                id: me,
                // The wall's footprint starts at `at`: a zero-length body there.
                s0: at,
                lat: (l as f64 * w, (l + 1) as f64 * w),
                half_len: 0.0,
                ahead: true,
                rule: Rule::LaneEnd,
                profile: Profile {
                    v0: 0.0,
                    accel: 0.0,
                    t1: 0.0,
                    brake: p.others_max_brake,
                },
                keep_only,
            });
        }
    }
    walls
}

fn overlap(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.1 && b.0 < a.1
}

/// When the ego's fallback has stopped at the latest, s from the decision.
fn ego_stop_time(ego: &Ego, p: &EnvelopeParams) -> f64 {
    p.response_time + (ego.state.v + p.ego_max_accel.max(0.0) * p.response_time) / p.ego_brake
}

/// One sample of the ego's fallback trajectory.
#[derive(Debug, Clone, Copy)]
struct EgoSample {
    station: f64,
    v: f64,
    lat: (f64, f64),
}

fn restrict_finite(
    ego: &Ego,
    scene: &[Other],
    actions: &[Action],
    p: &EnvelopeParams,
) -> Restriction {
    let mut safe = Vec::with_capacity(actions.len());
    let mut binding: Vec<(Binding, f64)> = Vec::new();
    let lane = ego.road.lane_of(ego.d0);
    // A change's target lane must be on the road and exist where the change starts (a lane
    // that starts ahead, such as an acceleration lane seen from the motorway, is not entered
    // before it begins). Keeping the lane is never removed here, even with the ego's centre
    // beside the road's edge or where the map has no lane under it: the other vehicles and the
    // lane-end walls bind it, so a minimal-risk brake always has a cause.
    let on_road = |a: &Action| {
        a.lane == LaneChoice::Keep || ego.road.lane_exists(lane + a.lane.delta(), ego.s0)
    };
    for a in actions {
        if !on_road(a) {
            continue;
        }
        match first_violation(ego, scene, a, p) {
            None => safe.push(*a),
            Some(o) => {
                let b = Binding {
                    by: o.id,
                    rule: o.rule,
                };
                if !binding.iter().any(|(x, _)| *x == b) {
                    binding.push((b, (o.s0 - ego.s0).abs()));
                }
            }
        }
    }
    binding.sort_by(|a, b| a.1.total_cmp(&b.1));
    let binding: Vec<Binding> = binding.into_iter().map(|(b, _)| b).collect();
    let removed = safe.len() < actions.len();
    if safe.is_empty() {
        let mr = minimal_risk(actions, p.ego_brake);
        return Restriction {
            actions: ActionSpace::Finite(vec![mr]),
            bound: true,
            binding,
            minimal_risk: true,
        };
    }
    Restriction {
        actions: ActionSpace::Finite(safe),
        bound: removed,
        binding: if removed { binding } else { Vec::new() },
        minimal_risk: false,
    }
}

/// The minimal-risk action: `keep lane at -ego_brake` when the set has no braking that
/// strong, else the set's strongest braking that keeps the lane (any strongest braking if none
/// keeps it).
fn minimal_risk(actions: &[Action], ego_brake: f64) -> Action {
    let strongest = |keep_only: bool| {
        actions
            .iter()
            .filter(|a| !keep_only || a.lane == LaneChoice::Keep)
            .min_by(|a, b| a.accel.total_cmp(&b.accel))
            .copied()
    };
    let own = strongest(true).or_else(|| strongest(false));
    match own {
        Some(a) if a.accel <= -ego_brake => a,
        _ => Action::keep(-ego_brake),
    }
}

fn restrict_interval(
    ego: &Ego,
    scene: &[Other],
    lo: f64,
    hi: f64,
    p: &EnvelopeParams,
) -> Restriction {
    let check = |a: f64| first_violation(ego, scene, &Action::keep(a), p);
    if check(hi).is_none() {
        return Restriction::unrestricted(ActionSpace::Interval { lo, hi });
    }
    let cause = check(hi).map(|o| Binding {
        by: o.id,
        rule: o.rule,
    });
    if check(lo).is_some() {
        return Restriction {
            actions: ActionSpace::Interval { lo, hi: lo },
            bound: true,
            binding: cause.into_iter().collect(),
            minimal_risk: true,
        };
    }
    let (mut ok, mut bad) = (lo, hi);
    for _ in 0..30 {
        let mid = 0.5 * (ok + bad);
        if check(mid).is_none() {
            ok = mid;
        } else {
            bad = mid;
        }
        if bad - ok < 1e-3 {
            break;
        }
    }
    Restriction {
        actions: ActionSpace::Interval { lo, hi: ok },
        bound: true,
        binding: cause.into_iter().collect(),
        minimal_risk: false,
    }
}

/// The first other vehicle (in time) to which `action`'s fallback trajectory is unsafe.
fn first_violation<'a>(
    ego: &Ego,
    scene: &'a [Other],
    action: &Action,
    p: &EnvelopeParams,
) -> Option<&'a Other> {
    let h = ego.game.horizon;
    let dt = h.dt / h.substeps.max(1) as f64;
    let ego_stop = ego_stop_time(ego, p);
    if let Some(o) = unsafe_cut_in(ego, scene, action, p, dt, ego_stop) {
        return Some(o);
    }
    let path = fallback(ego, action, p, dt, ego_stop, true);
    let profiles: Vec<Profile> = scene.iter().map(|o| o.profile).collect();
    let end = profiles
        .iter()
        .map(Profile::stop_time)
        .fold(ego_stop, f64::max)
        .min(60.0);
    let steps = (end / dt).ceil() as usize + 1;
    // Past the end of the path the ego stands still where it stopped.
    let at = |k: usize| &path[k.min(path.len() - 1)];
    let half_l = 0.5 * ego.dims.length;
    // Per other vehicle: (gap, gap rate) at the previous sample.
    let mut prev: Vec<(f64, f64)> = scene
        .iter()
        .zip(&profiles)
        .map(|(o, pr)| gap_and_rate(o, pr, 0.0, at(0).station, at(0).v, half_l, p))
        .collect();
    for k in 1..=steps {
        let (now, before) = (at(k), at(k - 1));
        let t = k as f64 * dt;
        for ((o, pr), last) in scene.iter().zip(&profiles).zip(prev.iter_mut()) {
            if o.keep_only && action.lane != LaneChoice::Keep {
                continue;
            }
            let (g, r) = gap_and_rate(o, pr, t, now.station, now.v, half_l, p);
            if overlap(now.lat, o.lat) || overlap(before.lat, o.lat) {
                let (g0, r0) = *last;
                let mut lowest = g.min(g0);
                if r0 < 0.0 && r > 0.0 {
                    // Constant relative acceleration through the two ends: the parabola's
                    // minimum inside the interval.
                    let rel_acc = (r - r0) / dt;
                    lowest = lowest.min(g0 - r0 * r0 / (2.0 * rel_acc));
                }
                if lowest < 0.0 {
                    return Some(o);
                }
            }
            *last = (g, r);
        }
    }
    None
}

/// The ego's fallback trajectory for `action`, every `dt` from now (sample 0) until it has
/// stopped (`ego_stop` bounds that time; at most 60 s): hold `action` for the response time,
/// then brake at `ego_brake` (or, without `brake_after_hold`, keep holding it), steering the
/// same lane choice throughout.
fn fallback(
    ego: &Ego,
    action: &Action,
    p: &EnvelopeParams,
    dt: f64,
    ego_stop: f64,
    brake_after_hold: bool,
) -> Vec<EgoSample> {
    let hold_steps = (p.response_time / dt - 1e-9).ceil().max(0.0) as usize;
    let steps = (ego_stop.min(60.0) / dt).ceil() as usize + 1;
    let mut driver = LaneDriver::start(ego.road, ego.d0, action.lane);
    let mut state = ego.state;
    let mut f = ego.road.to_frenet(state.x, state.y);
    let half_w = 0.5 * ego.dims.width;
    let mut station = ego.s0;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(EgoSample {
        station,
        v: state.v,
        lat: (ego.d0 - half_w, ego.d0 + half_w),
    });
    for k in 1..=steps {
        let holding = k <= hold_steps || !brake_after_hold;
        let accel = if holding { action.accel } else { -p.ego_brake };
        let cap = if holding { ego.cap } else { None };
        // Station: exact constant-acceleration travel over the step along the current course
        // (forward Euler would overstate the travel while braking by up to v dt / 2, which
        // is not conservative towards a follower); offset: the game's bicycle and lane driver.
        // `f` is the state's road frame: the course, the steering and (after the step) the
        // sample's offset each use the one projection of each state.
        let course = state.phi + state.beta - f.road_heading;
        let (ds, _) = advance_1d_capped(0.0, state.v, accel, cap, dt);
        station += ds * course.cos();
        state = highway_step_from(
            ego.road,
            ego.game,
            &mut driver,
            state,
            &f,
            accel,
            cap,
            dt,
            1,
        );
        f = ego
            .road
            .to_frenet_hinted(state.x, state.y, &mut driver.hint);
        out.push(EgoSample {
            station,
            v: state.v,
            lat: (f.d - half_w, f.d + half_w),
        });
    }
    out
}

/// How far along the road a lane change held at constant speed from `state` has come when it
/// reaches two lateral lines, m: where the footprint's edge towards the target lane first
/// crosses `enter` (where a follower of that lane starts to bind, the envelope's cut-in rule), and
/// where its far edge has crossed `leave` (the ego has left its lane). `None` for a line not
/// crossed within `within` s. The path is the envelope's own (the game's bicycle and lane
/// driver), whose lateral motion is set by distance travelled more than by time: above
/// walking pace the distances hardly depend on the speed.
#[allow(clippy::too_many_arguments)]
pub fn lane_change_distances(
    road: &Highway,
    game: &GameConfig,
    state: VehicleState,
    dims: BoxDims,
    choice: LaneChoice,
    p: &EnvelopeParams,
    (enter, leave): (f64, f64),
    within: f64,
) -> (Option<f64>, Option<f64>) {
    let ego = Ego::new(road, game, state, dims, None);
    let h = game.horizon;
    let dt = h.dt / h.substeps.max(1) as f64;
    let path = fallback(
        &ego,
        &Action {
            accel: 0.0,
            lane: choice,
        },
        p,
        dt,
        within,
        false,
    );
    let left = choice.delta() > 0;
    let distance_to = |crossed: &dyn Fn(&EgoSample) -> bool| {
        path.iter().find(|e| crossed(e)).map(|e| e.station - ego.s0)
    };
    if left {
        (
            distance_to(&|e: &EgoSample| e.lat.1 > enter),
            distance_to(&|e: &EgoSample| e.lat.0 >= leave),
        )
    } else {
        (
            distance_to(&|e: &EgoSample| e.lat.0 < enter),
            distance_to(&|e: &EgoSample| e.lat.1 <= leave),
        )
    }
}

/// The follower in a lane the ego enters, if any, for which the cut-in along the held
/// `action` is unsafe by RSS at the moment of entry (module documentation).
fn unsafe_cut_in<'a>(
    ego: &Ego,
    scene: &'a [Other],
    action: &Action,
    p: &EnvelopeParams,
    dt: f64,
    ego_stop: f64,
) -> Option<&'a Other> {
    let mut followers = scene
        .iter()
        .filter(|o| !o.ahead && o.rule == Rule::LaneChange)
        .peekable();
    followers.peek()?;
    let held = fallback(ego, action, p, dt, ego_stop, false);
    let half_l = 0.5 * ego.dims.length;
    followers.find(|o| {
        let Some(k) = held.iter().position(|e| overlap(e.lat, o.lat)) else {
            return false;
        };
        let e = &held[k];
        let t = k as f64 * dt;
        let (ds, v_f) = crate::game::advance_1d(0.0, o.profile.v0, p.others_max_accel, t);
        let gap = e.station - half_l - (o.s0 + ds + o.half_len);
        let needed = rss_longitudinal_distance(
            v_f,
            e.v,
            p.response_time,
            p.others_max_accel,
            p.others_min_brake,
            p.others_max_brake,
        );
        gap < needed + p.margin
    })
}

/// Footprint gap (minus `margin`) between the ego at station `s_ego`, speed `v_ego` and the
/// other vehicle's worst case at time `t`, and its rate of change.
fn gap_and_rate(
    o: &Other,
    profile: &Profile,
    t: f64,
    s_ego: f64,
    v_ego: f64,
    half_l: f64,
    p: &EnvelopeParams,
) -> (f64, f64) {
    let (ds, v) = profile.at(t);
    let s = o.s0 + ds;
    if o.ahead {
        (s - o.half_len - (s_ego + half_l) - p.margin, v - v_ego)
    } else {
        (s_ego - half_l - (s + o.half_len) - p.margin, v_ego - v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rss_distance_is_the_textbook_formula() {
        // v_r rho + a rho^2 / 2 + (v_r + a rho)^2 / (2 b_r) - v_f^2 / (2 b_f)
        let (vr, vf, rho, a, br, bf): (f64, f64, f64, f64, f64, f64) =
            (27.0, 25.0, 0.5, 2.0, 4.0, 6.0);
        let want = vr * rho + 0.5 * a * rho * rho + (vr + a * rho).powi(2) / (2.0 * br)
            - vf * vf / (2.0 * bf);
        let got = rss_longitudinal_distance(vr, vf, rho, a, br, bf);
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        // A much faster leader needs no distance.
        assert_eq!(
            rss_longitudinal_distance(10.0, 40.0, 0.5, 0.0, 6.0, 6.0),
            0.0
        );
    }

    #[test]
    fn worst_case_profiles_stop_and_do_not_reverse() {
        let p = Profile {
            v0: 20.0,
            accel: 2.0,
            t1: 0.5,
            brake: 4.0,
        };
        let (s, v) = p.at(100.0);
        assert_eq!(v, 0.0);
        assert!((s - travel(20.0, 2.0, 0.5, 4.0)).abs() < 1e-9);
        assert!((p.stop_time() - (0.5 + 21.0 / 4.0)).abs() < 1e-12);
    }
}
