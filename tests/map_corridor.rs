//! A route's carriageway as the planner's road where lanes end: the written motorway
//! (`params/maps/motorway_ramps.osm`), whose leftmost lane is dropped at 900 m and whose
//! on-ramp's acceleration lane ends at 350 m, is one road from its start to its end, the lanes
//! that end being lanes with an end; a route from the dropped lane is driven to its end.

use pgame::map::lanelet2::{parse, Lanelet2Options};
use pgame::map::{Corridor, LaneGraph, LaneletId};
use std::path::PathBuf;
use std::process::Command;

fn map_path() -> String {
    concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/maps/motorway_ramps.osm"
    )
    .to_string()
}

fn motorway() -> LaneGraph {
    let text = std::fs::read_to_string(map_path()).unwrap();
    parse(&text, &Lanelet2Options::default()).unwrap().graph
}

fn corridor(graph: &LaneGraph, from: i64, to: i64) -> Corridor {
    let route = graph
        .shortest_route(LaneletId(from), LaneletId(to), 50.0)
        .expect("a route");
    Corridor::along(graph, &route).expect("a corridor")
}

#[test]
fn a_lane_dropped_on_the_left_is_a_lane_with_an_end() {
    let graph = motorway();
    // From the leftmost lane's start (501) to the end of the lane beside it (413), past the
    // drop at 900 m.
    let c = corridor(&graph, 501, 413);
    assert_eq!(c.truncated_at, None, "the drop does not break the edge");
    assert_eq!(c.lanes, 5, "four motorway lanes and the acceleration lane");
    assert!(c.fit_error < 0.01, "{}", c.fit_error);
    let road = c.highway().unwrap();
    let station = |id: i64, end: bool| {
        let l = graph.get(LaneletId(id)).unwrap();
        let p = if end {
            l.centre.last()
        } else {
            l.centre.first()
        };
        road.to_frenet(p.x, p.y)
    };
    // The dropped lane is the road's leftmost, up to where lanelet 510 ends.
    let drop = station(510, true);
    assert_eq!(road.lane_of(drop.d), 4);
    let left = c
        .lane_extents
        .iter()
        .find(|e| e.lane == 4)
        .expect("an extent");
    assert!(
        left.from == f64::NEG_INFINITY && (left.to - drop.s).abs() < 0.5,
        "{left:?}"
    );
    assert_eq!(road.lane_end(4, drop.s - 100.0), Some(left.to));
    // The lanes right of it run on to the end, in the same lanes of the road.
    let end = station(413, true);
    assert_eq!(road.lane_of(end.d), 3, "{end:?}");
    assert!(end.s > 1190.0, "{end:?}");
    assert_eq!(road.lane_end(3, drop.s), None);
    // The acceleration lane is the road's rightmost lane, beside the motorway.
    let ramp = c
        .lane_extents
        .iter()
        .find(|e| e.lane == 0)
        .expect("an extent");
    let (ramp_from, ramp_to) = (station(102, false).s, station(104, true).s);
    assert!(
        (ramp.from - ramp_from).abs() < 0.5 && (ramp.to - ramp_to).abs() < 0.5,
        "{ramp:?}"
    );
    // A route that does not reach the drop keeps its lanes as before it.
    let short = corridor(&graph, 201, 208);
    assert!(short
        .lane_extents
        .iter()
        .all(|e| e.lane != 4 || e.to.is_finite()));
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pgame-corridor-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Both egos start in the dropped lane and drive their route to its end, 300 m past the
/// drop, among IDM/MOBIL traffic that leaves the lane before it ends.
#[test]
fn a_route_from_the_dropped_lane_is_driven_to_its_end() {
    for ego in ["planner", "idm-mobil"] {
        let out = out_dir(ego);
        let o = Command::new(env!("CARGO_BIN_EXE_pgame"))
            .args(["simulate", "--map", &map_path(), "--ego", ego])
            .args([
                "--start-x",
                "5",
                "--start-y",
                "13.2",
                "--goal-x",
                "1060",
                "--goal-y",
                "452",
            ])
            .args(["--traffic-density", "30", "--duration", "60", "--seed", "2"])
            .args(["--no-figures", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
        let s: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert!(s["corridor_truncated_at"].is_null(), "{ego}: {s}");
        assert_eq!(s["route"][0], 501, "{ego}: {s}");
        assert!(s["route_length"].as_f64().unwrap() > 1190.0, "{ego}: {s}");
        assert_eq!(s["ego_route_completed"], true, "{ego}: {s}");
        assert_eq!(s["collision_count"], 0, "{ego}: {s}");
        assert_eq!(s["off_road_steps"], 0, "{ego}: {s}");
        assert_eq!(s["traffic_off_road_steps"], 0, "{ego}: {s}");
        let _ = std::fs::remove_dir_all(&out);
    }
}
