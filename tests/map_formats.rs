//! One road, two formats, one lane graph: the maps written here (`params/maps`, by
//! `scripts/gen_maps.py`) read by the CommonRoad reader and by the Lanelet2 reader give the same
//! lanelets (ids, bounds to the millimetre, speed limits, stop lines) and the same topology
//! (successors, predecessors, neighbours with their direction), and a route over one is a route
//! over the other.

use pgame::map::lanelet2::{self, Lanelet2Options};
use pgame::map::{commonroad, LaneGraph, Lanelet};

const MAPS: [&str; 6] = [
    "paper_highway",
    "paper_curved",
    "motorway_ramps",
    "t_junction",
    "four_arm",
    "roundabout",
];

fn read(name: &str, ext: &str) -> String {
    let p = format!("{}/params/maps/{name}.{ext}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn sorted(mut v: Vec<pgame::map::LaneletId>) -> Vec<pgame::map::LaneletId> {
    v.sort();
    v
}

fn close_points(a: &Lanelet, b: &Lanelet, name: &str) {
    for (bound, pa, pb) in [
        ("left", a.left.points(), b.left.points()),
        ("right", a.right.points(), b.right.points()),
    ] {
        assert_eq!(pa.len(), pb.len(), "{name} {} {bound}", a.id);
        for (p, q) in pa.iter().zip(pb) {
            assert!((p - q).norm() < 1e-3, "{name} {} {bound}: {p} vs {q}", a.id);
        }
    }
}

fn same_graph(cr: &LaneGraph, l2: &LaneGraph, name: &str) {
    let mut ids: Vec<_> = cr.lanelets().iter().map(|l| l.id).collect();
    let mut other: Vec<_> = l2.lanelets().iter().map(|l| l.id).collect();
    ids.sort();
    other.sort();
    assert_eq!(ids, other, "{name}: the same lanelets");
    assert!(ids.len() >= 12, "{name}: {} lanelets", ids.len());
    for a in cr.lanelets() {
        let b = l2.get(a.id).expect("same ids");
        close_points(a, b, name);
        assert_eq!(
            sorted(a.successors.clone()),
            sorted(b.successors.clone()),
            "{name} {}",
            a.id
        );
        assert_eq!(
            sorted(a.predecessors.clone()),
            sorted(b.predecessors.clone()),
            "{name} {}",
            a.id
        );
        assert_eq!(a.left_neighbour, b.left_neighbour, "{name} {} left", a.id);
        assert_eq!(
            a.right_neighbour, b.right_neighbour,
            "{name} {} right",
            a.id
        );
        match (a.speed_limit, b.speed_limit) {
            (Some(x), Some(y)) => assert!((x - y).abs() < 1e-3, "{name} {}: {x} vs {y}", a.id),
            (x, y) => assert_eq!(x, y, "{name} {} speed limit", a.id),
        }
        match (a.stop_line, b.stop_line) {
            (Some(x), Some(y)) => {
                assert!(
                    (x[0] - y[0]).norm() < 1e-3 && (x[1] - y[1]).norm() < 1e-3,
                    "{name} {}",
                    a.id
                )
            }
            (x, y) => assert_eq!(x.is_some(), y.is_some(), "{name} {} stop line", a.id),
        }
    }
}

#[test]
fn commonroad_and_lanelet2_readings_of_one_map_are_one_graph() {
    for name in MAPS {
        let cr = commonroad::parse(&read(name, "xml")).unwrap_or_else(|e| panic!("{name}: {e}"));
        let l2 = lanelet2::parse(&read(name, "osm"), &Lanelet2Options::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        same_graph(&cr.graph, &l2.graph, name);
        // A route found on one is the route on the other.
        let ids: Vec<_> = cr.graph.lanelets().iter().map(|l| l.id).collect();
        let (first, last) = (ids[0], ids[ids.len() - 1]);
        assert_eq!(
            cr.graph.shortest_route(first, last, 50.0),
            l2.graph.shortest_route(first, last, 50.0),
            "{name}"
        );
    }
}
