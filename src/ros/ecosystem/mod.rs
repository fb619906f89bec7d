//! The ecosystem's messages, beside the native interface (`pgame_msgs`): the ego from
//! `nav_msgs/Odometry`, the others from `autoware_perception_msgs/PredictedObjects` or
//! `TrackedObjects` (`input.ego`, `input.objects`), and the plan out as an
//! `autoware_planning_msgs/Trajectory` (and, with `output.control`, each command as an
//! `autoware_control_msgs/Control`).
//!
//! | file | what lives there |
//! |---|---|
//! | `wire.rs` | the wire types, field for field as the upstream `.msg` files |
//! | `inputs.rs` | odometry and objects read as the planner's vehicle states, or typed rejections |
//! | `outputs.rs` | the plan as a `Trajectory`, a command as a `Control` |

pub mod inputs;
pub mod outputs;
pub mod wire;

/// Where the ego state comes from (`input.ego`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EgoSource {
    /// `pgame_msgs/VehicleState` on `ego/state`.
    Pgame,
    /// `nav_msgs/Odometry` on `localization/kinematic_state` (Autoware's topic).
    Odometry,
}

/// Where the other vehicles come from (`input.objects`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectsSource {
    /// `pgame_msgs/VehicleStateArray` on `traffic/vehicles`.
    Pgame,
    /// `autoware_perception_msgs/PredictedObjects` on `perception/object_recognition/objects`.
    PredictedObjects,
    /// `autoware_perception_msgs/TrackedObjects` on
    /// `perception/object_recognition/tracking/objects`.
    TrackedObjects,
}

impl EgoSource {
    /// The values `input.ego` takes.
    pub const NAMES: [&'static str; 2] = ["pgame", "odometry"];

    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "pgame" => Some(EgoSource::Pgame),
            "odometry" => Some(EgoSource::Odometry),
            _ => None,
        }
    }

    /// The topic it is read from (relative: a namespace moves it; remappable).
    pub fn topic(self) -> &'static str {
        match self {
            EgoSource::Pgame => "ego/state",
            EgoSource::Odometry => "localization/kinematic_state",
        }
    }

    pub fn ros_type(self) -> &'static str {
        match self {
            EgoSource::Pgame => "pgame_msgs/msg/VehicleState",
            EgoSource::Odometry => "nav_msgs/msg/Odometry",
        }
    }
}

impl ObjectsSource {
    /// The values `input.objects` takes.
    pub const NAMES: [&'static str; 3] = ["pgame", "predicted_objects", "tracked_objects"];

    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "pgame" => Some(ObjectsSource::Pgame),
            "predicted_objects" => Some(ObjectsSource::PredictedObjects),
            "tracked_objects" => Some(ObjectsSource::TrackedObjects),
            _ => None,
        }
    }

    /// The topic it is read from (relative: a namespace moves it; remappable).
    pub fn topic(self) -> &'static str {
        match self {
            ObjectsSource::Pgame => "traffic/vehicles",
            ObjectsSource::PredictedObjects => "perception/object_recognition/objects",
            ObjectsSource::TrackedObjects => "perception/object_recognition/tracking/objects",
        }
    }

    pub fn ros_type(self) -> &'static str {
        match self {
            ObjectsSource::Pgame => "pgame_msgs/msg/VehicleStateArray",
            ObjectsSource::PredictedObjects => "autoware_perception_msgs/msg/PredictedObjects",
            ObjectsSource::TrackedObjects => "autoware_perception_msgs/msg/TrackedObjects",
        }
    }
}

/// The topic of the plan as a `Trajectory`.
pub const TRAJECTORY_TOPIC: &str = "planner/trajectory";
/// The topic of the commands as `Control` (Autoware's vehicle interface reads it).
pub const CONTROL_TOPIC: &str = "control/command/control_cmd";
