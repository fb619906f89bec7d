//! The node base: [`node::RosNode`] and the parts it is built from. Every file here imports
//! only the files listed above it, never one below, so the parts can be read, tested and
//! replaced one at a time:
//!
//! | file | what lives there | imports (of `dds/`) |
//! |---|---|---|
//! | `error.rs` | `NodeError`, `SecurityError` | none |
//! | `qos.rs` | the QoS profiles of topics, `/clock` and `/parameter_events` | none |
//! | `clock.rs` | the `/clock` filter, `SimClock`, the system clock | none |
//! | `logging.rs` | terminal and `/rosout` logging, log filters | none |
//! | `liveness.rs` | the DDS-liveness watchdog | none |
//! | `memlimit.rs` | the memory ceiling of the nodes | none |
//! | `env.rs` | `ROS_DOMAIN_ID`, `RMW_IMPLEMENTATION` | error |
//! | `security.rs` | DDS Security (SROS2) from the environment | error |
//! | `discovery.rs` | `ros_discovery_info`: one name, one node | error |
//! | `service.rs` | services answered in either request/reply mapping | error |
//! | `type_description.rs` | type descriptions, RIHS01 hashes (and the USER_DATA that announces them), `~/get_type_description` | error, qos, service |
//! | `params_srv.rs` | the parameter store and services | error, qos, service, type_description |
//! | `node.rs` | `RosNode`: publishers, subscriptions, `/clock`, start-up | all but `discovery`, `service` |

pub mod clock;
pub mod discovery;
pub mod env;
pub mod error;
pub mod liveness;
pub mod logging;
pub mod memlimit;
pub mod node;
pub mod params_srv;
pub mod qos;
pub mod security;
pub mod service;
pub mod type_description;
