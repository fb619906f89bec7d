//! A ROS 2 service server that answers every request in the request/reply mapping the
//! request came in, so one node serves `rmw_cyclonedds_cpp` and `rmw_fastrtps_cpp` clients
//! at once, without `RMW_IMPLEMENTATION`.
//!
//! Both RMWs use the same DDS topics (`rq/<service>Request`, `rr/<service>Reply`) and
//! types; they differ in where the request's identity travels:
//! - **Cyclone** (`rmw_cyclonedds_cpp`): a 16-byte header at the start of the CDR payload,
//!   `{uint64 client handle; int64 sequence}`; the reply carries the same header back.
//! - **Enhanced** (`rmw_fastrtps_cpp`, Connext's "extended" mode; DDS-RPC's enhanced
//!   mapping): no header; the request's `related_sample_identity` inline QoS names the
//!   client's reply reader, and the reply's `related_sample_identity` is that reader's GUID
//!   with the request's sequence number.
//!
//! `ros2-client`'s own `Server` decodes with one fixed mapping, so a node built on it
//! answers only one kind of client and the others hang. Here the request reader takes the
//! payload raw with its inline QoS ([`classify`] decides per request) and the reply writer
//! frames each reply to match. The reply writer always sets `related_sample_identity`
//! (Cyclone clients ignore it, Fast DDS clients filter on it), so a reply meant for one
//! client is dropped by every other.
//!
//! The request reader is created through the `ros2-client` node, so the service appears in
//! the node's graph (`ros2 node info`, `ros2 param list`); the reply writer is a plain
//! RustDDS writer (the only way to set `related_sample_identity`), announced by DDS
//! discovery but not in the node's `ros_discovery_info`.

use std::marker::PhantomData;

use futures::stream::FusedStream;
use futures::StreamExt;
use ros2_client::dds::rustdds::{
    self, bytes::Bytes, no_key, policy::UserData, serialization, QosPolicies,
    RepresentationIdentifier, SampleIdentity, SequenceNumber, Timestamp, TopicKind,
    WriteOptionsBuilder, GUID,
};
use ros2_client::dds::{Node, ServiceMapping, Subscription};
use ros2_client::message_info::MessageInfo;
use ros2_client::qos::QosProfile;
use serde::de::{DeserializeOwned, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

use super::error::NodeError;

/// Length of rmw_cyclonedds' request/reply header (client handle + sequence number).
pub const CYCLONE_HEADER_LEN: usize = 16;

/// A payload taken byte for byte (after the 4-byte encapsulation header), so the mapping
/// can be chosen once the sample's inline QoS is known.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawPayload(pub Vec<u8>);

impl<'de> Deserialize<'de> for RawPayload {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<RawPayload, D::Error> {
        struct Bytewise;
        impl<'de> Visitor<'de> for Bytewise {
            type Value = RawPayload;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a service payload")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawPayload, A::Error> {
                let mut out = Vec::new();
                // CDR is not self-describing: read bytes until the input ends (the
                // deserializer reports the end as an error, which here means "done").
                while let Ok(Some(b)) = seq.next_element::<u8>() {
                    out.push(b);
                }
                Ok(RawPayload(out))
            }
        }
        d.deserialize_tuple(usize::MAX, Bytewise)
    }
}

/// Writes a ready-made CDR (little-endian) payload as it is.
pub struct RawAdapter;

impl no_key::SerializerAdapter<RawPayload> for RawAdapter {
    type Error = std::convert::Infallible;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawPayload) -> Result<Bytes, Self::Error> {
        Ok(Bytes::copy_from_slice(&value.0))
    }
}

/// How to answer one request: the reply's framing and its `related_sample_identity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReplyTo {
    pub mapping: ServiceMapping,
    /// rmw_cyclonedds' header, echoed back in the reply (Cyclone mapping only).
    pub header: Option<[u8; CYCLONE_HEADER_LEN]>,
    pub related: SampleIdentity,
}

/// What arrived: the request body (without any header) and how to answer it.
#[derive(Debug, Clone, PartialEq)]
pub struct Classified<'a> {
    pub body: &'a [u8],
    pub reply: ReplyTo,
}

fn decodes_whole<R: DeserializeOwned>(body: &[u8]) -> bool {
    // CDR payloads may end with up to 3 bytes of padding.
    match serialization::deserialize_from_cdr_with_rep_id::<R>(
        body,
        RepresentationIdentifier::CDR_LE,
    ) {
        Ok((_, used)) => used <= body.len() && body.len() - used < 4,
        Err(_) => false,
    }
}

/// Decides the mapping of one request. `related` is the sample's `related_sample_identity`
/// inline QoS (only Enhanced clients send one), `writer`/`sequence` the sample's own
/// identity; `forced` is the `RMW_IMPLEMENTATION` override.
///
/// Without an override: a request with `related_sample_identity` is Enhanced; one without
/// is Cyclone if it decodes as header + request and not as a bare request, else Enhanced
/// (a client that puts no identity anywhere gets a reply addressed to its request's own
/// identity, as DDS-RPC's enhanced mapping says). `None` if it decodes in neither.
pub fn classify<'a, R: DeserializeOwned>(
    payload: &'a [u8],
    related: Option<SampleIdentity>,
    writer: GUID,
    sequence: SequenceNumber,
    forced: Option<ServiceMapping>,
) -> Option<Classified<'a>> {
    let cyclone = || -> Option<Classified<'a>> {
        if payload.len() < CYCLONE_HEADER_LEN {
            return None;
        }
        let (head, body) = payload.split_at(CYCLONE_HEADER_LEN);
        let mut header = [0u8; CYCLONE_HEADER_LEN];
        header.copy_from_slice(head);
        let mut guid = writer.to_bytes();
        guid[8..16].copy_from_slice(&header[0..8]);
        let high = i32::from_le_bytes([header[8], header[9], header[10], header[11]]);
        let low = u32::from_le_bytes([header[12], header[13], header[14], header[15]]);
        Some(Classified {
            body,
            reply: ReplyTo {
                mapping: ServiceMapping::Cyclone,
                header: Some(header),
                related: SampleIdentity {
                    writer_guid: GUID::from_bytes(guid),
                    sequence_number: SequenceNumber::from_high_low(high, low),
                },
            },
        })
    };
    let enhanced = || -> Classified<'a> {
        let mut id = related.unwrap_or(SampleIdentity {
            writer_guid: writer,
            sequence_number: sequence,
        });
        // Fast DDS names its reply reader in the request's related_sample_identity but
        // may leave the sequence number unknown: the request's own is meant.
        if id.sequence_number == SequenceNumber::UNKNOWN {
            id.sequence_number = sequence;
        }
        Classified {
            body: payload,
            reply: ReplyTo {
                mapping: ServiceMapping::Enhanced,
                header: None,
                related: id,
            },
        }
    };
    match forced {
        Some(ServiceMapping::Cyclone) => cyclone(),
        Some(_) => Some(enhanced()),
        None if related.is_some() => Some(enhanced()),
        None => match cyclone() {
            Some(c) if decodes_whole::<R>(c.body) && !decodes_whole::<R>(payload) => Some(c),
            _ if decodes_whole::<R>(payload) => Some(enhanced()),
            other => other.filter(|c| decodes_whole::<R>(c.body)),
        },
    }
}

/// The reply payload for `reply`: rmw_cyclonedds' header (Cyclone) and the CDR response.
pub fn frame_reply<A: Serialize>(reply: &ReplyTo, response: &A) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    if let Some(h) = reply.header {
        out.extend_from_slice(&h);
    }
    // The header is 16 bytes, so the response's CDR alignment (at most 8) is unchanged.
    let mut body = Vec::new();
    serialization::to_writer_with_rep_id(&mut body, response, RepresentationIdentifier::CDR_LE)
        .map_err(|e| e.to_string())?;
    out.extend_from_slice(&body);
    Ok(out)
}

/// One service, served in both mappings.
pub struct DualServer<Req, Resp> {
    requests: Subscription<RawPayload>,
    replies: no_key::DataWriter<RawPayload, RawAdapter>,
    forced: Option<ServiceMapping>,
    name: String,
    _types: PhantomData<fn(Req) -> Resp>,
}

/// A request as received: its decoded body and where its reply goes.
pub type Incoming<Req> = (ReplyTo, Req);

impl<Req: DeserializeOwned + 'static, Resp: Serialize> DualServer<Req, Resp> {
    /// Creates the endpoints of service `fq_name` (`/node/list_parameters`) of type
    /// `package/srv/Type` (given as `package`, `type_name`). `forced` pins one mapping.
    /// `user_data` is what both endpoints announce in discovery (REP 2011: the service
    /// type's hash, as rmw_cyclonedds_cpp announces it for request and reply alike).
    #[allow(clippy::too_many_arguments)]
    pub fn create(
        node: &mut Node,
        participant: &rustdds::DomainParticipant,
        fq_name: &str,
        package: &str,
        type_name: &str,
        qos: &QosProfile,
        user_data: Option<UserData>,
        forced: Option<ServiceMapping>,
    ) -> Result<Self, NodeError> {
        let dds_qos: QosPolicies = qos.into();
        let dds_qos = match user_data {
            Some(u) => dds_qos.with_user_data(u),
            None => dds_qos,
        };
        let dds = |what: &str, e: String| NodeError::Dds(format!("service {fq_name}: {what}: {e}"));
        let rq_topic = participant
            .create_topic(
                format!("rq{fq_name}Request"),
                format!("{package}::srv::dds_::{type_name}_Request_"),
                &dds_qos,
                TopicKind::NoKey,
            )
            .map_err(|e| dds("request topic", e.to_string()))?;
        let rr_topic = participant
            .create_topic(
                format!("rr{fq_name}Reply"),
                format!("{package}::srv::dds_::{type_name}_Response_"),
                &dds_qos,
                TopicKind::NoKey,
            )
            .map_err(|e| dds("reply topic", e.to_string()))?;
        let requests = node
            .create_subscription::<RawPayload>(&rq_topic, Some(qos.clone()))
            .map_err(|e| dds("request reader", e.to_string()))?;
        let replies = participant
            .create_publisher(&dds_qos)
            .map_err(|e| dds("publisher", e.to_string()))?
            .create_datawriter_no_key::<RawPayload, RawAdapter>(&rr_topic, Some(dds_qos.clone()))
            .map_err(|e| dds("reply writer", e.to_string()))?;
        Ok(DualServer {
            requests,
            replies,
            forced,
            name: fq_name.to_string(),
            _types: PhantomData,
        })
    }

    /// The decoded requests; undecodable ones are logged and skipped.
    pub fn requests(&self) -> impl FusedStream<Item = Incoming<Req>> + '_ {
        self.requests
            .async_stream()
            .filter_map(move |r| async move {
                match r {
                    Ok((raw, info)) => self.decode(&raw.0, &info),
                    Err(e) => {
                        log::debug!(target: "pgame::ros", "{}: read error: {e:?}", self.name);
                        None
                    }
                }
            })
    }

    fn decode(&self, payload: &[u8], info: &MessageInfo) -> Option<Incoming<Req>> {
        let related = info.related_request_id().map(SampleIdentity::from);
        let writer = GUID::from(info.publisher_gid());
        let seq = SequenceNumber::from(info.sequence_number());
        let Some(c) = classify::<Req>(payload, related, writer, seq, self.forced) else {
            log::warn!(target: "pgame::ros", "{}: a request in no known mapping ({} bytes) ignored", self.name, payload.len());
            return None;
        };
        match serialization::deserialize_from_cdr_with_rep_id::<Req>(
            c.body,
            RepresentationIdentifier::CDR_LE,
        ) {
            Ok((req, _)) => {
                log::debug!(target: "pgame::ros", "{}: request in {:?} mapping", self.name, c.reply.mapping);
                Some((c.reply, req))
            }
            Err(e) => {
                log::warn!(target: "pgame::ros", "{}: undecodable request ignored: {e}", self.name);
                None
            }
        }
    }

    /// Sends `response` framed for the request it answers.
    pub async fn reply(&self, to: ReplyTo, response: Resp) -> Result<(), String> {
        let payload = frame_reply(&to, &response)?;
        let opts = WriteOptionsBuilder::new()
            .source_timestamp(Timestamp::now())
            .related_sample_identity(to.related)
            .build();
        self.replies
            .async_write_with_options(RawPayload(payload), opts)
            .await
            .map(|_| ())
            .map_err(|e| format!("{e:?}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ros2_client::rcl_interfaces as rcl;

    fn cdr<T: Serialize>(v: &T) -> Vec<u8> {
        let mut b = Vec::new();
        serialization::to_writer_with_rep_id(&mut b, v, RepresentationIdentifier::CDR_LE)
            .expect("serialize");
        b
    }

    fn writer() -> GUID {
        GUID::from_bytes([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 1, 3])
    }

    fn get_req() -> rcl::GetParametersRequest {
        rcl::GetParametersRequest {
            names: vec!["solver".into(), "max_agents".into()],
        }
    }

    #[test]
    fn raw_payload_takes_every_byte() {
        let bytes = cdr(&get_req());
        let (raw, used) = serialization::deserialize_from_cdr_with_rep_id::<RawPayload>(
            &bytes,
            RepresentationIdentifier::CDR_LE,
        )
        .expect("raw");
        assert_eq!((raw.0, used), (bytes.clone(), bytes.len()));
    }

    #[test]
    fn cyclone_header_is_recognised_and_echoed() {
        let header: [u8; 16] = [
            0xaa, 0xbb, 0xcc, 0xdd, 0xee, 0xff, 0x11, 0x22, 0, 0, 0, 0, 7, 0, 0, 0,
        ];
        let mut payload = header.to_vec();
        payload.extend(cdr(&get_req()));
        let seq = SequenceNumber::from(3);
        let c = classify::<rcl::GetParametersRequest>(&payload, None, writer(), seq, None)
            .expect("classified");
        assert_eq!(c.reply.mapping, ServiceMapping::Cyclone);
        assert_eq!(c.reply.header, Some(header));
        assert_eq!(c.reply.related.sequence_number, SequenceNumber::from(7));
        assert_eq!(&c.reply.related.writer_guid.to_bytes()[8..], &header[..8]);
        assert_eq!(c.body, &cdr(&get_req())[..]);
        let reply =
            frame_reply(&c.reply, &rcl::GetParametersResponse { values: vec![] }).expect("frame");
        assert_eq!(&reply[..16], &header);
    }

    #[test]
    fn related_identity_or_bare_payload_is_enhanced() {
        let body = cdr(&get_req());
        let reader = GUID::from_bytes([9; 16]);
        let related = SampleIdentity {
            writer_guid: reader,
            sequence_number: SequenceNumber::UNKNOWN,
        };
        let seq = SequenceNumber::from(5);
        let c = classify::<rcl::GetParametersRequest>(&body, Some(related), writer(), seq, None)
            .expect("classified");
        assert_eq!(c.reply.mapping, ServiceMapping::Enhanced);
        assert_eq!(c.reply.header, None);
        assert_eq!(c.reply.related.writer_guid, reader);
        assert_eq!(
            c.reply.related.sequence_number, seq,
            "unknown seq = the request's"
        );
        // No inline QoS and no header: Enhanced, answered to the request's own identity.
        let c = classify::<rcl::GetParametersRequest>(&body, None, writer(), seq, None)
            .expect("classified");
        assert_eq!(c.reply.mapping, ServiceMapping::Enhanced);
        assert_eq!(c.reply.related.writer_guid, writer());
        let reply =
            frame_reply(&c.reply, &rcl::GetParametersResponse { values: vec![] }).expect("frame");
        assert_eq!(reply, cdr(&rcl::GetParametersResponse { values: vec![] }));
    }

    #[test]
    fn empty_requests_are_told_apart_and_the_override_wins() {
        // list_parameters with no prefixes: 16 bytes bare, 32 with the header.
        let req = rcl::ListParametersRequest {
            prefixes: vec![],
            depth: 0,
        };
        let bare = cdr(&req);
        let mut framed = vec![1u8; 8];
        framed.extend([0, 0, 0, 0, 1, 0, 0, 0]);
        framed.extend(bare.clone());
        let seq = SequenceNumber::from(1);
        let m = |p: &[u8], f| {
            classify::<rcl::ListParametersRequest>(p, None, writer(), seq, f)
                .map(|c| c.reply.mapping)
        };
        assert_eq!(m(&bare, None), Some(ServiceMapping::Enhanced));
        assert_eq!(m(&framed, None), Some(ServiceMapping::Cyclone));
        assert_eq!(
            m(&framed, Some(ServiceMapping::Enhanced)),
            Some(ServiceMapping::Enhanced)
        );
        assert_eq!(
            m(&bare, Some(ServiceMapping::Cyclone)),
            Some(ServiceMapping::Cyclone)
        );
        assert_eq!(m(&[1, 2, 3], None), None);
    }
}
