//! What the ROS environment variables say about a node's transport, read as rcl and the
//! RMWs read them: `ROS_DOMAIN_ID` and `RMW_IMPLEMENTATION`.

use ros2_client::dds::ServiceMapping;

use super::error::NodeError;

/// The request/reply mapping `RMW_IMPLEMENTATION` pins for the parameter services:
/// Cyclone's own for `rmw_cyclonedds_cpp`, the "Enhanced" one for Fast DDS and Connext
/// (in its default "extended" mode); `None` (unset or another RMW) serves both, each
/// request in the mapping it came in (see `service.rs`).
pub fn service_mapping_from_env(rmw: Option<&str>) -> Option<ServiceMapping> {
    match rmw.map(str::trim) {
        Some(r) if r.contains("cyclonedds") => Some(ServiceMapping::Cyclone),
        Some(r) if r.contains("fastrtps") || r.contains("fastdds") || r.contains("connext") => {
            Some(ServiceMapping::Enhanced)
        }
        _ => None,
    }
}

/// Parses `ROS_DOMAIN_ID` (unset or empty means 0).
pub fn domain_id_from_env(v: Option<&str>) -> Result<u16, NodeError> {
    match v.map(str::trim) {
        None | Some("") => Ok(0),
        Some(s) => match s.parse::<u16>() {
            Ok(d) if d <= 232 => Ok(d),
            _ => Err(NodeError::BadDomainId(s.to_string())),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_id_parsing() {
        assert_eq!(domain_id_from_env(None).ok(), Some(0));
        assert_eq!(domain_id_from_env(Some("")).ok(), Some(0));
        assert_eq!(domain_id_from_env(Some(" 42 ")).ok(), Some(42));
        assert!(domain_id_from_env(Some("233")).is_err());
        assert!(domain_id_from_env(Some("-1")).is_err());
        let e = domain_id_from_env(Some("abc")).expect_err("not a number");
        assert!(e.to_string().contains("ROS_DOMAIN_ID `abc`"));
    }

    #[test]
    fn mapping_follows_rmw() {
        assert_eq!(
            service_mapping_from_env(Some("rmw_cyclonedds_cpp")),
            Some(ServiceMapping::Cyclone)
        );
        assert_eq!(
            service_mapping_from_env(Some("rmw_fastrtps_cpp")),
            Some(ServiceMapping::Enhanced)
        );
        assert_eq!(service_mapping_from_env(None), None);
        assert_eq!(service_mapping_from_env(Some("")), None);
    }
}
