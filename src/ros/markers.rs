//! `/planner/markers`: one decision drawn as a `visualization_msgs/MarkerArray` for RViz
//! and Foxglove.
//!
//! Pure: a scene and the decision's [`PlannerStatus`] in, the array out. Each array starts
//! with a `DELETEALL`, so a vehicle that left the scene disappears with the next decision
//! and every marker can live forever (`lifetime` 0) until then; namespaces and ids are
//! stable (the vehicle's id), so a viewer updates a vehicle's marker in place.
//!
//! | namespace | type | what |
//! |---|---|---|
//! | `footprints` | `CUBE` | every vehicle of the scene at its current pose, its own size (the ego's from `vehicle.length/width`, the game's model) |
//! | `trajectories` | `LINE_STRIP` | each player's predicted trajectory, one point per prediction step |
//! | `envelope` | `LINE_STRIP` | a red outline around each vehicle that bound the safety envelope |
//! | `ego_text` | `TEXT_VIEW_FACING` | above the ego: manoeuvre, target, acceleration, solver and its status (id 0), the envelope's rules when it binds (id 1) |
//!
//! Colours: the ego always [`EGO_COLOR`]; another vehicle the [`PALETTE`] entry of its id
//! (stable from decision to decision, unlike its index in the game, which follows the
//! distance to the ego); a vehicle of the scene left out of the game is grey.

use super::msgs::{
    ColorRGBA, Header, Marker, MarkerArray, PlannerStatus, Point, Pose, Quaternion, Vector3,
    VehicleState,
};
use crate::game::BoxDims;
use crate::map::{LaneGraph, LaneletId};

/// What the markers are drawn from, besides the status: the scene the decision saw.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    /// The ego's state, if one was received.
    pub ego: Option<VehicleState>,
    /// The ego's footprint in the game (`vehicle.length/width`).
    pub ego_dims: BoxDims,
    /// The other (accepted) vehicles.
    pub others: Vec<VehicleState>,
}

pub const NS_FOOTPRINTS: &str = "footprints";
pub const NS_TRAJECTORIES: &str = "trajectories";
pub const NS_ENVELOPE: &str = "envelope";
pub const NS_TEXT: &str = "ego_text";

/// The ego's colour (green; the palette has none).
pub const EGO_COLOR: ColorRGBA = rgba(0.1, 0.8, 0.2, 1.0);
/// A vehicle's colour when the game left it out.
pub const IDLE_COLOR: ColorRGBA = rgba(0.6, 0.6, 0.6, 1.0);
/// The binding vehicles' outline.
pub const ENVELOPE_COLOR: ColorRGBA = rgba(1.0, 0.0, 0.0, 1.0);
/// The others' colours, by vehicle id modulo the length (no green, no red).
pub const PALETTE: [ColorRGBA; 8] = [
    rgba(0.12, 0.47, 0.71, 1.0),
    rgba(1.0, 0.5, 0.05, 1.0),
    rgba(0.58, 0.4, 0.74, 1.0),
    rgba(0.55, 0.34, 0.29, 1.0),
    rgba(0.89, 0.47, 0.76, 1.0),
    rgba(0.74, 0.74, 0.13, 1.0),
    rgba(0.09, 0.75, 0.81, 1.0),
    rgba(0.2, 0.2, 0.55, 1.0),
];

/// \[m\] height of the footprint boxes (a car's, roughly).
const BOX_HEIGHT: f64 = 1.5;
/// \[m\] width of the trajectory and outline lines.
const LINE_WIDTH: f64 = 0.25;
/// \[m\] how far the envelope outline stands off the binding vehicle's footprint.
const OUTLINE_MARGIN: f64 = 0.4;
/// \[m\] height of the text lines and of the first line above the ground.
const TEXT_HEIGHT: f64 = 1.2;
const TEXT_Z: f64 = 4.0;

const fn rgba(r: f32, g: f32, b: f32, a: f32) -> ColorRGBA {
    ColorRGBA { r, g, b, a }
}

/// A vehicle id as a marker id (ids above `i32::MAX` wrap into the positive range; two
/// vehicles 2^31 apart would share a marker).
fn marker_id(id: u32) -> i32 {
    (id & 0x7fff_ffff) as i32
}

/// The colour of vehicle `id`: the ego's, its palette entry, or grey out of the game.
pub fn color_of(id: u32, ego: Option<u32>, in_game: bool) -> ColorRGBA {
    if Some(id) == ego {
        EGO_COLOR
    } else if in_game {
        PALETTE[id as usize % PALETTE.len()]
    } else {
        IDLE_COLOR
    }
}

fn identity() -> Pose {
    Pose {
        orientation: Quaternion::from_yaw(0.0),
        ..Default::default()
    }
}

fn marker(header: &Header, ns: &str, id: i32, marker_type: i32) -> Marker {
    Marker {
        header: header.clone(),
        ns: ns.to_string(),
        id,
        marker_type,
        action: Marker::ADD,
        pose: identity(),
        ..Default::default()
    }
}

/// The footprint box of `v` (sized `dims`) at its pose.
fn footprint(header: &Header, v: &VehicleState, dims: BoxDims, color: ColorRGBA) -> Marker {
    Marker {
        pose: Pose {
            position: Point {
                x: v.x,
                y: v.y,
                z: 0.5 * BOX_HEIGHT,
            },
            orientation: Quaternion::from_yaw(v.phi),
        },
        scale: Vector3 {
            x: dims.length,
            y: dims.width,
            z: BOX_HEIGHT,
        },
        color: ColorRGBA { a: 0.8, ..color },
        ..marker(header, NS_FOOTPRINTS, marker_id(v.id), Marker::CUBE)
    }
}

/// A closed red rectangle `OUTLINE_MARGIN` outside `v`'s footprint, just above the box.
fn outline(header: &Header, v: &VehicleState, dims: BoxDims) -> Marker {
    let (s, c) = v.phi.sin_cos();
    let (hl, hw) = (
        0.5 * dims.length + OUTLINE_MARGIN,
        0.5 * dims.width + OUTLINE_MARGIN,
    );
    let corner = |l: f64, w: f64| Point {
        x: v.x + l * c - w * s,
        y: v.y + l * s + w * c,
        z: BOX_HEIGHT + 0.1,
    };
    Marker {
        scale: Vector3 {
            x: LINE_WIDTH,
            ..Default::default()
        },
        color: ENVELOPE_COLOR,
        points: vec![
            corner(hl, hw),
            corner(-hl, hw),
            corner(-hl, -hw),
            corner(hl, -hw),
            corner(hl, hw),
        ],
        ..marker(header, NS_ENVELOPE, marker_id(v.id), Marker::LINE_STRIP)
    }
}

fn text(header: &Header, id: i32, at: (f64, f64), z: f64, body: String) -> Marker {
    Marker {
        pose: Pose {
            position: Point {
                x: at.0,
                y: at.1,
                z,
            },
            ..identity()
        },
        scale: Vector3 {
            z: TEXT_HEIGHT,
            ..Default::default()
        },
        color: rgba(1.0, 1.0, 1.0, 1.0),
        text: body,
        ..marker(header, NS_TEXT, id, Marker::TEXT_VIEW_FACING)
    }
}

/// The ego's line: manoeuvre, target, acceleration, solver and status (or the fallback).
pub fn ego_text(s: &PlannerStatus) -> String {
    let target = if !s.route.is_empty() {
        format!("route {}", s.route)
    } else if s.target_lane >= 0 {
        format!("lane {}", s.target_lane)
    } else {
        "no target".to_string()
    };
    let mut t = format!(
        "{} -> {target}, a={:+.2} m/s^2 | {}: {}",
        s.manoeuvre, s.acceleration, s.solver, s.solver_status
    );
    if s.fallback {
        t.push_str(&format!(" | FALLBACK: {}", s.fallback_reason));
    }
    t
}

/// The envelope's line: each binding vehicle's rule, nearest cause first.
pub fn envelope_text(s: &PlannerStatus) -> String {
    let rules: Vec<String> = s
        .envelope_binding_ids
        .iter()
        .zip(&s.envelope_rules)
        .map(|(id, rule)| format!("{rule} (vehicle {id})"))
        .collect();
    format!("envelope: {}", rules.join(", "))
}

/// The markers of one decision, every one in `header`'s frame and stamp.
pub fn marker_array(header: &Header, scene: &Scene, status: &PlannerStatus) -> MarkerArray {
    let ego_id = scene.ego.as_ref().map(|e| e.id);
    let in_game = |id: u32| status.predictions.iter().any(|p| p.id == id);
    let mut markers = vec![Marker {
        action: Marker::DELETEALL,
        ..marker(header, "", 0, Marker::CUBE)
    }];
    let vehicles = scene
        .ego
        .iter()
        .map(|e| (e, scene.ego_dims))
        .chain(scene.others.iter().map(|v| (v, v.footprint())));
    let mut dims_of = Vec::new();
    for (v, dims) in vehicles {
        let color = color_of(v.id, ego_id, in_game(v.id));
        markers.push(footprint(header, v, dims, color));
        dims_of.push((v, dims));
    }
    for p in &status.predictions {
        let n = p.x.len().min(p.y.len());
        markers.push(Marker {
            scale: Vector3 {
                x: LINE_WIDTH,
                ..Default::default()
            },
            color: color_of(p.id, ego_id, true),
            points: (0..n)
                .map(|k| Point {
                    x: p.x[k],
                    y: p.y[k],
                    z: 0.1,
                })
                .collect(),
            ..marker(header, NS_TRAJECTORIES, marker_id(p.id), Marker::LINE_STRIP)
        });
    }
    let at = scene.ego.as_ref().map_or((0.0, 0.0), |e| (e.x, e.y));
    markers.push(text(header, 0, at, TEXT_Z, ego_text(status)));
    if status.envelope_bound {
        for id in &status.envelope_binding_ids {
            if let Some((v, dims)) = dims_of.iter().find(|(v, _)| v.id == *id) {
                markers.push(outline(header, v, *dims));
            }
        }
        markers.push(text(
            header,
            1,
            at,
            TEXT_Z + 1.5 * TEXT_HEIGHT,
            envelope_text(status),
        ));
    }
    MarkerArray { markers }
}

/// `/planner/map`: the lane graph as RViz and Foxglove draw it, published once (transient
/// local) when the planner plans on a map.
///
/// | namespace | type | what |
/// |---|---|---|
/// | `lanelet_bounds` | `LINE_LIST` | every lanelet's left and right bound, segment by segment (id 0) |
/// | `route` | `LINE_STRIP` | the centreline of each lanelet of the planner's route, in driving order (id: its index in the route) |
/// | `stop_lines` | `LINE_LIST` | every stop or give-way line (id 0; absent when the map has none) |
pub const NS_MAP_BOUNDS: &str = "lanelet_bounds";
pub const NS_MAP_ROUTE: &str = "route";
pub const NS_MAP_STOP_LINES: &str = "stop_lines";
/// Colour of the lanelet bounds (light grey), the route (green, translucent) and stop lines.
pub const MAP_BOUND_COLOR: ColorRGBA = rgba(0.8, 0.8, 0.8, 1.0);
pub const MAP_ROUTE_COLOR: ColorRGBA = rgba(0.1, 0.8, 0.2, 0.5);
pub const MAP_STOP_COLOR: ColorRGBA = rgba(1.0, 1.0, 1.0, 1.0);
/// \[m\] width of the bound lines and of the route's band.
const BOUND_WIDTH: f64 = 0.1;
const ROUTE_WIDTH: f64 = 1.0;

fn point(p: &crate::road::geometry::Point2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

/// The map's markers in `header`'s frame: its bounds, `route`'s centrelines and stop lines.
pub fn map_markers(header: &Header, graph: &LaneGraph, route: &[LaneletId]) -> MarkerArray {
    let line = |ns, id, kind, width, color| Marker {
        scale: Vector3 {
            x: width,
            ..Default::default()
        },
        color,
        ..marker(header, ns, id, kind)
    };
    let mut bounds = line(
        NS_MAP_BOUNDS,
        0,
        Marker::LINE_LIST,
        BOUND_WIDTH,
        MAP_BOUND_COLOR,
    );
    let mut stops = line(
        NS_MAP_STOP_LINES,
        0,
        Marker::LINE_LIST,
        2.0 * BOUND_WIDTH,
        MAP_STOP_COLOR,
    );
    for l in graph.lanelets() {
        for bound in [&l.left, &l.right] {
            for w in bound.points().windows(2) {
                bounds.points.extend([point(&w[0]), point(&w[1])]);
            }
        }
        if let Some([a, b]) = &l.stop_line {
            stops.points.extend([point(a), point(b)]);
        }
    }
    let mut markers = vec![bounds];
    markers.extend(route.iter().enumerate().filter_map(|(i, id)| {
        let l = graph.get(*id)?;
        Some(Marker {
            points: l.centre.points().iter().map(point).collect(),
            ..line(
                NS_MAP_ROUTE,
                i32::try_from(i).unwrap_or(i32::MAX),
                Marker::LINE_STRIP,
                ROUTE_WIDTH,
                MAP_ROUTE_COLOR,
            )
        })
    }));
    if !stops.points.is_empty() {
        markers.push(stops);
    }
    MarkerArray { markers }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::msgs::{PredictedTrajectory, Time};

    fn car(id: u32, x: f64, y: f64, phi: f64, length: f64, width: f64) -> VehicleState {
        VehicleState {
            id,
            x,
            y,
            phi,
            length,
            width,
            speed: 20.0,
            ..Default::default()
        }
    }

    fn prediction(id: u32, steps: usize) -> PredictedTrajectory {
        PredictedTrajectory {
            id,
            dt: 0.5,
            x: (1..=steps).map(|k| k as f64).collect(),
            y: vec![7.5; steps],
            speed: vec![20.0; steps],
            phi: vec![0.0; steps],
            ..Default::default()
        }
    }

    fn scene() -> Scene {
        Scene {
            ego: Some(car(0, 0.0, 7.5, 0.1, 4.5, 1.8)),
            ego_dims: BoxDims {
                length: 4.8,
                width: 1.9,
            },
            others: vec![
                car(3, 20.0, 7.5, 0.0, 12.0, 2.5),
                car(9, -30.0, 2.5, 0.0, 4.0, 1.7),
            ],
        }
    }

    fn status() -> PlannerStatus {
        PlannerStatus {
            manoeuvre: "keep_lane a=-2.0".into(),
            acceleration: -2.0,
            solver: "exact".into(),
            solver_status: "optimal".into(),
            target_lane: 1,
            predictions: vec![prediction(0, 8), prediction(3, 8)],
            ..Default::default()
        }
    }

    fn header() -> Header {
        Header::new(Time { sec: 3, nanosec: 0 }, "road")
    }

    fn of<'a>(a: &'a MarkerArray, ns: &str) -> Vec<&'a Marker> {
        a.markers.iter().filter(|m| m.ns == ns).collect()
    }

    #[test]
    fn deleteall_first_then_one_footprint_per_vehicle_with_its_size_and_pose() {
        let a = marker_array(&header(), &scene(), &status());
        assert_eq!(a.markers[0].action, Marker::DELETEALL);
        assert_eq!(a.markers[0].ns, "");
        assert!(a.markers[1..].iter().all(|m| m.action == Marker::ADD));
        assert!(a.markers.iter().all(|m| m.header == header()));
        let f = of(&a, NS_FOOTPRINTS);
        assert_eq!(f.iter().map(|m| m.id).collect::<Vec<_>>(), [0, 3, 9]);
        assert!(f.iter().all(|m| m.marker_type == Marker::CUBE));
        // The ego at the game's size, the others at their own.
        let sizes: Vec<(f64, f64)> = f.iter().map(|m| (m.scale.x, m.scale.y)).collect();
        assert_eq!(sizes, [(4.8, 1.9), (12.0, 2.5), (4.0, 1.7)]);
        let q = f[0].pose.orientation;
        assert!((2.0 * q.z.atan2(q.w) - 0.1).abs() < 1e-12);
        assert_eq!((f[1].pose.position.x, f[1].pose.position.y), (20.0, 7.5));
        // Colours: the ego's, the palette's for a player, grey for one out of the game.
        assert_eq!(f[0].color.g, EGO_COLOR.g);
        assert_eq!(f[1].color.r, PALETTE[3].r);
        assert_eq!(f[2].color.r, IDLE_COLOR.r);
    }

    #[test]
    fn one_trajectory_per_prediction_point_for_point_in_the_agents_colour() {
        let a = marker_array(&header(), &scene(), &status());
        let t = of(&a, NS_TRAJECTORIES);
        assert_eq!(t.len(), 2);
        assert!(t.iter().all(|m| m.marker_type == Marker::LINE_STRIP));
        assert_eq!(t[1].id, 3);
        assert_eq!(t[1].points.len(), 8);
        assert_eq!((t[1].points[7].x, t[1].points[7].y), (8.0, 7.5));
        assert_eq!(t[0].color, EGO_COLOR);
        assert_eq!(t[1].color, PALETTE[3]);
        assert!(t.iter().all(|m| m.scale.x > 0.0 && m.lifetime.sec == 0));
    }

    #[test]
    fn the_text_says_the_manoeuvre_target_and_solver_status_above_the_ego() {
        let a = marker_array(&header(), &scene(), &status());
        let t = of(&a, NS_TEXT);
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].marker_type, Marker::TEXT_VIEW_FACING);
        assert_eq!((t[0].pose.position.x, t[0].pose.position.y), (0.0, 7.5));
        assert!(t[0].pose.position.z > BOX_HEIGHT && t[0].scale.z > 0.0);
        assert_eq!(
            t[0].text,
            "keep_lane a=-2.0 -> lane 1, a=-2.00 m/s^2 | exact: optimal"
        );
        assert!(of(&a, NS_ENVELOPE).is_empty());

        let mut s = status();
        s.fallback = true;
        s.fallback_reason = "ego state stale".into();
        s.route = "south_left".into();
        assert!(ego_text(&s).contains("route south_left"));
        assert!(ego_text(&s).ends_with("FALLBACK: ego state stale"));
    }

    #[test]
    fn a_binding_envelope_outlines_its_vehicles_in_red_and_names_the_rules() {
        let mut s = status();
        s.envelope_bound = true;
        s.envelope_binding_ids = vec![3, 42];
        s.envelope_rules = vec!["longitudinal".into(), "lane_change".into()];
        let a = marker_array(&header(), &scene(), &s);
        let e = of(&a, NS_ENVELOPE);
        // Vehicle 42 is not in the scene: nothing to outline.
        assert_eq!(e.len(), 1);
        assert_eq!((e[0].id, e[0].color), (3, ENVELOPE_COLOR));
        let p = &e[0].points;
        assert_eq!(p.len(), 5);
        assert_eq!(p[0], p[4]);
        // 12 x 2.5 m at (20, 7.5), heading 0, plus the margin on every side.
        let xs: Vec<f64> = p.iter().map(|q| q.x).collect();
        let ys: Vec<f64> = p.iter().map(|q| q.y).collect();
        let bounds = |v: &[f64]| {
            (
                v.iter().cloned().fold(f64::INFINITY, f64::min),
                v.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        assert_eq!(bounds(&xs), (14.0 - OUTLINE_MARGIN, 26.0 + OUTLINE_MARGIN));
        assert_eq!(bounds(&ys), (6.25 - OUTLINE_MARGIN, 8.75 + OUTLINE_MARGIN));
        let t = of(&a, NS_TEXT);
        assert_eq!(t.len(), 2);
        assert_eq!(
            t[1].text,
            "envelope: longitudinal (vehicle 3), lane_change (vehicle 42)"
        );
    }

    #[test]
    fn no_ego_still_gives_the_text_and_the_others() {
        let sc = Scene {
            ego: None,
            ..scene()
        };
        let a = marker_array(&header(), &sc, &PlannerStatus::default());
        assert_eq!(of(&a, NS_FOOTPRINTS).len(), 2);
        assert_eq!(of(&a, NS_TEXT).len(), 1);
        assert_eq!(marker_id(u32::MAX), i32::MAX);
    }

    #[test]
    fn the_wire_structs_list_the_fields_of_the_jazzy_msg_files() {
        use crate::ros::msgs::{ColorRGBA, CompressedImage, Duration, MeshFile, UVCoordinate};
        fn fields_msg(text: &str) -> Vec<String> {
            text.lines()
                .map(|l| l.split('#').next().unwrap_or("").trim())
                .filter(|l| !l.is_empty())
                .filter_map(|l| l.split_whitespace().nth(1))
                .filter(|n| !n.contains('='))
                .map(str::to_string)
                .collect()
        }
        fn fields_rust<M: serde::Serialize + Default>() -> Vec<String> {
            let y = serde_saphyr::to_string(&M::default()).expect("yaml");
            y.lines()
                .filter(|l| !l.starts_with(' ') && !l.starts_with('-'))
                .filter_map(|l| l.split(':').next())
                .map(|k| k.trim_matches('"').to_string())
                .collect()
        }
        macro_rules! check {
            ($t:ty, $path:literal) => {
                assert_eq!(
                    fields_rust::<$t>(),
                    fields_msg(include_str!(concat!(
                        "../../launch_scripts/msg_std/",
                        $path
                    ))),
                    $path
                )
            };
        }
        check!(Marker, "visualization_msgs/Marker.msg");
        check!(MarkerArray, "visualization_msgs/MarkerArray.msg");
        check!(MeshFile, "visualization_msgs/MeshFile.msg");
        check!(UVCoordinate, "visualization_msgs/UVCoordinate.msg");
        check!(CompressedImage, "sensor_msgs/CompressedImage.msg");
        check!(ColorRGBA, "std_msgs/ColorRGBA.msg");
        check!(Vector3, "geometry_msgs/Vector3.msg");
        check!(Duration, "builtin_interfaces/Duration.msg");
    }
}
