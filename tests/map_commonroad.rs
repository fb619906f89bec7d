//! The CommonRoad reader on CommonRoad's own scenarios (NGSIM recordings of US 101,
//! Lankershim Boulevard and Peachtree Street, a BMW recording on the A9, generated urban
//! scenarios, and the reader's feature files), on broken variants of them, and under fuzzing.

use pgame::map::commonroad::{parse, GoalArea, Obstacle, Scenario, Shape, MAX_OBSTACLES};
use pgame::map::{LaneletId, MapError, Neighbour, ReadError, MAX_LANELETS};
use pgame::road::geometry::Point2;
use proptest::prelude::*;
use std::path::Path;

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/commonroad");

fn text(name: &str) -> String {
    std::fs::read_to_string(Path::new(DIR).join(name)).expect("test file")
}

fn read(name: &str) -> Scenario {
    parse(&text(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

fn p(x: f64, y: f64) -> Point2<f64> {
    Point2::new(x, y)
}

fn obstacle(s: &Scenario, id: i64) -> &Obstacle {
    s.obstacles.iter().find(|o| o.id == id).expect("obstacle")
}

fn with_trajectories(s: &Scenario) -> usize {
    s.obstacles.iter().filter(|o| o.states.len() > 1).count()
}

/// Share of the obstacles whose initial position `locate` puts on a lanelet.
fn located_share(s: &Scenario) -> f64 {
    let starts: Vec<_> = s
        .obstacles
        .iter()
        .filter_map(|o| o.states.first())
        .collect();
    let on = starts
        .iter()
        .filter(|st| {
            s.graph
                .locate(st.position, Some(st.orientation), 0.5)
                .is_some()
        })
        .count();
    on as f64 / starts.len() as f64
}

#[test]
fn every_scenario_with_lanelets_is_read_and_the_two_without_are_refused() {
    let mut names: Vec<_> = std::fs::read_dir(DIR)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".xml"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 12);
    for name in &names {
        let result = parse(&text(name));
        // Two feature files hold obstacles or a planning problem but no road, which the
        // format requires (`lanelet` minOccurs 1) and a lane graph cannot be without.
        if name == "test_reading_obstacles.xml" || name == "test_reading_planning_problem.xml" {
            assert!(
                matches!(
                    result,
                    Err(ReadError::Graph {
                        source: MapError::Empty,
                        ..
                    })
                ),
                "{name}: {result:?}"
            );
            continue;
        }
        let s = result.unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(["2018b", "2020a"].contains(&s.version.as_str()), "{name}");
        assert!(!s.graph.lanelets().is_empty(), "{name}");
        for o in &s.obstacles {
            for w in o.states.windows(2) {
                assert!(w[0].time_step < w[1].time_step, "{name}: obstacle {}", o.id);
            }
        }
    }
}

#[test]
fn us101_4_1_2020a_facts() {
    let s = read("USA_US101-4_1_T-1.xml");
    assert_eq!(s.version, "2020a");
    assert_eq!(s.benchmark_id, "USA_US101-4_1_T-1");
    assert!(close(s.time_step, 0.1));
    assert!(close(s.time_of(90), 9.0));
    assert_eq!(s.graph.lanelets().len(), 12);
    assert_eq!(s.obstacles.len(), 22);
    assert_eq!(with_trajectories(&s), 22);
    assert!(s.obstacles.iter().all(|o| o.dynamic && o.kind == "car"));
    let l2 = s.graph.get(LaneletId(2)).unwrap();
    assert_eq!(l2.successors, vec![LaneletId(4)]);
    assert_eq!(l2.left_neighbour, None);
    assert_eq!(
        l2.right_neighbour,
        Some(Neighbour {
            id: LaneletId(42),
            same_direction: true
        })
    );
    let l42 = s.graph.get(LaneletId(42)).unwrap();
    assert_eq!(l42.left_neighbour.map(|n| n.id), Some(LaneletId(2)));
    assert_eq!(l42.right_neighbour.map(|n| n.id), Some(LaneletId(6)));
    assert_eq!(l42.successors, vec![LaneletId(40)]);

    // Vehicle 427: 100 recorded states after its initial one; step 10 from the file.
    let o = obstacle(&s, 427);
    assert_eq!(o.states.len(), 101);
    let st = &o.states[10];
    assert_eq!(st.time_step, 10);
    assert_eq!(st.position, p(30.0633, -27.3131));
    assert_eq!(st.velocity, Some(1.4966));
    assert!(st.exact);
    assert!(matches!(o.shape, Shape::Rectangle { .. }));

    assert_eq!(s.problems.len(), 1);
    let pp = &s.problems[0];
    assert_eq!(pp.id, 458);
    assert_eq!(pp.initial.position, p(0.0, 0.0));
    assert_eq!(pp.initial.velocity, Some(5.331));
    assert_eq!(pp.initial.orientation, -0.76501);
    assert_eq!(pp.initial.yaw_rate, Some(-0.007396));
    assert_eq!(pp.initial.slip_angle, Some(0.000997));
    let g = &pp.goals[0];
    assert_eq!(g.time_steps, (90, 100));
    assert_eq!(g.velocity, Some((0.0, 3.0)));
    assert_eq!(g.orientation, Some((-0.81093, -0.63639)));
    assert_eq!(
        g.areas,
        vec![GoalArea::Rectangle {
            centre: p(17.836, -17.2178),
            length: 2.2678,
            width: 1.7444,
            orientation: -0.73431
        }]
    );
    assert!(g.contains(&s.graph, p(17.836, -17.2178)));
    // 1 m along the rectangle's length (2.27 m) is inside, 1 m across its width (1.74 m) not.
    let (sn, cs) = (-0.73431f64).sin_cos();
    assert!(g.contains(&s.graph, p(17.836 + cs, -17.2178 + sn)));
    assert!(!g.contains(&s.graph, p(17.836 - sn, -17.2178 + cs)));

    let share = located_share(&s);
    println!(
        "US101-4_1: {:.0}% of initial positions on a lanelet",
        share * 100.0
    );
    assert_eq!(share, 1.0);
}

#[test]
fn us101_3_3_2018b_facts() {
    let s = read("USA_US101-3_3_T-1.xml");
    assert_eq!(s.version, "2018b");
    assert!(close(s.time_step, 0.1));
    assert_eq!(s.graph.lanelets().len(), 12);
    assert_eq!(s.obstacles.len(), 12);
    assert_eq!(with_trajectories(&s), 12);
    let l31 = s.graph.get(LaneletId(31)).unwrap();
    assert_eq!(l31.successors, vec![LaneletId(29)]);
    assert_eq!(
        l31.right_neighbour,
        Some(Neighbour {
            id: LaneletId(33),
            same_direction: true
        })
    );
    assert_eq!(l31.left.first(), p(-44.8542, 41.9582));
    let l29 = s.graph.get(LaneletId(29)).unwrap();
    assert_eq!(l29.predecessors, vec![LaneletId(31)]);
    assert_eq!(l29.right_neighbour.map(|n| n.id), Some(LaneletId(27)));

    let o = obstacle(&s, 363);
    assert_eq!(o.kind, "car");
    assert_eq!(o.states.len(), 32);
    assert_eq!(o.states[0].position, p(20.3796, -18.5216));
    assert_eq!(o.states[10].time_step, 10);
    assert_eq!(o.states[10].position, p(27.2806, -24.9738));
    assert_eq!(o.states[10].velocity, Some(7.8502));
    assert!(matches!(
        o.shape,
        Shape::Rectangle { length, width, .. } if length == 4.1148 && width == 2.4079
    ));

    let pp = &s.problems[0];
    assert_eq!(pp.id, 396);
    assert_eq!(pp.initial.position, p(0.0, 0.0));
    assert_eq!(pp.initial.velocity, Some(9.65));
    assert_eq!(pp.initial.orientation, -0.72);
    let g = &pp.goals[0];
    assert_eq!(g.areas, vec![GoalArea::Lanelets(vec![LaneletId(31)])]);
    assert_eq!(g.time_steps, (30, 31));
    assert_eq!(g.velocity, Some((0.0, 8.6007)));
    assert_eq!(g.orientation, None);
    let (mid, _) = l31.centre.at(l31.length() / 2.0);
    assert!(g.contains(&s.graph, mid));
    let (far, _) = l29.centre.at(l29.length() / 2.0);
    assert!(!g.contains(&s.graph, far));

    let share = located_share(&s);
    println!(
        "US101-3_3: {:.0}% of initial positions on a lanelet",
        share * 100.0
    );
    assert_eq!(share, 1.0);
}

#[test]
fn lankershim_2018b_facts() {
    let s = read("USA_Lanker-1_1_T-1.xml");
    assert_eq!(s.version, "2018b");
    assert_eq!(s.graph.lanelets().len(), 91);
    assert_eq!(with_trajectories(&s), 24);
    let l = s.graph.get(LaneletId(3419)).unwrap();
    assert_eq!(l.successors, vec![LaneletId(3432)]);
    assert_eq!(
        l.left_neighbour,
        Some(Neighbour {
            id: LaneletId(3464),
            same_direction: false
        })
    );
    assert_eq!(l.right_neighbour.map(|n| n.id), Some(LaneletId(3422)));
    // 30 mph, as the 2018b <speedLimit> gives it in m/s.
    assert_eq!(l.speed_limit, Some(13.4112));
    let o = obstacle(&s, 1213);
    assert_eq!(o.states[10].time_step, 10);
    assert_eq!(o.states[10].position, p(11.1357, 23.4826));
    assert_eq!(o.states[10].velocity, Some(10.2078));
    let pp = &s.problems[0];
    assert_eq!(pp.id, 1215);
    assert_eq!(pp.initial.velocity, Some(7.1171));
    assert_eq!(pp.initial.orientation, 1.1078);
    let g = &pp.goals[0];
    assert_eq!(g.time_steps, (30, 40));
    assert!(g.contains(&s.graph, p(13.083, 26.9093)));
    assert!(!g.contains(&s.graph, p(0.0, 0.0)));
    println!(
        "Lankershim: {:.0}% of initial positions on a lanelet",
        located_share(&s) * 100.0
    );
}

#[test]
fn peachtree_2020a_signs_lights_intersection() {
    let s = read("USA_Peach-4_8_T-1.xml");
    assert_eq!(s.graph.lanelets().len(), 79);
    assert_eq!(s.traffic_signs.len(), 79);
    assert_eq!(s.traffic_lights.len(), 4);
    // The limit comes from the R2-1 sign 43839 it references (35 mph in m/s).
    let l = s.graph.get(LaneletId(43349)).unwrap();
    assert_eq!(l.speed_limit, Some(15.6464));
    let sign = s.traffic_signs.iter().find(|t| t.id == 43839).unwrap();
    assert_eq!(sign.elements[0].id, "R2-1");
    assert_eq!(sign.elements[0].values, vec!["15.6464".to_string()]);
    // A stop line without points is the lanelet's end.
    assert_eq!(
        l.stop_line,
        Some([
            *l.left.points().last().unwrap(),
            *l.right.points().last().unwrap()
        ])
    );
    let tl = s.traffic_lights.iter().find(|t| t.id == 43918).unwrap();
    let cycle: Vec<_> = tl
        .cycle
        .iter()
        .map(|c| (c.colour.as_str(), c.duration))
        .collect();
    assert_eq!(cycle, vec![("green", 400), ("yellow", 30), ("red", 570)]);
    assert_eq!(tl.time_offset, 590);
    assert_eq!(
        tl.position,
        Some(p(13.617899999999999, -13.369799999999998))
    );
    assert_eq!(tl.direction.as_deref(), Some("all"));
    assert!(tl.active);
    assert_eq!(s.intersections.len(), 1);
    let i = &s.intersections[0];
    assert_eq!(i.id, 43922);
    let inc = &i.incomings[0];
    assert_eq!(inc.id, 43923);
    let ids = |v: &[i64]| v.iter().map(|&k| LaneletId(k)).collect::<Vec<_>>();
    assert_eq!(inc.lanelets, ids(&[43402, 43404, 43406]));
    assert_eq!(inc.successors_right, ids(&[43646]));
    assert_eq!(inc.successors_straight, ids(&[43836, 43838]));
    assert_eq!(inc.successors_left, ids(&[43834]));
    assert_eq!(inc.is_left_of, Some(43924));
    assert_eq!(
        s.problems[0].goals[0].areas,
        vec![GoalArea::Lanelets(ids(&[43616, 43482, 43474, 43478]))]
    );
}

#[test]
fn uncertain_states_are_read_as_their_centres() {
    // The A9 recording gives trajectory positions as rectangles and values as intervals.
    let s = read("DEU_A9-3_1_T-1.xml");
    assert!(close(s.time_step, 0.2));
    assert!(s.graph.lanelets().iter().all(|l| l.speed_limit.is_some()));
    let st = &obstacle(&s, 3536).states[1];
    assert_eq!(st.time_step, 1);
    assert_eq!(st.position, p(357.0545917691177, -5866.296812159101));
    assert!(close(st.orientation, (0.0021 + 0.0352) / 2.0));
    assert!(close(st.velocity.unwrap(), (27.0069 + 27.5434) / 2.0));
    assert!(!st.exact);
}

#[test]
fn feature_files_list_what_is_not_read() {
    let s = read("test_reading_all.xml");
    assert_eq!(s.obstacles.len(), 4);
    let building = obstacle(&s, 1234);
    assert!(!building.dynamic && building.states.is_empty() && building.kind == "building");
    let dropped: Vec<_> = s
        .dropped
        .iter()
        .map(|d| (d.element.as_str(), d.line))
        .collect();
    assert_eq!(
        dropped,
        vec![("occupancySet", 293), ("phantomObstacle", 426)]
    );
    // Lanelet 100 references sign 201: a maximum speed of 10 m/s.
    assert_eq!(s.graph.get(LaneletId(100)).unwrap().speed_limit, Some(10.0));
    let s = read("test_reading_lanelets.xml");
    assert_eq!(s.dropped.len(), 1);
    assert_eq!(
        (s.dropped[0].element.as_str(), s.dropped[0].line),
        ("trafficSignRef", 39)
    );
    let s = read("test_reading_intersection_traffic_sign.xml");
    assert_eq!(s.intersections.len(), 1);
    assert_eq!(s.traffic_lights.len(), 4);
    assert_eq!(s.intersections[0].crossings.len(), 1);
}

// ---------------------------------------------------------------------------------------
// Broken input.

/// The line (from 1) of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> u32 {
    let at = text.find(needle).expect("needle");
    text[..at].matches('\n').count() as u32 + 1
}

fn element_error(e: ReadError) -> (u32, String, String) {
    match e {
        ReadError::Element {
            line,
            element,
            reason,
            ..
        } => (line, element, reason),
        other => panic!("not an element error: {other:?}"),
    }
}

#[test]
fn a_truncated_file_is_refused_at_its_end() {
    let t = text("USA_US101-3_3_T-1.xml");
    for cut in [10, 1000, t.len() / 2, t.len() - 20] {
        let part = &t[..cut];
        match parse(part) {
            // Where the text ends, or (an element left open) where the root opened.
            Err(ReadError::Xml { line, .. }) => {
                let last = part.matches('\n').count() as u32 + 1;
                assert!(line == last || line == 1, "cut at {cut}: line {line}");
            }
            other => panic!("cut at {cut}: {other:?}"),
        }
    }
}

#[test]
fn a_nan_coordinate_is_refused_at_its_line() {
    let t = text("USA_US101-3_3_T-1.xml").replacen("<x>-43.2207</x>", "<x>NaN</x>", 1);
    let (line, element, reason) = element_error(parse(&t).unwrap_err());
    assert_eq!(line, line_of(&t, "<x>NaN"));
    assert_eq!(line, 9);
    assert_eq!(element, "x");
    assert!(reason.contains("not finite"), "{reason}");
}

#[test]
fn a_missing_x_is_refused_at_its_point() {
    let t = text("USA_US101-3_3_T-1.xml").replacen("<x>-43.2207</x>", "", 1);
    let (line, element, reason) = element_error(parse(&t).unwrap_err());
    assert_eq!((line, element.as_str()), (8, "point"));
    assert!(reason.contains("<x>"), "{reason}");
}

#[test]
fn a_dangling_successor_is_a_graph_error() {
    let t = text("USA_US101-4_1_T-1.xml").replacen(
        "<successor ref=\"4\"/>",
        "<successor ref=\"999999\"/>",
        1,
    );
    assert_eq!(
        parse(&t).unwrap_err(),
        ReadError::Graph {
            format: "CommonRoad",
            source: MapError::DanglingReference {
                lanelet: LaneletId(2),
                field: "successor",
                target: LaneletId(999999)
            }
        }
    );
}

#[test]
fn an_unknown_shape_is_refused_at_its_line() {
    let t = text("USA_US101-3_3_T-1.xml");
    let at = t.find("<shape>").unwrap();
    let end = t[at..].find("</shape>").unwrap() + at;
    let mut broken = t.clone();
    broken.replace_range(at..end, "<shape>\n      <ellipse><a>1</a></ellipse>\n    ");
    let (line, element, reason) = element_error(parse(&broken).unwrap_err());
    assert_eq!(line, line_of(&broken, "<ellipse>"));
    assert_eq!(element, "ellipse");
    assert!(reason.contains("unknown shape"), "{reason}");
}

#[test]
fn decreasing_time_steps_are_refused_at_the_state() {
    let t = text("USA_US101-3_3_T-1.xml");
    // Obstacle 363's state at step 5 is given step 3.
    let at = t.find("<exact>5</exact>").unwrap();
    let mut broken = t.clone();
    broken.replace_range(at..at + "<exact>5</exact>".len(), "<exact>3</exact>");
    let (line, element, reason) = element_error(parse(&broken).unwrap_err());
    assert_eq!(element, "state");
    // The <state> opens 11 lines above its <time><exact>.
    assert_eq!(line, line_of(&t, "<exact>5</exact>") - 11);
    assert!(reason.contains("does not follow"), "{reason}");
}

#[test]
fn other_versions_and_non_commonroad_roots_are_refused() {
    let t = text("USA_US101-3_3_T-1.xml").replacen("2018b", "2017a", 1);
    let (line, element, reason) = element_error(parse(&t).unwrap_err());
    assert_eq!((line, element.as_str()), (1, "commonRoad"));
    assert!(reason.contains("2017a"), "{reason}");
    assert!(parse("<osm/>").is_err());
}

#[test]
fn too_many_lanelets_are_refused_before_they_are_built() {
    let mut t = String::from("<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">\n");
    for k in 0..=MAX_LANELETS {
        t.push_str(&format!("<lanelet id=\"{}\"/>\n", k + 1));
    }
    t.push_str("</commonRoad>\n");
    let (line, element, reason) = element_error(parse(&t).unwrap_err());
    assert_eq!(element, "lanelet");
    assert_eq!(line, MAX_LANELETS as u32 + 2);
    assert!(reason.contains("more than 100000"), "{reason}");
    assert_eq!(MAX_OBSTACLES, 100_000);
}

// ---------------------------------------------------------------------------------------
// Fuzzing: broken real files never panic.

const FUZZED: &[&str] = &[
    "USA_US101-3_3_T-1.xml",
    "USA_Peach-4_8_T-1.xml",
    "DEU_A9-3_1_T-1.xml",
    "test_reading_all.xml",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn broken_files_never_panic(
        file in 0..FUZZED.len(),
        cut in 0.0..1.0f64,
        edits in proptest::collection::vec((0.0..1.0f64, 0u8..=255, 0usize..3, 1usize..8), 0..6),
    ) {
        let mut bytes = text(FUZZED[file]).into_bytes();
        for (at, byte, op, len) in edits {
            let k = ((at * bytes.len() as f64) as usize).min(bytes.len().saturating_sub(1));
            match op {
                0 => bytes[k] = byte,
                1 => { bytes.drain(k..(k + len).min(bytes.len())); }
                _ => bytes.insert(k, byte),
            }
        }
        let keep = (cut.sqrt() * bytes.len() as f64) as usize;
        bytes.truncate(keep.max(1));
        let t = String::from_utf8_lossy(&bytes);
        let _ = parse(&t);
    }
}
