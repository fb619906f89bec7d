//! Highway traffic that nobody tunes for: the intelligent driver model (IDM) following the
//! leader in its lane, with MOBIL lane changes, and the published parameters of both.
//!
//! # Models
//! - **IDM** (M. Treiber, A. Hennecke, D. Helbing, "Congested traffic states in empirical
//!   observations and microscopic simulations", Phys. Rev. E 62, 1805, 2000, eqs. (1)-(2)):
//!   `a_IDM = a [1 - (v/v0)^delta - (s*/s)^2]`, `s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))`,
//!   with `s` the gap between bumpers (each vehicle's own length, [`SimVehicle::dims`](super::world::SimVehicle::dims)) and
//!   `dv = v - v_leader`. Car parameters of that paper's Table I: `a = 0.73 m/s^2`,
//!   `b = 1.67 m/s^2`, `T = 1.6 s`, `s0 = 2 m`, `delta = 4` ([`IdmModel::treiber2000_car`]).
//! - **Trucks** ([`IdmModel::truck`]): the truck set of A. Kesting, M. Treiber, D. Helbing,
//!   "General lane-changing model MOBIL for car-following models", Transportation Research
//!   Record 1999, 86-94, 2007 (Table 1 as we recall it: `T = 2.0 s`, `a = 0.3 m/s^2`,
//!   `b = 2.0 m/s^2`, `s0 = 2 m`, `v0 = 80 km/h`; the Treiber 2000 paper has one vehicle class
//!   only). Their desired speed is the vehicle's own `desired_speed`.
//! - **MOBIL** (same 2007 paper, eqs. (2)-(6), symmetric passing rule): a change to lane `t` is
//!   *safe* when the new follower's IDM acceleration behind the changer is at least `-b_safe`
//!   (`b_safe = 4 m/s^2`) and both new gaps are positive, and *worth it* when
//!   `a~_me - a_me + p [(a~_n - a_n) + (a~_o - a_o)] > Delta a_th` (`n` the new follower, `o`
//!   the old one, `~` after the change), `Delta a_th = 0.1 m/s^2`, politeness `p = 0.2` (the
//!   paper's "realistic" range is `0 < p <= 0.5`). The European keep-right bias is left out:
//!   traffic here passes on either side, which is the harder case for an ego. All drivers
//!   decide from the same snapshot (the simulator's synchronous update), so the safety
//!   criterion also counts the vehicles two lanes over, which may pick the same target lane at
//!   the same instant (without this, pairs merged side by side into the middle lane).
//!
//! # What a driver sees
//! Every vehicle occupies the lanes its footprint covers laterally, and while a lane change is
//! under way ([`LaneDriver::changing`](crate::vehicle::LaneDriver::changing)) also its target lane: a vehicle moving into my lane is
//! a leader or follower there from the moment it starts, as a signalling driver would be.
//! A driver judges the others with its own IDM parameters (it cannot know theirs) and their
//! desired speeds. A vehicle does not start a new change while one is in progress; during a
//! change it follows the nearer-constraining leader of the lanes it occupies.

use super::world::{Motion, World};
use crate::game::{Action, Environment};
use crate::road::Highway;
use crate::vehicle::LaneChoice;
use serde::{Deserialize, Serialize};

/// The longitudinal IDM parameters of one driver class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IdmModel {
    /// Maximum acceleration `a`, m/s^2.
    pub max_accel: f64,
    /// Comfortable deceleration `b`, m/s^2.
    pub comfort_decel: f64,
    /// Desired time headway `T`, s.
    pub time_headway: f64,
    /// Jam distance `s0` between bumpers, m.
    pub min_gap: f64,
    /// Acceleration exponent `delta`.
    pub exponent: f64,
}

impl Default for IdmModel {
    fn default() -> Self {
        Self::treiber2000_car()
    }
}

/// The vehicle ahead as a driver sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leader {
    /// Gap between my front bumper and its rear bumper, m.
    pub gap: f64,
    /// Its speed, m/s.
    pub speed: f64,
}

impl IdmModel {
    /// Treiber, Hennecke and Helbing 2000, Table I (the highway car).
    pub const fn treiber2000_car() -> Self {
        Self {
            max_accel: 0.73,
            comfort_decel: 1.67,
            time_headway: 1.6,
            min_gap: 2.0,
            exponent: 4.0,
        }
    }

    /// Trucks of Kesting, Treiber and Helbing 2007 (Table 1).
    pub const fn truck() -> Self {
        Self {
            max_accel: 0.3,
            comfort_decel: 2.0,
            time_headway: 2.0,
            min_gap: 2.0,
            exponent: 4.0,
        }
    }

    /// The IDM acceleration at speed `v` with desired speed `v0` behind `leader` (m/s^2,
    /// unclamped; a gap at or below 0 counts as a 1 cm gap, i.e. the strongest braking).
    pub fn accel(&self, v: f64, v0: f64, leader: Option<Leader>) -> f64 {
        let free = self.max_accel * (1.0 - (v / v0.max(0.1)).powf(self.exponent));
        match leader {
            None => free,
            Some(l) => {
                let dv = v - l.speed;
                let s_star = self.min_gap
                    + (v * self.time_headway
                        + v * dv / (2.0 * (self.max_accel * self.comfort_decel).sqrt()))
                    .max(0.0);
                free - self.max_accel * (s_star / l.gap.max(0.01)).powi(2)
            }
        }
    }

    /// The steady-state gap behind a leader at constant speed `v < v0` (where the IDM
    /// acceleration is 0): `s_e = (s0 + v T) / sqrt(1 - (v/v0)^delta)`.
    pub fn equilibrium_gap(&self, v: f64, v0: f64) -> Option<f64> {
        let r = 1.0 - (v / v0).powf(self.exponent);
        (r > 0.0).then(|| (self.min_gap + v * self.time_headway) / r.sqrt())
    }

    /// The first field outside its range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, String)> {
        [
            ("max_accel", self.max_accel),
            ("comfort_decel", self.comfort_decel),
            ("time_headway", self.time_headway),
            ("exponent", self.exponent),
        ]
        .into_iter()
        .find(|(_, v)| !(v.is_finite() && *v > 0.0))
        .map(|(n, v)| (n, format!("must be finite and > 0, got {v}")))
        .or_else(|| {
            (!(self.min_gap.is_finite() && self.min_gap >= 0.0)).then(|| {
                (
                    "min_gap",
                    format!("must be finite and >= 0, got {}", self.min_gap),
                )
            })
        })
    }
}

/// MOBIL's lane-change rule (Kesting, Treiber, Helbing 2007).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MobilParams {
    /// Politeness `p`: weight of the other drivers' advantage (paper: 0 < p <= 0.5 realistic).
    pub politeness: f64,
    /// Changing threshold `Delta a_th`, m/s^2 (paper: 0.1).
    pub threshold: f64,
    /// Safe braking `b_safe`: the most a change may impose on the new follower, m/s^2
    /// (paper: 4).
    pub safe_decel: f64,
}

impl Default for MobilParams {
    fn default() -> Self {
        Self {
            politeness: 0.2,
            threshold: 0.1,
            safe_decel: 4.0,
        }
    }
}

/// An IDM/MOBIL driver: longitudinal model, lane-change rule and the physical braking limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IdmMobilParams {
    pub idm: IdmModel,
    pub mobil: MobilParams,
    /// Commanded accelerations are clamped to `[-max_brake, idm.max_accel]`, m/s^2 (a car's
    /// emergency braking on dry asphalt, about 9 m/s^2: the IDM itself is unbounded).
    pub max_brake: f64,
}

impl Default for IdmMobilParams {
    fn default() -> Self {
        Self::car()
    }
}

impl IdmMobilParams {
    /// A car: Treiber 2000 IDM, MOBIL defaults.
    pub fn car() -> Self {
        Self {
            idm: IdmModel::treiber2000_car(),
            mobil: MobilParams::default(),
            max_brake: 9.0,
        }
    }
    /// A truck: the 2007 paper's truck IDM, MOBIL defaults, weaker emergency braking.
    pub fn truck() -> Self {
        Self {
            idm: IdmModel::truck(),
            mobil: MobilParams::default(),
            max_brake: 6.0,
        }
    }

    /// The first field outside its range, with the reason (dotted name).
    pub fn invalid_field(&self) -> Option<(String, String)> {
        if let Some((n, r)) = self.idm.invalid_field() {
            return Some((format!("idm.{n}"), r));
        }
        let m = &self.mobil;
        for (n, v) in [
            ("mobil.threshold", m.threshold),
            ("mobil.safe_decel", m.safe_decel),
            ("max_brake", self.max_brake),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Some((n.into(), format!("must be finite and >= 0, got {v}")));
            }
        }
        (!m.politeness.is_finite()).then(|| ("mobil.politeness".into(), "must be finite".into()))
    }
}

/// One vehicle of a highway scene, in road coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Car {
    s: f64,
    v: f64,
    v0: f64,
    length: f64,
    /// Lowest and highest lane occupied (footprint, plus the target lane while changing).
    lanes: (i64, i64),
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
            .map(|l| idm_behind(&cars, m, me, leader_in(&cars, me, l, me)))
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
        .map(|l| idm_behind(&cars, m, me, leader_now(l)))
        .fold(f64::INFINITY, f64::min);
    let old_follower = follower_in(&cars, me, current, me);
    // The old follower's gain once I leave: it follows my leader instead of me.
    let old_gain = old_follower.map_or(0.0, |o| {
        idm_behind(&cars, m, o, leader_in(&cars, o, current, me))
            - idm_behind(&cars, m, o, Some(me))
    });
    let mut best: Option<(f64, LaneChoice, f64)> = None;
    for choice in [LaneChoice::Left, LaneChoice::Right] {
        let target = current + choice.delta();
        if target < 0 || target >= road.lanes() as i64 {
            continue;
        }
        let new_leader = leader_in(&cars, me, target, me);
        let new_follower = follower_in(&cars, me, target, me);
        // Safety criterion: neither the new follower nor I brake harder than b_safe, and both
        // new gaps are positive. Every driver decides from the same snapshot, so a vehicle two
        // lanes over may pick the same target at the same instant: for safety (not for the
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
        let a_me_new = idm_behind(&cars, m, me, new_leader);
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
