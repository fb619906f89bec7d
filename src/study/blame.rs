//! RSS blame for the ego's collisions at the intersection (the `ego_at_fault_collisions`
//! metric).
//!
//! # Definition
//! The ego is **at fault** for a collision with vehicle `X` iff both:
//! 1. the contact is not a rear-end in which the ego is the vehicle in front (in a shared lane
//!    the rear vehicle is to blame; "in front" is the envelope's same-lane relation,
//!    [`relation`], seen from `X`);
//! 2. at some ego decision before the contact, the ego commanded an acceleration that was
//!    neither safe with respect to `X` by the envelope's pair rule, evaluated with the *real*
//!    states of both at that instant ([`proper_response`]: at a crossing, it could still
//!    stop before the zone or clear it before `X`'s earliest possible arrival; behind `X`, it
//!    kept the RSS longitudinal distance), nor the strongest braking of its action set (RSS's
//!    proper response when nothing is safe).
//!
//! A stopped ego is therefore not at fault when it stopped where the rule let it (before the
//! zone), but it is when it stopped in `X`'s path after entering the zone with an unsafe
//! action.
//! So the ego is not at fault when it was in a conflict zone legitimately (it entered with an
//! action the check said was safe, and `X`, reaching the zone, could only have done so
//! outside the limits assumed, or entered when it could not have cleared it), nor when it
//! braked as hard as it could. Every column, the paper's too, is judged by the same
//! [`EnvelopeParams`] (the study's), whether or not its ego uses the envelope.
//!
//! The judge sees the world's states, not the ego's beliefs: no vehicle is
//! [`Observed::believed_player`] to it, so an envelope ego that trusted a vehicle it believed
//! to play (`players_accel_time`) is still judged by the untrusting standard, the stricter
//! one. A proper response also covers evacuating a conflict zone the ego can no longer stop
//! before ([`proper_response`]).

use crate::game::{ActionSpace, AgentId, GameConfig};
use crate::planner::envelope::intersection::{proper_response, relation, Relation};
use crate::planner::envelope::EnvelopeParams;
use crate::planner::Observed;
use crate::road::Intersection;

/// The RSS standard a column is judged by.
#[derive(Debug, Clone)]
pub struct Judge<'a> {
    pub ix: &'a Intersection,
    pub params: &'a EnvelopeParams,
    /// The ego's action space (its strongest braking is the proper response).
    pub space: ActionSpace,
    pub game: GameConfig,
}

/// What the ego did wrong so far in an episode.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BlameLog {
    /// Vehicles with respect to which the ego commanded an action neither safe nor the
    /// strongest braking, with the time of the first such decision.
    pub violations: Vec<(AgentId, f64)>,
}

impl Judge<'_> {
    fn strongest_braking(&self) -> f64 {
        match &self.space {
            ActionSpace::Interval { lo, .. } => *lo,
            ActionSpace::Finite(a) => a.iter().map(|x| x.accel).fold(f64::INFINITY, f64::min),
        }
    }

    /// Records the ego's decision `accel` taken at `time` in the scene `scene` (every vehicle's
    /// real state at that instant, the ego included).
    pub fn record(
        &self,
        log: &mut BlameLog,
        scene: &[Observed],
        ego: AgentId,
        accel: f64,
        time: f64,
    ) {
        if accel <= self.strongest_braking() + 1e-9 {
            return;
        }
        let Some(me) = scene.iter().find(|o| o.id == ego) else {
            return;
        };
        for other in scene.iter().filter(|o| o.id != ego) {
            if log.violations.iter().any(|(id, _)| *id == other.id) {
                continue;
            }
            let ok = proper_response(
                self.ix,
                me,
                other,
                accel,
                &self.space,
                &self.game,
                self.params,
            );
            if !ok {
                log.violations.push((other.id, time));
            }
        }
    }

    /// Is the ego at fault for its contact with `other` in the scene `scene` at contact?
    pub fn at_fault(
        &self,
        log: &BlameLog,
        scene: &[Observed],
        ego: AgentId,
        other: AgentId,
    ) -> bool {
        let (Some(me), Some(x)) = (
            scene.iter().find(|o| o.id == ego),
            scene.iter().find(|o| o.id == other),
        ) else {
            return false;
        };
        let ego_in_front = matches!(relation(self.ix, x, me), Relation::Leader { .. });
        !ego_in_front && log.violations.iter().any(|(id, _)| *id == other)
    }
}
