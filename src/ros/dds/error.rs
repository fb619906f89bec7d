//! The errors of the DDS edge. A leaf: it imports nothing else of `dds/`, so that every
//! part of the node base (services, parameters, type descriptions, security, discovery)
//! can return them without importing the node that is built from those parts.

use std::path::PathBuf;

use crate::ros::args::ArgsError;

/// Errors of node creation and I/O set-up.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum NodeError {
    #[error(transparent)]
    Args(#[from] ArgsError),
    #[error("ROS_DOMAIN_ID `{0}` is not an integer in 0..=232")]
    BadDomainId(String),
    #[error("invalid ROS name `{name}`: {reason}")]
    BadName { name: String, reason: String },
    #[error("DDS: {0}")]
    Dds(String),
    #[error("{0}")]
    Config(String),
    #[error(transparent)]
    Security(#[from] SecurityError),
}

/// Why a secured node cannot start.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum SecurityError {
    #[error("SECURITY ERROR: ROS_SECURITY_ENABLE is true, ROS_SECURITY_STRATEGY is Enforce and ROS_SECURITY_KEYSTORE is not set")]
    NoKeystore,
    #[error("SECURITY ERROR: directory '{0}' does not exist (enclave not in the keystore)")]
    NoEnclave(PathBuf),
    #[error("SECURITY ERROR: couldn't find all security files in '{dir}': missing {missing}")]
    MissingFiles { dir: PathBuf, missing: String },
    #[error("SECURITY ERROR: ROS_SECURITY_STRATEGY is Enforce but this build has no DDS Security (build with `--features security`)")]
    NotBuilt,
    #[error("SECURITY ERROR: {file}: {reason}")]
    BadFile { file: PathBuf, reason: String },
    #[error("SECURITY ERROR: the DDS participant refused the security files in '{dir}': {reason}")]
    Refused { dir: PathBuf, reason: String },
}
