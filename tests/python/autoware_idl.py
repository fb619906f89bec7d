"""The ecosystem's messages for the independent peer, typed by hand from the upstream
`.msg` files (not generated from our copies, not from the Rust structs):

- nav_msgs/Odometry, geometry_msgs/*: ros2/common_interfaces, branch jazzy (5.3.5);
- unique_identifier_msgs/UUID: ros2/unique_identifier_msgs, branch jazzy (2.5.0);
- autoware_perception_msgs, autoware_planning_msgs, autoware_control_msgs:
  autowarefoundation/autoware_msgs 1.12.0.

DDS type names follow ROS 2 (`pkg::msg::dds_::Type_`)."""

from dataclasses import dataclass, field

import cyclonedds.idl as idl
import cyclonedds.idl.types as t


def _name(pkg, name):
    return f"{pkg}::msg::dds_::{name}_"


@dataclass
class Time(idl.IdlStruct, typename=_name("builtin_interfaces", "Time")):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Duration(idl.IdlStruct, typename=_name("builtin_interfaces", "Duration")):
    sec: t.int32 = 0
    nanosec: t.uint32 = 0


@dataclass
class Header(idl.IdlStruct, typename=_name("std_msgs", "Header")):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
class Point(idl.IdlStruct, typename=_name("geometry_msgs", "Point")):
    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0


@dataclass
class Point32(idl.IdlStruct, typename=_name("geometry_msgs", "Point32")):
    x: t.float32 = 0.0
    y: t.float32 = 0.0
    z: t.float32 = 0.0


@dataclass
class Quaternion(idl.IdlStruct, typename=_name("geometry_msgs", "Quaternion")):
    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0
    w: t.float64 = 1.0


@dataclass
class Vector3(idl.IdlStruct, typename=_name("geometry_msgs", "Vector3")):
    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0


@dataclass
class Pose(idl.IdlStruct, typename=_name("geometry_msgs", "Pose")):
    position: Point = field(default_factory=Point)
    orientation: Quaternion = field(default_factory=Quaternion)


def _zeros36():
    return [0.0] * 36


@dataclass
class PoseWithCovariance(idl.IdlStruct, typename=_name("geometry_msgs", "PoseWithCovariance")):
    pose: Pose = field(default_factory=Pose)
    covariance: t.array[t.float64, 36] = field(default_factory=_zeros36)


@dataclass
class Twist(idl.IdlStruct, typename=_name("geometry_msgs", "Twist")):
    linear: Vector3 = field(default_factory=Vector3)
    angular: Vector3 = field(default_factory=Vector3)


@dataclass
class TwistWithCovariance(idl.IdlStruct, typename=_name("geometry_msgs", "TwistWithCovariance")):
    twist: Twist = field(default_factory=Twist)
    covariance: t.array[t.float64, 36] = field(default_factory=_zeros36)


@dataclass
class Accel(idl.IdlStruct, typename=_name("geometry_msgs", "Accel")):
    linear: Vector3 = field(default_factory=Vector3)
    angular: Vector3 = field(default_factory=Vector3)


@dataclass
class AccelWithCovariance(idl.IdlStruct, typename=_name("geometry_msgs", "AccelWithCovariance")):
    accel: Accel = field(default_factory=Accel)
    covariance: t.array[t.float64, 36] = field(default_factory=_zeros36)


@dataclass
class Polygon(idl.IdlStruct, typename=_name("geometry_msgs", "Polygon")):
    points: t.sequence[Point32] = field(default_factory=list)


@dataclass
class Odometry(idl.IdlStruct, typename=_name("nav_msgs", "Odometry")):
    header: Header = field(default_factory=Header)
    child_frame_id: str = ""
    pose: PoseWithCovariance = field(default_factory=PoseWithCovariance)
    twist: TwistWithCovariance = field(default_factory=TwistWithCovariance)


@dataclass
class UUID(idl.IdlStruct, typename=_name("unique_identifier_msgs", "UUID")):
    uuid: t.array[t.uint8, 16] = field(default_factory=lambda: [0] * 16)


@dataclass
class ObjectClassification(idl.IdlStruct, typename=_name("autoware_perception_msgs", "ObjectClassification")):
    label: t.uint8 = 0
    probability: t.float32 = 0.0


@dataclass
class Shape(idl.IdlStruct, typename=_name("autoware_perception_msgs", "Shape")):
    type: t.uint8 = 0
    footprint: Polygon = field(default_factory=Polygon)
    dimensions: Vector3 = field(default_factory=Vector3)


@dataclass
class PredictedPath(idl.IdlStruct, typename=_name("autoware_perception_msgs", "PredictedPath")):
    path: t.sequence[Pose] = field(default_factory=list)
    time_step: Duration = field(default_factory=Duration)
    confidence: t.float32 = 0.0


@dataclass
class PredictedObjectKinematics(idl.IdlStruct,
                                typename=_name("autoware_perception_msgs", "PredictedObjectKinematics")):
    initial_pose_with_covariance: PoseWithCovariance = field(default_factory=PoseWithCovariance)
    initial_twist_with_covariance: TwistWithCovariance = field(default_factory=TwistWithCovariance)
    initial_acceleration_with_covariance: AccelWithCovariance = field(default_factory=AccelWithCovariance)
    predicted_paths: t.sequence[PredictedPath] = field(default_factory=list)


@dataclass
class PredictedObject(idl.IdlStruct, typename=_name("autoware_perception_msgs", "PredictedObject")):
    object_id: UUID = field(default_factory=UUID)
    existence_probability: t.float32 = 0.0
    classification: t.sequence[ObjectClassification] = field(default_factory=list)
    kinematics: PredictedObjectKinematics = field(default_factory=PredictedObjectKinematics)
    shape: Shape = field(default_factory=Shape)


@dataclass
class PredictedObjects(idl.IdlStruct, typename=_name("autoware_perception_msgs", "PredictedObjects")):
    header: Header = field(default_factory=Header)
    objects: t.sequence[PredictedObject] = field(default_factory=list)


@dataclass
class TrackedObjectKinematics(idl.IdlStruct,
                              typename=_name("autoware_perception_msgs", "TrackedObjectKinematics")):
    pose_with_covariance: PoseWithCovariance = field(default_factory=PoseWithCovariance)
    twist_with_covariance: TwistWithCovariance = field(default_factory=TwistWithCovariance)
    acceleration_with_covariance: AccelWithCovariance = field(default_factory=AccelWithCovariance)
    orientation_availability: t.uint8 = 0
    is_stationary: bool = False


@dataclass
class TrackedObject(idl.IdlStruct, typename=_name("autoware_perception_msgs", "TrackedObject")):
    object_id: UUID = field(default_factory=UUID)
    existence_probability: t.float32 = 0.0
    classification: t.sequence[ObjectClassification] = field(default_factory=list)
    kinematics: TrackedObjectKinematics = field(default_factory=TrackedObjectKinematics)
    shape: Shape = field(default_factory=Shape)


@dataclass
class TrackedObjects(idl.IdlStruct, typename=_name("autoware_perception_msgs", "TrackedObjects")):
    header: Header = field(default_factory=Header)
    objects: t.sequence[TrackedObject] = field(default_factory=list)


@dataclass
class TrajectoryPoint(idl.IdlStruct, typename=_name("autoware_planning_msgs", "TrajectoryPoint")):
    time_from_start: Duration = field(default_factory=Duration)
    pose: Pose = field(default_factory=Pose)
    longitudinal_velocity_mps: t.float32 = 0.0
    lateral_velocity_mps: t.float32 = 0.0
    acceleration_mps2: t.float32 = 0.0
    heading_rate_rps: t.float32 = 0.0
    front_wheel_angle_rad: t.float32 = 0.0
    rear_wheel_angle_rad: t.float32 = 0.0


@dataclass
class Trajectory(idl.IdlStruct, typename=_name("autoware_planning_msgs", "Trajectory")):
    header: Header = field(default_factory=Header)
    points: t.sequence[TrajectoryPoint] = field(default_factory=list)


@dataclass
class Lateral(idl.IdlStruct, typename=_name("autoware_control_msgs", "Lateral")):
    stamp: Time = field(default_factory=Time)
    control_time: Time = field(default_factory=Time)
    steering_tire_angle: t.float32 = 0.0
    steering_tire_rotation_rate: t.float32 = 0.0
    is_defined_steering_tire_rotation_rate: bool = False


@dataclass
class Longitudinal(idl.IdlStruct, typename=_name("autoware_control_msgs", "Longitudinal")):
    stamp: Time = field(default_factory=Time)
    control_time: Time = field(default_factory=Time)
    velocity: t.float32 = 0.0
    acceleration: t.float32 = 0.0
    jerk: t.float32 = 0.0
    is_defined_acceleration: bool = False
    is_defined_jerk: bool = False


@dataclass
class Control(idl.IdlStruct, typename=_name("autoware_control_msgs", "Control")):
    stamp: Time = field(default_factory=Time)
    control_time: Time = field(default_factory=Time)
    lateral: Lateral = field(default_factory=Lateral)
    longitudinal: Longitudinal = field(default_factory=Longitudinal)
