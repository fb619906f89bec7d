//! A simulated episode as an MCAP file with ROS 2 message schemas (`ros2msg` encoding) and
//! CDR messages, as rosbag2's mcap storage writes them: `ros2 bag info/play` and Foxglove
//! open it. Each integration step becomes one message on each of `/clock`
//! (`rosgraph_msgs/msg/Clock`), `/ego/state` (`pgame_msgs/msg/VehicleState`) and
//! `/traffic/vehicles` (`pgame_msgs/msg/VehicleStateArray`), stamped with the simulated time
//! — the topics the traffic node publishes during the same run.
//!
//! The schemas are the `.msg` files the nodes are built against (msg/ and the standard
//! ones in launch_scripts/msg_std), embedded at build time, each with its dependencies in
//! the `ros2msg` layout (`====` separator, `MSG: pkg/Type`).

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use ros2_client::dds::rustdds::{serialization, RepresentationIdentifier};
use serde::Serialize;

use super::msgs::{Clock, Header, RosMessage, Time, VehicleState, VehicleStateArray};
use crate::sim::world::{Motion, SimVehicle, VehicleRecord};
use crate::sim::Episode;

/// Errors of writing an MCAP log.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum McapLogError {
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    #[error("CDR encoding of a {ty}: {reason}")]
    Cdr { ty: &'static str, reason: String },
    #[error("simulated time {0} s is outside the MCAP timestamp range")]
    Time(f64),
}

const TIME_MSG: &str = include_str!("../../launch_scripts/msg_std/builtin_interfaces/Time.msg");
const HEADER_MSG: &str = include_str!("../../launch_scripts/msg_std/std_msgs/Header.msg");
const CLOCK_MSG: &str = include_str!("../../launch_scripts/msg_std/rosgraph_msgs/Clock.msg");
const VEHICLE_STATE_MSG: &str = include_str!("../../msg/msg/VehicleState.msg");
const VEHICLE_STATE_ARRAY_MSG: &str = include_str!("../../msg/msg/VehicleStateArray.msg");

/// A `ros2msg` schema: the type's definition, then each dependency's after a separator.
fn ros2msg(main: &str, deps: &[(&str, &str)]) -> String {
    let mut out = main.trim_end().to_string();
    out.push('\n');
    for (name, text) in deps {
        out.push_str(&"=".repeat(80));
        out.push_str(&format!("\nMSG: {name}\n"));
        out.push_str(text.trim_end());
        out.push('\n');
    }
    out
}

/// The schemas of the three topics, by full ROS type name.
pub fn schemas() -> Vec<(String, String)> {
    let time = ("builtin_interfaces/Time", TIME_MSG);
    let header = ("std_msgs/Header", HEADER_MSG);
    vec![
        (Clock::ros_type(), ros2msg(CLOCK_MSG, &[time])),
        (
            VehicleState::ros_type(),
            ros2msg(VEHICLE_STATE_MSG, &[header, time]),
        ),
        (
            VehicleStateArray::ros_type(),
            ros2msg(
                VEHICLE_STATE_ARRAY_MSG,
                &[("pgame_msgs/VehicleState", VEHICLE_STATE_MSG), header, time],
            ),
        ),
    ]
}

/// A message as rosbag2 stores it: the CDR encapsulation header, then little-endian CDR.
pub fn cdr<M: RosMessage + Serialize>(m: &M) -> Result<Vec<u8>, McapLogError> {
    let mut out = vec![0x00, 0x01, 0x00, 0x00];
    serialization::to_writer_with_rep_id(&mut out, m, RepresentationIdentifier::CDR_LE).map_err(
        |e| McapLogError::Cdr {
            ty: M::NAME,
            reason: e.to_string(),
        },
    )?;
    Ok(out)
}

/// A logged vehicle as the traffic node would publish it (dims, route and desired speed
/// from the world's vehicle of that id).
fn vehicle_msg(r: &VehicleRecord, header: &Header, world: &[SimVehicle]) -> VehicleState {
    let v = world.iter().find(|v| v.id == r.id);
    let route = v.and_then(|v| match &v.motion {
        Motion::Route { route, .. } => Some(route.name()),
        Motion::Highway { .. } => None,
    });
    VehicleState {
        header: header.clone(),
        id: r.id.0,
        x: r.x,
        y: r.y,
        speed: r.v,
        phi: r.heading,
        beta: r.beta,
        length: v.map_or(f64::NAN, |v| v.dims.length),
        width: v.map_or(f64::NAN, |v| v.dims.width),
        lane: i32::try_from(r.lane).unwrap_or(VehicleState::LANE_UNKNOWN),
        station: if route.is_some() { r.s } else { f64::NAN },
        route: route.unwrap_or_default(),
        desired_speed: v.map_or(f64::NAN, |v| v.desired_speed),
    }
}

/// Writes `episode` (run in a world whose vehicles are `vehicles`) to `out`. Returns the
/// number of messages written.
pub fn write_episode<W: Write + Seek>(
    out: W,
    episode: &Episode,
    vehicles: &[SimVehicle],
) -> Result<u64, McapLogError> {
    let mut w = mcap::WriteOptions::new()
        .profile("ros2")
        .library(concat!("pgame ", env!("CARGO_PKG_VERSION")))
        .create(out)?;
    let mut channel = BTreeMap::new();
    for (name, text) in schemas() {
        let schema = w.add_schema(&name, "ros2msg", text.as_bytes())?;
        channel.insert(name, schema);
    }
    let none = BTreeMap::new();
    let clock = w.add_channel(channel[&Clock::ros_type()], "/clock", "cdr", &none)?;
    let ego = w.add_channel(
        channel[&VehicleState::ros_type()],
        "/ego/state",
        "cdr",
        &none,
    )?;
    let traffic = w.add_channel(
        channel[&VehicleStateArray::ros_type()],
        "/traffic/vehicles",
        "cdr",
        &none,
    )?;
    let mut sequence = 0u32;
    let mut count = 0u64;
    for step in &episode.steps {
        let stamp = Time::from_secs_f64(step.time);
        let nanos = u64::try_from(stamp.to_nanos()).map_err(|_| McapLogError::Time(step.time))?;
        let header = Header::new(stamp, "road");
        let (mine, others): (Vec<_>, Vec<_>) =
            step.vehicles.iter().partition(|r| r.id == episode.ego);
        let mut put = |channel_id: u16, data: Vec<u8>| -> Result<(), McapLogError> {
            sequence = sequence.wrapping_add(1);
            count += 1;
            w.write_to_known_channel(
                &mcap::records::MessageHeader {
                    channel_id,
                    sequence,
                    log_time: nanos,
                    publish_time: nanos,
                },
                &data,
            )?;
            Ok(())
        };
        put(clock, cdr(&Clock { clock: stamp })?)?;
        if let Some(r) = mine.first() {
            put(ego, cdr(&vehicle_msg(r, &header, vehicles))?)?;
        }
        let array = VehicleStateArray {
            header: header.clone(),
            vehicles: others
                .iter()
                .map(|r| vehicle_msg(r, &header, vehicles))
                .collect(),
        };
        put(traffic, cdr(&array)?)?;
    }
    w.finish()?;
    Ok(count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schemas_carry_their_dependencies() {
        let s: BTreeMap<String, String> = schemas().into_iter().collect();
        let array = &s["pgame_msgs/msg/VehicleStateArray"];
        assert!(array.starts_with(VEHICLE_STATE_ARRAY_MSG.trim_end()));
        for dep in [
            "MSG: pgame_msgs/VehicleState\n",
            "MSG: std_msgs/Header\n",
            "MSG: builtin_interfaces/Time\n",
        ] {
            assert!(array.contains(dep), "{dep}");
        }
        assert!(s["rosgraph_msgs/msg/Clock"].contains("MSG: builtin_interfaces/Time\n"));
    }

    #[test]
    fn messages_start_with_the_cdr_encapsulation_header() {
        let b = cdr(&Clock {
            clock: Time::from_secs_f64(1.5),
        })
        .expect("cdr");
        assert_eq!(b, [0, 1, 0, 0, 1, 0, 0, 0, 0x00, 0x65, 0xcd, 0x1d]);
    }
}
