//! The paper's intersection as a lane graph (`params/maps/paper_intersection.osm`, Lanelet2,
//! written by `scripts/gen_maps.py`; `road: intersection: map:` with compass route names)
//! is the intersection the simulator draws (`road::Intersection::new`): the same twelve
//! routes within the junction fit's tolerance, the same conflicts, no rule between any two
//! (an all-way stop), and the paper's intersection scenario runs on it as on the drawn one.

use pgame::game::Environment;
use pgame::map::conflict::conflict_areas;
use pgame::map::junction::{compass_names, junction, CompassError, JunctionParams};
use pgame::map::parse_with_controls;
use pgame::road::Intersection;
use pgame::sim::scenario::RunOptions;
use pgame::sim::{run_episode, Scenario};
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scenario(name: &str) -> Scenario {
    Scenario::load(root().join("params/scenarios").join(name)).expect("scenario loads")
}

fn intersection(sc: &Scenario) -> Arc<Intersection> {
    match sc.environment().expect("environment") {
        Environment::Intersection(ix) => ix,
        Environment::Highway(_) => panic!("an intersection scenario"),
    }
}

#[test]
fn the_lane_graph_intersection_is_the_drawn_one() {
    let drawn = intersection(&scenario("intersection.yaml"));
    let mapped = intersection(&scenario("intersection_map.yaml"));
    assert_eq!(mapped.routes().len(), 12);
    assert!(!mapped.has_rules(), "an all-way stop orders no pair");
    assert!(
        (mapped.lane_width() - 4.0).abs() < 1e-6,
        "{}",
        mapped.lane_width()
    );
    for d in drawn.routes() {
        let m = mapped
            .route_by_name(&d.name())
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(d.approach == 0, m.approach == mapped.routes()[0].approach);
        // Same start, same stations: the fitted path stays within the fit's tolerance of the
        // drawn one at every station both have.
        let len = d.path.length().min(m.path.length());
        let mut worst: f64 = 0.0;
        let mut s = 0.0;
        while s <= len {
            let (p, q) = (d.path.pose(s), m.path.pose(s));
            worst = worst.max((p.x - q.x).hypot(p.y - q.y));
            s += 0.25;
        }
        assert!(worst <= 0.1, "{}: {worst} m apart", d.name());
        assert!((d.box_entry - m.box_entry).abs() < 1e-6, "{}", d.name());
        // The drawn right turn's exit is w/2 longer (its path runs on 42 m past the arc).
        let longer = if d.name().ends_with("right") {
            2.0
        } else {
            0.0
        };
        assert!(
            (d.path.length() - longer - m.path.length()).abs() < 0.1,
            "{}: {} / {}",
            d.name(),
            d.path.length(),
            m.path.length()
        );
    }
    // The same pairs conflict, over the same stretches (to the sampling step and the fit).
    let mut worst: f64 = 0.0;
    for a in drawn.routes() {
        for b in drawn.routes() {
            let (ma, mb) = (
                mapped.route_by_name(&a.name()).unwrap(),
                mapped.route_by_name(&b.name()).unwrap(),
            );
            match (drawn.conflict(a, b), mapped.conflict(&ma, &mb)) {
                (None, None) => {}
                (Some(zd), Some(zm)) => {
                    for (x, y, la, lb) in [
                        (zd.a.0, zm.a.0, a.path.length(), ma.path.length()),
                        (zd.a.1, zm.a.1, a.path.length(), ma.path.length()),
                        (zd.b.0, zm.b.0, b.path.length(), mb.path.length()),
                        (zd.b.1, zm.b.1, b.path.length(), mb.path.length()),
                    ] {
                        // A zone that runs to a route's end ends at its (different) length.
                        if !((x - la).abs() < 1e-6 && (y - lb).abs() < 1e-6) {
                            worst = worst.max((x - y).abs());
                        }
                    }
                }
                (zd, zm) => panic!(
                    "{} / {}: {zd:?} drawn, {zm:?} on the map",
                    a.name(),
                    b.name()
                ),
            }
        }
    }
    assert!(worst <= 0.5, "conflict zones {worst} m apart");
    println!("conflict zones at most {worst} m apart");
}

#[test]
fn the_paper_scenario_runs_on_the_lane_graph_intersection_as_on_the_drawn_one() {
    let run = |name: &str| {
        let sc = scenario(name);
        let mut world = sc.build_world(RunOptions::default()).expect("world builds");
        run_episode(&mut world, sc.duration).expect("episode runs")
    };
    let (drawn, mapped) = (run("intersection.yaml"), run("intersection_map.yaml"));
    assert_eq!(drawn.ids(), mapped.ids());
    let (mut far, mut faster): (f64, f64) = (0.0, 0.0);
    for id in drawn.ids() {
        let (a, b) = (drawn.track(id), mapped.track(id));
        assert_eq!(a.len(), b.len());
        assert!(a.len() > 100, "the run is logged");
        for ((ta, ra), (tb, rb)) in a.iter().zip(&b) {
            assert_eq!(ta, tb);
            far = far.max((ra.x - rb.x).hypot(ra.y - rb.y));
            faster = faster.max((ra.v - rb.v).abs());
        }
    }
    // Positions differ by the fit (at most 0.1 m), speeds hardly at all.
    assert!(far <= 0.1 && faster <= 1e-3, "{far} m, {faster} m/s");
    let (sa, sb) = (drawn.summary(), mapped.summary());
    assert_eq!(sa.collision_count, 0);
    assert_eq!(sb.collision_count, 0);
    assert!((sa.ego_mean_speed - sb.ego_mean_speed).abs() < 1e-3);
}

#[test]
fn compass_names_are_refused_where_an_approach_has_two_lanes() {
    let text = std::fs::read_to_string(root().join("params/maps/four_arm.osm")).unwrap();
    let (graph, controls) = parse_with_controls("osm", &text).unwrap();
    let areas = conflict_areas(&graph, &controls).unwrap();
    let j = junction(&graph, &areas, 0, &JunctionParams::default()).unwrap();
    match compass_names(&j.intersection) {
        Err(CompassError::SameName { name, routes }) => {
            assert_eq!(name, "south_straight", "{routes:?}");
        }
        other => panic!("{other:?}"),
    }
    // The T-junction's six routes have compass names, and keep their rules under them.
    let text = std::fs::read_to_string(root().join("params/maps/t_junction.osm")).unwrap();
    let (graph, controls) = parse_with_controls("osm", &text).unwrap();
    let areas = conflict_areas(&graph, &controls).unwrap();
    let j = junction(&graph, &areas, 0, &JunctionParams::default()).unwrap();
    let names = compass_names(&j.intersection).unwrap();
    let ix = j.intersection.clone().with_route_names(&names).unwrap();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(
        sorted,
        [
            "east_left",
            "east_straight",
            "south_left",
            "south_right",
            "west_right",
            "west_straight"
        ]
    );
    let route = |n: &str| ix.route_by_name(n).unwrap();
    let old = |n: &str| j.intersection.route_by_name(n).unwrap();
    assert_eq!(
        ix.gives_way(&route("south_left"), &route("west_straight")),
        Some(true)
    );
    assert_eq!(
        ix.gives_way(&route("south_left"), &route("west_straight")),
        j.intersection.gives_way(&old("31-42-23"), &old("11-12-13"))
    );
    assert!(j.intersection.with_route_names(&names[..5]).is_err());
    let mut twice = names.clone();
    twice[1] = twice[0].clone();
    assert!(ix.clone().with_route_names(&twice).is_err());
}

#[test]
fn a_map_intersection_with_a_drawn_lane_width_or_an_unknown_route_is_refused() {
    let text =
        std::fs::read_to_string(root().join("params/scenarios/intersection_map.yaml")).unwrap();
    let base = Some(Path::new(env!("CARGO_MANIFEST_DIR")).join("params/scenarios"));
    let widened = text.replace(
        "    approach_length: 40.0",
        "    lane_width: 5.0\n    approach_length: 40.0",
    );
    assert_ne!(widened, text);
    let e = Scenario::parse_in(&widened, base.as_deref())
        .unwrap_err()
        .to_string();
    assert!(e.contains("lane width from the map"), "{e}");
    let by_lanelets = text.replace("route_names: compass", "route_names: lanelets");
    let e = Scenario::parse_in(&by_lanelets, base.as_deref())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("south_straight") && e.contains("101-111-303"),
        "{e}"
    );
    let missing = text.replace("paper_intersection.osm", "no_such_map.osm");
    let e = Scenario::parse_in(&missing, base.as_deref())
        .unwrap_err()
        .to_string();
    assert!(e.contains("no_such_map.osm"), "{e}");
}
