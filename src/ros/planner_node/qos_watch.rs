//! Says why an input never arrives when the reason is QoS: a reliable input subscription
//! (`input.reliability:=reliable`) does not match a best-effort publisher, and DDS says
//! nothing about it. Every second the node looks at the writers discovered on its input
//! topics and logs one WARN per writer whose reliability its readers refuse, naming the
//! parameter that would match it; the fallback's reason ("ego state never received", ...)
//! then has its explanation beside it in the log.

use std::collections::HashSet;
use std::time::Duration;

use ros2_client::dds::rustdds::policy::Reliability;
use ros2_client::dds::rustdds::DomainParticipant;

use crate::ros::dds::qos::InputReliability;

/// The writers on DDS topic `dds_topic` that a reader requesting `requested` does not
/// match: their GUIDs, as text. A writer announcing no reliability is reliable (the DDS
/// default of a DataWriter).
pub(super) fn unmatched_writers(
    dp: &DomainParticipant,
    dds_topic: &str,
    requested: InputReliability,
) -> Vec<String> {
    dp.discovered_writers()
        .into_iter()
        .filter(|w| w.publication_topic_data.topic_name == dds_topic)
        .filter(|w| {
            let best_effort = matches!(
                w.publication_topic_data.reliability,
                Some(Reliability::BestEffort)
            );
            !requested.matches(best_effort)
        })
        .map(|w| format!("{:?}", w.writer_proxy.remote_writer_guid))
        .collect()
}

/// Watches the input topics (resolved ROS names) for writers the readers refuse, for as
/// long as the runtime runs.
pub(super) fn spawn(dp: DomainParticipant, topics: Vec<String>, requested: InputReliability) {
    if requested == InputReliability::BestEffort {
        // A best-effort reader matches every writer.
        return;
    }
    tokio::spawn(async move {
        let mut warned: HashSet<String> = HashSet::new();
        let mut tick = tokio::time::interval(Duration::from_secs(1));
        loop {
            tick.tick().await;
            for topic in &topics {
                for guid in unmatched_writers(&dp, &format!("rt{topic}"), requested) {
                    if warned.insert(guid.clone()) {
                        log::warn!(
                            target: "pgame::planner",
                            "the best-effort publisher {guid} on {topic} does not match: \
                             input.reliability is {} (its samples never arrive; \
                             input.reliability:=best_effort matches it)",
                            requested.name()
                        );
                    }
                }
            }
        }
    });
}
