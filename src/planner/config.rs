//! What shapes a planner's game besides the vehicles: the game's settings, the pair costs,
//! the strategy sets, which vehicles play, and the safety envelope.

use super::envelope::EnvelopeParams;
use crate::game::{
    Action, ActionSpace, AgentId, Environment, GameConfig, InverseDistance, PairTerm, TanhBox,
};
use serde::{Deserialize, Serialize};

/// Finite (`21` lane-change actions / an acceleration list) or continuous (`[-3, 3]`) game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ActionKind {
    #[default]
    Finite,
    Continuous,
}

/// Strategy sets used when building a game (paper defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActionConfig {
    /// Finite or continuous accelerations.
    pub kind: ActionKind,
    /// Accelerations of the finite game, m/s^2 (paper: -3..3 in steps of 1).
    pub accelerations: Vec<f64>,
    /// Lower end of the continuous interval, m/s^2 (paper: -3).
    pub accel_min: f64,
    /// Upper end of the continuous interval, m/s^2 (paper: 3).
    pub accel_max: f64,
    /// Offer the left / keep / right lane choices on highways (paper: yes).
    pub lane_changes: bool,
}

impl Default for ActionConfig {
    fn default() -> Self {
        Self {
            kind: ActionKind::Finite,
            accelerations: crate::game::PAPER_ACCELERATIONS.to_vec(),
            accel_min: -3.0,
            accel_max: 3.0,
            lane_changes: true,
        }
    }
}

impl ActionConfig {
    /// The strategy set of a vehicle in `env`.
    pub fn space(&self, env: &Environment) -> ActionSpace {
        match (self.kind, env) {
            (ActionKind::Continuous, _) => ActionSpace::Interval {
                lo: self.accel_min,
                hi: self.accel_max,
            },
            (ActionKind::Finite, Environment::Highway(_)) if self.lane_changes => {
                ActionSpace::Finite(
                    self.accelerations
                        .iter()
                        .flat_map(|&a| {
                            crate::vehicle::LaneChoice::ALL.map(|lane| Action { accel: a, lane })
                        })
                        .collect(),
                )
            }
            (ActionKind::Finite, _) => ActionSpace::accelerations(&self.accelerations),
        }
    }
}

/// Everything a planner needs besides the vehicles and the solver.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlannerConfig {
    /// Horizon, bicycle and steering parameters, off-road penalty, tie-break.
    pub game: GameConfig,
    /// Highway pair cost (paper eq. tanh_cost).
    pub tanh_box: TanhBox,
    /// Intersection pair cost (paper eq. cost_inverse).
    pub inverse_distance: InverseDistance,
    /// Strategy sets.
    pub actions: ActionConfig,
    /// Only vehicles within this distance (m) of the deciding vehicle take part in its game;
    /// `None` = all of them (the paper's 5-vehicle games).
    pub range: Option<f64>,
    /// At most this many agents in one game, the deciding vehicle included, chosen by
    /// relevance ([`crate::planner::scene::relevant_first`]: the leaders and followers in its
    /// lane and the lanes next to it first); `None` = every vehicle within `range`. The
    /// safety envelope checks every observed vehicle whatever this is.
    pub max_players: Option<usize>,
    /// Vehicles that do not play the game (an ego driven by a baseline controller, say): every
    /// other planner predicts them holding their current speed, as a single-strategy agent
    /// (acceleration 0), instead of assuming they play the equilibrium.
    pub non_strategic: Vec<AgentId>,
    /// Vehicles held to a prediction instead of playing: each is a single-strategy agent
    /// holding its action (set per decision from the beliefs, [`crate::planner::intentions`]).
    /// Fixing one agent's strategy keeps the game an exact potential game over the others
    /// (its pair terms become self terms of theirs).
    pub predicted: Vec<(AgentId, Action)>,
    /// The safety envelope restricting the deciding vehicle's own strategy set
    /// (`None`: the paper's method, unrestricted).
    pub envelope: Option<EnvelopeParams>,
}

impl PlannerConfig {
    /// The paper's method, unrestricted: seven accelerations x {left, keep, right} each held
    /// for the whole horizon, the fixed 7 m x 4.5 m tanh box between centres at the 0.5 s
    /// samples, every vehicle a player, no safety envelope. Equal to `PlannerConfig::default()`
    /// (the `pfo_paper` column).
    pub fn paper() -> Self {
        Self::default()
    }

    /// The highway planner (the `pfo` column), the paper's game with three changes:
    ///
    /// - the safety envelope ([`crate::planner::envelope::highway`]) restricts the deciding
    ///   vehicle's actions to those that are RSS-safe (`envelope:`
    ///   [`EnvelopeParams::highway`]);
    /// - the pair term uses each vehicle's own length and width and charges crossings between
    ///   samples (`tanh_box:` [`TanhBox::footprints`]);
    /// - positive accelerations stop at each vehicle's desired speed
    ///   (`game.saturate_at_desired`), so the ego can reach and hold its desired speed.
    ///
    /// Other settings (horizon, weights, range, `non_strategic`) are the caller's, as for
    /// [`PlannerConfig::paper`]; set `non_strategic` for vehicles known not to play (the
    /// envelope's guarantee does not depend on it: it assumes only RSS bounds of the others).
    ///
    /// In a simulated world the settings go where the world reads them: either the whole
    /// `WorldConfig::planner`, or, from a scenario file, `scenario.game` and
    /// `scenario.tanh_box` from this config and `envelope` on the ego's vehicle entry only
    /// (so that only the ego's own set is restricted; the others' predicted games are the
    /// same either way).
    pub fn highway_safe() -> Self {
        Self {
            game: GameConfig {
                saturate_at_desired: true,
                ..GameConfig::default()
            },
            tanh_box: TanhBox::footprints(),
            envelope: Some(EnvelopeParams::highway()),
            ..Self::default()
        }
    }

    /// The pair term of `env`: the tanh box on highways, inverse distance at intersections.
    pub(super) fn pair_term(&self, env: &Environment) -> PairTerm {
        match env {
            // Footprint boxes fit the road's lanes (a neighbour centred in the next lane is no
            // contact, whatever the lane width); the paper's fixed box is left as it is.
            Environment::Highway(road) if self.tanh_box.footprints => PairTerm::TanhBox(TanhBox {
                lane_width: Some(road.lane_width()),
                ..self.tanh_box
            }),
            Environment::Highway(_) => PairTerm::TanhBox(self.tanh_box),
            Environment::Intersection(_) => PairTerm::InverseDistance(self.inverse_distance),
        }
    }
}
