//! `/planner/map`: with `map:=FILE`, the lane graph and the planner's route as a
//! `visualization_msgs/MarkerArray` ([`crate::ros::markers::map_markers`]), published once at
//! start-up on a latched (transient local) topic, so RViz and Foxglove started later still
//! draw it.

use ros2_client::Publisher;

use super::super::dds::node::RosNode;
use super::super::dds::qos::latched_qos;
use super::super::markers::map_markers;
use super::super::msgs::{Header, MarkerArray, Time};
use super::super::planner::{map_route, PlannerConfig};

/// Frame of the map's markers when `frame_id` is not set: the map's own coordinates.
const MAP_FRAME: &str = "map";

/// The map of `cfg` (none without `map`): its latched publisher, created with the node's other
/// endpoints, and the markers to send once the node has started.
pub struct MapTopic {
    publisher: Publisher<MarkerArray>,
    markers: Option<MarkerArray>,
}

impl MapTopic {
    pub fn new(ros: &mut RosNode, cfg: &PlannerConfig) -> anyhow::Result<Option<Self>> {
        if cfg.map.is_empty() {
            return Ok(None);
        }
        // The planner has already read this map and routed on it (a map it cannot read stops
        // the node before this), so an error here is the file changing underneath.
        let (graph, route) = map_route(&cfg.map, cfg.map_start, cfg.map_goal)
            .map_err(|e| anyhow::anyhow!("/planner/map: {e}"))?;
        let publisher = ros.publisher_with_qos::<MarkerArray>("planner/map", latched_qos())?;
        let header = Header {
            stamp: Time::default(),
            frame_id: if cfg.frame_id.is_empty() {
                MAP_FRAME.to_string()
            } else {
                cfg.frame_id.clone()
            },
        };
        log::info!(
            target: "pgame::planner",
            "/planner/map: {} lanelets, route of {} lanelets",
            graph.lanelets().len(),
            route.len()
        );
        Ok(Some(Self {
            publisher,
            markers: Some(map_markers(&header, &graph, &route)),
        }))
    }

    /// Sends the markers (once); the topic keeps them for late subscribers while `self` lives.
    pub fn publish(&mut self) -> anyhow::Result<()> {
        if let Some(m) = self.markers.take() {
            self.publisher
                .publish(m)
                .map_err(|e| anyhow::anyhow!("/planner/map: {e:?}"))?;
        }
        Ok(())
    }
}
