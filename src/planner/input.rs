//! Plausibility of what arrives from outside: the rules a reported vehicle must pass before
//! it reaches a game, and where it is on the road. A rejected vehicle is refused with a typed
//! [`Rejection`] and a reason naming the vehicle and the field, never fed to the solver.
//! Independent of any message type: the ROS node fills a [`Report`] from each
//! `VehicleState` message.

use crate::game::Environment;
use crate::game::Kinematics;
use crate::road::{Highway, Route};
use crate::vehicle::VehicleState;

/// One vehicle as reported from outside, before any check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Report<'a> {
    pub id: u32,
    /// \[m\] reference point in the planner's frame.
    pub x: f64,
    pub y: f64,
    /// \[m/s\]
    pub speed: f64,
    /// \[rad\] heading and slip angle.
    pub phi: f64,
    pub beta: f64,
    /// \[m\] body size.
    pub length: f64,
    pub width: f64,
    /// \[m/s\] 0 when not stated.
    pub desired_speed: f64,
    /// Highway lane index, [`LANE_UNKNOWN`] when not stated.
    pub lane: i32,
    /// Intersection route name, empty on a highway.
    pub route: &'a str,
    /// \[m\] station along the route, used when it agrees with `x, y`
    /// ([`STATION_AGREEMENT`]).
    pub station: f64,
    /// The frame the state is given in.
    pub frame_id: &'a str,
}

/// `lane` when the sender does not say.
pub const LANE_UNKNOWN: i32 = -1;

/// Why an incoming vehicle was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Rejection {
    NonFinite,
    Implausible,
    DuplicateId,
    Oversized,
    Unsupported,
    UnknownRoute,
    OffRoute,
    /// `length` / `width` not within (0, [`MAX_BODY_LENGTH`]] / (0, [`MAX_BODY_WIDTH`]]
    /// (0, -0, negative, below [`MIN_BODY_SIZE`] such as denormals, or absurdly large).
    BadSize,
    /// `phi` beyond +-[`MAX_HEADING`] or `beta` beyond +-pi/2.
    BadHeading,
    /// Highway: `lane` beyond the road's lanes, or not the lane `y` lies in.
    BadLane,
    /// Highway: the reference point farther than [`OFF_ROAD_MARGIN`] lanes outside the road.
    OffRoad,
    /// `route` or `header.frame_id` longer than [`MAX_ROUTE_BYTES`] / [`MAX_FRAME_ID_BYTES`].
    LongString,
}

impl Rejection {
    pub const ALL: [Rejection; 12] = [
        Rejection::NonFinite,
        Rejection::Implausible,
        Rejection::DuplicateId,
        Rejection::Oversized,
        Rejection::Unsupported,
        Rejection::UnknownRoute,
        Rejection::OffRoute,
        Rejection::BadSize,
        Rejection::BadHeading,
        Rejection::BadLane,
        Rejection::OffRoad,
        Rejection::LongString,
    ];
    pub fn key(self) -> &'static str {
        match self {
            Rejection::NonFinite => "rejected_non_finite",
            Rejection::Implausible => "rejected_implausible",
            Rejection::DuplicateId => "rejected_duplicate_id",
            Rejection::Oversized => "rejected_oversized",
            Rejection::Unsupported => "rejected_unsupported",
            Rejection::UnknownRoute => "rejected_unknown_route",
            Rejection::OffRoute => "rejected_off_route",
            Rejection::BadSize => "rejected_bad_size",
            Rejection::BadHeading => "rejected_bad_heading",
            Rejection::BadLane => "rejected_bad_lane",
            Rejection::OffRoad => "rejected_off_road",
            Rejection::LongString => "rejected_long_string",
        }
    }
    /// Position in [`Rejection::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// \[m\] Smallest plausible body dimension. `VehicleState.msg` documents `length` and
/// `width` as required and `> 0` (no "0 = unknown", unlike `desired_speed`), so 0 and -0
/// are invalid; this floor also refuses denormals and other sizes no road user has.
pub const MIN_BODY_SIZE: f64 = 0.1;
/// \[m\] Longest plausible body (a long road train is about 25 m).
pub const MAX_BODY_LENGTH: f64 = 30.0;
/// \[m\] Widest plausible body (wide loads are about 4.5 m).
pub const MAX_BODY_WIDTH: f64 = 5.0;
/// \[rad\] Headings are accepted within +-2 pi (one turn either way: a sender that does not
/// wrap its yaw, or wraps it to [0, 2 pi), is still understood) and normalised to
/// (-pi, pi] as the .msg documents ([`normalized_heading`]); beyond that the number is
/// not a heading any sender meant and the vehicle is rejected.
pub const MAX_HEADING: f64 = 2.0 * std::f64::consts::PI;
/// \[lanes\] Highway: a vehicle whose reference point lies farther than this many lane widths
/// outside the road edges is not on this road (an ego there gets the fallback).
pub const OFF_ROAD_MARGIN: f64 = 0.5;
/// \[bytes\] Longest accepted `route` name.
pub const MAX_ROUTE_BYTES: usize = 64;
/// \[bytes\] Longest accepted `header.frame_id` (the `frame_id` parameter's limit: the ego's
/// is copied into every outgoing message when that parameter is empty).
pub const MAX_FRAME_ID_BYTES: usize = 256;

/// `phi` wrapped to (-pi, pi].
pub fn normalized_heading(phi: f64) -> f64 {
    use std::f64::consts::PI;
    let r = phi.rem_euclid(2.0 * PI); // [0, 2 pi)
    if r > PI {
        r - 2.0 * PI
    } else {
        r
    }
}

/// Checks one vehicle's numbers (the road-specific checks are [`locate`]'s) against the
/// highest plausible speed `max_speed` (m/s); `Err` names the first problem.
pub fn validate(v: &Report<'_>, max_speed: f64) -> Result<(), (Rejection, String)> {
    let finite = [
        ("x", v.x),
        ("y", v.y),
        ("speed", v.speed),
        ("phi", v.phi),
        ("beta", v.beta),
        ("length", v.length),
        ("width", v.width),
    ];
    for (name, value) in finite {
        if !value.is_finite() {
            return Err((
                Rejection::NonFinite,
                format!("vehicle {}: {name} = {value}", v.id),
            ));
        }
    }
    if v.desired_speed.is_infinite() || v.desired_speed < 0.0 {
        return Err((
            Rejection::NonFinite,
            format!("vehicle {}: desired_speed = {}", v.id, v.desired_speed),
        ));
    }
    let reject = |kind: Rejection, what: String| Err((kind, format!("vehicle {}: {what}", v.id)));
    if v.route.len() > MAX_ROUTE_BYTES {
        return reject(
            Rejection::LongString,
            format!(
                "route name of {} bytes (max {MAX_ROUTE_BYTES})",
                v.route.len()
            ),
        );
    }
    if v.frame_id.len() > MAX_FRAME_ID_BYTES {
        return reject(
            Rejection::LongString,
            format!(
                "frame_id of {} bytes (max {MAX_FRAME_ID_BYTES})",
                v.frame_id.len()
            ),
        );
    }
    let implausible = |what: String| reject(Rejection::Implausible, what);
    if v.x.abs() > 1e7 || v.y.abs() > 1e7 {
        return implausible(format!("position ({}, {}) is outside +-1e7 m", v.x, v.y));
    }
    if v.speed < 0.0 || v.speed > max_speed {
        return implausible(format!("speed {} m/s outside [0, {}]", v.speed, max_speed));
    }
    if v.desired_speed > max_speed {
        return implausible(format!(
            "desired_speed {} m/s above {}",
            v.desired_speed, max_speed
        ));
    }
    if v.beta.abs() > std::f64::consts::FRAC_PI_2 || v.phi.abs() > MAX_HEADING {
        return reject(
            Rejection::BadHeading,
            format!(
                "phi {} rad beyond +-2 pi or beta {} rad beyond +-pi/2",
                v.phi, v.beta
            ),
        );
    }
    // NaN is already refused above; `!(a..=b).contains` also catches -0 (== 0 < MIN).
    if !(MIN_BODY_SIZE..=MAX_BODY_LENGTH).contains(&v.length)
        || !(MIN_BODY_SIZE..=MAX_BODY_WIDTH).contains(&v.width)
    {
        return reject(
            Rejection::BadSize,
            format!(
                "size {:e} x {:e} m outside [{MIN_BODY_SIZE}, {MAX_BODY_LENGTH}] x [{MIN_BODY_SIZE}, {MAX_BODY_WIDTH}]",
                v.length, v.width
            ),
        );
    }
    if v.lane < LANE_UNKNOWN {
        return reject(Rejection::BadLane, format!("lane index {}", v.lane));
    }
    Ok(())
}

/// Highway: the vehicle is on the road (at most [`OFF_ROAD_MARGIN`] lane widths outside
/// its edges) and its `lane`, when given, is one of the road's and the one its position
/// lies in (the lane centre within half a lane width of the position).
pub fn on_the_road(road: &Highway, v: &Report<'_>) -> Result<(), (Rejection, String)> {
    let d = road.to_frenet(v.x, v.y).d;
    let w = road.lane_width();
    let margin = OFF_ROAD_MARGIN * w;
    if !d.is_finite() || d < -margin || d > road.width() + margin {
        return Err((
            Rejection::OffRoad,
            format!(
                "vehicle {}: ({:.2}, {:.2}) is {d:.2} m from the right edge, off the {:.2} m wide road",
                v.id,
                v.x,
                v.y,
                road.width()
            ),
        ));
    }
    if v.lane == LANE_UNKNOWN {
        return Ok(());
    }
    if v.lane < 0 || v.lane as usize >= road.lanes() {
        return Err((
            Rejection::BadLane,
            format!(
                "vehicle {}: lane {} beyond the road's {} lanes",
                v.id,
                v.lane,
                road.lanes()
            ),
        ));
    }
    let off = d - road.lane_center(i64::from(v.lane));
    if off.abs() > 0.5 * w + 1e-9 {
        return Err((
            Rejection::BadLane,
            format!(
                "vehicle {}: lane {} disagrees with its position ({off:+.2} m from the lane centre, more than half a lane)",
                v.id, v.lane
            ),
        ));
    }
    Ok(())
}

/// A published `station` is used when its pose is this close to the published `x, y` \[m\].
pub const STATION_AGREEMENT: f64 = 0.1;

/// The bicycle state of a reported vehicle (heading normalised to (-pi, pi]).
pub fn model_state(v: &Report<'_>) -> VehicleState {
    VehicleState {
        x: v.x,
        y: v.y,
        v: v.speed,
        phi: normalized_heading(v.phi),
        beta: v.beta,
    }
}

/// The vehicle's state as the game sees it in `env`: the bicycle state on a highway (on the
/// road, its lane consistent); on an intersection its route and the station along it (the
/// reported station when its pose lies within [`STATION_AGREEMENT`] of `x, y`, else the
/// projection of `x, y`, refused farther than `route_tolerance` m from the route).
pub fn locate(
    env: &Environment,
    v: &Report<'_>,
    route_tolerance: f64,
) -> Result<Kinematics, (Rejection, String)> {
    match env {
        Environment::Highway(road) => {
            if v.route.is_empty() {
                on_the_road(road, v)?;
                Ok(Kinematics::Highway(model_state(v)))
            } else {
                Err((
                    Rejection::Unsupported,
                    format!(
                        "vehicle {}: route `{}` given, but the planner plays a highway game",
                        v.id, v.route
                    ),
                ))
            }
        }
        Environment::Intersection(ix) => {
            if v.route.is_empty() {
                return Err((
                    Rejection::Unsupported,
                    format!(
                        "vehicle {}: no route, but the planner plays an intersection game",
                        v.id
                    ),
                ));
            }
            let route = ix.route_by_name(v.route).map_err(|_| {
                let known: Vec<String> = ix.routes().iter().map(|r| r.name()).collect();
                (
                    Rejection::UnknownRoute,
                    format!(
                        "vehicle {}: unknown route `{}` (known: {})",
                        v.id,
                        v.route,
                        known.join(", ")
                    ),
                )
            })?;
            let s = station_on(&route, v, route_tolerance)?;
            Ok(Kinematics::Route {
                route,
                s,
                v: v.speed,
            })
        }
    }
}

/// The station of `v` along `route` (see [`locate`]).
fn station_on(
    route: &Route,
    v: &Report<'_>,
    route_tolerance: f64,
) -> Result<f64, (Rejection, String)> {
    let near = |s: f64| {
        let p = route.path.pose(s);
        (p.x - v.x).hypot(p.y - v.y)
    };
    if v.station.is_finite() && near(v.station) <= STATION_AGREEMENT {
        return Ok(v.station);
    }
    let p = route.path.project(v.x, v.y);
    let off = near(p.s);
    if p.s.is_finite() && off <= route_tolerance {
        Ok(p.s)
    } else {
        Err((
            Rejection::OffRoute,
            format!(
                "vehicle {}: ({:.2}, {:.2}) is {off:.2} m off route `{}` (route_tolerance {} m)",
                v.id,
                v.x,
                v.y,
                route.name(),
                route_tolerance
            ),
        ))
    }
}
