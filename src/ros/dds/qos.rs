//! The QoS profiles of the node's topics and services. A leaf of `dds/`: the node, the
//! parameter services and the type-description service all take their QoS from here.

use std::time::Duration;

use ros2_client::qos::{Durability, History, QosProfile, Reliability, WhenFull};

/// QoS for pgame's topics: the ROS 2 default (reliable, volatile, keep last 10), announced
/// in discovery as set here, the history depth included (`PID_HISTORY`, patches/rustdds-0.15.1).
pub fn default_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::Wait(Duration::from_millis(50)),
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// QoS of the nodes' `/clock` subscription: best effort, keep last 1 (rclcpp's and rclpy's
/// `ClockQoS`). A best-effort reader matches reliable and best-effort publishers alike
/// (`ros2 bag play --clock`, Gazebo, pgame's traffic node); a reliable one would refuse the
/// best-effort ones, and then nothing is ever decided.
pub fn clock_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 1 })
}

/// A latched topic (the map, `/planner/map`): reliable, transient local, keep last 1, so a
/// viewer started later still receives the one sample (RViz's map displays subscribe so).
pub fn latched_qos() -> QosProfile {
    default_qos()
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// `/parameter_events` as rclcpp declares it: reliable, volatile, keep last 1000.
pub fn parameter_events_qos() -> QosProfile {
    default_qos().history(History::KeepLast { depth: 1000 })
}
