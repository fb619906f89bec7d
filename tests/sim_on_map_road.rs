//! The paper's lane-change scenarios on the lane-graph version of its highway
//! (`params/maps/paper_highway.osm` read, routed and fitted as a corridor, `road: highway:
//! map:`) run exactly as on the highway the simulator draws: every vehicle's every logged
//! state is the same; scenario 4 runs on its road's OpenDRIVE file as on its Lanelet2 file.

use pgame::game::AgentId;
use pgame::sim::scenario::RunOptions;
use pgame::sim::{run_episode, Episode, Scenario};
use std::path::Path;

fn dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("params/scenarios")
}

fn run(sc: &Scenario) -> Episode {
    let mut world = sc.build_world(RunOptions::default()).expect("world builds");
    run_episode(&mut world, sc.duration).expect("episode runs")
}

const MAP_ROAD: &str = "road:
  highway:
    map: {file: ../maps/paper_highway.osm, start: [1.0, 2.5], goal: [999.0, 2.5]}
";

fn same_run(drawn: &Episode, mapped: &Episode, name: &str) {
    let ids = drawn.ids();
    assert_eq!(ids, mapped.ids(), "{name}");
    for id in ids {
        let (a, b) = (drawn.track(id), mapped.track(id));
        assert_eq!(a.len(), b.len(), "{name} vehicle {id:?}");
        for ((ta, ra), (tb, rb)) in a.iter().zip(&b) {
            assert_eq!(ta, tb);
            assert_eq!(
                format!("{ra:?}"),
                format!("{rb:?}"),
                "{name} vehicle {id:?} at {ta} s"
            );
        }
    }
    let (sa, sb) = (drawn.summary(), mapped.summary());
    assert_eq!(sa.collision_count, sb.collision_count, "{name}");
    assert_eq!(
        format!("{:?}", sa.ego_lane_changes),
        format!("{:?}", sb.ego_lane_changes),
        "{name}"
    );
    assert!(
        drawn.track(AgentId(1)).len() > 100,
        "{name}: the run is logged"
    );
}

#[test]
fn lane_change_scenarios_1_to_3_run_the_same_on_the_map() {
    for n in 1..=3 {
        let name = format!("lane_change_{n}");
        let path = dir().join(format!("{name}.yaml"));
        let drawn = Scenario::load(&path).expect("scenario");
        let text = std::fs::read_to_string(&path).expect("scenario text");
        // The same file with its road block replaced by the map's.
        let start = text.find("road:\n").expect("a road block");
        let end = text[start..]
            .find("vehicles:")
            .expect("vehicles after the road")
            + start;
        let mapped_text = format!("{}{MAP_ROAD}{}", &text[..start], &text[end..]);
        let mapped = Scenario::parse_in(&mapped_text, Some(&dir())).expect("map scenario");
        same_run(&run(&drawn), &run(&mapped), &name);
    }
}

#[test]
fn the_example_scenario_on_the_map_is_lane_change_1() {
    let drawn = Scenario::load(dir().join("lane_change_1.yaml")).expect("scenario");
    let mapped = Scenario::load(dir().join("lane_change_1_map.yaml")).expect("map scenario");
    same_run(&run(&drawn), &run(&mapped), "lane_change_1_map");
}

#[test]
fn a_map_road_with_drawn_fields_or_a_bad_route_is_refused() {
    let base = "name: x\nduration: 1.0\nego: 1\nvehicles:\n  - {id: 1, lane: 1, s: 0.0, speed: 20.0, desired_speed: 20.0, behaviour: ne}\n";
    let both = format!(
        "road:\n  highway:\n    lanes: 2\n    map: {{file: ../maps/paper_highway.osm, start: [1.0, 2.5], goal: [999.0, 2.5]}}\n{base}"
    );
    let err = Scenario::parse_in(&both, Some(&dir()))
        .unwrap_err()
        .to_string();
    assert!(err.contains("leave them out"), "{err}");
    let off_map = format!(
        "road:\n  highway:\n    map: {{file: ../maps/paper_highway.osm, start: [1.0, 50.0], goal: [999.0, 2.5]}}\n{base}"
    );
    let err = Scenario::parse_in(&off_map, Some(&dir()))
        .unwrap_err()
        .to_string();
    assert!(err.contains("lies on no lanelet"), "{err}");
    let missing = format!(
        "road:\n  highway:\n    map: {{file: ../maps/nowhere.osm, start: [1.0, 2.5], goal: [999.0, 2.5]}}\n{base}"
    );
    let err = Scenario::parse_in(&missing, Some(&dir()))
        .unwrap_err()
        .to_string();
    assert!(err.contains("nowhere.osm"), "{err}");
}

/// A scenario written from a map run (`scenario.yaml`) keeps its lanes' extents, open ends
/// (`-inf` / `+inf`, where a lane runs past the corridor's ends) included, and reads back as
/// the same road.
#[test]
fn lane_extents_round_trip_through_a_scenario_file() {
    let text = "name: t\nduration: 10.0\nroad:\n  highway:\n    lanes: 3\n    lane_width: 3.5\n    \
                segments:\n      - {length: 1000.0, curvature: 0.0}\n    lane_extents:\n      \
                - {lane: 0, from: 100.0, to: 350.0}\n      - {lane: 2, from: -.inf, to: 900.0}\n      \
                - {lane: 1, from: 20.0, to: .inf}\nvehicles:\n  \
                - {id: 1, lane: 2, s: 50.0, speed: 20.0, desired_speed: 25.0, behaviour: idm_mobil}\n";
    let sc = Scenario::parse(text).expect("valid scenario");
    let written = serde_saphyr::to_string(&sc).expect("yaml");
    let again = Scenario::parse(&written).expect("reads back");
    assert_eq!(sc, again, "{written}");
    let pgame::game::Environment::Highway(road) = again.environment().expect("road") else {
        panic!("a highway")
    };
    assert_eq!(road.lane_end(0, 200.0), Some(350.0));
    assert_eq!(road.lane_end(2, -1e9), Some(900.0));
    assert!(road.lane_exists(1, 1e9) && !road.lane_exists(1, 10.0));
    assert_eq!(road.lane_end(1, 500.0), None);
}

/// Scenario 4's road in OpenDRIVE (`paper_curved.xodr`: a line and an arc) drives scenario 4
/// as its Lanelet2 file (5 m chords of the same curve) does: the same lane change at the same
/// time, the same collisions, lanes and summary; every logged position within 2 cm.
#[test]
fn scenario_4_on_the_opendrive_road_runs_as_on_the_lanelet2_road() {
    let path = dir().join("lane_change_4_map.yaml");
    let text = std::fs::read_to_string(&path).expect("scenario text");
    assert!(text.contains("paper_curved.osm"));
    let osm = Scenario::parse_in(&text, Some(&dir())).expect("map scenario");
    let xodr_text = text.replace("paper_curved.osm", "paper_curved.xodr");
    let xodr = Scenario::parse_in(&xodr_text, Some(&dir())).expect("OpenDRIVE scenario");
    let (a, b) = (run(&osm), run(&xodr));
    let (sa, sb) = (a.summary(), b.summary());
    assert_eq!(format!("{sa:?}"), format!("{sb:?}"));
    assert_eq!(sa.ego_lane_changes.len(), 1, "{:?}", sa.ego_lane_changes);
    for id in a.ids() {
        let (ta, tb) = (a.track(id), b.track(id));
        assert_eq!(ta.len(), tb.len());
        for ((t, ra), (_, rb)) in ta.iter().zip(&tb) {
            let gap = (ra.x - rb.x).hypot(ra.y - rb.y);
            assert!(gap < 0.02, "vehicle {id:?} at {t} s: {gap} m apart");
        }
    }
}
