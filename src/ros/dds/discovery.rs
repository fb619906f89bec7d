//! One name, one node: a node that finds another participant announcing its own fully
//! qualified name says so (an ERROR in the log, an ERROR status on `/diagnostics`).
//!
//! Two planners under one name mean two command streams for one vehicle and two servers
//! answering each parameter call; ROS 2 itself only warns (`rcl` logs "Publisher already
//! registered" at most). Every ROS 2 participant (rclcpp, rclpy, ros2-client) announces its
//! nodes on the DDS topic `ros_discovery_info` (`rmw_dds_common/msg/ParticipantEntitiesInfo`,
//! no `rt/` prefix), transient-local, so a node started later still sees the earlier ones'
//! announcements. `ros2-client` reads that topic only in its spinner, which pgame's nodes do
//! not run, and keeps what it learns private; so this module reads the topic itself through
//! the context's rustdds participant, and compares the node names announced by *other*
//! participants (another GUID prefix) with the node's own.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use futures::StreamExt;
use ros2_client::builtin_topics::ros_discovery;
use ros2_client::dds::rustdds::policy::{Durability, History, Reliability};
use ros2_client::dds::rustdds::{
    CDRDeserializerAdapter, DomainParticipant, Duration as DdsDuration, QosPolicyBuilder,
    RTPSEntity, TopicKind, GUID,
};
use ros2_client::entities_info::ParticipantEntitiesInfo;
use ros2_client::Gid;

use super::error::NodeError;
use crate::ros::msgs::{DiagnosticStatus, KeyValue};

/// What the participants on the domain announce: participant (GUID prefix, as text) ->
/// the fully qualified names of its nodes. A later announcement of a participant replaces
/// its earlier one (that is what `ParticipantEntitiesInfo` means).
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Announcements {
    nodes: BTreeMap<String, Vec<String>>,
}

impl Announcements {
    /// Records the announcement of participant `who`.
    pub fn announce(&mut self, who: String, nodes: Vec<String>) {
        if nodes.is_empty() {
            self.nodes.remove(&who);
        } else {
            self.nodes.insert(who, nodes);
        }
    }

    /// The other participants (not `own`) that announce a node named `name`.
    pub fn clashes(&self, own: &str, name: &str) -> Vec<String> {
        self.nodes
            .iter()
            .filter(|(who, nodes)| who.as_str() != own && nodes.iter().any(|n| n == name))
            .map(|(who, _)| who.clone())
            .collect()
    }
}

/// The name check of one node: its name, its participant, and what it has seen.
#[derive(Debug, Clone)]
pub struct NameCheck {
    name: String,
    own: String,
    seen: Arc<Mutex<(Announcements, Vec<String>)>>,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// A participant as text: the GUID prefix (first 12 bytes) of any of its entities, in hex.
fn participant_text(guid: GUID) -> String {
    guid.to_bytes()[..12]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl NameCheck {
    /// A check for the node `name` (fully qualified) of the participant `own` (its GUID),
    /// with nothing seen yet.
    pub fn new(name: &str, own: GUID) -> NameCheck {
        NameCheck {
            name: name.to_string(),
            own: participant_text(own),
            seen: Arc::default(),
        }
    }

    /// Takes one announcement (`gid` the announcing participant's); logs an ERROR when
    /// the set of other participants using the node's name changes to a non-empty one, INFO
    /// when it empties.
    pub fn offer(&self, gid: Gid, nodes: Vec<String>) {
        let who = participant_text(GUID::from(gid));
        let mut g = lock(&self.seen);
        g.0.announce(who, nodes);
        let now = g.0.clashes(&self.own, &self.name);
        if now != g.1 {
            if now.is_empty() {
                log::info!(target: "pgame::ros", "node name {}: no other participant uses it any more", self.name);
            } else {
                log::error!(
                    target: "pgame::ros",
                    "node name {} is also used by participant(s) {}: two nodes under one name \
                     (two command streams, two parameter servers); start only one, or rename \
                     one with --ros-args -r __node:=NAME / -r __ns:=/NS",
                    self.name,
                    now.join(", ")
                );
            }
            g.1 = now;
        }
    }

    /// The other participants using the node's name now.
    pub fn clashes(&self) -> Vec<String> {
        lock(&self.seen).1.clone()
    }

    /// The check as a `/diagnostics` status: ERROR while another participant uses the node's
    /// name.
    pub fn status(&self) -> DiagnosticStatus {
        let clashes = self.clashes();
        let (level, message) = if clashes.is_empty() {
            (
                DiagnosticStatus::LEVEL_OK,
                "no other node with this name".to_string(),
            )
        } else {
            (
                DiagnosticStatus::LEVEL_ERROR,
                format!(
                    "node name {} also used by {} other participant(s)",
                    self.name,
                    clashes.len()
                ),
            )
        };
        DiagnosticStatus {
            level,
            name: format!("{}: node name", self.name.trim_start_matches('/')),
            message,
            hardware_id: String::new(),
            values: vec![
                KeyValue::new("node_name", &self.name),
                KeyValue::new("name_clashes", clashes.len()),
                KeyValue::new("clashing_participants", clashes.join(",")),
            ],
        }
    }
}

/// Starts the check for the node `name` of `participant`: a reader of `ros_discovery_info`
/// (transient local, so announcements made before the node started arrive too) whose samples go
/// to the returned [`NameCheck`]. Undecodable announcements (e.g. a node name ros2-client
/// refuses) are skipped. Runs on the current tokio runtime until the process ends.
pub fn watch(participant: &DomainParticipant, name: &str) -> Result<NameCheck, NodeError> {
    let dds =
        |e: &dyn std::fmt::Display| NodeError::Dds(format!("{}: {e}", ros_discovery::TOPIC_NAME));
    let qos = QosPolicyBuilder::new()
        .durability(Durability::TransientLocal)
        .reliability(Reliability::Reliable {
            max_blocking_time: DdsDuration::ZERO,
        })
        .history(History::KeepLast { depth: 64 })
        .build()
        .with_user_data(ros2_client::builtin_topics::type_hash_user_data(
            ros_discovery::TYPE_HASH,
        ));
    let topic = participant
        .create_topic(
            ros_discovery::TOPIC_NAME.to_string(),
            ros_discovery::TYPE_NAME.to_string(),
            &qos,
            TopicKind::NoKey,
        )
        .map_err(|e| dds(&e))?;
    let subscriber = participant.create_subscriber(&qos).map_err(|e| dds(&e))?;
    let reader = subscriber
        .create_simple_datareader_no_key::<ParticipantEntitiesInfo, CDRDeserializerAdapter<_>>(
            &topic,
            Some(qos),
        )
        .map_err(|e| dds(&e))?;
    let check = NameCheck::new(name, participant.guid());
    let c = check.clone();
    tokio::spawn(async move {
        let stream = reader.as_async_stream();
        futures::pin_mut!(stream);
        while let Some(s) = stream.next().await {
            match s {
                Ok(change) => {
                    let info = change.into_value();
                    let nodes = info
                        .nodes()
                        .iter()
                        .map(|n| n.fully_qualified_name())
                        .collect();
                    c.offer(info.gid(), nodes);
                }
                Err(e) => {
                    log::debug!(target: "pgame::ros", "{}: unreadable sample: {e:?}", ros_discovery::TOPIC_NAME)
                }
            }
        }
    });
    Ok(check)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gid(last: u8) -> Gid {
        let mut b = [1u8; 16];
        b[11] = last;
        Gid::from(b)
    }

    #[test]
    fn another_participant_with_our_name_is_a_clash_and_ours_is_not() {
        let own = GUID::from(gid(1));
        let check = NameCheck::new("/pgame_planner", own);
        // The node's own announcement.
        check.offer(gid(1), vec!["/pgame_planner".into()]);
        assert!(check.clashes().is_empty());
        assert_eq!(check.status().level, DiagnosticStatus::LEVEL_OK);
        // Another participant with other names, and one in another namespace.
        check.offer(
            gid(2),
            vec!["/pgame_traffic".into(), "/a/pgame_planner".into()],
        );
        assert!(check.clashes().is_empty());
        // One with the node's name.
        check.offer(gid(3), vec!["/x".into(), "/pgame_planner".into()]);
        assert_eq!(check.clashes().len(), 1);
        let st = check.status();
        assert_eq!(st.level, DiagnosticStatus::LEVEL_ERROR);
        assert!(st
            .values
            .iter()
            .any(|kv| kv.key == "name_clashes" && kv.value == "1"));
        // It goes away (its node destroyed): the clash ends.
        check.offer(gid(3), vec!["/x".into()]);
        assert!(check.clashes().is_empty());
        check.offer(gid(2), vec![]);
        assert_eq!(check.status().level, DiagnosticStatus::LEVEL_OK);
    }
}
