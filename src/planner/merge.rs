//! Merging from a lane that ends: the speed at which the ego lines up with a gap of the lane
//! it must merge into.
//!
//! The game's strategies are held for its whole horizon (the paper's 4 s), so it cannot plan
//! "slow down, then change lanes": on an acceleration lane it would track its desired speed
//! beside whatever traffic is there until the lane's end enters the horizon, and a gap large
//! enough for the envelope's cut-in rule rarely happens to be beside it then. Before the game
//! is built, the ego's desired speed is therefore replaced by a speed that brings it beside a
//! gap of the target lane in which a cut-in would be safe by RSS ([`merge_speed`]); the game,
//! its exact-potential structure and the envelope are unchanged (the desired speed enters
//! only the ego's own speed-tracking term).
//!
//! # The gap
//! The target lane is the neighbouring lane that goes on past the end. Its vehicles are
//! predicted at constant speed. A gap between a follower `f` and a leader `l` (or the open
//! road before the first or after the last) moves with its two vehicles; it fits the ego at
//! the gap's speed where the envelope would let it cut in: behind `l` by the RSS distance of
//! a rear vehicle to `l`, and ahead of `f` by the RSS distance of `f` to it from the speed
//! `f` may have reached when the ego's footprint reaches its lane, plus what `f` gains
//! meanwhile (the envelope's cut-in rule lets the follower accelerate at `others_max_accel`
//! until then; the change is timed on the envelope's own lane-change path,
//! [`lane_change_distances`]). Each with its margin.
//!
//! For each gap the search finds the earliest time at which the ego can be inside it,
//! arriving at the gap's speed with accelerations within `LINE_UP_ACCEL` (`reach`), early
//! enough that the change is over before the ego's front passes the end. Of the gaps, the
//! ego takes the one it reaches soonest and aims at the average speed that brings it there
//! then (the gap's speed once it is inside). A gap that comes from behind is therefore
//! waited for, one ahead chased. With no gap to take it slows to stop short of the end (the
//! envelope's room), where a later gap can still be taken.

use super::envelope::highway::{
    lane_change_distances, rss_longitudinal_distance, way_out, LANE_END_ROOM, MIN_CHANGE_SPEED,
};
use super::envelope::EnvelopeParams;
use super::scene::Observed;
use crate::game::{GameConfig, Kinematics};
use crate::road::Highway;
use crate::vehicle::{LaneChoice, VehicleState};

/// The lane's end matters to the ego once it is this many seconds away at its speed, s.
const LOOKAHEAD_TIME: f64 = 15.0;
/// The slowest speed aimed at, m/s (the game's desired speeds are positive).
pub const MIN_SPEED: f64 = 0.5;
/// Largest speed change the ego is assumed to make while lining up, m/s^2.
const LINE_UP_ACCEL: f64 = 2.0;

/// One vehicle of the target lane: station and speed.
#[derive(Debug, Clone, Copy)]
struct Car {
    s: f64,
    v: f64,
    half_len: f64,
}

/// Braking the ego plans on for giving up a gap while it lines up with it, m/s^2: below the
/// paper's strongest (its finite set's -3 m/s^2), since the game tracks a desired speed
/// softly, so that giving a gap up is not a minimal-risk brake.
pub const ABORT_BRAKE: f64 = 2.0;
/// Time before the ego brakes for a gap it gives up, s: one decision period to see it go and
/// one for the held action.
const ABORT_REACTION: f64 = 1.0;
/// Least length of a slot the ego aims at, m (of the stations it may be at in a gap): a slot
/// only just long enough is gone before the ego is in it when its vehicles change speed.
pub const MIN_SLOT: f64 = 10.0;
/// Step of the search over line-up times, s.
const SEARCH_STEP: f64 = 0.25;

/// The ego's desired speed while its lane ends ahead (None when it does not, or when no
/// neighbouring lane goes on past the end): see the module documentation. `desired` is the
/// ego's own desired speed, which the returned speed never exceeds by more than the gap's
/// traffic does.
pub fn merge_speed(
    road: &Highway,
    me: &Observed,
    others: &[&Observed],
    p: &EnvelopeParams,
    game: &GameConfig,
    desired: f64,
) -> Option<f64> {
    let Kinematics::Highway(ego) = me.kinematics else {
        return None;
    };
    let f = road.to_frenet(ego.x, ego.y);
    let lane = road.lane_of(f.d);
    let end = road.lane_end(lane, f.s)?;
    let half_len = 0.5 * me.dims.length;
    let lookahead = (ego.v.max(desired) * LOOKAHEAD_TIME).max(100.0);
    if end - f.s > lookahead {
        return None;
    }
    let choice = way_out(road, lane, f.s, end)?;
    let target = lane + choice.delta();
    let w = road.lane_width();
    let (lo, hi) = (target as f64 * w, (target + 1) as f64 * w);
    let mut cars: Vec<Car> = others
        .iter()
        .filter_map(|o| {
            let Kinematics::Highway(s) = o.kinematics else {
                return None;
            };
            let g = road.to_frenet(s.x, s.y);
            (lo <= g.d && g.d < hi).then_some(Car {
                s: g.s,
                v: s.v.max(0.0),
                half_len: 0.5 * o.dims.length,
            })
        })
        .collect();
    cars.sort_by(|a, b| a.s.total_cmp(&b.s));
    // How long the change takes on the envelope's own path: until the footprint reaches a
    // follower's widened interval (from then on the follower binds, having accelerated
    // until then), and until it has left the lane that ends.
    let follower_edge = if choice == LaneChoice::Left {
        lo + 0.5 * w - 0.5 * me.dims.width - p.lateral_margin
    } else {
        hi - 0.5 * w + 0.5 * me.dims.width + p.lateral_margin
    };
    let own_edge = if choice == LaneChoice::Left { lo } else { hi };
    let timing_state = VehicleState {
        v: ego.v.max(MIN_CHANGE_SPEED),
        ..ego
    };
    let (enter, leave) = lane_change_distances(
        road,
        game,
        timing_state,
        me.dims,
        choice,
        p,
        (follower_edge, own_edge),
        LOOKAHEAD_TIME,
    );
    // (A line not crossed within the lookahead: the change does not fit before the end.)
    let (d_enter, d_leave) = (enter.unwrap_or(0.0), leave.unwrap_or(f64::INFINITY));
    let room = d_leave.max(LANE_END_ROOM);
    let to_room = end - room - p.margin - (f.s + half_len) - ego.v * ABORT_REACTION;
    let v_abort = (2.0 * ABORT_BRAKE * to_room.max(0.0)).sqrt();
    let behind_rss = |v_follower: f64, v_ego: f64| {
        rss_longitudinal_distance(
            v_follower,
            v_ego,
            p.response_time,
            p.others_max_accel,
            p.others_min_brake,
            p.others_max_brake,
        )
    };
    let ahead_rss = |v_ego: f64, v_leader: f64| {
        rss_longitudinal_distance(
            v_ego,
            v_leader,
            p.response_time,
            p.ego_max_accel,
            p.ego_brake,
            p.others_max_brake,
        )
    };
    let v_max = desired.max(v_gap_cap(&cars, desired));
    let mut best: Option<(f64, f64)> = None; // (time to line up, speed to aim at)
    for k in 0..=cars.len() {
        let follower = k.checked_sub(1).map(|i| cars[i]);
        let leader = cars.get(k).copied();
        let v_gap = match (follower, leader) {
            (Some(a), Some(b)) => a.v.min(b.v),
            (Some(a), None) => a.v.max(desired.min(a.v + 5.0)),
            (None, Some(b)) => b.v,
            (None, None) => desired,
        }
        .min(v_max);
        // The follower may accelerate until the ego's footprint reaches it (the envelope's
        // cut-in rule), so the ego must be ahead of it by the RSS distance from the speed it
        // has then, plus what it gains meanwhile.
        let a_max = p.others_max_accel;
        let follower_room = |a: &Car| {
            let t_enter = d_enter / v_gap.max(MIN_CHANGE_SPEED);
            let gain = (a.v - v_gap) * t_enter + 0.5 * a_max * t_enter * t_enter;
            a.half_len + behind_rss(a.v + a_max * t_enter, v_gap) + gain + p.margin + half_len
        };
        let leader_room = |b: &Car| b.half_len + ahead_rss(v_gap, b.v) + p.margin + half_len;
        // The earliest line-up time at which the slot (moving with its two vehicles) is
        // within the ego's reach, arriving at the gap's speed, short of the end.
        let mut t = 0.0;
        while t <= LOOKAHEAD_TIME {
            let rear = follower.map_or(f64::NEG_INFINITY, |a| a.s + a.v * t + follower_room(&a));
            let front = leader.map_or(f64::INFINITY, |b| b.s + b.v * t - leader_room(&b));
            let (near, far) = reach(f.s, ego.v, v_gap, t, LINE_UP_ACCEL, v_max);
            // The gap's slot less half the least slot at each end, within the ego's reach.
            let (slot_lo, slot_hi) = (
                (rear + 0.5 * MIN_SLOT).max(near),
                (front - 0.5 * MIN_SLOT).min(far),
            );
            // The change must be over before the ego's front passes the end; lining up later
            // only brings the ego nearer to it.
            if slot_lo + half_len + d_leave > end - p.margin {
                break;
            }
            if slot_lo <= slot_hi {
                // The point of the slot nearest to where the ego would be at the gap's speed.
                let natural = f.s + 0.5 * (ego.v + v_gap) * t;
                let at = natural.clamp(slot_lo, slot_hi);
                let aim = if t > 0.0 { (at - f.s) / t } else { v_gap };
                // Until it is beside its slot, the ego stays able to give the gap up and stop,
                // braking at ABORT_BRAKE, where it can still steer out of the lane (the
                // envelope's room): a gap can close before the ego gets there.
                let aim = if t > 0.0 { aim.min(v_abort) } else { aim };
                let aim = aim.clamp(MIN_SPEED, v_max);
                if best.is_none_or(|(bt, _)| t < bt) {
                    best = Some((t, aim));
                }
                break;
            }
            t += SEARCH_STEP;
        }
    }
    match best {
        Some((_, aim)) => Some(aim),
        // No gap fits before the end: slow to stop short of it (a desired speed must be
        // positive; the envelope stops the ego before the end).
        None => Some(MIN_SPEED),
    }
}

/// The stations (from `s`) the ego can be at after `t` s, starting
/// at speed `v` and arriving at speed `v_end`, with accelerations within `accel` and speeds
/// within `[0, v_max]`: the nearest and the farthest.
fn reach(s: f64, v: f64, v_end: f64, t: f64, accel: f64, v_max: f64) -> (f64, f64) {
    let change = (v_end - v).abs() / accel;
    if change > t {
        // The gap's speed cannot be reached in time: only the straight change is near it.
        let (d, _) = crate::game::advance_1d(0.0, v, accel * (v_end - v).signum(), t);
        return (s + d, s + d);
    }
    let spare = t - change;
    let base = 0.5 * (v + v_end) * change + v_end * spare;
    // The spare time spent on an excursion up (down) and back: a triangle of height
    // accel * spare / 2, capped by the speed limits.
    let up = (0.5 * accel * spare).min((v_max - v.max(v_end)).max(0.0));
    let down = (0.5 * accel * spare).min(v.min(v_end));
    let excursion = |dv: f64| dv * (spare - dv / accel);
    (s + base - excursion(down), s + base + excursion(up))
}

/// The fastest the ego may aim while lining up: its own desired speed, or the target lane's
/// fastest vehicle if that is faster (to get ahead of it).
fn v_gap_cap(cars: &[Car], desired: f64) -> f64 {
    cars.iter().map(|c| c.v).fold(desired, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{Action, ActionSpace};
    use crate::game::{AgentId, BoxDims, Weights};
    use crate::road::LaneExtent;

    fn road() -> Highway {
        Highway::straight(3, 4.0, 2000.0)
            .unwrap()
            .with_lane_extents(&[LaneExtent {
                lane: 0,
                from: 0.0,
                to: 400.0,
            }])
            .unwrap()
    }

    /// `merge_speed` with the highway envelope and the default game.
    fn speed(road: &Highway, me: &Observed, others: &[&Observed], desired: f64) -> Option<f64> {
        let p = EnvelopeParams::highway();
        merge_speed(road, me, others, &p, &GameConfig::default(), desired)
    }

    fn car(id: u32, s: f64, lane: i64, v: f64) -> Observed {
        Observed {
            id: AgentId(id),
            kinematics: Kinematics::Highway(VehicleState {
                x: s,
                y: 2.0 + 4.0 * lane as f64,
                v,
                phi: 0.0,
                beta: 0.0,
            }),
            desired_speed: 30.0,
            weights: Weights::default(),
            dims: BoxDims::default(),
            believed_player: false,
            accel: None,
        }
    }

    #[test]
    fn no_lane_end_ahead_no_merge_speed() {
        let r = road();
        // In lane 1 (which goes on), and in lane 0 far from its end.
        assert_eq!(speed(&r, &car(0, 300.0, 1, 25.0), &[], 30.0), None);
        let far = Highway::straight(3, 4.0, 5000.0)
            .unwrap()
            .with_lane_extents(&[LaneExtent {
                lane: 0,
                from: 0.0,
                to: 3000.0,
            }])
            .unwrap();
        assert_eq!(speed(&far, &car(0, 100.0, 0, 25.0), &[], 30.0), None);
    }

    #[test]
    fn an_empty_target_lane_keeps_the_desired_speed() {
        let v = speed(&road(), &car(0, 200.0, 0, 20.0), &[], 30.0);
        assert_eq!(v, Some(30.0));
    }

    #[test]
    fn the_ego_drops_back_behind_a_car_beside_it_into_the_gap_behind() {
        // A car beside the ego at the same speed, the next one 150 m behind: no room ahead
        // of the car beside before the lane's end is reached (it sits 10 m ahead), so the
        // ego aims below the car's speed to fall in behind it.
        let others = [car(1, 210.0, 1, 25.0), car(2, 60.0, 1, 25.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = speed(&road(), &car(0, 200.0, 0, 25.0), &refs, 30.0).unwrap();
        assert!(v < 25.0, "{v}");
        // With the car beside 60 m behind instead and nothing ahead, the gap ahead of it is
        // taken: the ego keeps its speed or gains.
        let others = [car(1, 140.0, 1, 25.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = speed(&road(), &car(0, 200.0, 0, 25.0), &refs, 30.0).unwrap();
        assert!(v >= 25.0, "{v}");
    }

    #[test]
    fn with_no_gap_before_the_end_the_ego_slows_to_stop() {
        // A platoon 30 m apart beside and around the ego: no slot fits anywhere.
        let others: Vec<Observed> = (0..20)
            .map(|k| car(k + 1, -200.0 + 30.0 * k as f64, 1, 25.0))
            .collect();
        let refs: Vec<&Observed> = others.iter().collect();
        let v = speed(&road(), &car(0, 300.0, 0, 25.0), &refs, 30.0);
        assert_eq!(v, Some(MIN_SPEED));
    }

    #[test]
    fn a_gap_that_comes_from_behind_is_waited_for() {
        // The ego at 17 m/s, a car 60 m behind it in the target lane at 30 m/s and nothing
        // else: getting ahead of that car would take the ego past the lane's end, so it slows
        // and lets the car pass, to merge behind it.
        let others = [car(1, 140.0, 1, 30.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = speed(&road(), &car(0, 200.0, 0, 17.0), &refs, 30.0).unwrap();
        assert!(v < 17.0, "{v}");
        // The same car 300 m behind: the ego goes ahead of it at its desired speed.
        let others = [car(1, -100.0, 1, 30.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = speed(&road(), &car(0, 200.0, 0, 17.0), &refs, 30.0).unwrap();
        assert!(v >= 17.0, "{v}");
    }

    /// Whenever the rule says the ego is inside its slot (it aims at the gap's speed, here
    /// the follower's 25 m/s), the envelope lets it change lanes: the rule's gap is the
    /// envelope's cut-in rule, the follower's acceleration until the ego reaches its lane
    /// included. A rule that judged the gap at constant speeds would put the ego in slots
    /// the envelope refuses.
    #[test]
    fn inside_its_slot_the_envelope_lets_the_ego_change() {
        let p = EnvelopeParams::highway();
        let g = GameConfig::default();
        let r = road();
        let ego = car(0, 200.0, 0, 25.0);
        let mut inside = 0;
        let mut outside = 0;
        for behind in (10..=200).step_by(5) {
            let others = [car(1, 200.0 - behind as f64, 1, 25.0)];
            let refs: Vec<&Observed> = others.iter().collect();
            let v = speed(&r, &ego, &refs, 25.0).unwrap();
            if (v - 25.0).abs() > 1e-9 {
                outside += 1;
                continue;
            }
            inside += 1;
            let env = crate::game::Environment::Highway(std::sync::Arc::new(r.clone()));
            let allowed = crate::planner::envelope::restrict(
                &env,
                &ego,
                &refs,
                &ActionSpace::lane_change(),
                &g,
                &p,
            );
            let ActionSpace::Finite(acts) = allowed.actions else {
                unreachable!()
            };
            assert!(
                acts.contains(&Action {
                    accel: 0.0,
                    lane: LaneChoice::Left
                }),
                "follower {behind} m behind: {acts:?}"
            );
        }
        assert!(
            inside > 0 && outside > 0,
            "{inside} inside, {outside} outside"
        );
    }

    /// The room the envelope keeps before the end is enough to leave the lane from
    /// standstill: a change started there, accelerating gently along the lane driver's path,
    /// has left the lane before the ego's front reaches the end.
    #[test]
    fn the_room_before_the_end_is_enough_to_leave_from_standstill() {
        let p = EnvelopeParams::highway();
        let g = GameConfig::default();
        let r = road();
        let dims = BoxDims::default();
        let at = |s: f64, v: f64| VehicleState {
            x: s,
            y: 2.0,
            v,
            phi: 0.0,
            beta: 0.0,
        };
        let room =
            crate::planner::envelope::highway::lane_end_room(&r, &g, at(300.0, 0.0), dims, &p);
        assert!(room > LANE_END_ROOM, "{room}");
        // Stopped with its front `room + margin` short of the end, then accelerating at
        // 1 m/s^2 (capped at 6 m/s) with the lane driver steering left.
        let start = 400.0 - room - p.margin - 0.5 * dims.length;
        let mut state = at(start, 0.0);
        let mut driver = crate::vehicle::LaneDriver::start(&r, 2.0, LaneChoice::Left);
        let dt = 0.05;
        let mut left_lane = false;
        for _ in 0..2000 {
            let f = r.to_frenet(state.x, state.y);
            if f.d - 0.5 * dims.width >= 4.0 {
                left_lane = true;
                break;
            }
            assert!(
                f.s + 0.5 * dims.length < 400.0,
                "front at the end, offset {}",
                f.d
            );
            state = crate::game::highway_step_from(
                &r,
                &g,
                &mut driver,
                state,
                &f,
                1.0,
                Some(6.0),
                dt,
                1,
            );
        }
        assert!(left_lane);
    }
}
