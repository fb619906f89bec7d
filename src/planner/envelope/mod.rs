//! The safety envelope: a stage that turns a scene into a restriction of the deciding
//! vehicle's strategy set and says which vehicle caused it (the shape of ad_rss_lib: per-pair
//! situations, a check with safe distances from response time and acceleration bounds, and a
//! proper response that composes every pair's restriction).
//!
//! The envelope is computed before the game is solved; the solver then only sees actions
//! that stay safe whatever each other vehicle does within its physical limits over the
//! response time. If no action is safe, the set is the minimal-risk action alone (the
//! strongest braking that holds the lane or route).

pub mod highway;
pub mod intersection;

use crate::game::{ActionSpace, AgentId, Environment, GameConfig};
use crate::planner::scene::Observed;
use serde::{Deserialize, Serialize};

/// The default and largest [`EnvelopeParams::others_accel_time`], s: longer than any approach
/// to a crossing takes, so it bounds nothing.
pub const UNBOUNDED_ACCEL_TIME: f64 = 60.0;

/// RSS parameters (units in each field). Defaults are documented where they are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnvelopeParams {
    /// Response time `rho` of the deciding vehicle, s.
    pub response_time: f64,
    /// Braking the deciding vehicle is sure to apply after the response time, m/s^2 (> 0).
    pub ego_brake: f64,
    /// Largest acceleration of the deciding vehicle during the response time, m/s^2.
    pub ego_max_accel: f64,
    /// Largest acceleration any other vehicle may apply, m/s^2.
    pub others_max_accel: f64,
    /// How long another vehicle may go on accelerating at `others_max_accel` towards a
    /// crossing, s; after it, its speed is assumed not to rise (intersections only; see
    /// [`intersection`]). 60 s (the default) is beyond any crossing, i.e. no such assumption.
    pub others_accel_time: f64,
    /// The same for a vehicle believed to play the game ([`Observed::believed_player`]: its
    /// observed accelerations were explained by the equilibrium, which responds to the
    /// ego), s; the shorter of the two applies. Default 0.5 s, the response time: it may do
    /// anything within its limits for that long, then it stops gaining speed (RSS's
    /// reasonable other, which would even brake). Only intersections use it, and only
    /// planners with tracks and beliefs set the flag.
    pub players_accel_time: f64,
    /// Strongest braking any other vehicle may apply, m/s^2 (> 0).
    pub others_max_brake: f64,
    /// Braking an other vehicle is assumed to apply at least when it must respond, m/s^2.
    pub others_min_brake: f64,
    /// Longitudinal safety margin added to every safe distance, m.
    pub margin: f64,
    /// Lateral safe distance between two vehicles without lateral velocity (highway), m:
    /// added on each side of every other vehicle's footprint.
    pub lateral_margin: f64,
    /// Lateral speed above which an other vehicle counts as changing lanes (highway), m/s:
    /// it then occupies the lane it is moving into as well as its own.
    pub lateral_motion: f64,
    /// At a junction, guard against every route a vehicle could still take: one that has not
    /// yet passed the fork of its approach binds the ego as each route of that approach
    /// would (intersections only; default off: the paper's intersection gives every vehicle
    /// its route). The game then predicts it on its approach's straightest route.
    pub route_hypotheses: bool,
}

impl Default for EnvelopeParams {
    fn default() -> Self {
        Self {
            response_time: 0.5,
            ego_brake: 3.0,
            ego_max_accel: 3.0,
            others_max_accel: 3.0,
            others_accel_time: UNBOUNDED_ACCEL_TIME,
            players_accel_time: 0.5,
            others_max_brake: 3.0,
            others_min_brake: 3.0,
            margin: 1.0,
            lateral_margin: 0.5,
            lateral_motion: 0.5,
            route_hypotheses: false,
        }
    }
}

impl EnvelopeParams {
    /// Highway RSS parameters (what [`crate::planner::PlannerConfig::highway_safe`] uses), chosen
    /// from physics and the literature rather than from the study's outcomes:
    ///
    /// - `response_time` 0.5 s: the planner decides every 0.5 s and holds the decision, so
    ///   0.5 s is the ego's true response time (RSS analyses of automated vehicles use
    ///   0.5 s, e.g. Naumann et al. 2021 for German highways).
    /// - `ego_brake` 6 m/s^2: braking a passenger car is sure of on dry asphalt (its limit is
    ///   8-10 m/s^2). The envelope offers this braking as the ego's minimal-risk action when
    ///   the game's strategy set has no braking that strong (the paper's stops at -3).
    /// - `ego_max_accel` 3 m/s^2: the game's largest acceleration.
    /// - `others_max_accel` 2 m/s^2: above what traffic models give at highway speed (IDM's
    ///   maximum acceleration is 1-1.5 m/s^2 for cars, less for trucks) and what human
    ///   drivers use there.
    /// - `others_max_brake` 6 m/s^2: the hardest braking a leader is assumed to apply,
    ///   equal to the ego's own sure braking (the RSS convention that leaders may brake as
    ///   hard as any vehicle is sure to).
    /// - `others_min_brake` 4 m/s^2: the braking a responding follower applies at least:
    ///   MOBIL's safe braking `b_safe` (Kesting, Treiber, Helbing 2007), the braking a lane
    ///   change may impose on the new follower, which is also a common RSS `a_min,brake`.
    /// - `margin` 1 m between footprints; `lateral_margin` 0.5 m (the RSS lateral formula with
    ///   0.2 m/s^2 lateral acceleration gives only 0.16 m; 0.5 m covers lane-keeping wobble);
    ///   `lateral_motion` 0.5 m/s (a lane change with the paper's steering reaches 3-4 m/s).
    ///
    /// These values are not checked against the text of Naumann et al. 2021; they are argued
    /// from the physical and model bounds named above.
    pub fn highway() -> Self {
        Self {
            response_time: 0.5,
            ego_brake: 6.0,
            ego_max_accel: 3.0,
            others_max_accel: 2.0,
            others_accel_time: UNBOUNDED_ACCEL_TIME,
            players_accel_time: 0.5,
            others_max_brake: 6.0,
            others_min_brake: 4.0,
            margin: 1.0,
            lateral_margin: 0.5,
            lateral_motion: 0.5,
            route_hypotheses: false,
        }
    }

    /// The parameters that apply to `other`: a vehicle believed to play the game may keep
    /// accelerating only for the shorter `players_accel_time`.
    pub fn for_vehicle(&self, other: &Observed) -> Self {
        let mut p = *self;
        if other.believed_player {
            p.others_accel_time = p.others_accel_time.min(p.players_accel_time);
        }
        p
    }

    /// The first field outside its physical range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, String)> {
        let fields = [
            ("response_time", self.response_time, 0.0, 5.0),
            ("ego_brake", self.ego_brake, 0.1, 15.0),
            ("ego_max_accel", self.ego_max_accel, 0.0, 15.0),
            ("others_max_accel", self.others_max_accel, 0.0, 15.0),
            (
                "others_accel_time",
                self.others_accel_time,
                0.0,
                UNBOUNDED_ACCEL_TIME,
            ),
            (
                "players_accel_time",
                self.players_accel_time,
                0.0,
                UNBOUNDED_ACCEL_TIME,
            ),
            ("others_max_brake", self.others_max_brake, 0.1, 15.0),
            ("others_min_brake", self.others_min_brake, 0.1, 15.0),
            ("margin", self.margin, 0.0, 50.0),
            ("lateral_margin", self.lateral_margin, 0.0, 10.0),
            ("lateral_motion", self.lateral_motion, 0.0, 10.0),
        ];
        fields.into_iter().find_map(|(name, v, lo, hi)| {
            (!(v.is_finite() && (lo..=hi).contains(&v)))
                .then(|| (name, format!("{v} is outside [{lo}, {hi}]")))
        })
    }
}

/// Which rule of the envelope removed actions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// Safe longitudinal distance to a vehicle ahead in the same lane.
    Longitudinal,
    /// A lane change into a gap unsafe for the new leader or the new follower.
    LaneChange,
    /// Lateral safe distance to a vehicle alongside.
    Lateral,
    /// Entering a conflict zone that can neither be cleared before the other's earliest
    /// arrival nor stopped before.
    Crossing,
    /// The end of the lane the ego is in or enters (an on-ramp's acceleration lane, a lane
    /// drop): a wall across that lane that the fallback must stop before. The binding
    /// names the deciding vehicle itself.
    LaneEnd,
}

impl Rule {
    /// Its snake_case name, as serialized.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Longitudinal => "longitudinal",
            Rule::LaneChange => "lane_change",
            Rule::Lateral => "lateral",
            Rule::Crossing => "crossing",
            Rule::LaneEnd => "lane_end",
        }
    }
}

/// One vehicle that bound the choice, and by which rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Binding {
    pub by: AgentId,
    pub rule: Rule,
}

/// The deciding vehicle's restricted strategy set.
#[derive(Debug, Clone, PartialEq)]
pub struct Restriction {
    /// The actions left (never empty).
    pub actions: ActionSpace,
    /// Did the envelope remove any action?
    pub bound: bool,
    /// The vehicles (and rules) that removed actions, nearest cause first.
    pub binding: Vec<Binding>,
    /// No action was safe: `actions` is the minimal-risk action alone.
    pub minimal_risk: bool,
}

impl Restriction {
    /// Nothing removed.
    pub fn unrestricted(actions: ActionSpace) -> Self {
        Self {
            actions,
            bound: false,
            binding: Vec::new(),
            minimal_risk: false,
        }
    }
}

/// Restricts `me`'s strategy set `space` in the scene `others` (every other observed vehicle).
pub fn restrict(
    env: &Environment,
    me: &Observed,
    others: &[&Observed],
    space: &ActionSpace,
    game: &GameConfig,
    params: &EnvelopeParams,
) -> Restriction {
    match env {
        Environment::Highway(road) => highway::restrict(road, me, others, space, game, params),
        Environment::Intersection(ix) => {
            intersection::restrict(ix, me, others, space, game, params)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Rule;

    /// The names the status and the logs print are the serialized ones.
    #[test]
    fn rule_names_are_their_serde_names() {
        for rule in [
            Rule::Longitudinal,
            Rule::LaneChange,
            Rule::Lateral,
            Rule::Crossing,
            Rule::LaneEnd,
        ] {
            let serialized = serde_json::to_value(rule).expect("serializes");
            assert_eq!(serialized, serde_json::Value::String(rule.name().into()));
        }
    }
}
