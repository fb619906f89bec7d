//! A lane change in progress as part of the state a decision starts from.
//!
//! The game counts a lane choice from the lane the vehicle is in now (the lane driver's
//! convention, [`crate::vehicle::LaneDriver::start`]). A vehicle that executes its plans
//! exactly (the simulator's lane driver) is back at a lane centre within a decision or two;
//! a real plant is slower or faster than that law, so the next decision can find it
//! anywhere between two lanes, or past the target's centre still turning. Deciding afresh
//! from the measured state alone then gives the manoeuvre up: "keep" from just past the lane
//! line is a different lane from "keep" one metre before it, and "left" from past the
//! target's centre starts a second change the game never chose.
//!
//! [`LaneChangeHold`] remembers the change the last decision chose (the lane it left and the
//! lane it is going to) until the vehicle has settled in the target lane (near its centre,
//! heading along the road). Until then the vehicle's own strategy set keeps only the lane
//! choices that lead to one of those two lanes: continue, or abort back. An abort is the
//! game's explicit choice (its costs, or a safety envelope that removed "continue"), and the
//! abort is itself a change in progress, held the same way. Restricting one player's own
//! set keeps the game an exact potential game (the potential is unchanged, only its domain
//! shrinks). Without a remembered change (the first decision, a restarted node) a vehicle
//! between two lanes chooses between those two ([`control::hold_lane_change`]).
//!
//! The ego's planner (`ego::EgoPlanner`) keeps one, for the ROS planner node and
//! the simulator's command-driven ego alike.

use super::control;
use crate::game::{Action, ActionSpace, AgentId, Game};
use crate::road::Highway;
use crate::vehicle::{wrap_angle, VehicleState};
use crate::GameError;

/// \[m\] a change has settled once the vehicle is this close to the target lane's centre
/// (the offset below which [`control::hold_lane_change`] sees a vehicle as in its lane) ...
pub const SETTLED_OFFSET: f64 = control::BETWEEN_LANES;

/// \[rad\] ... and its heading is this close to the road's (2 deg: at 27 m/s the vehicle
/// then drifts sideways at under 1 m/s, no longer crossing lanes). The lane driver's own
/// changes end with about 0.2 deg left.
pub const SETTLED_HEADING: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// One lane change: the lane left and the lane aimed at (lane indices from 0 = rightmost;
/// the target may lie off the road when the game chose that).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LaneChange {
    pub from: i64,
    pub to: i64,
}

/// The lane change the last decision chose, held until it has settled or is aborted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LaneChangeHold {
    change: Option<LaneChange>,
}

/// The lane a lane choice is counted from: the lane the vehicle is in, within the road (as
/// the lane driver and so the game's rollout count it).
fn current_lane(road: &Highway, d: f64) -> i64 {
    road.lane_of(d).clamp(0, road.lanes() as i64 - 1)
}

/// Whether a vehicle in `state` has settled in `lane`: near its centre, heading along the
/// road.
pub fn settled_in(road: &Highway, state: &VehicleState, lane: i64) -> bool {
    let f = road.to_frenet(state.x, state.y);
    (f.d - road.lane_center(lane)).abs() <= SETTLED_OFFSET
        && wrap_angle(state.phi - f.road_heading).abs() <= SETTLED_HEADING
}

impl LaneChangeHold {
    /// The change in progress, if any (it may have settled since the last decision; see
    /// [`LaneChangeHold::active`]).
    pub fn change(&self) -> Option<LaneChange> {
        self.change
    }

    /// The change still in progress for a vehicle now in `state`: `None` once it has
    /// settled in the target lane.
    pub fn active(&self, road: &Highway, state: &VehicleState) -> Option<LaneChange> {
        self.change.filter(|c| !settled_in(road, state, c.to))
    }

    /// The vehicle's own strategy set for the decision from `state`: with a change in
    /// progress, the actions whose lane choice leads to its target or back to the lane it
    /// left; without one, [`control::hold_lane_change`]. `None` when nothing is removed (or
    /// when the rule would remove everything: a vehicle somehow far from both lanes decides
    /// freely rather than not at all).
    pub fn restrict(
        &self,
        road: &Highway,
        state: &VehicleState,
        space: &ActionSpace,
    ) -> Option<ActionSpace> {
        let d = road.to_frenet(state.x, state.y).d;
        let Some(change) = self.active(road, state) else {
            return control::hold_lane_change(road, d, space);
        };
        let ActionSpace::Finite(actions) = space else {
            return None;
        };
        let current = current_lane(road, d);
        let kept: Vec<Action> = actions
            .iter()
            .copied()
            .filter(|a| {
                let lane = current + a.lane.delta();
                lane == change.to || lane == change.from
            })
            .collect();
        (!kept.is_empty() && kept.len() < actions.len()).then_some(ActionSpace::Finite(kept))
    }

    /// Records the decision taken from `state`: the lane its choice leads to becomes (or
    /// stays) the change in progress; leading back to the lane left is an abort, itself held
    /// until it settles; keeping the lane the vehicle is in ends any change.
    pub fn record(&mut self, road: &Highway, state: &VehicleState, action: &Action) {
        let d = road.to_frenet(state.x, state.y).d;
        let current = current_lane(road, d);
        let target = current + action.lane.delta();
        self.change = match self.active(road, state) {
            Some(c) if target == c.to => Some(c),
            Some(c) if target == c.from => Some(LaneChange {
                from: c.to,
                to: c.from,
            }),
            // The target lane reached, or a choice outside the two (only when the rule
            // could not restrict): a new change from the lane the vehicle is in.
            _ if target == current => None,
            _ => Some(LaneChange {
                from: current,
                to: target,
            }),
        };
    }

    /// Forgets the change (the vehicle was reset or is no longer observed).
    pub fn clear(&mut self) {
        self.change = None;
    }
}

/// `game` with player `me`'s strategy set replaced by `actions` (the other players' sets,
/// the environment and the configuration unchanged).
pub fn with_own_actions(game: &Game, me: AgentId, actions: ActionSpace) -> Result<Game, GameError> {
    let mut agents = game.agents().to_vec();
    if let Some(a) = agents.iter_mut().find(|a| a.id == me) {
        a.actions = actions;
    }
    Game::new(game.env().clone(), agents, *game.config())
}

/// `game` with player `me` starting from `state` (a highway vehicle; its strategy set,
/// the others and the configuration unchanged): the stitched start of
/// [`crate::planner::stitch`].
pub fn with_own_start(game: &Game, me: AgentId, state: VehicleState) -> Result<Game, GameError> {
    let mut agents = game.agents().to_vec();
    if let Some(a) = agents.iter_mut().find(|a| a.id == me) {
        a.kinematics = crate::game::Kinematics::Highway(state);
    }
    Game::new(game.env().clone(), agents, *game.config())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::LaneChoice;

    fn road() -> Highway {
        Highway::straight(3, 5.0, 3000.0).expect("road")
    }

    fn at(d: f64, phi: f64) -> VehicleState {
        VehicleState {
            x: 100.0,
            y: d,
            v: 27.0,
            phi,
            beta: 0.0,
        }
    }

    fn lanes(space: &ActionSpace) -> Vec<LaneChoice> {
        let ActionSpace::Finite(a) = space else {
            panic!("finite")
        };
        let mut l: Vec<LaneChoice> = a.iter().map(|a| a.lane).collect();
        l.dedup();
        l.sort_by_key(|c| c.delta());
        l.dedup();
        l
    }

    const LEFT: Action = Action {
        accel: 0.0,
        lane: LaneChoice::Left,
    };
    const KEEP: Action = Action {
        accel: 0.0,
        lane: LaneChoice::Keep,
    };
    const RIGHT: Action = Action {
        accel: 0.0,
        lane: LaneChoice::Right,
    };

    #[test]
    fn a_change_is_held_through_a_slow_plant_until_it_settles() {
        let (road, all) = (road(), ActionSpace::lane_change());
        let mut hold = LaneChangeHold::default();
        // From the centre of lane 0: anything goes; the game chooses left.
        assert_eq!(hold.restrict(&road, &at(2.5, 0.0), &all), None);
        hold.record(&road, &at(2.5, 0.0), &LEFT);
        assert_eq!(hold.change(), Some(LaneChange { from: 0, to: 1 }));
        // A slow plant is still in lane 0, barely turned: continue (left) or abort (keep).
        let s = at(2.9, 0.02);
        let r = hold.restrict(&road, &s, &all).expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Keep, LaneChoice::Left]);
        hold.record(&road, &s, &LEFT);
        // Across the line: keep is now the continuation, right the abort.
        let s = at(5.8, 0.1);
        let r = hold.restrict(&road, &s, &all).expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Right, LaneChoice::Keep]);
        hold.record(&road, &s, &KEEP);
        assert_eq!(hold.change(), Some(LaneChange { from: 0, to: 1 }));
        // Close to the centre but still turning at 5 deg: not settled, no third lane.
        let s = at(7.3, 0.09);
        let r = hold.restrict(&road, &s, &all).expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Right, LaneChoice::Keep]);
        hold.record(&road, &s, &KEEP);
        // Settled: free again, and keeping the lane ends the change.
        let s = at(7.4, 0.01);
        assert_eq!(hold.restrict(&road, &s, &all), None);
        hold.record(&road, &s, &KEEP);
        assert_eq!(hold.change(), None);
    }

    #[test]
    fn a_fast_plant_past_the_target_centre_does_not_start_a_second_change() {
        let (road, all) = (road(), ActionSpace::lane_change());
        let mut hold = LaneChangeHold::default();
        hold.record(&road, &at(2.5, 0.0), &LEFT);
        // 1.6 m past lane 1's centre, still heading left: the stateless rule would offer
        // lane 2 (left) and forbid the way back to lane 0; the held change offers lane 1
        // (keep) and lane 0 (right).
        let s = at(9.1, 0.05);
        let stateless = control::hold_lane_change(&road, 9.1, &all).expect("restricted");
        assert_eq!(lanes(&stateless), [LaneChoice::Keep, LaneChoice::Left]);
        let r = hold.restrict(&road, &s, &all).expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Right, LaneChoice::Keep]);
    }

    #[test]
    fn an_abort_is_held_as_the_change_back() {
        let (road, all) = (road(), ActionSpace::lane_change());
        let mut hold = LaneChangeHold::default();
        hold.record(&road, &at(2.5, 0.0), &LEFT);
        let s = at(5.6, 0.1);
        hold.record(&road, &s, &RIGHT);
        assert_eq!(hold.change(), Some(LaneChange { from: 1, to: 0 }));
        // Back in lane 0 but still swinging right: lane 0 (keep) or lane 1 (left) only.
        let s = at(3.6, -0.08);
        let r = hold.restrict(&road, &s, &all).expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Keep, LaneChoice::Left]);
        hold.record(&road, &s, &KEEP);
        assert_eq!(hold.change(), Some(LaneChange { from: 1, to: 0 }));
        assert_eq!(hold.active(&road, &at(2.6, 0.0)), None, "settled");
    }

    #[test]
    fn without_a_change_a_vehicle_between_lanes_keeps_to_those_two() {
        let (road, all) = (road(), ActionSpace::lane_change());
        let hold = LaneChangeHold::default();
        let r = hold
            .restrict(&road, &at(5.3, 0.0), &all)
            .expect("restricted");
        assert_eq!(lanes(&r), [LaneChoice::Right, LaneChoice::Keep]);
        assert_eq!(
            hold.restrict(&road, &at(5.3, 0.0), &ActionSpace::paper_interval()),
            None
        );
    }

    #[test]
    fn the_restricted_game_keeps_the_others_sets() {
        use crate::game::{AgentSpec, Environment, GameConfig, Kinematics, PairTerm};
        use std::sync::Arc;
        let road = Arc::new(road());
        let agent = |id: u32, d: f64| AgentSpec {
            id: AgentId(id),
            kinematics: Kinematics::Highway(at(d, 0.0)),
            desired_speed: 27.0,
            weights: Default::default(),
            actions: ActionSpace::lane_change(),
            pair_term: PairTerm::TanhBox(Default::default()),
            dims: Default::default(),
        };
        let game = Game::new(
            Environment::Highway(road),
            vec![agent(1, 2.5), agent(2, 7.5)],
            GameConfig::default(),
        )
        .expect("game");
        let held = ActionSpace::Finite(vec![KEEP]);
        let g = with_own_actions(&game, AgentId(2), held.clone()).expect("game");
        assert_eq!(g.agents()[1].actions, held);
        assert_eq!(g.agents()[0].actions, ActionSpace::lane_change());
    }
}
