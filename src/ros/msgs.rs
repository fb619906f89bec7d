//! Wire types: serde structs that mirror ROS 2 `.msg` definitions field for field.
//!
//! CDR serialisation follows field order, so the order and the primitive types here must
//! match the `.msg` files exactly (`msg/msg/*.msg` for `pgame_msgs`, the upstream ROS 2
//! definitions for the standard types). The wire round-trip test (`tests/python`) checks
//! every type against an independent Cyclone DDS peer whose types are generated from the
//! same `.msg` text.

use serde::{Deserialize, Serialize};

/// A ROS 2 message type: its package and name, from which the DDS type name derives.
pub trait RosMessage:
    Serialize + for<'de> Deserialize<'de> + Clone + std::fmt::Debug + Send + 'static
{
    /// ROS package, e.g. `"pgame_msgs"`.
    const PACKAGE: &'static str;
    /// Message name, e.g. `"VehicleState"`.
    const NAME: &'static str;

    /// ROS 2 type name as `ros2 topic` prints it: `pkg/msg/Type`.
    fn ros_type() -> String {
        format!("{}/msg/{}", Self::PACKAGE, Self::NAME)
    }

    /// DDS type name used on the wire: `pkg::msg::dds_::Type_`.
    fn dds_type() -> String {
        format!("{}::msg::dds_::{}_", Self::PACKAGE, Self::NAME)
    }
}

macro_rules! ros_message {
    ($t:ty, $pkg:literal, $name:literal) => {
        impl RosMessage for $t {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = $name;
        }
    };
}

// ---------------------------------------------------------------------------------------
// builtin_interfaces, std_msgs, rosgraph_msgs

/// `builtin_interfaces/msg/Time`: seconds and nanoseconds since the epoch (or since the
/// start of simulation when the clock is simulated).
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize,
)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Time, "builtin_interfaces", "Time");

impl Time {
    /// From nanoseconds; saturates outside the `i32` seconds range, negative clamps to 0.
    pub fn from_nanos(nanos: i64) -> Self {
        let nanos = nanos.max(0);
        let sec = nanos / 1_000_000_000;
        let nanosec = (nanos % 1_000_000_000) as u32;
        if sec > i64::from(i32::MAX) {
            Time {
                sec: i32::MAX,
                nanosec: 999_999_999,
            }
        } else {
            Time {
                sec: sec as i32,
                nanosec,
            }
        }
    }

    /// From seconds (non-finite or negative gives 0).
    pub fn from_secs_f64(secs: f64) -> Self {
        if secs.is_finite() && secs > 0.0 {
            Self::from_nanos((secs * 1e9).round().min(i64::MAX as f64) as i64)
        } else {
            Time::default()
        }
    }

    /// Nanoseconds since the epoch (a negative `sec` from a peer is kept as is).
    pub fn to_nanos(self) -> i64 {
        i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec.min(999_999_999))
    }

    /// Seconds as `f64`.
    pub fn to_secs_f64(self) -> f64 {
        self.to_nanos() as f64 * 1e-9
    }
}

/// `std_msgs/msg/Header`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}
ros_message!(Header, "std_msgs", "Header");

impl Header {
    pub fn new(stamp: Time, frame_id: &str) -> Self {
        Header {
            stamp,
            frame_id: frame_id.to_string(),
        }
    }
}

/// `rosgraph_msgs/msg/Clock`: the simulated time, published on `/clock`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clock {
    pub clock: Time,
}
ros_message!(Clock, "rosgraph_msgs", "Clock");

// ---------------------------------------------------------------------------------------
// ackermann_msgs

/// `ackermann_msgs/msg/AckermannDrive` (all `float32`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AckermannDrive {
    /// \[rad\] desired front wheel steering angle, positive left.
    pub steering_angle: f32,
    /// [rad/s] desired steering rate; 0 = as fast as possible.
    pub steering_angle_velocity: f32,
    /// [m/s] desired forward speed.
    pub speed: f32,
    /// [m/s^2] desired acceleration.
    pub acceleration: f32,
    /// [m/s^3] desired jerk; 0 = as fast as possible.
    pub jerk: f32,
}
ros_message!(AckermannDrive, "ackermann_msgs", "AckermannDrive");

/// `ackermann_msgs/msg/AckermannDriveStamped`: the planner's command on `/ego/command`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AckermannDriveStamped {
    pub header: Header,
    pub drive: AckermannDrive,
}
ros_message!(
    AckermannDriveStamped,
    "ackermann_msgs",
    "AckermannDriveStamped"
);

// ---------------------------------------------------------------------------------------
// diagnostic_msgs

/// `diagnostic_msgs/msg/KeyValue`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}
ros_message!(KeyValue, "diagnostic_msgs", "KeyValue");

impl KeyValue {
    pub fn new(key: &str, value: impl ToString) -> Self {
        KeyValue {
            key: key.to_string(),
            value: value.to_string(),
        }
    }
}

/// `diagnostic_msgs/msg/DiagnosticStatus`. `level` is a `byte` (u8): see the `LEVEL_*`
/// constants.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct DiagnosticStatus {
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<KeyValue>,
}
ros_message!(DiagnosticStatus, "diagnostic_msgs", "DiagnosticStatus");

impl DiagnosticStatus {
    pub const LEVEL_OK: u8 = 0;
    pub const LEVEL_WARN: u8 = 1;
    pub const LEVEL_ERROR: u8 = 2;
    pub const LEVEL_STALE: u8 = 3;
}

/// `diagnostic_msgs/msg/DiagnosticArray`, published on `/diagnostics`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct DiagnosticArray {
    pub header: Header,
    pub status: Vec<DiagnosticStatus>,
}
ros_message!(DiagnosticArray, "diagnostic_msgs", "DiagnosticArray");

// ---------------------------------------------------------------------------------------
// pgame_msgs (msg/msg/*.msg)

/// `pgame_msgs/msg/VehicleState`. See `msg/msg/VehicleState.msg` for frames and units.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleState {
    pub header: Header,
    pub id: u32,
    /// \[m\]
    pub x: f64,
    /// \[m\]
    pub y: f64,
    /// [m/s]
    pub speed: f64,
    /// \[rad\] heading
    pub phi: f64,
    /// \[rad\] slip angle
    pub beta: f64,
    /// \[m\]
    pub length: f64,
    /// \[m\]
    pub width: f64,
    /// Lane index from the right, or [`VehicleState::LANE_UNKNOWN`].
    pub lane: i32,
    /// Intersection route name; empty = none.
    pub route: String,
    /// \[m\] station along `route` if known (see the `.msg`).
    pub station: f64,
    /// [m/s] NaN or 0 = unknown.
    pub desired_speed: f64,
}
ros_message!(VehicleState, "pgame_msgs", "VehicleState");

impl VehicleState {
    pub const LANE_UNKNOWN: i32 = -1;

    /// The desired speed if the sender knew it (finite and > 0).
    pub fn known_desired_speed(&self) -> Option<f64> {
        (self.desired_speed.is_finite() && self.desired_speed > 0.0).then_some(self.desired_speed)
    }

    /// The footprint the sender gives (finite and > 0), each dimension defaulting to the
    /// standard car's where it is missing.
    pub fn footprint(&self) -> crate::game::BoxDims {
        let d = crate::game::BoxDims::default();
        let known = |x: f64, default: f64| if x.is_finite() && x > 0.0 { x } else { default };
        crate::game::BoxDims {
            length: known(self.length, d.length),
            width: known(self.width, d.width),
        }
    }
}

/// `pgame_msgs/msg/VehicleStateArray`, published on `/traffic/vehicles`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleStateArray {
    pub header: Header,
    pub vehicles: Vec<VehicleState>,
}
ros_message!(VehicleStateArray, "pgame_msgs", "VehicleStateArray");

/// `pgame_msgs/msg/PredictedTrajectory`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PredictedTrajectory {
    pub id: u32,
    /// [m/s^2]
    pub acceleration: f64,
    /// `LANE_CHANGE_*`
    pub lane_change: i8,
    /// \[s\]
    pub dt: f64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub speed: Vec<f64>,
    pub phi: Vec<f64>,
}
ros_message!(PredictedTrajectory, "pgame_msgs", "PredictedTrajectory");

impl PredictedTrajectory {
    pub const LANE_CHANGE_RIGHT: i8 = -1;
    pub const LANE_CHANGE_KEEP: i8 = 0;
    pub const LANE_CHANGE_LEFT: i8 = 1;
}

/// `pgame_msgs/msg/VehicleBelief`: the planner's belief about one other vehicle.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleBelief {
    pub id: u32,
    pub p_player: f64,
    pub p_follower: f64,
    pub p_constant_speed: f64,
    /// Follows the predicted path a perception stack gave (0 without one).
    pub p_predicted_path: f64,
    /// `player`, `follower`, `constant_speed` or `predicted_path`.
    pub most_likely: String,
    /// [m/s]
    pub desired_speed: f64,
    pub updates: u32,
    /// Held to its prediction in this decision's game.
    pub predicted: bool,
    /// Trusted to play ([`crate::planner::beliefs::Belief::trusted`]): the intersection envelope's
    /// crossing rule gives it the players' shorter acceleration time.
    pub trusted: bool,
}
ros_message!(VehicleBelief, "pgame_msgs", "VehicleBelief");

/// `pgame_msgs/msg/PlannerStatus`, published on `/planner/status`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlannerStatus {
    pub header: Header,
    pub decision: u64,
    pub manoeuvre: String,
    /// [m/s^2]
    pub acceleration: f64,
    /// \[rad\]
    pub steering_angle: f64,
    pub lane_change: i8,
    pub solver: String,
    pub solver_status: String,
    pub potential: f64,
    pub ne_gap: f64,
    /// \[s\]
    pub solve_time: f64,
    /// \[s\]
    pub time_budget: f64,
    pub num_agents: u32,
    pub iterations: u32,
    /// The solver stopped at the time budget (best solution so far).
    pub budget_exceeded: bool,
    /// `potential - proven lower bound` (0 = proven optimal, inf = no bound, NaN = fallback).
    pub optimality_gap: f64,
    pub fallback: bool,
    pub fallback_reason: String,
    pub rejected_vehicles: u64,
    pub deadline_overruns: u64,
    /// Highway: the lane the decision drives to (0 = rightmost), [`PlannerStatus::NO_LANE`]
    /// on routes.
    pub target_lane: i32,
    /// Intersection: the ego's route; empty on highways.
    pub route: String,
    /// [m/s] the speed the ego's game tracks (its desired speed); NaN on fallback.
    pub reference_speed: f64,
    /// The safety envelope removed some of the ego's actions.
    pub envelope_bound: bool,
    /// The vehicles whose presence removed them, nearest cause first.
    pub envelope_binding_ids: Vec<u32>,
    /// The rule of each binding vehicle (same order).
    pub envelope_rules: Vec<String>,
    /// Beliefs about the other vehicles in the scene (empty without intentions).
    pub beliefs: Vec<VehicleBelief>,
    pub predictions: Vec<PredictedTrajectory>,
    /// The inputs the decision was taken from: `"ego: <type> on <topic>; objects: ...; <reliability>"`.
    pub inputs: String,
    /// Sim time: the inputs whose sample of this instant had not come when the bounded wait
    /// ended (`"ego"`, `"objects"`); empty when all came.
    pub late_inputs: Vec<String>,
}
ros_message!(PlannerStatus, "pgame_msgs", "PlannerStatus");

impl PlannerStatus {
    pub const NO_LANE: i32 = -1;
}

// ---------------------------------------------------------------------------------------
// geometry_msgs, nav_msgs

/// `geometry_msgs/msg/Point`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
ros_message!(Point, "geometry_msgs", "Point");

/// `geometry_msgs/msg/Quaternion`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}
ros_message!(Quaternion, "geometry_msgs", "Quaternion");

impl Quaternion {
    /// A rotation by `yaw` (rad) about +z.
    pub fn from_yaw(yaw: f64) -> Self {
        let (s, c) = (0.5 * yaw).sin_cos();
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }
    }
}

/// `geometry_msgs/msg/Pose`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub position: Point,
    pub orientation: Quaternion,
}
ros_message!(Pose, "geometry_msgs", "Pose");

/// `geometry_msgs/msg/PoseStamped`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseStamped {
    pub header: Header,
    pub pose: Pose,
}
ros_message!(PoseStamped, "geometry_msgs", "PoseStamped");

/// `nav_msgs/msg/Path`: the ego's planned path on `/planner/path`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Path {
    pub header: Header,
    pub poses: Vec<PoseStamped>,
}
ros_message!(Path, "nav_msgs", "Path");

// ---------------------------------------------------------------------------------------
// visualization_msgs (and the types its Marker uses), the Jazzy layout

/// `builtin_interfaces/msg/Duration`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Duration, "builtin_interfaces", "Duration");

/// `geometry_msgs/msg/Vector3`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}
ros_message!(Vector3, "geometry_msgs", "Vector3");

/// `std_msgs/msg/ColorRGBA` (each in [0, 1]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ColorRGBA {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}
ros_message!(ColorRGBA, "std_msgs", "ColorRGBA");

/// `sensor_msgs/msg/CompressedImage`: only inside [`Marker::texture`] here (left empty).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CompressedImage {
    pub header: Header,
    pub format: String,
    pub data: Vec<u8>,
}
ros_message!(CompressedImage, "sensor_msgs", "CompressedImage");

/// `visualization_msgs/msg/UVCoordinate`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UVCoordinate {
    pub u: f32,
    pub v: f32,
}
ros_message!(UVCoordinate, "visualization_msgs", "UVCoordinate");

/// `visualization_msgs/msg/MeshFile`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MeshFile {
    pub filename: String,
    pub data: Vec<u8>,
}
ros_message!(MeshFile, "visualization_msgs", "MeshFile");

/// `visualization_msgs/msg/Marker` as Jazzy defines it: the texture and mesh fields
/// (added after Foxy) sit between `colors` and `text` and before `mesh_use_embedded_materials`;
/// a reader with the older layout would misread everything from `texture_resource` on.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    pub header: Header,
    pub ns: String,
    pub id: i32,
    /// `ARROW` .. `ARROW_STRIP`.
    #[serde(rename = "type")]
    pub marker_type: i32,
    /// `ADD`, `DELETE`, `DELETEALL`.
    pub action: i32,
    pub pose: Pose,
    pub scale: Vector3,
    pub color: ColorRGBA,
    /// 0 = until replaced or deleted.
    pub lifetime: Duration,
    pub frame_locked: bool,
    pub points: Vec<Point>,
    pub colors: Vec<ColorRGBA>,
    pub texture_resource: String,
    pub texture: CompressedImage,
    pub uv_coordinates: Vec<UVCoordinate>,
    pub text: String,
    pub mesh_resource: String,
    pub mesh_file: MeshFile,
    pub mesh_use_embedded_materials: bool,
}
ros_message!(Marker, "visualization_msgs", "Marker");

impl Marker {
    pub const ARROW: i32 = 0;
    pub const CUBE: i32 = 1;
    pub const SPHERE: i32 = 2;
    pub const CYLINDER: i32 = 3;
    pub const LINE_STRIP: i32 = 4;
    pub const LINE_LIST: i32 = 5;
    pub const CUBE_LIST: i32 = 6;
    pub const SPHERE_LIST: i32 = 7;
    pub const POINTS: i32 = 8;
    pub const TEXT_VIEW_FACING: i32 = 9;
    pub const MESH_RESOURCE: i32 = 10;
    pub const TRIANGLE_LIST: i32 = 11;
    pub const ARROW_STRIP: i32 = 12;

    pub const ADD: i32 = 0;
    pub const MODIFY: i32 = 0;
    pub const DELETE: i32 = 2;
    pub const DELETEALL: i32 = 3;
}

/// `visualization_msgs/msg/MarkerArray`, published on `/planner/markers`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MarkerArray {
    pub markers: Vec<Marker>,
}
ros_message!(MarkerArray, "visualization_msgs", "MarkerArray");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dds_names_follow_ros2_convention() {
        assert_eq!(
            VehicleState::dds_type(),
            "pgame_msgs::msg::dds_::VehicleState_"
        );
        assert_eq!(
            AckermannDriveStamped::ros_type(),
            "ackermann_msgs/msg/AckermannDriveStamped"
        );
        assert_eq!(Clock::dds_type(), "rosgraph_msgs::msg::dds_::Clock_");
    }

    #[test]
    fn time_conversions() {
        let t = Time::from_secs_f64(12.25);
        assert_eq!(
            t,
            Time {
                sec: 12,
                nanosec: 250_000_000
            }
        );
        assert_eq!(t.to_nanos(), 12_250_000_000);
        assert_eq!(Time::from_secs_f64(f64::NAN), Time::default());
        assert_eq!(Time::from_nanos(-5), Time::default());
        assert_eq!(Time::from_nanos(i64::MAX).sec, i32::MAX);
    }

    #[test]
    fn unknown_desired_speed() {
        let mut v = VehicleState {
            desired_speed: f64::NAN,
            ..Default::default()
        };
        assert_eq!(v.known_desired_speed(), None);
        v.desired_speed = 0.0;
        assert_eq!(v.known_desired_speed(), None);
        v.desired_speed = 25.0;
        assert_eq!(v.known_desired_speed(), Some(25.0));
    }
    #[test]
    fn marker_cdr_follows_the_jazzy_field_order() {
        use ros2_client::dds::rustdds::{serialization, RepresentationIdentifier};
        let m = Marker {
            header: Header::new(Time { sec: 1, nanosec: 2 }, "r"),
            ns: "n".into(),
            id: 7,
            marker_type: Marker::CUBE,
            action: Marker::ADD,
            text: "t".into(),
            mesh_use_embedded_materials: true,
            ..Default::default()
        };
        let mut b = Vec::new();
        serialization::to_writer_with_rep_id(&mut b, &m, RepresentationIdentifier::CDR_LE)
            .expect("cdr");
        let u32_at = |o: usize| u32::from_le_bytes(b[o..o + 4].try_into().expect("4 bytes"));
        // header: stamp (8), frame_id "r" (len 4 + 2 bytes, padded to 16); ns "n" at 16..22.
        assert_eq!((u32_at(0), u32_at(4), u32_at(8)), (1, 2, 2));
        assert_eq!((u32_at(16), b[20]), (2, b'n'));
        // id, type, action at 24, 28, 32; pose (7 f64) from 40 (8-aligned), scale 96..120,
        // color 120..136, lifetime 136..144, frame_locked at 144, points length at 148.
        assert_eq!((u32_at(24), u32_at(28), u32_at(32)), (7, 1, 0));
        assert_eq!(f64::from_le_bytes(b[88..96].try_into().expect("8")), 0.0);
        assert_eq!((b[144], u32_at(148), u32_at(152)), (0, 0, 0));
        // texture_resource "" at 156; texture: stamp 164..172, frame_id "" 172..177,
        // format "" 180..185, data [] 188..192; uv_coordinates [] 192; text "t" 196..202.
        assert_eq!((u32_at(156), u32_at(188), u32_at(192)), (1, 0, 0));
        assert_eq!((u32_at(196), b[200]), (2, b't'));
        // mesh_resource "" 204..209; mesh_file: filename "" 212..217, data [] 220..224;
        // mesh_use_embedded_materials last.
        assert_eq!((u32_at(204), u32_at(212), u32_at(220)), (1, 1, 0));
        assert_eq!((b.len(), b[224]), (225, 1));
    }
}
