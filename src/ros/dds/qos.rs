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

/// The reliability the planner's input subscriptions request (`input.reliability`).
///
/// DDS matches a reader with a writer only when the writer offers at least what the reader
/// requests: a *reliable* reader never matches a *best-effort* writer (rclcpp's
/// `SensorDataQoS`, common for localisation and perception outputs), while a *best-effort*
/// reader matches both kinds, at the price of no repair: a sample lost on the wire stays
/// lost, also from a reliable writer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputReliability {
    /// Reliable, volatile, keep last 10 ([`default_qos`]): every sample of a reliable writer
    /// arrives, or is repaired; best-effort writers do not match.
    Reliable,
    /// Best effort, volatile, keep last 10: matches reliable and best-effort writers alike.
    BestEffort,
}

impl InputReliability {
    /// The values `input.reliability` takes.
    pub const NAMES: [&'static str; 2] = ["reliable", "best_effort"];

    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "reliable" => Some(InputReliability::Reliable),
            "best_effort" => Some(InputReliability::BestEffort),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            InputReliability::Reliable => "reliable",
            InputReliability::BestEffort => "best_effort",
        }
    }

    /// The QoS of an input subscription of this reliability.
    pub fn qos(self) -> QosProfile {
        match self {
            InputReliability::Reliable => default_qos(),
            InputReliability::BestEffort => default_qos().reliability(Reliability::BestEffort),
        }
    }

    /// Whether a writer offering `offered` (best effort or not) matches a reader of this
    /// reliability.
    pub fn matches(self, offered_best_effort: bool) -> bool {
        self == InputReliability::BestEffort || !offered_best_effort
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_best_effort_reader_matches_both_kinds_of_writers_a_reliable_one_only_reliable() {
        assert!(InputReliability::BestEffort.matches(true));
        assert!(InputReliability::BestEffort.matches(false));
        assert!(InputReliability::Reliable.matches(false));
        assert!(!InputReliability::Reliable.matches(true));
        for n in InputReliability::NAMES {
            assert_eq!(InputReliability::parse(n).map(|r| r.name()), Some(n));
        }
        assert_eq!(InputReliability::parse("sensor_data"), None);
        assert_eq!(
            InputReliability::BestEffort.qos().reliability,
            Reliability::BestEffort
        );
    }
}
