//! Tracks and beliefs around one deciding vehicle's decisions: the stage between what it
//! observes and the game it plays (docs/architecture.md, "Data flow": observed states ─►
//! tracks per id ─► beliefs ─► game with non-players as predictions).
//!
//! The caller (the simulator's `ne` behaviour, or the ROS planner node) calls
//! - [`Intentions::observe`] for every state it receives (any rate);
//! - at each decision, [`Intentions::prepare`]: weighs the last decision's predictions with
//!   what each vehicle did since, and returns the scene as the game should see it (each
//!   vehicle's estimated desired speed) and the predictions for vehicles not believed to
//!   play (held as single-strategy agents, see [`super::PlannerConfig::predicted`]);
//! - after solving, [`Intentions::record`]: stores what every hypothesis predicts for the
//!   coming period, from the equilibrium profile, the follower model and the vehicle's
//!   predicted path;
//! - whenever a perception stack predicts a vehicle's path, [`Intentions::expect`]: the
//!   most confident path of its latest state (or none), read at the next decision as the
//!   *predicted path* hypothesis ([`super::predicted_path`]).

use super::beliefs::{Belief, BeliefParams, Beliefs, DriverKind, Predictions};
use super::predicted_path::PredictedPath;
use super::scene::Observed;
use super::tracks::{Sample, TrackError, TrackParams, Tracks};
use crate::game::{Action, ActionSpace, AgentId, Environment, Game, Kinematics, TrajPoint};
use std::collections::HashMap;

/// A vehicle ahead closer than this (bumper gap, m) means the vehicle is not driving freely,
/// so its speed says nothing about its desired speed.
const FREE_GAP: f64 = 60.0;

/// \[s\] A predicted path older than this at a decision is not read (its vehicle's newer
/// states came without one, or stopped coming).
pub const MAX_PATH_AGE: f64 = 1.0;

/// Tracks and beliefs of one deciding vehicle.
#[derive(Debug, Clone, Default)]
pub struct Intentions {
    tracks: Tracks,
    beliefs: Beliefs,
    /// Per vehicle, the latest predicted path a perception stack gave and when.
    paths: HashMap<AgentId, (f64, PredictedPath)>,
    /// The action each vehicle's path stood for at the last [`Intentions::prepare`], for
    /// [`Intentions::record`].
    path_actions: HashMap<AgentId, Action>,
}

/// One vehicle's belief as reported on the status topic and in logs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeliefReport {
    pub id: AgentId,
    pub belief: Belief,
    pub most_likely: DriverKind,
    /// Trusted to play ([`Belief::trusted`]): the envelope's crossing rule gave it the
    /// players' shorter acceleration time.
    pub trusted: bool,
}

/// The scene prepared for one decision.
#[derive(Debug, Clone, PartialEq)]
pub struct Prepared {
    /// The vehicles with their estimated desired speeds.
    pub vehicles: Vec<Observed>,
    /// Vehicles believed not to play, with the action their most likely model predicts.
    pub predicted: Vec<(AgentId, Action)>,
}

/// Station (m) and speed (m/s) of a vehicle along its road or route.
fn longitudinal(env: &Environment, k: &Kinematics) -> (f64, f64) {
    match (env, k) {
        (Environment::Highway(road), Kinematics::Highway(s)) => (road.to_frenet(s.x, s.y).s, s.v),
        (_, Kinematics::Route { s, v, .. }) => (*s, *v),
        (_, Kinematics::Highway(s)) => (s.x, s.v),
    }
}

/// The nearest vehicle ahead of `me` in its lane (highway) or on its route / approach lane
/// before the box (intersection): bumper gap (m) and its speed (m/s).
pub fn leader_of(env: &Environment, me: &Observed, others: &[Observed]) -> Option<(f64, f64)> {
    let mut best: Option<(f64, f64)> = None;
    for o in others.iter().filter(|o| o.id != me.id) {
        let ahead = match (env, &me.kinematics, &o.kinematics) {
            (Environment::Highway(road), Kinematics::Highway(a), Kinematics::Highway(b)) => {
                let (fa, fb) = (road.to_frenet(a.x, a.y), road.to_frenet(b.x, b.y));
                ((fa.d - fb.d).abs() < 0.5 * road.lane_width() && fb.s > fa.s)
                    .then_some((fb.s - fa.s, b.v))
            }
            (
                _,
                Kinematics::Route {
                    route: ra, s: sa, ..
                },
                Kinematics::Route {
                    route: rb,
                    s: sb,
                    v: vb,
                },
            ) => {
                let same =
                    ra.index() == rb.index() || (ra.approach == rb.approach && *sb <= rb.box_entry);
                (same && sb > sa).then_some((sb - sa, *vb))
            }
            _ => None,
        };
        if let Some((dist, v)) = ahead {
            let gap = dist - 0.5 * (me.dims.length + o.dims.length);
            if best.is_none_or(|(g, _)| gap < g) {
                best = Some((gap, v));
            }
        }
    }
    best
}

impl Intentions {
    pub fn new(tracks: TrackParams, beliefs: BeliefParams) -> Self {
        Self {
            tracks: Tracks::new(tracks),
            beliefs: Beliefs::new(beliefs),
            paths: HashMap::new(),
            path_actions: HashMap::new(),
        }
    }

    /// The predicted path a perception stack gave with the state of `id` observed at `t`
    /// (s), or `None` when that state came without one (an earlier path is then forgotten).
    pub fn expect(&mut self, id: AgentId, t: f64, path: Option<PredictedPath>) {
        match path {
            Some(p) if t.is_finite() => {
                self.paths.insert(id, (t, p));
            }
            _ => {
                self.paths.remove(&id);
            }
        }
    }

    /// Records an observed state of a vehicle at time `t` (s).
    pub fn observe(&mut self, t: f64, env: &Environment, v: &Observed) -> Result<(), TrackError> {
        let (s, speed) = longitudinal(env, &v.kinematics);
        self.tracks.observe(v.id, Sample { t, s, v: speed })
    }

    /// Forgets every track and belief (a new episode: time went backwards).
    pub fn clear(&mut self) {
        self.tracks.clear();
        self.beliefs.clear();
        self.paths.clear();
        self.path_actions.clear();
    }

    /// The belief about `id`, if it is tracked.
    pub fn belief(&self, id: AgentId) -> Option<&Belief> {
        self.beliefs.get(id)
    }

    /// Every belief except `me`'s, by id.
    pub fn reports(&self, me: AgentId) -> Vec<BeliefReport> {
        let params = *self.beliefs.params();
        let mut out: Vec<BeliefReport> = self
            .beliefs
            .iter()
            .filter(|(id, _)| *id != me)
            .map(|(id, b)| BeliefReport {
                id,
                belief: *b,
                most_likely: b.most_likely(),
                trusted: b.trusted(&params),
            })
            .collect();
        out.sort_by_key(|r| r.id);
        out
    }

    /// Updates the beliefs from what every vehicle did since the last decision and returns
    /// the scene for this decision at time `now` (see the module documentation). `me` is the
    /// deciding vehicle (never predicted, its desired speed kept); the desired speeds of the
    /// vehicles in `given` came with their states and are kept too (in the simulator every
    /// desired speed is common knowledge, as in the paper), the others' are the estimates.
    /// A vehicle's predicted path (fresh: [`MAX_PATH_AGE`]) is read as the action that
    /// reproduces it over `horizon` seconds.
    pub fn prepare(
        &mut self,
        now: f64,
        env: &Environment,
        me: AgentId,
        vehicles: &[Observed],
        given: &dyn Fn(AgentId) -> bool,
        horizon: f64,
    ) -> Prepared {
        let dropped = self.tracks.prune(now);
        self.beliefs.forget(&dropped);
        for id in &dropped {
            self.paths.remove(id);
        }
        self.paths.retain(|_, (t, _)| now - *t <= MAX_PATH_AGE);
        self.path_actions.clear();
        let mut out = Vec::with_capacity(vehicles.len());
        let mut predicted = Vec::new();
        for v in vehicles {
            if v.id == me {
                out.push(v.clone());
                continue;
            }
            let (_, speed) = longitudinal(env, &v.kinematics);
            let free = leader_of(env, v, vehicles).is_none_or(|(gap, _)| gap > FREE_GAP);
            self.beliefs.entry(v.id, v.desired_speed);
            let mut observed_accel = None;
            if let Some(since) = self.beliefs.pending_since(v.id) {
                let observed = self
                    .tracks
                    .get(v.id)
                    .and_then(|tr| tr.mean_accel_since(since - 1e-9));
                observed_accel = observed;
                if let Some(a) = observed {
                    self.beliefs.update(v.id, a, speed, free);
                }
            }
            let path_action = self
                .paths
                .get(&v.id)
                .map(|(_, p)| p.as_action(env, &v.kinematics, horizon));
            let params = *self.beliefs.params();
            let b = self.beliefs.entry(v.id, v.desired_speed);
            match path_action {
                Some(a) => {
                    b.admit_predicted_path(&params);
                    self.path_actions.insert(v.id, a);
                }
                None => b.withdraw_predicted_path(),
            }
            let belief = self.beliefs.get(v.id).copied();
            let mut seen = v.clone();
            seen.accel = seen.accel.or(observed_accel);
            if let Some(b) = belief {
                if b.updates > 0 && !given(v.id) {
                    seen.desired_speed = b.desired_speed.max(0.1);
                }
                seen.believed_player = b.trusted(self.beliefs.params());
                match b.most_likely() {
                    DriverKind::Player => {}
                    DriverKind::ConstantSpeed => predicted.push((v.id, Action::keep(0.0))),
                    DriverKind::Follower => {
                        let a = self.follower_accel(env, &seen, vehicles);
                        predicted.push((v.id, Action::keep(a)));
                    }
                    DriverKind::PredictedPath => {
                        // In play only with a path (withdrawn above otherwise).
                        if let Some(a) = path_action {
                            predicted.push((v.id, a));
                        }
                    }
                }
            }
            out.push(seen);
        }
        Prepared {
            vehicles: out,
            predicted,
        }
    }

    fn follower_accel(&self, env: &Environment, v: &Observed, vehicles: &[Observed]) -> f64 {
        let (_, speed) = longitudinal(env, &v.kinematics);
        let idm = self.beliefs.params().idm;
        let leader =
            leader_of(env, v, vehicles).map(|(gap, speed)| crate::drivers::Leader { gap, speed });
        idm.accel(speed, v.desired_speed, leader).clamp(-3.0, 3.0)
    }

    /// Stores, for every other vehicle, what each hypothesis predicts over the coming period:
    /// as a player, its acceleration in `profile` (the equilibrium of `game`), or, for a
    /// vehicle the game held to a prediction, its best response to that equilibrium over
    /// `full_space` (so a vehicle wrongly believed not to play can be recognised again); the
    /// follower model's acceleration; and 0.
    #[allow(clippy::too_many_arguments)]
    pub fn record(
        &mut self,
        now: f64,
        env: &Environment,
        me: AgentId,
        vehicles: &[Observed],
        game: &Game,
        profile: &[Action],
        predicted: &[(AgentId, Action)],
        full_space: &ActionSpace,
    ) {
        // The equilibrium's trajectories, rolled out once for every best response below.
        let rolled: Vec<Vec<TrajPoint>> = if predicted.is_empty() {
            Vec::new()
        } else {
            profile
                .iter()
                .enumerate()
                .map(|(j, a)| game.rollout(j, a))
                .collect()
        };
        for v in vehicles.iter().filter(|v| v.id != me) {
            let player = game.index_of(v.id).and_then(|i| {
                if predicted.iter().any(|(id, _)| *id == v.id) {
                    best_response(game, i, full_space, &rolled)
                } else {
                    profile.get(i).map(|a| a.accel)
                }
            });
            let follower = self.follower_accel(env, v, vehicles);
            self.beliefs.predict(
                v.id,
                now,
                Predictions {
                    player,
                    follower,
                    constant: 0.0,
                    predicted_path: self.path_actions.get(&v.id).map(|a| a.accel),
                },
            );
        }
    }
}

/// Agent `i`'s best response (its acceleration) to the equilibrium whose trajectories are
/// `rolled` (one per player) if its strategy set were `full` instead of the single prediction
/// the game held it to. Its cost depends only on its own strategy and the others' fixed
/// trajectories, so those are rolled out once (by the caller) and only its own candidates
/// here; the strategy set is not part of the cost, so no new game is built.
fn best_response(
    game: &Game,
    i: usize,
    full: &ActionSpace,
    rolled: &[Vec<TrajPoint>],
) -> Option<f64> {
    let candidates: Vec<Action> = match full {
        ActionSpace::Finite(list) => list.clone(),
        ActionSpace::Interval { lo, hi } => (0..25)
            .map(|k| Action::keep(lo + (hi - lo) * k as f64 / 24.0))
            .collect(),
    };
    let mut best: Option<(f64, f64)> = None;
    for a in candidates {
        let ti = game.rollout(i, &a);
        let mut c = game.self_cost(i, &ti, &a);
        for (j, tj) in rolled.iter().enumerate() {
            if game.interacts(i, j) {
                c += game.pair_cost(i, j, &ti, tj);
            }
        }
        if best.is_none_or(|(bc, _)| c < bc) {
            best = Some((c, a.accel));
        }
    }
    best.map(|(_, a)| a)
}
