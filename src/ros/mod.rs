//! The ROS 2 edge: wire types, `--ros-args`, the DDS node base (`dds/`), the planner and
//! traffic nodes and the topic tools. Nothing outside `src/ros/` and the node binaries
//! imports it, and it is the only place that knows DDS (`ros2-client`, pinned in
//! Cargo.toml).

pub mod args;
pub mod dds;
pub mod ecosystem;
#[cfg(feature = "live")]
pub mod live;
#[cfg(feature = "live")]
pub mod live_sim;
pub mod markers;
#[cfg(feature = "mcap")]
pub mod mcap_log;
pub mod msgs;
pub mod planner;
pub mod planner_node;
pub mod topic;
pub mod traffic_node;
