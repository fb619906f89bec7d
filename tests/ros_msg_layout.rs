//! The Rust wire structs list the same fields, in the same order, as the `.msg` files
//! (`msg/msg/` for pgame_msgs, `launch_scripts/msg_std/` for the standard ones). CDR is
//! positional, so an order mismatch would corrupt data silently; the DDS round-trip test
//! (tests/python/test_wire.py) checks the primitive types and values on the wire.
#![cfg(feature = "ros")]

use std::path::PathBuf;

use pgame::ros::msgs::*;

fn msg_file(pkg: &str, name: &str) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    if pkg == "pgame_msgs" {
        root.join("msg").join("msg").join(format!("{name}.msg"))
    } else {
        root.join("launch_scripts")
            .join("msg_std")
            .join(pkg)
            .join(format!("{name}.msg"))
    }
}

/// Field names of a `.msg` file in order, constants skipped.
fn msg_fields<M: RosMessage>() -> Vec<String> {
    let path = msg_file(M::PACKAGE, M::NAME);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    text.lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            let _ty = it.next()?;
            let rest: String = it.collect::<Vec<_>>().join(" ");
            if rest.contains('=') {
                None
            } else {
                rest.split_whitespace().next().map(str::to_string)
            }
        })
        .collect()
}

/// Top-level field names of a Rust message in serialisation order.
fn rust_fields<M: RosMessage + Default>() -> Vec<String> {
    let yaml = serde_saphyr::to_string(&M::default()).expect("serialise");
    yaml.lines()
        .filter(|l| !l.starts_with(' ') && !l.starts_with('-'))
        .filter_map(|l| l.split(':').next())
        .map(|k| k.trim_matches('"').to_string())
        .collect()
}

fn check<M: RosMessage + Default>() {
    assert_eq!(
        rust_fields::<M>(),
        msg_fields::<M>(),
        "{} differs from its .msg",
        M::ros_type()
    );
}

#[test]
fn every_wire_struct_matches_its_msg_file() {
    check::<Time>();
    check::<Header>();
    check::<Clock>();
    check::<AckermannDrive>();
    check::<AckermannDriveStamped>();
    check::<KeyValue>();
    check::<DiagnosticStatus>();
    check::<DiagnosticArray>();
    check::<VehicleState>();
    check::<VehicleStateArray>();
    check::<PredictedTrajectory>();
    check::<VehicleBelief>();
    check::<PlannerStatus>();
    check::<Point>();
    check::<Quaternion>();
    check::<Pose>();
    check::<PoseStamped>();
    check::<Path>();
}

#[test]
fn every_ecosystem_wire_struct_matches_its_upstream_msg_file() {
    use pgame::ros::ecosystem::wire::*;
    check::<PoseWithCovariance>();
    check::<Twist>();
    check::<TwistWithCovariance>();
    check::<Accel>();
    check::<AccelWithCovariance>();
    check::<Point32>();
    check::<Polygon>();
    check::<Odometry>();
    check::<Uuid>();
    check::<ObjectClassification>();
    check::<Shape>();
    check::<PredictedPath>();
    check::<PredictedObjectKinematics>();
    check::<PredictedObject>();
    check::<PredictedObjects>();
    check::<TrackedObjectKinematics>();
    check::<TrackedObject>();
    check::<TrackedObjects>();
    check::<TrajectoryPoint>();
    check::<Trajectory>();
    check::<Lateral>();
    check::<Longitudinal>();
    check::<Control>();
}
