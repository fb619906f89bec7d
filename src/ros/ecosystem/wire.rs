//! Wire types of the ecosystem's messages the planner reads and writes besides `pgame_msgs`:
//! serde structs that mirror the upstream `.msg` files field for field (CDR is positional).
//!
//! The `.msg` texts are copies in `launch_scripts/msg_std/`, taken from:
//! - `nav_msgs`, `geometry_msgs`: ros2/common_interfaces, branch `jazzy` (5.3.5, commit
//!   5283bd97b335);
//! - `unique_identifier_msgs`: ros2/unique_identifier_msgs, branch `jazzy` (2.5.0, commit
//!   ced22ce6e0d1);
//! - `autoware_perception_msgs`, `autoware_planning_msgs`, `autoware_control_msgs`:
//!   autowarefoundation/autoware_msgs, tag `1.12.0` (commit 7025d8f7df0e).
//!
//! `tests/ros_msg_layout.rs` checks the field order against those files and
//! `tests/python/test_ecosystem.py` the values on the wire against an independent peer.

use serde::de::{self, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::ros::msgs::{Duration, Header, Pose, RosMessage, Time, Vector3};

macro_rules! ros_message {
    ($t:ty, $pkg:literal, $name:literal) => {
        impl RosMessage for $t {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = $name;
        }
    };
}

/// `float64[36]`: a row-major 6x6 covariance. CDR writes a fixed array as its elements
/// without a length, which is serde's tuple; serde's own array impls stop at 32 elements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Covariance(pub [f64; 36]);

impl Default for Covariance {
    fn default() -> Self {
        Covariance([0.0; 36])
    }
}

impl Serialize for Covariance {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(36)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Covariance;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("36 float64")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance, A::Error> {
                let mut out = [0.0; 36];
                for (i, slot) in out.iter_mut().enumerate() {
                    *slot = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(i, &self))?;
                }
                Ok(Covariance(out))
            }
        }
        d.deserialize_tuple(36, V)
    }
}

// ---------------------------------------------------------------------------------------
// geometry_msgs, nav_msgs, unique_identifier_msgs

/// `geometry_msgs/msg/PoseWithCovariance`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseWithCovariance {
    pub pose: Pose,
    pub covariance: Covariance,
}
ros_message!(PoseWithCovariance, "geometry_msgs", "PoseWithCovariance");

/// `geometry_msgs/msg/Twist`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Twist {
    pub linear: Vector3,
    pub angular: Vector3,
}
ros_message!(Twist, "geometry_msgs", "Twist");

/// `geometry_msgs/msg/TwistWithCovariance`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TwistWithCovariance {
    pub twist: Twist,
    pub covariance: Covariance,
}
ros_message!(TwistWithCovariance, "geometry_msgs", "TwistWithCovariance");

/// `geometry_msgs/msg/Accel`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Accel {
    pub linear: Vector3,
    pub angular: Vector3,
}
ros_message!(Accel, "geometry_msgs", "Accel");

/// `geometry_msgs/msg/AccelWithCovariance`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AccelWithCovariance {
    pub accel: Accel,
    pub covariance: Covariance,
}
ros_message!(AccelWithCovariance, "geometry_msgs", "AccelWithCovariance");

/// `geometry_msgs/msg/Point32`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Point32 {
    pub x: f32,
    pub y: f32,
    pub z: f32,
}
ros_message!(Point32, "geometry_msgs", "Point32");

/// `geometry_msgs/msg/Polygon`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Polygon {
    pub points: Vec<Point32>,
}
ros_message!(Polygon, "geometry_msgs", "Polygon");

/// `nav_msgs/msg/Odometry`: the pose in `header.frame_id`, the twist in `child_frame_id`
/// (the vehicle's own frame: `linear.x` forward, `linear.y` to the left).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    pub pose: PoseWithCovariance,
    pub twist: TwistWithCovariance,
}
ros_message!(Odometry, "nav_msgs", "Odometry");

/// `unique_identifier_msgs/msg/UUID` (`uint8[16]`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Uuid {
    pub uuid: [u8; 16],
}
ros_message!(Uuid, "unique_identifier_msgs", "UUID");

// ---------------------------------------------------------------------------------------
// autoware_perception_msgs

/// `autoware_perception_msgs/msg/ObjectClassification`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ObjectClassification {
    pub label: u8,
    pub probability: f32,
}
ros_message!(
    ObjectClassification,
    "autoware_perception_msgs",
    "ObjectClassification"
);

impl ObjectClassification {
    pub const UNKNOWN: u8 = 0;
    pub const CAR: u8 = 1;
    pub const TRUCK: u8 = 2;
    pub const BUS: u8 = 3;
    pub const TRAILER: u8 = 4;
    pub const MOTORCYCLE: u8 = 5;
    pub const BICYCLE: u8 = 6;
    pub const PEDESTRIAN: u8 = 7;
    pub const ANIMAL: u8 = 8;
    pub const HAZARD: u8 = 9;
    pub const OVER_DRIVABLE: u8 = 10;
    pub const UNDER_DRIVABLE: u8 = 11;
}

/// `autoware_perception_msgs/msg/Shape`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Shape {
    /// `BOUNDING_BOX`, `CYLINDER` or `POLYGON`.
    #[serde(rename = "type")]
    pub shape_type: u8,
    /// The base polygon in the object's frame (`POLYGON`).
    pub footprint: Polygon,
    /// \[m\] `BOUNDING_BOX`: length, width, height; `CYLINDER`: diameter, diameter, height.
    pub dimensions: Vector3,
}
ros_message!(Shape, "autoware_perception_msgs", "Shape");

impl Shape {
    pub const BOUNDING_BOX: u8 = 0;
    pub const CYLINDER: u8 = 1;
    pub const POLYGON: u8 = 2;
}

/// `autoware_perception_msgs/msg/PredictedPath`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictedPath {
    pub path: Vec<Pose>,
    pub time_step: Duration,
    pub confidence: f32,
}
ros_message!(PredictedPath, "autoware_perception_msgs", "PredictedPath");

/// `autoware_perception_msgs/msg/PredictedObjectKinematics`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictedObjectKinematics {
    pub initial_pose_with_covariance: PoseWithCovariance,
    pub initial_twist_with_covariance: TwistWithCovariance,
    pub initial_acceleration_with_covariance: AccelWithCovariance,
    pub predicted_paths: Vec<PredictedPath>,
}
ros_message!(
    PredictedObjectKinematics,
    "autoware_perception_msgs",
    "PredictedObjectKinematics"
);

/// `autoware_perception_msgs/msg/PredictedObject`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictedObject {
    pub object_id: Uuid,
    pub existence_probability: f32,
    pub classification: Vec<ObjectClassification>,
    pub kinematics: PredictedObjectKinematics,
    pub shape: Shape,
}
ros_message!(
    PredictedObject,
    "autoware_perception_msgs",
    "PredictedObject"
);

/// `autoware_perception_msgs/msg/PredictedObjects`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictedObjects {
    pub header: Header,
    pub objects: Vec<PredictedObject>,
}
ros_message!(
    PredictedObjects,
    "autoware_perception_msgs",
    "PredictedObjects"
);

/// `autoware_perception_msgs/msg/TrackedObjectKinematics`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackedObjectKinematics {
    pub pose_with_covariance: PoseWithCovariance,
    pub twist_with_covariance: TwistWithCovariance,
    pub acceleration_with_covariance: AccelWithCovariance,
    /// `UNAVAILABLE`, `SIGN_UNKNOWN` or `AVAILABLE`.
    pub orientation_availability: u8,
    pub is_stationary: bool,
}
ros_message!(
    TrackedObjectKinematics,
    "autoware_perception_msgs",
    "TrackedObjectKinematics"
);

impl TrackedObjectKinematics {
    pub const UNAVAILABLE: u8 = 0;
    pub const SIGN_UNKNOWN: u8 = 1;
    pub const AVAILABLE: u8 = 2;
}

/// `autoware_perception_msgs/msg/TrackedObject`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackedObject {
    pub object_id: Uuid,
    pub existence_probability: f32,
    pub classification: Vec<ObjectClassification>,
    pub kinematics: TrackedObjectKinematics,
    pub shape: Shape,
}
ros_message!(TrackedObject, "autoware_perception_msgs", "TrackedObject");

/// `autoware_perception_msgs/msg/TrackedObjects`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackedObjects {
    pub header: Header,
    pub objects: Vec<TrackedObject>,
}
ros_message!(TrackedObjects, "autoware_perception_msgs", "TrackedObjects");

// ---------------------------------------------------------------------------------------
// autoware_planning_msgs, autoware_control_msgs

/// `autoware_planning_msgs/msg/TrajectoryPoint`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryPoint {
    pub time_from_start: Duration,
    pub pose: Pose,
    pub longitudinal_velocity_mps: f32,
    pub lateral_velocity_mps: f32,
    pub acceleration_mps2: f32,
    pub heading_rate_rps: f32,
    pub front_wheel_angle_rad: f32,
    pub rear_wheel_angle_rad: f32,
}
ros_message!(TrajectoryPoint, "autoware_planning_msgs", "TrajectoryPoint");

/// `autoware_planning_msgs/msg/Trajectory`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    pub header: Header,
    pub points: Vec<TrajectoryPoint>,
}
ros_message!(Trajectory, "autoware_planning_msgs", "Trajectory");

/// `autoware_control_msgs/msg/Lateral`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Lateral {
    pub stamp: Time,
    pub control_time: Time,
    pub steering_tire_angle: f32,
    pub steering_tire_rotation_rate: f32,
    pub is_defined_steering_tire_rotation_rate: bool,
}
ros_message!(Lateral, "autoware_control_msgs", "Lateral");

/// `autoware_control_msgs/msg/Longitudinal`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Longitudinal {
    pub stamp: Time,
    pub control_time: Time,
    pub velocity: f32,
    pub acceleration: f32,
    pub jerk: f32,
    pub is_defined_acceleration: bool,
    pub is_defined_jerk: bool,
}
ros_message!(Longitudinal, "autoware_control_msgs", "Longitudinal");

/// `autoware_control_msgs/msg/Control`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Control {
    pub stamp: Time,
    pub control_time: Time,
    pub lateral: Lateral,
    pub longitudinal: Longitudinal,
}
ros_message!(Control, "autoware_control_msgs", "Control");

#[cfg(test)]
mod tests {
    use super::*;
    use ros2_client::dds::rustdds::{serialization, RepresentationIdentifier};

    fn cdr<T: Serialize>(v: &T) -> Vec<u8> {
        let mut b = Vec::new();
        serialization::to_writer_with_rep_id(&mut b, v, RepresentationIdentifier::CDR_LE)
            .expect("cdr");
        b
    }

    #[test]
    fn fixed_arrays_have_no_length_prefix() {
        // UUID: 16 bytes, nothing else.
        let u = Uuid { uuid: [7; 16] };
        assert_eq!(cdr(&u), vec![7; 16]);
        // PoseWithCovariance: 7 + 36 float64, no length between them.
        let mut p = PoseWithCovariance::default();
        p.covariance.0[35] = 2.5;
        let b = cdr(&p);
        assert_eq!(b.len(), (7 + 36) * 8);
        assert_eq!(
            f64::from_le_bytes(b[b.len() - 8..].try_into().expect("8")),
            2.5
        );
    }

    #[test]
    fn odometry_round_trips_through_cdr() {
        let mut o = Odometry {
            header: Header::new(Time { sec: 3, nanosec: 4 }, "map"),
            child_frame_id: "base_link".into(),
            ..Default::default()
        };
        o.pose.covariance.0[0] = 0.1;
        o.twist.twist.linear.x = 12.0;
        let b = cdr(&o);
        let (back, _): (Odometry, usize) =
            serialization::deserialize_from_cdr_with_rep_id(&b, RepresentationIdentifier::CDR_LE)
                .expect("decode");
        assert_eq!(back, o);
        // a short buffer is an error, not a panic
        assert!(serialization::deserialize_from_cdr_with_rep_id::<Odometry>(
            &b[..b.len() - 9],
            RepresentationIdentifier::CDR_LE
        )
        .is_err());
    }
}
