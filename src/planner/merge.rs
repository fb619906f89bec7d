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
//! road before the first or after the last) fits the ego when it can sit, at the gap's speed,
//! behind `l` by the RSS distance of a rear vehicle to `l` and ahead of `f` by the RSS
//! distance of `f` to it (the envelope's own parameters, plus its margin each side). Of the
//! gaps whose slot is still short of the lane's end when the ego could reach it, the ego takes
//! the one it reaches soonest, and aims its speed at the slot's: the gap's speed plus the
//! distance to the slot over [`CATCH_UP_TIME`]. With no gap to take it slows to stop short of
//! the end (the envelope's room), where a later gap can still be taken.

use super::envelope::highway::rss_longitudinal_distance;
use super::envelope::EnvelopeParams;
use super::scene::Observed;
use crate::game::Kinematics;
use crate::road::Highway;

/// Time over which the ego closes the distance to its slot, s: a position error of `e` m is a
/// speed offset of `e / CATCH_UP_TIME`, so that the ego arrives at the slot with about the
/// gap's speed (a proportional controller on the position with this time constant).
pub const CATCH_UP_TIME: f64 = 4.0;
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

/// The ego's desired speed while its lane ends ahead (None when it does not, or when no
/// neighbouring lane goes on past the end): see the module documentation. `desired` is the
/// ego's own desired speed, which the returned speed never exceeds by more than the gap's
/// traffic does.
pub fn merge_speed(
    road: &Highway,
    me: &Observed,
    others: &[&Observed],
    p: &EnvelopeParams,
    desired: f64,
) -> Option<f64> {
    let Kinematics::Highway(ego) = me.kinematics else {
        return None;
    };
    let f = road.to_frenet(ego.x, ego.y);
    let lane = road.lane_of(f.d);
    let end = road.lane_end(lane, f.s)?;
    let half_len = 0.5 * me.dims.length;
    if end - f.s > (ego.v.max(desired) * LOOKAHEAD_TIME).max(100.0) {
        return None;
    }
    let target = [lane + 1, lane - 1]
        .into_iter()
        .find(|&t| road.lane_exists(t, end + 1.0) && road.lane_exists(t, f.s))?;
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
    // Where the ego's front may be at the latest when it is beside its slot: a change that
    // starts there may use the room the envelope keeps before the end.
    let last_front = end - p.margin;
    let behind_rss = |v_follower: f64, v_ego: f64| {
        rss_longitudinal_distance(
            v_follower,
            v_ego,
            p.response_time,
            p.others_max_accel,
            p.others_min_brake,
            p.ego_brake,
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
    // Each gap as (follower, leader), the open road at either end as None.
    let mut best: Option<(f64, f64)> = None; // (time to reach, speed to aim at)
    for k in 0..=cars.len() {
        let follower = k.checked_sub(1).map(|i| cars[i]);
        let leader = cars.get(k).copied();
        let v_gap = match (follower, leader) {
            (Some(a), Some(b)) => a.v.min(b.v),
            (Some(a), None) => a.v.max(desired.min(a.v + 5.0)),
            (None, Some(b)) => b.v,
            (None, None) => desired,
        };
        // The slot's range of ego centre stations now (moving at `v_gap`).
        let rear_limit = follower.map_or(f64::NEG_INFINITY, |a| {
            a.s + a.half_len + behind_rss(a.v, v_gap) + p.margin + half_len
        });
        let front_limit = leader.map_or(f64::INFINITY, |b| {
            b.s - b.half_len - ahead_rss(v_gap, b.v) - p.margin - half_len
        });
        if rear_limit > front_limit {
            continue;
        }
        let slot = f.s.clamp(rear_limit, front_limit);
        let error = slot - f.s;
        // Time to line up: the position error closed accelerating, then braking, at
        // LINE_UP_ACCEL (none when the ego is beside its slot already).
        let t = 2.0 * (error.abs() / LINE_UP_ACCEL).sqrt();
        // The slot must still be short of the lane's end when the ego gets there.
        if slot + v_gap * t + half_len > last_front && error != 0.0 {
            continue;
        }
        let aim = (v_gap + error / CATCH_UP_TIME).max(MIN_SPEED);
        if best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, aim));
        }
    }
    match best {
        Some((_, aim)) => Some(aim.min(desired.max(v_gap_cap(&cars, desired)))),
        // No gap fits before the end: slow to stop short of it (a desired speed must be
        // positive; the envelope stops the ego before the end).
        None => Some(MIN_SPEED),
    }
}

/// The fastest the ego may aim while lining up: its own desired speed, or the target lane's
/// fastest vehicle if that is faster (to get ahead of it).
fn v_gap_cap(cars: &[Car], desired: f64) -> f64 {
    cars.iter().map(|c| c.v).fold(desired, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::{AgentId, BoxDims, Weights};
    use crate::road::LaneExtent;
    use crate::vehicle::VehicleState;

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
        let p = EnvelopeParams::highway();
        let r = road();
        // In lane 1 (which goes on), and in lane 0 far from its end.
        assert_eq!(
            merge_speed(&r, &car(0, 300.0, 1, 25.0), &[], &p, 30.0),
            None
        );
        let far = Highway::straight(3, 4.0, 5000.0)
            .unwrap()
            .with_lane_extents(&[LaneExtent {
                lane: 0,
                from: 0.0,
                to: 3000.0,
            }])
            .unwrap();
        assert_eq!(
            merge_speed(&far, &car(0, 100.0, 0, 25.0), &[], &p, 30.0),
            None
        );
    }

    #[test]
    fn an_empty_target_lane_keeps_the_desired_speed() {
        let p = EnvelopeParams::highway();
        let v = merge_speed(&road(), &car(0, 200.0, 0, 20.0), &[], &p, 30.0);
        assert_eq!(v, Some(30.0));
    }

    #[test]
    fn the_ego_drops_back_behind_a_car_beside_it_into_the_gap_behind() {
        let p = EnvelopeParams::highway();
        // A car beside the ego at the same speed, the next one 150 m behind: no room ahead
        // of the car beside before the lane's end is reached (it sits 10 m ahead), so the
        // ego aims below the car's speed to fall in behind it.
        let others = [car(1, 210.0, 1, 25.0), car(2, 60.0, 1, 25.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = merge_speed(&road(), &car(0, 200.0, 0, 25.0), &refs, &p, 30.0).unwrap();
        assert!(v < 25.0, "{v}");
        // With the car beside 60 m behind instead and nothing ahead, the gap ahead of it is
        // taken: the ego keeps its speed or gains.
        let others = [car(1, 140.0, 1, 25.0)];
        let refs: Vec<&Observed> = others.iter().collect();
        let v = merge_speed(&road(), &car(0, 200.0, 0, 25.0), &refs, &p, 30.0).unwrap();
        assert!(v >= 25.0, "{v}");
    }

    #[test]
    fn with_no_gap_before_the_end_the_ego_slows_to_stop() {
        let p = EnvelopeParams::highway();
        // A platoon 30 m apart beside and around the ego: no slot fits anywhere.
        let others: Vec<Observed> = (0..20)
            .map(|k| car(k + 1, -200.0 + 30.0 * k as f64, 1, 25.0))
            .collect();
        let refs: Vec<&Observed> = others.iter().collect();
        let v = merge_speed(&road(), &car(0, 300.0, 0, 25.0), &refs, &p, 30.0);
        assert_eq!(v, Some(MIN_SPEED));
    }
}
