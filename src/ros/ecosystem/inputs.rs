//! The ecosystem's inputs as the planner's own vehicle states: the ego from
//! `nav_msgs/Odometry`, the others from `autoware_perception_msgs/PredictedObjects` or
//! `TrackedObjects`. What cannot be read as a vehicle is a typed rejection, counted by the
//! node as an invalid `VehicleState` is; the states that come out go through the same
//! plausibility rules ([`crate::planner::input`]) as the native ones.
//!
//! The positions are taken in the planner's frame as they come: the road frame on a
//! highway, the map's frame with `map:=FILE` (see docs/ros-interface.md, "Frames").

use crate::game::BoxDims;
use crate::planner::input::{Rejection, LANE_UNKNOWN};
use crate::planner::predicted_path::{PathError, PredictedPath};
use crate::ros::msgs::{Header, Pose, Quaternion, VehicleState};

use super::wire::{
    Odometry, PredictedObject, PredictedObjects, PredictedPath as WirePath, Shape, TrackedObject,
    TrackedObjectKinematics, TrackedObjects, Twist, Uuid,
};

/// The ego's id when it comes from `Odometry` (the ego is conventionally 0).
pub const ODOMETRY_EGO_ID: u32 = 0;

/// [m/s] a backward speed up to this is standstill noise, taken as 0; beyond it the
/// vehicle reverses, which the game does not model.
pub const REVERSE_TOLERANCE: f64 = 0.1;

/// How far a quaternion's norm may be from 1 before it is no orientation at all.
const QUATERNION_NORM_TOLERANCE: f64 = 0.1;

type Rejected = (Rejection, String);

/// Objects of one array read as vehicle states.
#[derive(Debug, Clone, Default)]
pub struct Converted {
    pub header: Header,
    pub vehicles: Vec<VehicleState>,
    /// One entry per object that is not a vehicle state (or every object of an array
    /// longer than the limit).
    pub rejected: Vec<Rejected>,
    /// Objects in the array.
    pub received: usize,
    /// Per vehicle read from a `PredictedObjects`, its most confident predicted path, or
    /// `None` when it came with none that could be read (empty for the other inputs, whose
    /// messages carry no paths).
    pub paths: Vec<(u32, Option<PredictedPath>)>,
    /// Why the predicted paths of a vehicle were not read, one entry per such vehicle (the
    /// vehicle itself is kept, without a path).
    pub path_rejections: Vec<String>,
}

/// \[rad\] the yaw of a quaternion (rotation about +z), or why it has none.
fn yaw(q: &Quaternion, what: &str) -> Result<f64, Rejected> {
    let parts = [q.x, q.y, q.z, q.w];
    if parts.iter().any(|v| !v.is_finite()) {
        return Err((
            Rejection::NonFinite,
            format!("{what}: orientation ({}, {}, {}, {})", q.x, q.y, q.z, q.w),
        ));
    }
    let norm = parts.iter().map(|v| v * v).sum::<f64>().sqrt();
    if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err((
            Rejection::Implausible,
            format!("{what}: orientation quaternion of norm {norm:.3}, not a rotation"),
        ));
    }
    Ok((2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z)))
}

/// (speed, slip angle) of a twist given in the vehicle's own frame (`linear.x` forward).
fn speed_and_slip(t: &Twist, what: &str) -> Result<(f64, f64), Rejected> {
    let (mut vx, vy) = (t.linear.x, t.linear.y);
    if !vx.is_finite() || !vy.is_finite() {
        return Err((
            Rejection::NonFinite,
            format!("{what}: twist linear ({vx}, {vy})"),
        ));
    }
    if vx < -REVERSE_TOLERANCE {
        return Err((
            Rejection::Unsupported,
            format!("{what}: reversing at {vx} m/s (the game models forward motion only)"),
        ));
    }
    vx = vx.max(0.0);
    let speed = vx.hypot(vy);
    let slip = if speed > 1e-3 { vy.atan2(vx) } else { 0.0 };
    Ok((speed, slip))
}

/// A vehicle state at `pose` moving with `twist`, the rest unknown (lane from `y`, no
/// route, its own desired speed unknown).
fn state(
    header: &Header,
    id: u32,
    pose: &Pose,
    twist: &Twist,
    dims: BoxDims,
    what: &str,
) -> Result<VehicleState, Rejected> {
    let phi = yaw(&pose.orientation, what)?;
    let (speed, beta) = speed_and_slip(twist, what)?;
    Ok(VehicleState {
        header: header.clone(),
        id,
        x: pose.position.x,
        y: pose.position.y,
        speed,
        phi,
        beta,
        length: dims.length,
        width: dims.width,
        lane: LANE_UNKNOWN,
        route: String::new(),
        station: f64::NAN,
        desired_speed: f64::NAN,
    })
}

/// The ego from an `Odometry`: pose in `header.frame_id`, twist in the vehicle's frame,
/// size from the `vehicle.*` parameters (`dims`).
pub fn ego_from_odometry(o: &Odometry, dims: BoxDims) -> Result<VehicleState, Rejected> {
    state(
        &o.header,
        ODOMETRY_EGO_ID,
        &o.pose.pose,
        &o.twist.twist,
        dims,
        "ego (odometry)",
    )
}

/// A vehicle id from an object's UUID: its FNV-1a hash, stable from message to message (so
/// the tracks follow the object). Two UUIDs of one scene sharing a hash (odds 1 in 2^32
/// per pair) are a duplicate id, rejected and counted.
pub fn object_id(u: &Uuid) -> u32 {
    let mut h: u32 = 0x811c_9dc5;
    for b in u.uuid {
        h ^= u32::from(b);
        h = h.wrapping_mul(0x0100_0193);
    }
    h
}

/// The footprint of a shape and the offset of its centre from the object's pose (in the
/// object's frame): a bounding box is centred on the pose; a cylinder is a square of its
/// diameter; a polygon is the box around its points.
fn footprint(s: &Shape, what: &str) -> Result<(BoxDims, (f64, f64)), Rejected> {
    let finite = |v: f64, name: &str| {
        if v.is_finite() {
            Ok(v)
        } else {
            Err((Rejection::NonFinite, format!("{what}: shape {name} = {v}")))
        }
    };
    match s.shape_type {
        Shape::BOUNDING_BOX => Ok((
            BoxDims {
                length: finite(s.dimensions.x, "dimensions.x")?,
                width: finite(s.dimensions.y, "dimensions.y")?,
            },
            (0.0, 0.0),
        )),
        Shape::CYLINDER => {
            let d = finite(s.dimensions.x, "dimensions.x")?;
            Ok((
                BoxDims {
                    length: d,
                    width: d,
                },
                (0.0, 0.0),
            ))
        }
        Shape::POLYGON => {
            let pts = &s.footprint.points;
            if pts.len() < 3 {
                return Err((
                    Rejection::BadSize,
                    format!("{what}: footprint polygon of {} point(s)", pts.len()),
                ));
            }
            let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
            for p in pts {
                let (x, y) = (
                    finite(f64::from(p.x), "footprint x")?,
                    finite(f64::from(p.y), "footprint y")?,
                );
                lo = (lo.0.min(x), lo.1.min(y));
                hi = (hi.0.max(x), hi.1.max(y));
            }
            Ok((
                BoxDims {
                    length: hi.0 - lo.0,
                    width: hi.1 - lo.1,
                },
                (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1)),
            ))
        }
        other => Err((
            Rejection::Unsupported,
            format!("{what}: shape type {other} (known: 0 bounding box, 1 cylinder, 2 polygon)"),
        )),
    }
}

/// One object as a vehicle state: its footprint's centre, heading and speed.
fn object_state(
    header: &Header,
    id: &Uuid,
    pose: &Pose,
    twist: &Twist,
    shape: &Shape,
) -> Result<VehicleState, Rejected> {
    let vid = object_id(id);
    let what = format!("vehicle {vid} (object)");
    let (dims, (dx, dy)) = footprint(shape, &what)?;
    let mut v = state(header, vid, pose, twist, dims, &what)?;
    let (s, c) = v.phi.sin_cos();
    v.x += c * dx - s * dy;
    v.y += s * dx + c * dy;
    Ok(v)
}

/// Reads an array of objects with `read`, unless it is longer than `max` (then every
/// object is rejected, as an oversized `VehicleStateArray` is).
fn convert<T>(
    header: &Header,
    objects: &[T],
    max: usize,
    read: impl Fn(&T) -> Result<VehicleState, Rejected>,
) -> Converted {
    let mut out = Converted {
        header: header.clone(),
        received: objects.len(),
        ..Converted::default()
    };
    if objects.len() > max {
        out.rejected = (0..objects.len())
            .map(|i| {
                (
                    Rejection::Oversized,
                    format!(
                        "object {i}: array of {} exceeds max_vehicles {max}",
                        objects.len()
                    ),
                )
            })
            .collect();
        return out;
    }
    for o in objects {
        match read(o) {
            Ok(v) => out.vehicles.push(v),
            Err(r) => out.rejected.push(r),
        }
    }
    out
}

/// \[s\] a `builtin_interfaces/Duration`, or `None` when it is none (nanoseconds beyond a
/// second).
fn seconds(d: &crate::ros::msgs::Duration) -> Option<f64> {
    (d.nanosec < 1_000_000_000).then(|| f64::from(d.sec) + 1e-9 * f64::from(d.nanosec))
}

/// One wire path, checked ([`PredictedPath::new`]); the positions of its poses.
fn read_path(p: &WirePath) -> Result<PredictedPath, PathError> {
    let dt = seconds(&p.time_step).unwrap_or(f64::NAN);
    PredictedPath::new(
        p.path
            .iter()
            .map(|q| (q.position.x, q.position.y))
            .collect(),
        dt,
        f64::from(p.confidence),
    )
}

/// The most confident of an object's predicted paths, or why none of them is read (one bad
/// path rejects them all: the most confident one cannot be told without it).
fn most_confident_path(paths: &[WirePath]) -> Result<Option<PredictedPath>, String> {
    if paths.len() > crate::planner::predicted_path::MAX_PATHS {
        return Err(PathError::TooMany(paths.len()).to_string());
    }
    let read: Vec<PredictedPath> = paths
        .iter()
        .enumerate()
        .map(|(i, p)| read_path(p).map_err(|e| format!("predicted path {i}: {e}")))
        .collect::<Result<_, _>>()?;
    PredictedPath::most_confident(read).map_err(|e| e.to_string())
}

/// `PredictedObjects` as vehicle states (the initial pose and twist) with, per vehicle, its
/// most confident predicted path; paths that cannot be read are rejected per vehicle
/// (`path_rejections`), the vehicle kept.
pub fn from_predicted_objects(m: &PredictedObjects, max: usize) -> Converted {
    let mut out = convert(&m.header, &m.objects, max, |o: &PredictedObject| {
        let k = &o.kinematics;
        object_state(
            &m.header,
            &o.object_id,
            &k.initial_pose_with_covariance.pose,
            &k.initial_twist_with_covariance.twist,
            &o.shape,
        )
    });
    if m.objects.len() > max {
        return out;
    }
    for o in &m.objects {
        let id = object_id(&o.object_id);
        if !out.vehicles.iter().any(|v| v.id == id) {
            continue;
        }
        match most_confident_path(&o.kinematics.predicted_paths) {
            Ok(p) => out.paths.push((id, p)),
            Err(why) => {
                out.path_rejections
                    .push(format!("vehicle {id} (object): {why}"));
                out.paths.push((id, None));
            }
        }
    }
    out
}

/// `TrackedObjects` as vehicle states. An orientation known only up to its sign is turned
/// to the direction of motion; an unavailable one is rejected (no heading to plan with).
pub fn from_tracked_objects(m: &TrackedObjects, max: usize) -> Converted {
    convert(&m.header, &m.objects, max, |o: &TrackedObject| {
        let k = &o.kinematics;
        let mut pose = k.pose_with_covariance.pose;
        let mut twist = k.twist_with_covariance.twist;
        match k.orientation_availability {
            TrackedObjectKinematics::AVAILABLE => {}
            TrackedObjectKinematics::SIGN_UNKNOWN if twist.linear.x < 0.0 => {
                // Facing the other way: turn by pi about the object's own z (q * (0, 0, 1, 0)),
                // so that the motion is forward.
                let q = pose.orientation;
                pose.orientation = Quaternion {
                    x: q.y,
                    y: -q.x,
                    z: q.w,
                    w: -q.z,
                };
                twist.linear.x = -twist.linear.x;
                twist.linear.y = -twist.linear.y;
            }
            TrackedObjectKinematics::SIGN_UNKNOWN => {}
            other => {
                return Err((
                    Rejection::Unsupported,
                    format!(
                        "vehicle {} (object): orientation availability {other} (no heading)",
                        object_id(&o.object_id)
                    ),
                ))
            }
        }
        object_state(&m.header, &o.object_id, &pose, &twist, &o.shape)
    })
}

#[cfg(test)]
mod tests {
    use super::super::wire::*;
    use super::*;
    use crate::ros::msgs::{Point, Time, Vector3};

    fn pose(x: f64, y: f64, yaw: f64) -> Pose {
        Pose {
            position: Point { x, y, z: 0.0 },
            orientation: Quaternion::from_yaw(yaw),
        }
    }

    fn object(n: u8, x: f64, y: f64, v: f64, shape: Shape) -> PredictedObject {
        let mut o = PredictedObject {
            object_id: Uuid { uuid: [n; 16] },
            shape,
            ..Default::default()
        };
        o.kinematics.initial_pose_with_covariance.pose = pose(x, y, 0.0);
        o.kinematics.initial_twist_with_covariance.twist.linear.x = v;
        o
    }

    fn bbox(l: f64, w: f64) -> Shape {
        Shape {
            shape_type: Shape::BOUNDING_BOX,
            dimensions: Vector3 { x: l, y: w, z: 1.5 },
            ..Default::default()
        }
    }

    #[test]
    fn odometry_gives_pose_speed_slip_and_the_configured_size() {
        let mut o = Odometry {
            header: Header::new(Time { sec: 2, nanosec: 0 }, "map"),
            ..Default::default()
        };
        o.pose.pose = pose(10.0, 7.5, 0.1);
        o.twist.twist.linear.x = 20.0;
        o.twist.twist.linear.y = 0.5;
        let dims = BoxDims {
            length: 4.8,
            width: 1.9,
        };
        let v = ego_from_odometry(&o, dims).expect("ego");
        assert_eq!((v.id, v.x, v.y), (0, 10.0, 7.5));
        assert!((v.phi - 0.1).abs() < 1e-12);
        assert!((v.speed - 20.0f64.hypot(0.5)).abs() < 1e-12);
        assert!((v.beta - 0.5f64.atan2(20.0)).abs() < 1e-12);
        assert_eq!((v.length, v.width, v.lane), (4.8, 1.9, LANE_UNKNOWN));
        assert_eq!(v.header.frame_id, "map");
        // standstill noise backwards is standstill; reversing is not modelled
        o.twist.twist.linear = Vector3 {
            x: -0.05,
            y: 0.0,
            z: 0.0,
        };
        assert_eq!(ego_from_odometry(&o, dims).expect("still").speed, 0.0);
        o.twist.twist.linear.x = -2.0;
        assert_eq!(
            ego_from_odometry(&o, dims).map_err(|e| e.0).err(),
            Some(Rejection::Unsupported)
        );
        o.twist.twist.linear.x = f64::NAN;
        assert_eq!(
            ego_from_odometry(&o, dims).map_err(|e| e.0).err(),
            Some(Rejection::NonFinite)
        );
        o.twist.twist.linear.x = 1.0;
        o.pose.pose.orientation = Quaternion::default();
        assert_eq!(
            ego_from_odometry(&o, dims).map_err(|e| e.0).err(),
            Some(Rejection::Implausible)
        );
    }

    #[test]
    fn shapes_give_footprints() {
        let h = Header::default();
        let mut m = PredictedObjects {
            header: h,
            objects: vec![object(1, 50.0, 2.5, 20.0, bbox(4.5, 1.8))],
        };
        let mut cyl = object(2, 80.0, 7.5, 10.0, bbox(0.0, 0.0));
        cyl.shape.shape_type = Shape::CYLINDER;
        cyl.shape.dimensions.x = 0.6;
        m.objects.push(cyl);
        // a polygon 2 m ahead of the pose: the vehicle's centre moves there (heading 90 deg)
        let mut poly = object(3, 100.0, 12.5, 5.0, bbox(0.0, 0.0));
        poly.kinematics.initial_pose_with_covariance.pose =
            pose(100.0, 12.5, 0.5 * std::f64::consts::PI);
        poly.shape = Shape {
            shape_type: Shape::POLYGON,
            footprint: Polygon {
                points: [(0.0, -1.0), (4.0, -1.0), (4.0, 1.0), (0.0, 1.0)]
                    .iter()
                    .map(|&(x, y)| Point32 { x, y, z: 0.0 })
                    .collect(),
            },
            ..Default::default()
        };
        m.objects.push(poly);
        let c = from_predicted_objects(&m, 64);
        assert!(c.rejected.is_empty(), "{:?}", c.rejected);
        let dims: Vec<(f64, f64)> = c.vehicles.iter().map(|v| (v.length, v.width)).collect();
        assert_eq!(dims, [(4.5, 1.8), (0.6, 0.6), (4.0, 2.0)]);
        let p = &c.vehicles[2];
        assert!(
            (p.x - 100.0).abs() < 1e-9 && (p.y - 14.5).abs() < 1e-9,
            "{p:?}"
        );
        assert_eq!(c.vehicles[0].id, object_id(&Uuid { uuid: [1; 16] }));
        assert_ne!(c.vehicles[0].id, c.vehicles[1].id);
    }

    #[test]
    fn bad_objects_are_rejected_by_kind() {
        let mut nan = object(1, 10.0, 2.5, 20.0, bbox(4.5, 1.8));
        nan.shape.dimensions.x = f64::NAN;
        let mut unknown = object(2, 10.0, 2.5, 20.0, bbox(4.5, 1.8));
        unknown.shape.shape_type = 7;
        let mut line = object(3, 10.0, 2.5, 20.0, bbox(0.0, 0.0));
        line.shape.shape_type = Shape::POLYGON;
        let m = PredictedObjects {
            header: Header::default(),
            objects: vec![
                nan,
                unknown,
                line,
                object(4, 10.0, 2.5, 20.0, bbox(0.0, 1.8)),
            ],
        };
        let c = from_predicted_objects(&m, 64);
        let kinds: Vec<Rejection> = c.rejected.iter().map(|r| r.0).collect();
        assert_eq!(
            kinds,
            [
                Rejection::NonFinite,
                Rejection::Unsupported,
                Rejection::BadSize
            ]
        );
        // a zero-length box converts; the plausibility rules reject its size
        assert_eq!(c.vehicles.len(), 1);
        assert_eq!(c.vehicles[0].length, 0.0);
    }

    /// A path of `n + 1` poses from (x, y) at speed v, braking at `a`, every `dt_ns`.
    fn braking_path(x: f64, y: f64, v: f64, a: f64, n: usize, dt_ns: i64) -> WirePath {
        let dt = dt_ns as f64 * 1e-9;
        WirePath {
            path: (0..=n)
                .map(|k| {
                    let t = k as f64 * dt;
                    pose(x + v * t + 0.5 * a * t * t, y, 0.0)
                })
                .collect(),
            time_step: crate::ros::msgs::Duration {
                sec: dt_ns.div_euclid(1_000_000_000) as i32,
                nanosec: dt_ns.rem_euclid(1_000_000_000) as u32,
            },
            confidence: 0.6,
        }
    }

    #[test]
    fn the_most_confident_predicted_path_comes_with_its_vehicle() {
        let mut o = object(1, 50.0, 7.5, 20.0, bbox(4.5, 1.8));
        let mut sure = braking_path(50.0, 7.5, 20.0, -2.0, 8, 500_000_000);
        sure.confidence = 0.9;
        o.kinematics.predicted_paths =
            vec![braking_path(50.0, 7.5, 20.0, 0.0, 8, 500_000_000), sure];
        let bare = object(2, 80.0, 2.5, 20.0, bbox(4.5, 1.8));
        let m = PredictedObjects {
            header: Header::default(),
            objects: vec![o, bare],
        };
        let c = from_predicted_objects(&m, 64);
        assert!(
            c.rejected.is_empty() && c.path_rejections.is_empty(),
            "{c:?}"
        );
        assert_eq!(c.paths.len(), 2);
        let (id, path) = &c.paths[0];
        assert_eq!(*id, c.vehicles[0].id);
        let path = path.as_ref().expect("a path");
        assert_eq!(path.confidence(), f64::from(0.9f32));
        assert!((path.fitted_accel(20.0, 4.0) + 2.0).abs() < 1e-9);
        assert_eq!(c.paths[1], (c.vehicles[1].id, None));
    }

    #[test]
    fn unreadable_predicted_paths_are_rejected_and_the_vehicle_kept() {
        let with = |paths: Vec<WirePath>| {
            let mut o = object(1, 50.0, 7.5, 20.0, bbox(4.5, 1.8));
            o.kinematics.predicted_paths = paths;
            from_predicted_objects(
                &PredictedObjects {
                    header: Header::default(),
                    objects: vec![o],
                },
                64,
            )
        };
        let good = braking_path(50.0, 7.5, 20.0, 0.0, 8, 500_000_000);
        let mut nan = good.clone();
        nan.path[3].position.x = f64::NAN;
        let mut unsure = good.clone();
        unsure.confidence = f32::NAN;
        let mut overlong = good.clone();
        overlong.time_step.nanosec = 1_500_000_000;
        for (bad, says) in [
            (
                braking_path(50.0, 7.5, 20.0, 0.0, 8, -500_000_000),
                "time_step",
            ),
            (braking_path(50.0, 7.5, 20.0, 0.0, 8, 0), "time_step"),
            (overlong, "time_step"),
            (nan, "not finite"),
            (unsure, "confidence"),
            (
                braking_path(50.0, 7.5, 20.0, 0.0, 600, 10_000_000),
                "more than",
            ),
        ] {
            let c = with(vec![good.clone(), bad]);
            assert_eq!(c.vehicles.len(), 1, "the vehicle stays: {c:?}");
            assert_eq!(c.paths, vec![(c.vehicles[0].id, None)]);
            assert_eq!(c.path_rejections.len(), 1, "{c:?}");
            assert!(
                c.path_rejections[0].contains(says),
                "{:?}",
                c.path_rejections
            );
        }
        let c = with(vec![good; 17]);
        assert!(c.path_rejections[0].contains("17 predicted paths"), "{c:?}");
    }

    #[test]
    fn a_hundred_thousand_objects_are_rejected_whole() {
        let m = TrackedObjects {
            header: Header::default(),
            objects: vec![TrackedObject::default(); 100_000],
        };
        let c = from_tracked_objects(&m, 64);
        assert_eq!((c.received, c.vehicles.len()), (100_000, 0));
        assert_eq!(c.rejected.len(), 100_000);
        assert!(c.rejected.iter().all(|r| r.0 == Rejection::Oversized));
    }

    #[test]
    fn tracked_orientation_up_to_sign_follows_the_motion() {
        let mut o = TrackedObject {
            object_id: Uuid { uuid: [9; 16] },
            shape: bbox(4.0, 2.0),
            ..Default::default()
        };
        o.kinematics.pose_with_covariance.pose = pose(30.0, 2.5, 0.0);
        o.kinematics.twist_with_covariance.twist.linear.x = -15.0;
        o.kinematics.orientation_availability = TrackedObjectKinematics::SIGN_UNKNOWN;
        let m = TrackedObjects {
            header: Header::default(),
            objects: vec![o.clone()],
        };
        let v = &from_tracked_objects(&m, 64).vehicles[0];
        assert!(
            (v.phi.abs() - std::f64::consts::PI).abs() < 1e-9,
            "{}",
            v.phi
        );
        assert!((v.speed - 15.0).abs() < 1e-12);
        o.kinematics.orientation_availability = TrackedObjectKinematics::UNAVAILABLE;
        let m = TrackedObjects {
            header: Header::default(),
            objects: vec![o],
        };
        assert_eq!(
            from_tracked_objects(&m, 64).rejected[0].0,
            Rejection::Unsupported
        );
    }
}
