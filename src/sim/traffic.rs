//! Highway traffic that nobody tunes for: every vehicle an IDM driver following the leader in
//! its lane, with MOBIL lane changes ([`crate::drivers`]: the models and their published
//! parameters), driving in the simulated world.
//!
//! # What a driver sees
//! Every vehicle occupies the lanes its footprint covers laterally, and while a lane change is
//! under way ([`LaneDriver::changing`](crate::vehicle::LaneDriver::changing)) also its target
//! lane: a vehicle moving into a driver's lane is a leader or follower there from the moment it
//! starts, as a signalling driver would be.
//! A driver judges the others with its own IDM parameters (it cannot know theirs) and their
//! desired speeds. A vehicle does not start a new change while one is in progress; during a
//! change it follows the nearer-constraining leader of the lanes it occupies.

use super::world::{Motion, World};
pub use crate::drivers::{IdmMobilParams, IdmModel, Leader, MobilParams};
use crate::game::{Action, Environment};
use crate::road::Highway;
use crate::vehicle::LaneChoice;

/// One vehicle of a highway scene, in road coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Car {
    s: f64,
    v: f64,
    v0: f64,
    length: f64,
    /// Lowest and highest lane occupied (footprint, plus the target lane while changing).
    lanes: (i64, i64),
    /// The lane of the centre of the footprint.
    centre_lane: i64,
    /// The lane a change under way started from (None when no change is under way).
    origin_lane: Option<i64>,
}

impl Car {
    fn occupies(&self, lane: i64) -> bool {
        (self.lanes.0..=self.lanes.1).contains(&lane)
    }
}

/// The lanes a footprint of `width` centred at offset `d` covers.
fn covered_lanes(road: &Highway, d: f64, width: f64) -> (i64, i64) {
    // A footprint exactly on a lane line does not reach into the next lane.
    let eps = 1e-6;
    (
        road.lane_of(d - 0.5 * width + eps),
        road.lane_of(d + 0.5 * width - eps),
    )
}

/// The highway scene of `world` (None unless every vehicle is a highway vehicle).
fn scene(world: &World, road: &Highway) -> Option<Vec<Car>> {
    world
        .vehicles()
        .iter()
        .map(|v| match &v.motion {
            Motion::Highway { state, driver } => {
                let f = road.to_frenet(state.x, state.y);
                let (mut lo, mut hi) = covered_lanes(road, f.d, v.dims.width);
                if driver.changing != 0 {
                    lo = lo.min(driver.target_lane);
                    hi = hi.max(driver.target_lane);
                }
                Some(Car {
                    s: f.s,
                    v: state.v,
                    v0: v.desired_speed,
                    length: v.dims.length,
                    lanes: (lo, hi),
                    centre_lane: road.lane_of(f.d),
                    origin_lane: (driver.changing != 0)
                        .then(|| driver.target_lane - i64::from(driver.changing)),
                })
            }
            Motion::Route { .. } => None,
        })
        .collect()
}

/// Is `j` ahead of `i` (ties broken by index, so that two vehicles never both lead)?
fn ahead(cars: &[Car], j: usize, i: usize) -> bool {
    cars[j].s > cars[i].s || (cars[j].s == cars[i].s && j > i)
}

fn gap(cars: &[Car], rear: usize, front: usize) -> f64 {
    cars[front].s - cars[rear].s - 0.5 * (cars[front].length + cars[rear].length)
}

/// The nearest vehicle ahead of `i` in `lane` (skipping `skip`).
fn leader_in(cars: &[Car], i: usize, lane: i64, skip: usize) -> Option<usize> {
    (0..cars.len())
        .filter(|&j| j != i && j != skip && cars[j].occupies(lane) && ahead(cars, j, i))
        .min_by(|&a, &b| cars[a].s.total_cmp(&cars[b].s))
}

/// The nearest vehicle behind `i` in `lane` (skipping `skip`).
fn follower_in(cars: &[Car], i: usize, lane: i64, skip: usize) -> Option<usize> {
    (0..cars.len())
        .filter(|&j| j != i && j != skip && cars[j].occupies(lane) && ahead(cars, i, j))
        .max_by(|&a, &b| cars[a].s.total_cmp(&cars[b].s))
}

/// IDM acceleration of `rear` behind `front` (or on a free road).
fn idm_behind(cars: &[Car], m: &IdmModel, rear: usize, front: Option<usize>) -> f64 {
    let leader = front.map(|f| Leader {
        gap: gap(cars, rear, f),
        speed: cars[f].v,
    });
    m.accel(cars[rear].v, cars[rear].v0, leader)
}

/// IDM acceleration of `rear` in `lane`: behind `front`, and, where `lane` ends ahead (an
/// on-ramp's acceleration lane, a lane drop) and `rear` is in it, no faster than before a
/// standing obstacle at the end (the usual model of a lane end in IDM/MOBIL simulations,
/// Treiber and Kesting, *Traffic Flow Dynamics*, 2013, ch. 14: the end pushes MOBIL to leave
/// the lane). `rear` is in the lane when its centre is, or while it changes out of it; a
/// footprint that only reaches over the line into a lane it neither drives in nor leaves (the
/// lane driver's overshoot as it settles into a change's target lane, or turns back from it)
/// is steering away from that lane, and its end does not make it brake.
fn idm_in_lane(
    road: &Highway,
    cars: &[Car],
    m: &IdmModel,
    rear: usize,
    lane: i64,
    front: Option<usize>,
) -> f64 {
    let a = idm_behind(cars, m, rear, front);
    let car = &cars[rear];
    if lane != car.centre_lane && car.origin_lane != Some(lane) {
        return a;
    }
    match road.lane_end(lane, cars[rear].s) {
        Some(end) => {
            let wall = Leader {
                gap: (end - cars[rear].s - 0.5 * cars[rear].length).max(0.0),
                speed: 0.0,
            };
            a.min(m.accel(cars[rear].v, cars[rear].v0, Some(wall)))
        }
        None => a,
    }
}

/// The IDM/MOBIL decision of vehicle `me` of a highway `world`: acceleration and lane choice.
/// Outside highways (or if `me` is not a highway vehicle) the vehicle keeps its lane on a free
/// road's IDM acceleration.
pub fn idm_mobil_decide(world: &World, me: usize, p: &IdmMobilParams) -> Action {
    let clamp = |a: f64| a.clamp(-p.max_brake, p.idm.max_accel);
    let ego = &world.vehicles()[me];
    let (Environment::Highway(road), Motion::Highway { state, driver }) =
        (world.env(), &ego.motion)
    else {
        return Action::keep(clamp(p.idm.accel(ego.speed(), ego.desired_speed, None)));
    };
    let Some(cars) = scene(world, road) else {
        return Action::keep(clamp(p.idm.accel(ego.speed(), ego.desired_speed, None)));
    };
    let m = &p.idm;
    let d = road.to_frenet(state.x, state.y).d;
    let current = road.lane_of(d);
    // A change under way: keep steering to its target, follow the most constraining leader of
    // every lane occupied.
    if driver.changing != 0 || current != driver.target_lane {
        let (lo, hi) = cars[me].lanes;
        let accel = (lo..=hi)
            .map(|l| idm_in_lane(road, &cars, m, me, l, leader_in(&cars, me, l, me)))
            .fold(f64::INFINITY, f64::min);
        let lane = match (driver.target_lane - current).signum() {
            1 => LaneChoice::Left,
            -1 => LaneChoice::Right,
            _ => LaneChoice::Keep,
        };
        return Action {
            accel: clamp(accel),
            lane,
        };
    }
    let (lo, hi) = cars[me].lanes;
    let leader_now = |l: i64| leader_in(&cars, me, l, me);
    let a_me = (lo..=hi)
        .map(|l| idm_in_lane(road, &cars, m, me, l, leader_now(l)))
        .fold(f64::INFINITY, f64::min);
    let old_follower = follower_in(&cars, me, current, me);
    // The old follower's gain once `me` leaves: it follows `me`'s leader instead of `me`.
    let old_gain = old_follower.map_or(0.0, |o| {
        idm_behind(&cars, m, o, leader_in(&cars, o, current, me))
            - idm_behind(&cars, m, o, Some(me))
    });
    let mut best: Option<(f64, LaneChoice, f64)> = None;
    for choice in [LaneChoice::Left, LaneChoice::Right] {
        let target = current + choice.delta();
        // A lane the road does not have here, or one that ends ahead, is not entered.
        let s_me = cars[me].s;
        if !road.lane_exists(target, s_me) || road.lane_end(target, s_me).is_some() {
            continue;
        }
        let new_leader = leader_in(&cars, me, target, me);
        let new_follower = follower_in(&cars, me, target, me);
        // Safety criterion: neither the new follower nor `me` brakes harder than b_safe, and
        // both new gaps are positive. Every driver decides from the same snapshot, so a vehicle
        // two lanes over may pick the same target at the same instant: for safety (not for the
        // incentive) its lane counts as the target lane too.
        let far = target + choice.delta();
        let lanes_checked = if (0..road.lanes() as i64).contains(&far) {
            vec![target, far]
        } else {
            vec![target]
        };
        let unsafe_in = |lane: i64| {
            let l = leader_in(&cars, me, lane, me);
            let f = follower_in(&cars, me, lane, me);
            l.is_some_and(|l| gap(&cars, me, l) <= 0.0)
                || f.is_some_and(|f| gap(&cars, f, me) <= 0.0)
                || idm_behind(&cars, m, me, l) < -p.mobil.safe_decel
                || f.is_some_and(|f| idm_behind(&cars, m, f, Some(me)) < -p.mobil.safe_decel)
        };
        if lanes_checked.into_iter().any(unsafe_in) {
            continue;
        }
        let a_me_new = idm_in_lane(road, &cars, m, me, target, new_leader);
        let a_new_after = new_follower.map(|f| idm_behind(&cars, m, f, Some(me)));
        let new_gain = match (new_follower, a_new_after) {
            (Some(f), Some(after)) => after - idm_behind(&cars, m, f, new_leader),
            _ => 0.0,
        };
        let incentive = a_me_new - a_me + p.mobil.politeness * (new_gain + old_gain);
        if incentive > p.mobil.threshold && best.is_none_or(|(b, _, _)| incentive > b) {
            best = Some((incentive, choice, a_me_new));
        }
    }
    match best {
        // While changing, respect both the old and the new leader.
        Some((_, lane, a_new)) => Action {
            accel: clamp(a_me.min(a_new)),
            lane,
        },
        None => Action::keep(clamp(a_me)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::LaneExtent;

    /// A car 40 m before the end of lane 0 at 25 m/s, its footprint over lanes 0 and 1.
    fn beside_the_end(centre_lane: i64, origin_lane: Option<i64>) -> Vec<Car> {
        vec![Car {
            s: 260.0,
            v: 25.0,
            v0: 30.0,
            length: 5.0,
            lanes: (0, 1),
            centre_lane,
            origin_lane,
        }]
    }

    #[test]
    fn a_lane_end_binds_the_cars_in_the_lane_and_those_leaving_it() {
        let road = Highway::straight(3, 3.5, 2000.0)
            .unwrap()
            .with_lane_extents(&[LaneExtent {
                lane: 0,
                from: 0.0,
                to: 300.0,
            }])
            .unwrap();
        let m = IdmModel::default();
        let free = m.accel(25.0, 30.0, None);
        let in_lane_0 = |cars: &[Car]| idm_in_lane(&road, cars, &m, 0, 0, None);
        // Centred in lane 0, or changing out of lane 0 (centre in lane 0 or already in lane 1):
        // the end is a standing obstacle 37.5 m ahead.
        for (centre, origin) in [(0, None), (0, Some(0)), (1, Some(0))] {
            let a = in_lane_0(&beside_the_end(centre, origin));
            assert!(a < -5.0, "centre {centre}, origin {origin:?}: {a}");
        }
        // Settling into lane 1 from lane 2, turning back from lane 1 to lane 2, or driving on
        // the line with its centre in lane 1: lane 0's end is not the car's to brake for.
        for (centre, origin) in [(1, Some(2)), (1, Some(1)), (1, None)] {
            let a = in_lane_0(&beside_the_end(centre, origin));
            assert_eq!(a, free, "centre {centre}, origin {origin:?}");
        }
    }
}
