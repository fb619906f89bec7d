//! Beliefs about the other vehicles: which kind of driver each one is, and its desired speed.
//!
//! The paper assumes every vehicle plays the game; its own future work names "prediction
//! and learning modules to account for uncertain intentions". This is that module, in the
//! shape of LUCIDGames (Le Cleac'h, Schwager, Manchester 2021): beliefs are state kept per
//! track id between decisions, updated each decision by how well each hypothesis explained
//! what the vehicle did since the last one, separate from the solver.
//!
//! Hypotheses ([`DriverKind`]):
//! - *player*: follows the equilibrium the planner computed (its acceleration in the last
//!   equilibrium profile);
//! - *follower*: an IDM driver (Treiber, Hennecke, Helbing 2000) reacting to its leader and
//!   not yielding to anyone else;
//! - *constant speed*: ignores everybody;
//! - *predicted path*: does what a perception stack predicted for it (Autoware's most
//!   confident `PredictedPath`, [`super::predicted_path`]), expressed as the action whose
//!   rollout best reproduces that path over the horizon. It is in play only for a vehicle
//!   that comes with a path: it then takes [`BeliefParams::predicted_path_share`] of the
//!   probability from the others, and gives it back when the paths stop coming. A vehicle
//!   that never has one is believed exactly as if the hypothesis did not exist.
//!
//! Each decision records what every hypothesis predicts for the coming period
//! ([`Predictions`]); at the next decision the observed mean acceleration (from the track)
//! weighs them with a Gaussian likelihood, and the posterior is mixed with the prior by a
//! small forgetting factor so a driver that changes its mind is followed, and no hypothesis
//! is ever ruled out for good. Where the hypotheses predict the same thing (a cruising car:
//! the equilibrium keeps its speed, IDM on a free road too) the belief does not move, which
//! is right: nothing was learnt.
//!
//! In the game, a vehicle whose most likely kind is not *player* is non-strategic: predicted
//! by that model (a single-strategy agent), not optimised. The game stays an exact potential
//! game over the remaining players: with the prediction's strategy fixed, a player's pair
//! term with it depends on the player's own strategy only, i.e. it is one more self term,
//! and Theorem 3's potential over the players is unchanged in form (the single-strategy
//! agent has no deviation to check). An external predicted path changes nothing in this
//! argument: it never enters a cost term; it only weighs what another vehicle is predicted
//! to do, and when it is the most likely kind it is one more single action the vehicle is
//! held to, like the follower's or the constant speed's.

pub use crate::drivers::IdmModel;
use crate::game::AgentId;
use serde::Serialize;
use std::collections::HashMap;

/// The driver hypotheses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DriverKind {
    Player,
    Follower,
    ConstantSpeed,
    /// Follows the predicted path a perception stack gave for it.
    PredictedPath,
}

impl DriverKind {
    pub const ALL: [DriverKind; 4] = [
        DriverKind::Player,
        DriverKind::Follower,
        DriverKind::ConstantSpeed,
        DriverKind::PredictedPath,
    ];
    pub fn name(self) -> &'static str {
        match self {
            DriverKind::Player => "player",
            DriverKind::Follower => "follower",
            DriverKind::ConstantSpeed => "constant_speed",
            DriverKind::PredictedPath => "predicted_path",
        }
    }
}

/// The free-road part of the IDM inverted: the desired speed that explains a free-road
/// acceleration `a` at speed `v`; `None` when `a` carries no information about it (not
/// below `max_accel`, or not positive).
pub fn desired_speed_from_free_accel(idm: &IdmModel, v: f64, a: f64) -> Option<f64> {
    if !(a > 0.05 && a < idm.max_accel && v > 0.5) {
        return None;
    }
    Some(v / (1.0 - a / idm.max_accel).powf(1.0 / idm.exponent))
}

/// Settings of the belief update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeliefParams {
    /// Prior probabilities of player, follower, constant speed (sum 1). The paper's setting
    /// is "everyone plays"; the prior leans that way but not so far that two decisions of
    /// contrary evidence cannot overturn it.
    pub prior: [f64; 3],
    /// Standard deviation of the observed mean acceleration around a hypothesis'
    /// prediction, m/s^2 (sensor noise, and the slack of a held action).
    pub accel_sigma: f64,
    /// Weight of the prior mixed into the posterior after every update (0..1).
    pub forgetting: f64,
    /// The follower hypothesis' model (the simulator's IDM, Treiber et al. 2000's car).
    pub idm: IdmModel,
    /// Smoothing of the desired-speed estimate (weight of a new estimate, 0..1).
    pub desired_speed_gain: f64,
    /// A vehicle is *trusted* to play ([`Belief::trusted`]) once *player* is its most likely
    /// kind with at least this probability...
    pub trust_probability: f64,
    /// ...and the equilibrium has predicted its acceleration within `trust_fit` standard
    /// deviations (`accel_sigma`) at each of its last `trust_updates` updates. The posterior
    /// only says which hypothesis explains the vehicle *best*; this says the best one
    /// explains it *well*. A driver none of the hypotheses describes (one that draws its
    /// accelerations at random) otherwise earns trust whenever its draw happens to land
    /// nearer the equilibrium than the other hypotheses, however far from all of them.
    pub trust_fit: f64,
    /// Consecutive fitting updates trust needs from a vehicle the equilibrium has never
    /// mispredicted (the prior alone earns no trust; one miss withdraws it at once).
    pub trust_updates: u32,
    /// ...and from one it has mispredicted before (`None`: it is never trusted again). A
    /// driver that draws its accelerations at random lands within `trust_fit` of the
    /// equilibrium now and then (about one draw in six or seven of the intersection's
    /// action sets), so a short run of fits among misses is chance, not play; each fit
    /// asked for divides the rate at which chance earns trust by six or seven. A player is
    /// mispredicted rarely and early (before the tracks have settled), so it earns trust on
    /// the short count. Trust lets the envelope assume that a crosser stops gaining speed
    /// after `players_accel_time`; withdrawn, the crosser's reach grows again at once,
    /// which is the one way the envelope's invariance can be lost (docs/safety-envelope.md).
    pub trust_updates_after_miss: Option<u32>,
    /// The probability the *predicted path* hypothesis starts with when a vehicle's first
    /// path comes, taken from the others in proportion (0..1); also its share of the prior
    /// the posterior is mixed with while paths come. As much as follower or constant speed
    /// start with: a perception stack's prediction is one more opinion, not the truth.
    pub predicted_path_share: f64,
}

impl Default for BeliefParams {
    fn default() -> Self {
        Self {
            prior: [0.5, 0.25, 0.25],
            accel_sigma: 0.5,
            forgetting: 0.05,
            idm: IdmModel::default(),
            desired_speed_gain: 0.3,
            trust_probability: 0.8,
            trust_fit: 1.0,
            trust_updates: 3,
            trust_updates_after_miss: Some(6),
            predicted_path_share: 0.25,
        }
    }
}

/// What each hypothesis predicts a vehicle does over the coming decision period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Predictions {
    /// Its acceleration in the equilibrium just computed (`None`: it was not a player of
    /// that game, so the hypothesis cannot be weighed this time).
    pub player: Option<f64>,
    /// The IDM acceleration.
    pub follower: f64,
    /// Always 0.
    pub constant: f64,
    /// The acceleration of the predicted path the vehicle came with (`None`: it came with
    /// none, and the hypothesis is not weighed).
    pub predicted_path: Option<f64>,
}

/// The belief about one vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Belief {
    /// Probabilities of player, follower, constant speed; with `p_predicted_path` they sum
    /// to 1.
    pub probabilities: [f64; 3],
    /// Probability of the predicted path (0 while the vehicle comes without one).
    pub p_predicted_path: f64,
    /// Estimated desired speed, m/s.
    pub desired_speed: f64,
    /// Updates so far.
    pub updates: u32,
    /// Consecutive updates at which the equilibrium predicted the vehicle's acceleration
    /// within `trust_fit` standard deviations (see [`BeliefParams::trust_fit`]).
    pub player_fits: u32,
    /// Updates at which it did not (at any time since the track began).
    pub player_misses: u32,
}

impl Belief {
    pub fn new(params: &BeliefParams, desired_speed: f64) -> Self {
        Self {
            probabilities: params.prior,
            p_predicted_path: 0.0,
            desired_speed,
            updates: 0,
            player_fits: 0,
            player_misses: 0,
        }
    }
    pub fn probability(&self, kind: DriverKind) -> f64 {
        match kind {
            DriverKind::Player => self.probabilities[0],
            DriverKind::Follower => self.probabilities[1],
            DriverKind::ConstantSpeed => self.probabilities[2],
            DriverKind::PredictedPath => self.p_predicted_path,
        }
    }

    /// A path came for the vehicle: the *predicted path* hypothesis comes into play with
    /// `predicted_path_share`, taken from the others in proportion (no-op when in play).
    pub fn admit_predicted_path(&mut self, params: &BeliefParams) {
        if self.p_predicted_path > 0.0 {
            return;
        }
        let share = params.predicted_path_share.clamp(0.0, 1.0);
        for p in &mut self.probabilities {
            *p *= 1.0 - share;
        }
        self.p_predicted_path = share;
    }

    /// The paths stopped coming: the hypothesis leaves play, its probability given back to
    /// the others in proportion (no-op when not in play).
    pub fn withdraw_predicted_path(&mut self) {
        if self.p_predicted_path <= 0.0 {
            return;
        }
        let rest: f64 = self.probabilities.iter().sum();
        if rest > 1e-300 {
            for p in &mut self.probabilities {
                *p /= rest;
            }
        } else {
            self.probabilities = [1.0, 0.0, 0.0];
        }
        self.p_predicted_path = 0.0;
    }

    /// The prior the posterior is mixed with: the configured one, with the predicted path's
    /// share carved out of it while that hypothesis is in play.
    fn prior(&self, params: &BeliefParams) -> ([f64; 3], f64) {
        if self.p_predicted_path > 0.0 {
            let share = params.predicted_path_share.clamp(0.0, 1.0);
            (params.prior.map(|p| p * (1.0 - share)), share)
        } else {
            (params.prior, 0.0)
        }
    }
    /// The most likely kind (ties go to *player*, the paper's assumption).
    pub fn most_likely(&self) -> DriverKind {
        let mut best = DriverKind::Player;
        for k in DriverKind::ALL {
            if self.probability(k) > self.probability(best) + 1e-12 {
                best = k;
            }
        }
        best
    }

    /// Has the vehicle shown, by what it did, that it plays the game: *player* is its most
    /// likely kind with probability at least `trust_probability`, and the equilibrium
    /// predicted it well at each of its last `trust_updates` updates (`trust_updates_after_miss`
    /// once it has been mispredicted)? The prior (0.5) earns no trust, and a vehicle whose
    /// accelerations the equilibrium does not explain (one that ignores the others, or
    /// drives erratically) loses it at the first miss.
    pub fn trusted(&self, params: &BeliefParams) -> bool {
        let needed = if self.player_misses == 0 {
            Some(params.trust_updates)
        } else {
            params.trust_updates_after_miss
        };
        needed.is_some_and(|n| self.player_fits >= n.max(1))
            && self.most_likely() == DriverKind::Player
            && self.probability(DriverKind::Player) >= params.trust_probability
    }

    /// Bayes' rule with the observed mean acceleration `observed` (m/s^2) against what each
    /// hypothesis predicted, then forgetting towards the prior.
    pub fn update(&mut self, observed: f64, predicted: &Predictions, params: &BeliefParams) {
        if !observed.is_finite() {
            return;
        }
        if let Some(p) = predicted.player {
            if (observed - p).abs() <= params.trust_fit * params.accel_sigma {
                self.player_fits = self.player_fits.saturating_add(1);
            } else {
                self.player_fits = 0;
                self.player_misses = self.player_misses.saturating_add(1);
            }
        }
        let like = |p: f64| {
            let z = (observed - p) / params.accel_sigma;
            (-0.5 * z * z).exp()
        };
        let l = [
            predicted.player.map(like),
            Some(like(predicted.follower)),
            Some(like(predicted.constant)),
            // Weighed only while in play (a path came with the vehicle).
            predicted
                .predicted_path
                .filter(|_| self.p_predicted_path > 0.0)
                .map(like),
        ];
        // A hypothesis that could not be weighed keeps the mean likelihood of the others,
        // so its probability is not moved by its absence.
        let known: Vec<f64> = l.iter().flatten().copied().collect();
        let mean = known.iter().sum::<f64>() / known.len() as f64;
        let p = [
            self.probabilities[0],
            self.probabilities[1],
            self.probabilities[2],
            self.p_predicted_path,
        ];
        let post: [f64; 4] = std::array::from_fn(|k| p[k] * l[k].unwrap_or(mean));
        let total: f64 = post.iter().sum();
        if !(total.is_finite() && total > 1e-300) {
            // Nothing explains it at all: learn nothing rather than divide by zero.
            return;
        }
        let f = params.forgetting.clamp(0.0, 1.0);
        let (prior, prior_path) = self.prior(params);
        self.probabilities = std::array::from_fn(|k| (1.0 - f) * post[k] / total + f * prior[k]);
        self.p_predicted_path = (1.0 - f) * post[3] / total + f * prior_path;
        self.updates = self.updates.saturating_add(1);
    }

    /// Refines the desired-speed estimate from the speed `v` and mean acceleration `a` just
    /// observed, when the vehicle drove freely (`free`: nobody close ahead). Cruising says
    /// the desired speed is about the current one; accelerating freely says, if the vehicle
    /// is believed to be an IDM follower, what the IDM's free term inverts to; anything else
    /// (braking, being held up, a player accelerating to clear a conflict) says nothing.
    pub fn observe_speed(&mut self, v: f64, a: f64, free: bool, params: &BeliefParams) {
        if !(free && v.is_finite() && a.is_finite()) {
            return;
        }
        let estimate = if a.abs() <= 0.05 {
            Some(v)
        } else if self.most_likely() == DriverKind::Follower {
            desired_speed_from_free_accel(&params.idm, v, a)
        } else {
            None
        };
        if let Some(e) = estimate {
            let g = params.desired_speed_gain.clamp(0.0, 1.0);
            self.desired_speed += g * (e - self.desired_speed);
        }
    }
}

/// Beliefs about every tracked vehicle, with the predictions of the last decision.
#[derive(Debug, Clone, Default)]
pub struct Beliefs {
    params: BeliefParams,
    entries: HashMap<AgentId, Entry>,
}

#[derive(Debug, Clone)]
struct Entry {
    belief: Belief,
    /// Time and predictions of the last decision, to be weighed at the next one.
    pending: Option<(f64, Predictions)>,
}

impl Beliefs {
    pub fn new(params: BeliefParams) -> Self {
        Self {
            params,
            entries: HashMap::new(),
        }
    }
    pub fn params(&self) -> &BeliefParams {
        &self.params
    }
    pub fn get(&self, id: AgentId) -> Option<&Belief> {
        self.entries.get(&id).map(|e| &e.belief)
    }
    /// The belief about `id`, created from the prior with `desired_speed` if new.
    pub fn entry(&mut self, id: AgentId, desired_speed: f64) -> &mut Belief {
        let p = self.params;
        &mut self
            .entries
            .entry(id)
            .or_insert_with(|| Entry {
                belief: Belief::new(&p, desired_speed),
                pending: None,
            })
            .belief
    }

    /// Weighs the predictions made for `id` at the last decision with the mean acceleration
    /// `observed` since then, and refines its desired speed. Returns whether an update
    /// happened (there were predictions to weigh).
    pub fn update(&mut self, id: AgentId, observed: f64, v: f64, free: bool) -> bool {
        let p = self.params;
        let Some(e) = self.entries.get_mut(&id) else {
            return false;
        };
        e.belief.observe_speed(v, observed, free, &p);
        match e.pending.take() {
            Some((_, pred)) => {
                e.belief.update(observed, &pred, &p);
                true
            }
            None => false,
        }
    }

    /// Records what each hypothesis predicts for `id` at a decision at time `t`.
    pub fn predict(&mut self, id: AgentId, t: f64, predictions: Predictions) {
        if let Some(e) = self.entries.get_mut(&id) {
            e.pending = Some((t, predictions));
        }
    }

    /// Time of the pending predictions of `id`, if any.
    pub fn pending_since(&self, id: AgentId) -> Option<f64> {
        self.entries.get(&id)?.pending.map(|(t, _)| t)
    }

    /// Forgets the vehicles in `ids` (their tracks were dropped).
    pub fn forget(&mut self, ids: &[AgentId]) {
        for id in ids {
            self.entries.remove(id);
        }
    }
    /// Forgets everything (a new episode).
    pub fn clear(&mut self) {
        self.entries.clear();
    }
    pub fn iter(&self) -> impl Iterator<Item = (AgentId, &Belief)> {
        self.entries.iter().map(|(id, e)| (*id, &e.belief))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn noisy(rng: &mut ChaCha8Rng, a: f64) -> f64 {
        a + rng.gen_range(-0.3..0.3)
    }

    #[test]
    fn a_vehicle_that_ignores_the_equilibrium_is_believed_constant_speed() {
        let p = BeliefParams::default();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let mut b = Belief::new(&p, 10.0);
        for k in 0..8 {
            // The equilibrium asks it to yield (brake); it keeps its speed.
            let pred = Predictions {
                player: Some(-2.0 - 0.1 * k as f64),
                follower: 0.6,
                constant: 0.0,
                predicted_path: None,
            };
            b.update(noisy(&mut rng, 0.0), &pred, &p);
        }
        assert_eq!(b.most_likely(), DriverKind::ConstantSpeed, "{b:?}");
        assert!(b.probability(DriverKind::ConstantSpeed) > 0.8, "{b:?}");
    }

    #[test]
    fn a_vehicle_that_follows_the_equilibrium_is_believed_a_player() {
        let p = BeliefParams::default();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut b = Belief::new(&p, 10.0);
        // Start from a belief that had drifted away from "player".
        b.probabilities = [0.2, 0.4, 0.4];
        for k in 0..8 {
            let eq = if k % 2 == 0 { -2.0 } else { 1.5 };
            let pred = Predictions {
                player: Some(eq),
                follower: 0.2,
                constant: 0.0,
                predicted_path: None,
            };
            b.update(noisy(&mut rng, eq), &pred, &p);
        }
        assert_eq!(b.most_likely(), DriverKind::Player, "{b:?}");
        assert!(b.probability(DriverKind::Player) > 0.8, "{b:?}");
    }

    #[test]
    fn trust_is_earned_by_play_and_lost_by_ignoring_the_equilibrium() {
        let p = BeliefParams::default();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut b = Belief::new(&p, 5.0);
        assert!(!b.trusted(&p), "the prior earns no trust");
        let pred = |eq: f64| Predictions {
            player: Some(eq),
            follower: 0.3,
            constant: 0.0,
            predicted_path: None,
        };
        let mut trusted_after = None;
        for k in 0..6 {
            let eq = if k % 2 == 0 { -2.0 } else { 1.5 };
            b.update(noisy(&mut rng, eq), &pred(eq), &p);
            if b.trusted(&p) && trusted_after.is_none() {
                trusted_after = Some(b.updates);
            }
        }
        let n = trusted_after.expect("trusted after following the equilibrium");
        assert!(n >= p.trust_updates, "{n}");
        // It stops yielding when the equilibrium asks it to: trust goes within two decisions.
        for k in 0..2 {
            b.update(noisy(&mut rng, 0.0), &pred(-2.5), &p);
            if k == 1 {
                assert!(!b.trusted(&p), "{b:?}");
            }
        }
        // Random accelerations (an erratic driver) do not earn it back: after a miss that
        // takes six draws in a row within 0.5 m/s^2 of the equilibrium (about 1 in 47 000).
        let mut trusted = 0;
        for _ in 0..400 {
            let eq = rng.gen_range(-1.0..1.0);
            b.update(rng.gen_range(-3.0..3.0), &pred(eq), &p);
            trusted += usize::from(b.trusted(&p));
        }
        assert_eq!(trusted, 0, "trusted at {trusted} of 400 decisions: {b:?}");
        // A player mispredicted once earns it again, on the longer count.
        let after = p
            .trust_updates_after_miss
            .expect("trust can be earned again");
        for k in 1..=after {
            b.update(noisy(&mut rng, 1.0), &pred(1.0), &p);
            assert_eq!(b.trusted(&p), k >= after, "after {k} fits: {b:?}");
        }
    }

    /// The rate at which chance earns trust: a driver that draws each acceleration from the
    /// finite set of the intersection (7 values, one of them the equilibrium's) against one
    /// that plays, over many tracks of an episode's length. The short count alone (trust
    /// after `trust_updates` fits in a row, whatever came before) would trust a drawing
    /// driver at some decision of about one track in twenty (24 decisions, 12 s: 5.4 %).
    #[test]
    fn a_driver_drawing_its_accelerations_is_seldom_trusted() {
        let p = BeliefParams::default();
        let set = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0];
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let (tracks, decisions) = (20_000, 24);
        let mut trusted_tracks = 0;
        let mut short_count_tracks = 0;
        for _ in 0..tracks {
            let mut b = Belief::new(&p, 5.0);
            let (mut ever, mut short_ever, mut run) = (false, false, 0);
            for _ in 0..decisions {
                let eq = set[rng.gen_range(0..set.len())];
                let drawn = set[rng.gen_range(0..set.len())];
                b.update(
                    drawn,
                    &Predictions {
                        player: Some(eq),
                        follower: 0.3,
                        constant: 0.0,
                        predicted_path: None,
                    },
                    &p,
                );
                ever |= b.trusted(&p);
                run = if drawn == eq { run + 1 } else { 0 };
                short_ever |= run >= p.trust_updates as usize;
            }
            trusted_tracks += usize::from(ever);
            short_count_tracks += usize::from(short_ever);
        }
        // Trust from a clean start of 3 fits: (1/7)^3 = 1 in 343; after a miss, 6 in a row.
        let rate = trusted_tracks as f64 / tracks as f64;
        assert!(
            rate < 0.005,
            "{trusted_tracks} of {tracks} drawing drivers trusted"
        );
        assert!(
            short_count_tracks as f64 / tracks as f64 > 0.04,
            "{short_count_tracks} of {tracks} with a short run"
        );
        // A player is trusted after the short count.
        let mut b = Belief::new(&p, 5.0);
        for k in 1..=p.trust_updates {
            b.update(
                1.0,
                &Predictions {
                    player: Some(1.0),
                    follower: 0.3,
                    constant: 0.0,
                    predicted_path: None,
                },
                &p,
            );
            assert_eq!(b.trusted(&p), k == p.trust_updates, "{b:?}");
        }
    }

    /// A driver none of the hypotheses describes: its accelerations land nearer the
    /// equilibrium's prediction than the others', but far from all of them. The posterior
    /// then makes it a player, since the equilibrium explains it *best*; trust needs the
    /// equilibrium to explain it *well*, and is withheld.
    #[test]
    fn the_best_of_bad_explanations_earns_no_trust() {
        let p = BeliefParams::default();
        let mut b = Belief::new(&p, 5.0);
        let pred = Predictions {
            player: Some(1.0),
            follower: 0.3,
            constant: 0.0,
            predicted_path: None,
        };
        for _ in 0..6 {
            b.update(2.5, &pred, &p);
        }
        assert_eq!(b.most_likely(), DriverKind::Player, "{b:?}");
        assert!(
            b.probability(DriverKind::Player) > p.trust_probability,
            "{b:?}"
        );
        assert!(!b.trusted(&p), "{b:?}");
        // After those misses it takes the longer count of fits; the next miss withdraws it.
        let after = p
            .trust_updates_after_miss
            .expect("trust can be earned again");
        for k in 1..after {
            b.update(if k % 2 == 0 { 1.2 } else { 0.9 }, &pred, &p);
            assert!(!b.trusted(&p), "{k} fits are not enough: {b:?}");
        }
        b.update(1.1, &pred, &p);
        assert!(b.trusted(&p), "{b:?}");
        b.update(2.0, &pred, &p);
        assert!(!b.trusted(&p), "{b:?}");
    }

    #[test]
    fn agreeing_hypotheses_teach_nothing() {
        let p = BeliefParams {
            forgetting: 0.0,
            ..BeliefParams::default()
        };
        let mut b = Belief::new(&p, 10.0);
        let pred = Predictions {
            player: Some(0.0),
            follower: 0.0,
            constant: 0.0,
            predicted_path: None,
        };
        b.update(0.1, &pred, &p);
        for k in 0..3 {
            assert!((b.probabilities[k] - p.prior[k]).abs() < 1e-12);
        }
        // A missing player prediction leaves its share where it was.
        let pred = Predictions {
            player: None,
            follower: 1.0,
            constant: 0.0,
            predicted_path: None,
        };
        let before = b.probability(DriverKind::Player);
        b.update(0.0, &pred, &p);
        assert!(b.probability(DriverKind::Player) >= before - 1e-12);
        assert!(b.probability(DriverKind::ConstantSpeed) > b.probability(DriverKind::Follower));
    }

    #[test]
    fn desired_speed_is_learnt_from_free_driving() {
        let p = BeliefParams::default();
        let idm = p.idm;
        let mut b = Belief::new(&p, 20.0);
        b.probabilities = [0.2, 0.6, 0.2];
        // A free IDM car with v0 = 30 accelerating from 22 m/s.
        let (mut v, dt) = (22.0, 0.5);
        for _ in 0..80 {
            let a = idm.accel(v, 30.0, None);
            b.observe_speed(v, a, true, &p);
            v += a * dt;
        }
        assert!((b.desired_speed - 30.0).abs() < 0.6, "{}", b.desired_speed);
        // Braking behind a leader says nothing.
        let before = b.desired_speed;
        b.observe_speed(12.0, -1.5, false, &p);
        assert_eq!(b.desired_speed, before);
    }

    #[test]
    fn the_free_road_inversion_recovers_the_desired_speed() {
        let idm = IdmModel::default();
        for v0 in [20.0, 30.0] {
            let a = idm.accel(15.0, v0, None);
            let back = desired_speed_from_free_accel(&idm, 15.0, a).expect("informative");
            assert!((back - v0).abs() < 1e-9, "{back} vs {v0}");
        }
        assert_eq!(desired_speed_from_free_accel(&idm, 15.0, -1.0), None);
    }

    /// A perception stack predicts the vehicle brakes, the equilibrium and the follower
    /// model that it keeps going, and it brakes: the predicted path gains the weight, and
    /// loses it again to the prior shares once the paths stop coming.
    #[test]
    fn a_path_that_brakes_makes_the_braking_hypothesis_gain_weight() {
        let p = BeliefParams::default();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut b = Belief::new(&p, 25.0);
        b.admit_predicted_path(&p);
        assert_eq!(
            b.probability(DriverKind::PredictedPath),
            p.predicted_path_share
        );
        let total = |b: &Belief| b.probabilities.iter().sum::<f64>() + b.p_predicted_path;
        assert!((total(&b) - 1.0).abs() < 1e-12);
        let pred = Predictions {
            player: Some(0.5),
            follower: 0.3,
            constant: 0.0,
            predicted_path: Some(-2.0),
        };
        let before = b.probability(DriverKind::PredictedPath);
        b.update(noisy(&mut rng, -2.0), &pred, &p);
        assert!(b.probability(DriverKind::PredictedPath) > before, "{b:?}");
        for _ in 0..3 {
            b.update(noisy(&mut rng, -2.0), &pred, &p);
        }
        assert_eq!(b.most_likely(), DriverKind::PredictedPath, "{b:?}");
        assert!(b.probability(DriverKind::PredictedPath) > 0.8, "{b:?}");
        assert!((total(&b) - 1.0).abs() < 1e-12);
        // A path that does not describe it loses to the hypothesis that does.
        let mut c = Belief::new(&p, 25.0);
        c.admit_predicted_path(&p);
        for _ in 0..4 {
            c.update(noisy(&mut rng, 0.0), &pred, &p);
        }
        assert_eq!(c.most_likely(), DriverKind::ConstantSpeed, "{c:?}");
        assert!(c.probability(DriverKind::PredictedPath) < 0.05, "{c:?}");
        b.withdraw_predicted_path();
        assert_eq!(b.probability(DriverKind::PredictedPath), 0.0);
        assert!((total(&b) - 1.0).abs() < 1e-12);
        assert_ne!(b.most_likely(), DriverKind::PredictedPath);
    }

    /// Without a path the hypothesis does not exist: the same updates give bit for bit the
    /// beliefs they gave before it was added (the simulator's runs do not move).
    #[test]
    fn without_a_path_the_beliefs_are_those_of_three_hypotheses() {
        let p = BeliefParams::default();
        let mut b = Belief::new(&p, 10.0);
        let pred = Predictions {
            player: None,
            follower: 0.6,
            constant: 0.0,
            predicted_path: Some(-3.0),
        };
        b.update(0.5, &pred, &p);
        // Bayes' rule over the three, by hand.
        let like = |m: f64| {
            let z = (0.5 - m) / p.accel_sigma;
            (-0.5 * z * z).exp()
        };
        let (lf, lc) = (like(0.6), like(0.0));
        let mean = 0.5 * (lf + lc);
        let post = [p.prior[0] * mean, p.prior[1] * lf, p.prior[2] * lc];
        let total: f64 = post.iter().sum();
        for (k, post_k) in post.iter().enumerate() {
            let want = (1.0 - p.forgetting) * post_k / total + p.forgetting * p.prior[k];
            assert_eq!(b.probabilities[k], want, "{k}: {b:?}");
        }
        assert_eq!(b.p_predicted_path, 0.0);
    }
}
