//! Traffic behaviours: what a vehicle does at each decision instant.
//!
//! Built in: `ne` (solve the game from the shared information, apply the own component),
//! `constant_speed`, `random_acceleration` (seeded), `idm` (intelligent driver model plus the
//! paper's simplified yielding rule), `idm_mobil` (highway IDM with MOBIL lane changes and
//! published parameters, [`super::traffic`]), `scripted` and `replay` (a given trajectory,
//! [`super::replay`]). Anything else — the study's baselines,
//! a learned policy — plugs in as [`Behaviour::Custom`] through the [`Controller`] trait.

use super::replay::Trajectory;
use super::world::{Motion, PlanInfo, World};
use super::SimError;
use crate::game::{Action, AgentId, Environment};
use crate::planner::decider::{DecideRequest, Decider};
use crate::planner::intentions::Intentions;
use crate::planner::{build_restricted_game, solve_for};
use crate::road::geometry::length;
use crate::road::{Intersection, Route, WAITING};
use crate::solve::{Solution, Solver};
use crate::vehicle::LaneChoice;
use rand::rngs::StdRng;
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// What a behaviour decided: the action held until the next decision, and for planners the
/// evidence of the solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    pub action: Action,
    pub plan: Option<PlanInfo>,
}

impl Decision {
    pub fn action(action: Action) -> Self {
        Self { action, plan: None }
    }
}

/// A user-supplied decision rule (baselines, learned policies).
pub trait Controller: Send {
    /// Short name for logs.
    fn name(&self) -> &str;
    /// Decides for vehicle index `me` of `world` at the current time.
    fn decide(&mut self, world: &World, me: usize) -> Result<Decision, SimError>;
}

/// One entry of a scripted behaviour: from `at` seconds on, hold this action.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScriptedAction {
    /// Start time, s.
    pub at: f64,
    /// Acceleration, m/s^2.
    pub accel: f64,
    /// Lane choice (highways), default keep.
    #[serde(default = "keep")]
    pub lane: LaneChoice,
}

fn keep() -> LaneChoice {
    LaneChoice::Keep
}

/// Intelligent driver model (Treiber et al. 2000) with the paper's simplified yielding rule
/// for conflicting vehicles at intersections.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IdmParams {
    /// Maximum acceleration `a`, m/s^2 (standard 1.0).
    pub max_accel: f64,
    /// Comfortable deceleration `b`, m/s^2 (standard 1.5).
    pub comfort_decel: f64,
    /// Desired time headway `T`, s (standard 1.5).
    pub time_headway: f64,
    /// Jam distance `s0`, m (standard 2.0).
    pub min_gap: f64,
    /// Acceleration exponent `delta` (standard 4).
    pub exponent: f64,
    /// Accelerations are clamped to `[-max_brake, max_accel_limit]`, m/s^2 (paper's box: 3).
    pub max_brake: f64,
    /// Distance below which a vehicle on a conflicting route is a threat, m.
    pub threat_distance: f64,
    /// Constant deceleration of the yielding vehicle, m/s^2.
    pub yield_brake: f64,
    /// Constant acceleration of the vehicle that goes first, m/s^2.
    pub yield_accel: f64,
}

impl Default for IdmParams {
    fn default() -> Self {
        Self {
            max_accel: 1.0,
            comfort_decel: 1.5,
            time_headway: 1.5,
            min_gap: 2.0,
            exponent: 4.0,
            max_brake: 3.0,
            threat_distance: 20.0,
            yield_brake: 3.0,
            yield_accel: 2.0,
        }
    }
}

/// How a vehicle behaves.
pub enum Behaviour {
    /// Solves the game every vehicle sees (same information) and applies its own component.
    Ne { solver: Arc<dyn Solver> },
    /// As [`Behaviour::Ne`], but with tracks and beliefs about the others
    /// ([`Intentions`], through the shared decision core [`Decider`]): each decision it updates what kind of driver each other vehicle is
    /// from what it did, plays the game with the estimated desired speeds, and holds the
    /// vehicles it believes not to play to their most likely model's prediction.
    NeWithIntentions {
        solver: Arc<dyn Solver>,
        decider: Box<Decider>,
    },
    /// Keeps speed and lane (follows the road's curvature) or route.
    ConstantSpeed,
    /// Draws an acceleration from its action set at every decision, keeps its lane.
    RandomAcceleration { rng: Box<StdRng> },
    /// Intelligent driver model with the yielding rule.
    Idm(IdmParams),
    /// Highway IDM following the leader in its lane, with MOBIL lane changes.
    IdmMobil(crate::drivers::IdmMobilParams),
    /// A timed list of actions (sorted by time).
    Scripted(Vec<ScriptedAction>),
    /// Any other decision rule.
    Custom(Box<dyn Controller>),
    /// Driven from outside the world (e.g. the ROS traffic node applying `/ego/command`): the
    /// command set by [`World::set_external_command`] is applied at every step; until one
    /// arrives the vehicle holds its speed and lane.
    External,
    /// Follows a given trajectory ([`Trajectory`]): the world sets its state from it at every
    /// step instead of integrating an action, so it reacts to nothing (recorded traffic).
    /// It "decides" the trajectory's acceleration and lane choice, for the record.
    Replay(Trajectory),
}

impl std::fmt::Debug for Behaviour {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

/// Solutions already computed at the current decision instant, reused by every `ne` vehicle
/// that builds the identical game (same players and solver): they would all compute the same
/// profile, so solving once is the same result at a fraction of the cost.
#[derive(Debug, Default)]
pub struct SolveCache {
    step: u64,
    entries: Vec<(String, Vec<AgentId>, Solution)>,
}

impl Behaviour {
    pub fn name(&self) -> String {
        match self {
            Behaviour::Ne { solver } => format!("ne({})", solver.name()),
            Behaviour::NeWithIntentions { solver, .. } => {
                format!("ne({}, intentions)", solver.name())
            }
            Behaviour::ConstantSpeed => "constant_speed".into(),
            Behaviour::RandomAcceleration { .. } => "random_acceleration".into(),
            Behaviour::Idm(_) => "idm".into(),
            Behaviour::IdmMobil(_) => "idm_mobil".into(),
            Behaviour::Scripted(_) => "scripted".into(),
            Behaviour::Custom(c) => c.name().to_string(),
            Behaviour::External => "external".into(),
            Behaviour::Replay(_) => "replay".into(),
        }
    }

    /// The tracks and beliefs of a planner that keeps them.
    pub fn intentions(&self) -> Option<&Intentions> {
        match self {
            Behaviour::NeWithIntentions { decider, .. } => decider.intentions(),
            _ => None,
        }
    }

    /// Decides for vehicle index `me` of `world`.
    pub fn decide(
        &mut self,
        world: &World,
        me: usize,
        cache: &mut SolveCache,
    ) -> Result<Decision, SimError> {
        let v = &world.vehicles()[me];
        match self {
            Behaviour::Ne { solver } => {
                let mut observed = world.observed();
                // Vehicles that play the common game share one solve per decision; a vehicle
                // with its own belief about the others plays (and caches) its own game.
                let mut key = solver.name().to_string();
                if let Some(w) = v.assumed_others_speed_weight {
                    for o in observed.iter_mut().filter(|o| o.id != v.id) {
                        o.weights.speed = w;
                    }
                    key = format!("{key}/belief of {}", v.id.0);
                }
                // A vehicle with its own safety envelope plays a game with a restricted set of
                // its own: its own solve, cached under its own key.
                let with_envelope;
                let cfg = match v.envelope {
                    Some(p) => {
                        key = format!("{key}/envelope of {}", v.id.0);
                        with_envelope = crate::planner::PlannerConfig {
                            envelope: Some(p),
                            ..world.config().planner.clone()
                        };
                        &with_envelope
                    }
                    None => &world.config().planner,
                };
                let (mut game, restriction) =
                    build_restricted_game(world.env(), v.id, &observed, cfg)?;
                // The ego starts from its stitched state, and a command-driven ego holds its
                // lane change in progress: its own game.
                if let Some(held) = world.shape_ego_game(v.id, &game)? {
                    key = format!("{key}/own start and set of {}", v.id.0);
                    game = held;
                }
                let players: Vec<AgentId> = game.agents().iter().map(|a| a.id).collect();
                if cache.step != world.step_index() {
                    cache.step = world.step_index();
                    cache.entries.clear();
                }
                let solution = match cache
                    .entries
                    .iter()
                    .find(|(k, p, _)| *k == key && *p == players)
                {
                    Some((_, _, sol)) => sol.clone(),
                    None => {
                        let plan = solve_for(&game, v.id, solver.as_ref())?;
                        cache
                            .entries
                            .push((key.clone(), players.clone(), plan.solution.clone()));
                        plan.solution
                    }
                };
                let k = game
                    .index_of(v.id)
                    .ok_or(SimError::UnknownVehicle { id: v.id.0 })?;
                // Held until the next decision: a strategy that saturates at the desired
                // speed within the step is executed as its mean acceleration.
                let action = game.executed(k, &solution.profile[k]);
                let mut plan = PlanInfo::of(solution, players);
                plan.envelope = restriction;
                Ok(Decision {
                    action,
                    plan: Some(plan),
                })
            }
            Behaviour::NeWithIntentions { solver, decider } => {
                let (env, now) = (world.env(), world.time());
                let mut observed = world.observed();
                for o in &observed {
                    // The simulator observes at decision instants only; a refused sample
                    // (time did not advance) leaves the track as it was.
                    let _ = decider.observe(now, env, o);
                }
                if let Some(w) = v.assumed_others_speed_weight {
                    for o in observed.iter_mut().filter(|o| o.id != v.id) {
                        o.weights.speed = w;
                    }
                }
                let cfg = crate::planner::PlannerConfig {
                    envelope: v.envelope,
                    ..world.config().planner.clone()
                };
                // Every desired speed is common knowledge in the simulator, as in the paper.
                let decided = decider.decide(&DecideRequest {
                    // The ego starts from its stitched state, and a command-driven ego holds
                    // its lane change in progress.
                    shape: &|g| Ok(world.shape_ego_game(v.id, &g)?.unwrap_or(g)),
                    ..DecideRequest::new(env, &cfg, now, v.id, &observed, solver.as_ref())
                })?;
                let mut plan = PlanInfo::of(decided.plan.solution, decided.plan.players);
                plan.envelope = decided.plan.envelope;
                plan.beliefs = decided
                    .beliefs
                    .iter()
                    .filter(|b| observed.iter().any(|o| o.id == b.id))
                    .map(|b| (*b, decided.predicted.iter().any(|(id, _)| *id == b.id)))
                    .collect();
                Ok(Decision {
                    action: decided.plan.action,
                    plan: Some(plan),
                })
            }
            Behaviour::ConstantSpeed => Ok(Decision::action(Action::keep(0.0))),
            Behaviour::RandomAcceleration { rng } => {
                let a = &world.config().planner.actions;
                let accel = match a.kind {
                    crate::planner::ActionKind::Continuous => {
                        rng.gen_range(a.accel_min..=a.accel_max)
                    }
                    crate::planner::ActionKind::Finite => {
                        if a.accelerations.is_empty() {
                            0.0
                        } else {
                            a.accelerations[rng.gen_range(0..a.accelerations.len())]
                        }
                    }
                };
                Ok(Decision::action(Action::keep(accel)))
            }
            Behaviour::Idm(p) => Ok(Decision::action(Action::keep(idm_accel(world, me, p)))),
            Behaviour::IdmMobil(p) => Ok(Decision::action(super::traffic::idm_mobil_decide(
                world, me, p,
            ))),
            Behaviour::Scripted(list) => {
                let t = world.time() + 1e-9;
                let act = list
                    .iter()
                    .rev()
                    .find(|e| e.at <= t)
                    .map_or(Action::keep(0.0), |e| Action {
                        accel: e.accel,
                        lane: e.lane,
                    });
                Ok(Decision::action(act))
            }
            Behaviour::Custom(c) => c.decide(world, me),
            Behaviour::External => Ok(Decision::action(
                v.external
                    .map_or(Action::keep(0.0), |(accel, _)| Action::keep(accel)),
            )),
            Behaviour::Replay(track) => Ok(Decision::action(track.action(
                world.env(),
                v.speed(),
                world.time(),
                world.config().sim_dt,
            ))),
        }
    }
}

/// The IDM acceleration of vehicle `me`, with the yielding rule at intersections.
pub fn idm_accel(world: &World, me: usize, p: &IdmParams) -> f64 {
    let vs = world.vehicles();
    let ego = &vs[me];
    let v = ego.speed();
    let ruled = matches!(world.env(), Environment::Intersection(ix) if ix.has_rules());
    // Leader: nearest vehicle ahead in the same lane (highway) or on the same approach lane
    // (at a junction with rules also on a route it has merged into).
    let mut leader: Option<(f64, f64)> = None; // (gap, leader speed)
    for (j, o) in vs.iter().enumerate() {
        if j == me {
            continue;
        }
        let ahead = match (world.env(), &ego.motion, &o.motion) {
            (
                Environment::Highway(road),
                Motion::Highway { state: a, .. },
                Motion::Highway { state: b, .. },
            ) => {
                let (fa, fb) = (road.to_frenet(a.x, a.y), road.to_frenet(b.x, b.y));
                ((fa.d - fb.d).abs() < 0.5 * road.lane_width() && fb.s > fa.s)
                    .then_some(fb.s - fa.s)
            }
            (
                _,
                Motion::Route {
                    route: ra, s: sa, ..
                },
                Motion::Route {
                    route: rb, s: sb, ..
                },
            ) => {
                // At a junction with rules, a vehicle that has left the shared approach still
                // leads while the two routes run close (the paper's intersection keeps its
                // rule: until the box).
                let shared = |ix: &Intersection| ix.conflict(ra, rb).is_some_and(|z| *sb <= z.b.1);
                let same_lane = ra.index() == rb.index()
                    || (ra.approach == rb.approach
                        && (*sb <= rb.box_entry
                            || matches!(world.env(), Environment::Intersection(ix) if ruled && shared(ix))));
                if same_lane {
                    (sb > sa).then_some(sb - sa)
                } else if let (Environment::Intersection(ix), true) = (world.env(), ruled) {
                    merged_leader(ix, ra, *sa, rb, *sb)
                } else {
                    None
                }
            }
            _ => None,
        };
        if let Some(dist) = ahead {
            let gap = dist - 0.5 * (ego.dims.length + o.dims.length);
            if leader.is_none_or(|(g, _)| gap < g) {
                leader = Some((gap, o.speed()));
            }
        }
    }
    let v0 = ego.desired_speed;
    let mut a = p.max_accel * (1.0 - (v / v0).powf(p.exponent));
    if let Some((gap, vl)) = leader {
        let s_star = p.min_gap
            + (v * p.time_headway + v * (v - vl) / (2.0 * (p.max_accel * p.comfort_decel).sqrt()))
                .max(0.0);
        a -= p.max_accel * (s_star / gap.max(0.1)).powi(2);
    }
    if let (Environment::Intersection(ix), Motion::Route { route, s, .. }, true) =
        (world.env(), &ego.motion, ruled)
    {
        if let Some(stop_at) = rules_stop(world, me, ix, route, *s, p) {
            let gap = stop_at - s - 0.5 * ego.dims.length;
            a = a.min(idm_free_and_leader(v, v0, gap, 0.0, p));
        }
        return a.clamp(-p.max_brake, p.max_accel);
    }
    // Yielding rule (paper, section V-D): for a threatening vehicle on a conflicting route,
    // brake if its own time to the conflict is not the smaller one, else accelerate.
    if let (Environment::Intersection(ix), Motion::Route { route, s, .. }) =
        (world.env(), &ego.motion)
    {
        let mut yield_to = false;
        let mut go = false;
        for Crossing {
            other: o,
            route: rb,
            s: sb,
            v: vb,
            zone: z,
        } in crossings(world, me, ix, route)
        {
            if !ix.in_conflict(route, *s, rb, sb, 0.0) {
                continue;
            }
            let (pa, pb) = (ego.pose(), o.pose());
            if length(&(pa.position() - pb.position())) > p.threat_distance {
                continue;
            }
            let ttc_me = (z.a.0 - s).max(0.0) / v.max(0.1);
            let ttc_other = (z.b.0 - sb).max(0.0) / vb.max(0.1);
            // Ties go to the lower id so that two identical vehicles do not both stop.
            if ttc_me > ttc_other || (ttc_me == ttc_other && ego.id > o.id) {
                yield_to = true;
            } else {
                go = true;
            }
        }
        if yield_to {
            a = a.min(-p.yield_brake);
        } else if go {
            a = a.max(p.yield_accel);
        }
    }
    a.clamp(-p.max_brake, p.max_accel.max(p.yield_accel))
}

/// Another vehicle on a route that meets vehicle `me`'s from another approach.
struct Crossing<'a> {
    other: &'a super::world::SimVehicle,
    route: &'a Route,
    s: f64,
    v: f64,
    /// The two routes' conflict zone (`a` on `me`'s route).
    zone: crate::road::ConflictZone,
}

/// The vehicles whose routes meet the route of vehicle `me` from another approach, in the
/// world's order.
fn crossings<'a>(
    world: &'a World,
    me: usize,
    ix: &'a Intersection,
    route: &'a Route,
) -> impl Iterator<Item = Crossing<'a>> + 'a {
    world
        .vehicles()
        .iter()
        .enumerate()
        .filter(move |(j, _)| *j != me)
        .filter_map(move |(_, o)| match &o.motion {
            Motion::Route { route: rb, s, v } if rb.approach != route.approach => {
                ix.conflict(route, rb).map(|zone| Crossing {
                    other: o,
                    route: rb,
                    s: *s,
                    v: *v,
                    zone,
                })
            }
            _ => None,
        })
}

/// Extra time a vehicle that gives way leaves between clearing a crossing and the arrival of
/// the vehicle it gives way to, s.
pub const CRITICAL_GAP: f64 = 1.5;
/// Room left between a vehicle waiting at a crossing and the crossing, m.
const STOP_MARGIN: f64 = 1.0;

/// The IDM acceleration behind a leader `gap` m ahead (bumper to bumper) at speed `vl`.
fn idm_free_and_leader(v: f64, v0: f64, gap: f64, vl: f64, p: &IdmParams) -> f64 {
    let s_star = p.min_gap
        + (v * p.time_headway + v * (v - vl) / (2.0 * (p.max_accel * p.comfort_decel).sqrt()))
            .max(0.0);
    p.max_accel * (1.0 - (v / v0.max(0.1)).powf(p.exponent) - (s_star / gap.max(0.1)).powi(2))
}

/// Routes that end in the same lane: the centre-line conflict reaches both ends.
fn merge_zone(ix: &Intersection, a: &Route, b: &Route) -> Option<crate::road::ConflictZone> {
    ix.conflict(a, b).filter(|z| {
        a.index() != b.index() && z.a.1 >= a.path.length() - 1.0 && z.b.1 >= b.path.length() - 1.0
    })
}

/// Distance along route `a` to a vehicle on route `b` that is ahead of it in the lane both
/// routes merge into (it has entered the shared part), if any.
fn merged_leader(ix: &Intersection, a: &Route, sa: f64, b: &Route, sb: f64) -> Option<f64> {
    let z = merge_zone(ix, a, b)?;
    let along = z.a.0 + (sb - z.b.0);
    (sb >= z.b.0 && along > sa).then_some(along - sa)
}

/// Whether vehicle `a` stands in the way of vehicle `b` (both on routes): its centre where
/// its footprint can overlap `b`'s for some position of `b` on its route (the envelope's
/// footprint conflict zone).
fn in_the_way(
    ix: &Intersection,
    a: &super::world::SimVehicle,
    b: &super::world::SimVehicle,
) -> bool {
    let (
        Motion::Route {
            route: ra, s: sa, ..
        },
        Motion::Route { route: rb, .. },
    ) = (&a.motion, &b.motion)
    else {
        return false;
    };
    ra.approach != rb.approach
        && crate::planner::envelope::intersection::crossing_zone(ix, ra, a.dims, rb, b.dims)
            .is_some_and(|z| *sa >= z.ego.0 && *sa <= z.ego.1)
}

/// A standstill at a junction with rules (every vehicle that has not left it waits: the
/// right-before-left gridlock of four arms, or a cycle of vehicles each waiting for the next)
/// is broken as drivers do, one at a time: the driver with the lowest id among those waiting
/// that nobody stands in the way of goes. None while anything there moves.
fn released(world: &World, ix: &Intersection) -> Option<usize> {
    let vs = world.vehicles();
    let on_route = |k: usize| match &vs[k].motion {
        Motion::Route { route, s, v } => Some((route, *s, *v)),
        _ => None,
    };
    let mut waiting = Vec::new();
    for k in 0..vs.len() {
        let Some((r, s, v)) = on_route(k) else {
            continue;
        };
        if s > r.box_exit {
            continue;
        }
        if v > WAITING {
            return None;
        }
        waiting.push(k);
    }
    waiting
        .iter()
        .copied()
        // A vehicle with a safety envelope (the planner) decides by it, not by this rule.
        .filter(|&k| vs[k].envelope.is_none())
        .filter(|&k| {
            !waiting
                .iter()
                .any(|&j| j != k && in_the_way(ix, &vs[j], &vs[k]))
        })
        .min_by_key(|&k| vs[k].id)
}

/// Time to cover `d` m from speed `v` accelerating at `a` up to `v0`, s.
fn travel_time(d: f64, v: f64, a: f64, v0: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    let v0 = v0.max(v).max(0.1);
    let a = a.max(1e-3);
    let t_top = (v0 - v) / a;
    let d_top = v * t_top + 0.5 * a * t_top * t_top;
    if d <= d_top {
        ((v * v + 2.0 * a * d).sqrt() - v) / a
    } else {
        t_top + (d - d_top) / v0
    }
}

/// The junction's rules for vehicle `me` on `route` at station `s`: the station before which
/// it must stop now (the nearest such), if any.
///
/// - It gives way to a vehicle on a crossing route unless it has entered the crossing (then it
///   clears it) or it would clear the crossing [`CRITICAL_GAP`] before that vehicle arrives
///   at its current speed (gap acceptance). Two vehicles that both wait for each other (a
///   right-before-left deadlock) are released by id: the lower goes.
/// - It has priority over a vehicle that gives way to it, but stops for one that has entered
///   the crossing anyway, or that can no longer stop short of it (braking at `max_brake`) and
///   gets there first (right of way is given, not taken).
/// - Pairs without a rule (lights, all-way stops) use the order of arrival: the one that
///   reaches the crossing later gives way.
/// - On merging routes the rules decide who enters the shared lane first; once one has
///   entered, the other follows it as a leader.
fn rules_stop(
    world: &World,
    me: usize,
    ix: &Intersection,
    route: &Route,
    s: f64,
    p: &IdmParams,
) -> Option<f64> {
    let vs = world.vehicles();
    let ego = &vs[me];
    let v = ego.speed();
    let half = 0.5 * ego.dims.length;
    if v <= WAITING && released(world, ix) == Some(me) {
        return None;
    }
    let mut stop: Option<f64> = None;
    for Crossing {
        other: o,
        route: rb,
        s: sb,
        v: vb,
        zone: z,
    } in crossings(world, me, ix, route)
    {
        let other_half = 0.5 * o.dims.length;
        let merge = merge_zone(ix, route, rb).is_some();
        // Past the crossing (on a merge: in the shared lane, where following takes over).
        let cleared = |st: f64, entry: f64, exit: f64, h: f64| {
            if merge {
                st >= entry + h
            } else {
                st > exit + h
            }
        };
        if cleared(sb, z.b.0, z.b.1, other_half) || cleared(s, z.a.0, z.a.1, half) {
            continue;
        }
        let entry = z.a.0 - half - STOP_MARGIN;
        // Entered: its centre is where the two centre lines run within the conflict
        // distance (a body there blocks the other route).
        let i_entered = s >= z.a.0;
        let it_entered = sb >= z.b.0;
        let must_yield = match ix.gives_way(route, rb) {
            Some(true) => {
                if i_entered {
                    false
                } else if it_entered {
                    true
                } else {
                    let to_clear = if merge { z.a.0 + half } else { z.a.1 + half };
                    let t_clear = travel_time(to_clear - s, v, p.max_accel, ego.desired_speed);
                    let t_arrive = (z.b.0 - other_half - sb).max(0.0) / vb.max(0.1);
                    let both_waiting = v < 0.5 && vb < 0.5;
                    if both_waiting {
                        ego.id > o.id
                    } else {
                        t_arrive < t_clear + CRITICAL_GAP
                    }
                }
            }
            // Priority is given, not taken: it stops for a vehicle that has entered, or that
            // can no longer stop short of the crossing and gets there first.
            Some(false) => {
                let committed =
                    vb > WAITING && sb + vb * vb / (2.0 * p.max_brake) > z.b.0 - other_half;
                let t_me = (z.a.0 - s).max(0.0) / v.max(0.1);
                let t_it = (z.b.0 - sb).max(0.0) / vb.max(0.1);
                !i_entered && (it_entered || (committed && t_it <= t_me))
            }
            None => {
                if i_entered != it_entered {
                    it_entered
                } else {
                    let t_me = (z.a.0 - s).max(0.0) / v.max(0.1);
                    let t_it = (z.b.0 - sb).max(0.0) / vb.max(0.1);
                    t_me > t_it || (t_me == t_it && ego.id > o.id)
                }
            }
        };
        // Past its stop line it can no longer wait short of the crossing: it goes on.
        if must_yield && !i_entered && s <= entry {
            stop = Some(stop.map_or(entry, |x: f64| x.min(entry)));
        }
    }
    stop
}
