//! The live view without ROS: the planner serves the Foxglove WebSocket protocol through the
//! Foxglove SDK (crate `foxglove`), so the Foxglove app (or any client of the protocol)
//! connects to `ws://HOST:PORT` and sees each decision as it is made, with no ROS
//! installation and no DDS on the viewer's side.
//!
//! | channel | encoding | what | rate |
//! |---|---|---|---|
//! | `/live/scene` | protobuf `foxglove.SceneUpdate` | the decision's `/planner/markers` (vehicles' footprints, predicted trajectories, envelope outlines, the ego's text) as scene entities, and the ego's planned path (entity `ego_path`) | once per decision |
//! | `/live/status` | JSON | `/planner/status` field for field | once per decision |
//! | `/live/command` | JSON | `/ego/command` field for field | every command (`control_rate`) |
//!
//! Entities are named `<namespace>/<id>` after the markers they come from, so the scene
//! updates a vehicle in place; each update starts by deleting every entity (the markers'
//! `DELETEALL`), so a vehicle that left the scene disappears with the next decision. Each
//! message carries the decision's stamp (ROS time; sim time with `use_sim_time`) as its log
//! time. [`scene_update`] is the pure conversion; [`LiveView`] owns the server and its
//! channels (its own SDK context, so nothing else in the process publishes on it).
//!
//! With nobody connected a message costs an encode and nothing is sent; a slow client
//! loses messages (the SDK's bounded per-client queue), never the planner's time.

use std::sync::Arc;

use foxglove::messages::{
    line_primitive, scene_entity_deletion, Color, CubePrimitive, KeyValuePair, LinePrimitive,
    Point3, Pose as FgPose, Quaternion as FgQuaternion, SceneEntity, SceneEntityDeletion,
    SceneUpdate, TextPrimitive, Timestamp, Vector3 as FgVector3,
};
use foxglove::{Channel, Context, RawChannel, WebSocketServerHandle};
use serde::Serialize;

use super::markers::{EGO_COLOR, NS_FOOTPRINTS};
use super::msgs::{
    AckermannDriveStamped, ColorRGBA, Header, Marker, MarkerArray, Path, PlannerStatus, Point,
    Pose, Time,
};

pub const SCENE_TOPIC: &str = "/live/scene";
pub const STATUS_TOPIC: &str = "/live/status";
pub const COMMAND_TOPIC: &str = "/live/command";
/// Id of the entity that draws the ego's planned path.
pub const PATH_ENTITY: &str = "ego_path";
/// \[m\] width of the planned path's line.
const PATH_WIDTH: f64 = 0.3;

/// A Foxglove timestamp of a ROS time (negative times, which ROS time never has, are 0).
fn timestamp(t: &Time) -> Timestamp {
    Timestamp::new(u32::try_from(t.sec).unwrap_or(0), t.nanosec)
}

fn color(c: &ColorRGBA) -> Color {
    Color {
        r: f64::from(c.r),
        g: f64::from(c.g),
        b: f64::from(c.b),
        a: f64::from(c.a),
    }
}

fn point(p: &Point) -> Point3 {
    Point3 {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

fn pose(p: &Pose) -> FgPose {
    FgPose {
        position: Some(FgVector3 {
            x: p.position.x,
            y: p.position.y,
            z: p.position.z,
        }),
        orientation: Some(FgQuaternion {
            x: p.orientation.x,
            y: p.orientation.y,
            z: p.orientation.z,
            w: p.orientation.w,
        }),
    }
}

fn entity(header: &Header, id: String) -> SceneEntity {
    SceneEntity {
        timestamp: Some(timestamp(&header.stamp)),
        frame_id: header.frame_id.clone(),
        id,
        ..Default::default()
    }
}

/// The scene entity a marker draws, `None` for the types `/planner/markers` does not use
/// (arrows, spheres, meshes, point lists).
fn marker_entity(m: &Marker) -> Option<SceneEntity> {
    let mut e = entity(&m.header, format!("{}/{}", m.ns, m.id));
    e.metadata = vec![
        KeyValuePair {
            key: "namespace".into(),
            value: m.ns.clone(),
        },
        KeyValuePair {
            key: "id".into(),
            value: m.id.to_string(),
        },
    ];
    let line = |kind: line_primitive::Type| LinePrimitive {
        r#type: kind as i32,
        pose: Some(pose(&m.pose)),
        thickness: m.scale.x,
        scale_invariant: false,
        points: m.points.iter().map(point).collect(),
        color: Some(color(&m.color)),
        ..Default::default()
    };
    match m.marker_type {
        Marker::CUBE => e.cubes.push(CubePrimitive {
            pose: Some(pose(&m.pose)),
            size: Some(FgVector3 {
                x: m.scale.x,
                y: m.scale.y,
                z: m.scale.z,
            }),
            color: Some(color(&m.color)),
        }),
        Marker::LINE_STRIP => e.lines.push(line(line_primitive::Type::LineStrip)),
        Marker::LINE_LIST => e.lines.push(line(line_primitive::Type::LineList)),
        Marker::TEXT_VIEW_FACING => e.texts.push(TextPrimitive {
            pose: Some(pose(&m.pose)),
            billboard: true,
            font_size: m.scale.z,
            scale_invariant: false,
            color: Some(color(&m.color)),
            text: m.text.clone(),
        }),
        _ => return None,
    }
    Some(e)
}

/// One decision as a scene update: everything earlier deleted, then an entity per marker
/// of `markers` (a `DELETEALL` marker is the deletion) and the ego's planned `path`.
pub fn scene_update(markers: &MarkerArray, path: &Path) -> SceneUpdate {
    let mut update = SceneUpdate {
        deletions: vec![SceneEntityDeletion {
            timestamp: Some(timestamp(&path.header.stamp)),
            r#type: scene_entity_deletion::Type::All as i32,
            id: String::new(),
        }],
        entities: markers
            .markers
            .iter()
            .filter(|m| m.action == Marker::ADD)
            .filter_map(marker_entity)
            .collect(),
    };
    let mut plan = entity(&path.header, PATH_ENTITY.to_string());
    plan.lines.push(LinePrimitive {
        r#type: line_primitive::Type::LineStrip as i32,
        pose: Some(pose(&Pose::default())),
        thickness: PATH_WIDTH,
        points: path.poses.iter().map(|p| point(&p.pose.position)).collect(),
        color: Some(color(&EGO_COLOR)),
        ..Default::default()
    });
    update.entities.push(plan);
    update
}

/// How many entities of `update` draw a vehicle (its footprint).
pub fn vehicle_count(update: &SceneUpdate) -> usize {
    let prefix = format!("{NS_FOOTPRINTS}/");
    update
        .entities
        .iter()
        .filter(|e| e.id.starts_with(&prefix))
        .count()
}

/// The Foxglove WebSocket server of a node and its channels.
pub struct LiveView {
    /// The SDK context the channels and the server belong to (they hold it weakly).
    _ctx: Arc<Context>,
    scene: Channel<SceneUpdate>,
    status: Arc<RawChannel>,
    command: Arc<RawChannel>,
    server: WebSocketServerHandle,
}

impl LiveView {
    /// Starts the server on `host:port` (port 0: any free port, see [`LiveView::port`]) on
    /// the current tokio runtime, named `name` in the client's connection list.
    pub async fn start(name: &str, host: &str, port: u16) -> Result<LiveView, String> {
        let ctx = Context::new();
        let scene = ctx.channel_builder(SCENE_TOPIC).build::<SceneUpdate>();
        let json = |topic: &str| {
            ctx.channel_builder(topic)
                .message_encoding("json")
                .build_raw()
                .map_err(|e| format!("channel {topic}: {e}"))
        };
        let status = json(STATUS_TOPIC)?;
        let command = json(COMMAND_TOPIC)?;
        let server = ctx
            .websocket_server()
            .name(name)
            .bind(host, port)
            .start()
            .await
            .map_err(|e| format!("Foxglove WebSocket server on {host}:{port}: {e}"))?;
        Ok(LiveView {
            _ctx: ctx,
            scene,
            status,
            command,
            server,
        })
    }

    /// The port the server listens on.
    pub fn port(&self) -> u16 {
        self.server.port()
    }

    /// Publishes one decision: its scene and its status, stamped with the decision's time.
    pub fn decision(&self, markers: &MarkerArray, path: &Path, status: &PlannerStatus) {
        let t = status.header.stamp.to_nanos().max(0) as u64;
        if self.scene.has_sinks() {
            self.scene.log_with_time(&scene_update(markers, path), t);
        }
        log_json(&self.status, status, t);
    }

    /// Publishes a command, stamped with its time.
    pub fn command(&self, cmd: &AckermannDriveStamped) {
        log_json(
            &self.command,
            cmd,
            cmd.header.stamp.to_nanos().max(0) as u64,
        );
    }
}

fn log_json<T: Serialize>(channel: &RawChannel, msg: &T, t: u64) {
    if !channel.has_sinks() {
        return;
    }
    match serde_json::to_vec(msg) {
        Ok(bytes) => channel.log_with_meta(&bytes, foxglove::PartialMetadata { log_time: Some(t) }),
        Err(e) => log::warn!(target: "pgame::live", "{}: {e}", channel.topic()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::BoxDims;
    use crate::ros::markers::{marker_array, Scene, NS_TRAJECTORIES};
    use crate::ros::msgs::{PoseStamped, PredictedTrajectory, VehicleState};

    fn header() -> Header {
        Header::new(Time::from_nanos(2_500_000_000), "road")
    }

    fn vehicle(id: u32, x: f64) -> VehicleState {
        VehicleState {
            id,
            x,
            y: 2.5,
            length: 4.5,
            width: 2.0,
            ..Default::default()
        }
    }

    #[test]
    fn a_decision_becomes_its_vehicles_predictions_and_path() {
        let scene = Scene {
            ego: Some(vehicle(0, 10.0)),
            ego_dims: BoxDims {
                length: 4.5,
                width: 2.0,
            },
            others: vec![vehicle(3, 30.0), vehicle(7, 50.0)],
        };
        let status = PlannerStatus {
            header: header(),
            predictions: vec![PredictedTrajectory {
                id: 3,
                x: vec![30.0, 35.0, 40.0],
                y: vec![2.5, 2.5, 2.5],
                ..Default::default()
            }],
            ..Default::default()
        };
        let markers = marker_array(&header(), &scene, &status);
        let path = Path {
            header: header(),
            poses: (0..5)
                .map(|k| PoseStamped {
                    header: header(),
                    pose: Pose {
                        position: Point {
                            x: 10.0 + 6.0 * k as f64,
                            y: 2.5,
                            z: 0.0,
                        },
                        ..Default::default()
                    },
                })
                .collect(),
        };
        let u = scene_update(&markers, &path);
        assert_eq!(u.deletions.len(), 1);
        assert_eq!(
            u.deletions[0].r#type,
            scene_entity_deletion::Type::All as i32
        );
        assert_eq!(vehicle_count(&u), 3);
        let by_id = |id: &str| u.entities.iter().find(|e| e.id == id).expect(id);
        let ego = by_id("footprints/0");
        assert_eq!(ego.frame_id, "road");
        assert_eq!(ego.timestamp, Some(Timestamp::new(2, 500_000_000)));
        let cube = &ego.cubes[0];
        assert_eq!(cube.size.unwrap().x, 4.5);
        assert_eq!(cube.pose.unwrap().position.unwrap().x, 10.0);
        let pred = by_id(&format!("{NS_TRAJECTORIES}/3"));
        assert_eq!(pred.lines[0].points.len(), 3);
        assert_eq!(pred.lines[0].points[2].x, 40.0);
        let plan = by_id(PATH_ENTITY);
        assert_eq!(plan.lines[0].points.len(), 5);
        assert_eq!(plan.lines[0].points[4].x, 34.0);
        assert!(by_id("ego_text/0").texts[0].text.len() > 3);
    }
}
