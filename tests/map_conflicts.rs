//! Conflict areas and right of way on maps: the T-junction written here (CommonRoad, a
//! priority road with a stop sign on the side road), Autoware's signalled intersection
//! (Lanelet2, right-of-way elements), the unsigned 4-arm junction and the roundabout written
//! here (both formats), and an uncontrolled junction built lanelet by lanelet.

use pgame::map::conflict::{
    conflict_areas, Basis, ConflictArea, ConflictKind, Control, Controls, Precedence,
};
use pgame::map::lanelet2::RegulatoryElement;
use pgame::map::{commonroad, lanelet2, LaneGraph, LaneletId, LaneletSpec};
use pgame::road::geometry::Point2;

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).expect("map file")
}

fn find(areas: &[ConflictArea], a: i64, b: i64) -> &ConflictArea {
    let key = [LaneletId(a.min(b)), LaneletId(a.max(b))];
    areas
        .iter()
        .find(|c| c.lanelets == key)
        .unwrap_or_else(|| panic!("no conflict between {a} and {b}: {areas:#?}"))
}

/// Who gives way between `a` and `b`, as the lanelet that yields.
fn yielder(areas: &[ConflictArea], a: i64, b: i64) -> Option<i64> {
    let c = find(areas, a, b);
    [a, b]
        .into_iter()
        .find(|&l| c.gives_way(LaneletId(l)) == Some(true))
}

/// Every span lies on its lanelet, and the two spans of an area lie at the same place: their
/// middles are within a lane width or two of each other.
fn check_geometry(graph: &LaneGraph, areas: &[ConflictArea]) {
    for c in areas {
        let mut mids = Vec::new();
        for (id, (from, to)) in c.lanelets.iter().zip(c.spans) {
            let l = graph.get(*id).expect("lanelet of the graph");
            assert!(
                0.0 <= from && from <= to && to <= l.length() + 1e-9,
                "{c:?}"
            );
            mids.push(l.centre.at(0.5 * (from + to)).0);
        }
        let gap = (mids[0] - mids[1]).norm();
        assert!(gap < 12.0, "the spans of {c:?} are {gap} m apart");
    }
}

#[test]
fn the_t_junction_gives_way_as_its_signs_say() {
    let sc = commonroad::parse(&read("params/maps/t_junction.xml")).expect("map");
    let controls = Controls::from_commonroad(&sc);
    // The main road's approaches carry the priority road sign (306), the side road a stop
    // sign (206); the speed limit signs (274) post nothing.
    assert_eq!(
        controls.posted.get(&LaneletId(11)),
        Some(&Control::Priority)
    );
    assert_eq!(
        controls.posted.get(&LaneletId(21)),
        Some(&Control::Priority)
    );
    assert_eq!(controls.posted.get(&LaneletId(31)), Some(&Control::Stop));
    assert_eq!(controls.posted.len(), 3, "{:?}", controls.posted);
    let areas = conflict_areas(&sc.graph, &controls).expect("areas");
    check_geometry(&sc.graph, &areas);
    // 11 -> 12 -> 13 eastbound, 21 -> 22 -> 23 westbound, 31 the side road from the south
    // (41 turns right into 13, 42 left into 23), 44 and 43 turn into it from 11 and 21.
    let pairs: Vec<[i64; 2]> = areas.iter().map(|c| c.lanelets.map(|l| l.0)).collect();
    assert_eq!(
        pairs,
        vec![[12, 41], [12, 42], [12, 43], [22, 42], [42, 43], [43, 44]]
    );
    assert_eq!(find(&areas, 12, 41).kind, ConflictKind::Merge);
    assert_eq!(find(&areas, 12, 42).kind, ConflictKind::Crossing);
    // The side road gives way to everything on the main road.
    for (main, side) in [(12, 41), (12, 42), (22, 42), (43, 42)] {
        assert_eq!(yielder(&areas, main, side), Some(side), "{main} / {side}");
        assert_eq!(find(&areas, main, side).basis, Basis::Posted);
    }
    // On the main road, the left turn into the side road gives way to oncoming traffic:
    // straight on (12) and turning right (44).
    for oncoming in [12, 44] {
        assert_eq!(yielder(&areas, 43, oncoming), Some(43));
        assert_eq!(find(&areas, 43, oncoming).basis, Basis::LeftTurnYields);
    }
}

#[test]
fn autoware_right_of_way_elements_decide_their_conflicts() {
    let map = lanelet2::parse(
        &read("tests/data/lanelet2/autoware_intersection.osm"),
        &Default::default(),
    )
    .expect("map");
    let controls = Controls::from_lanelet2(&map);
    let areas = conflict_areas(&map.graph, &controls).expect("areas");
    assert!(areas.len() > 50, "{} areas", areas.len());
    check_geometry(&map.graph, &areas);
    let mut checked = 0;
    for element in &map.regulatory {
        let RegulatoryElement::RightOfWay {
            right_of_way,
            yield_to_others,
            ..
        } = element
        else {
            continue;
        };
        for &y in yield_to_others {
            for &r in right_of_way {
                // Pairs some other element states the other way round are left to the lights.
                let reversed = map.regulatory.iter().any(|e| {
                    matches!(e, RegulatoryElement::RightOfWay { right_of_way, yield_to_others, .. }
                        if right_of_way.contains(&y) && yield_to_others.contains(&r))
                });
                let key = [y.min(r), y.max(r)];
                if reversed {
                    if let Some(c) = areas.iter().find(|c| c.lanelets == key) {
                        assert_ne!(c.basis, Basis::MapRelation, "{c:?}");
                    }
                    continue;
                }
                if let Some(c) = areas.iter().find(|c| c.lanelets == key) {
                    assert_eq!(c.gives_way(y), Some(true), "{c:?}");
                    assert_eq!(c.gives_way(r), Some(false), "{c:?}");
                    assert_eq!(c.basis, Basis::MapRelation);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 10, "only {checked} right-of-way pairs meet");
}

#[test]
fn the_unsigned_four_arm_junction_is_right_before_left_in_both_formats() {
    let read_map = |ext: &str| {
        let (graph, controls) =
            pgame::map::parse_with_controls(ext, &read(&format!("params/maps/four_arm.{ext}")))
                .expect("map");
        let areas = conflict_areas(&graph, &controls).expect("areas");
        check_geometry(&graph, &areas);
        areas
    };
    let (l2, cr) = (read_map("osm"), read_map("xml"));
    assert_eq!(
        l2.iter()
            .map(|c| (c.lanelets, c.kind, c.precedence, c.basis))
            .collect::<Vec<_>>(),
        cr.iter()
            .map(|c| (c.lanelets, c.kind, c.precedence, c.basis))
            .collect::<Vec<_>>(),
        "the Lanelet2 and CommonRoad files give the same areas and rules"
    );
    let areas = cr;
    // 44 areas, 11 per arm by symmetry; no sign anywhere.
    assert_eq!(areas.len(), 44);
    assert!(areas
        .iter()
        .all(|c| matches!(c.basis, Basis::RightHandRule | Basis::LeftTurnYields)));
    // Arm k's lanelets are 100 k + ...: 11 / 12 straight on, 21 left, 22 right; 1 south,
    // 2 east, 3 north, 4 west. From the south, the east is on the right.
    assert_eq!(yielder(&areas, 111, 211), Some(111));
    assert_eq!(yielder(&areas, 112, 411), Some(411));
    // Left turns give way to oncoming traffic; the right turn from the east into the north
    // arm goes before the straight on from the south that merges with it.
    assert_eq!(yielder(&areas, 121, 311), Some(121));
    assert_eq!(yielder(&areas, 111, 321), Some(321));
    assert_eq!(find(&areas, 111, 222).kind, ConflictKind::Merge);
    assert_eq!(yielder(&areas, 111, 222), Some(111));
    // The same rules at every arm: the areas of arm 2 are arm 1's turned a quarter.
    let turned = |id: i64| {
        let (arm, lane) = (id / 100, id % 100);
        (arm % 4 + 1) * 100 + lane
    };
    for c in areas.iter().filter(|c| c.lanelets[0].0 / 100 == 1) {
        let [a, b] = c.lanelets.map(|l| turned(l.0));
        let t = find(&areas, a, b);
        let yields = |area: &ConflictArea, id: i64| area.gives_way(LaneletId(id));
        assert_eq!(yields(c, c.lanelets[0].0), yields(t, a), "{c:?} / {t:?}");
        assert_eq!(c.kind, t.kind);
    }
}

#[test]
fn roundabout_entries_give_way_to_the_ring_in_both_formats() {
    for ext in ["osm", "xml"] {
        let (graph, controls) =
            pgame::map::parse_with_controls(ext, &read(&format!("params/maps/roundabout.{ext}")))
                .expect("map");
        let areas = conflict_areas(&graph, &controls).expect("areas");
        check_geometry(&graph, &areas);
        // Arm k's entry 100 k + 3 merges with the ring lanelet 100 k + 5 that passes the arm,
        // and gives way to it; the arms' own lanes and the exits meet nothing.
        let pairs: Vec<[i64; 2]> = areas.iter().map(|c| c.lanelets.map(|l| l.0)).collect();
        assert_eq!(
            pairs,
            vec![[103, 105], [203, 205], [303, 305], [403, 405]],
            "{ext}"
        );
        for k in 1..=4 {
            let c = find(&areas, 100 * k + 3, 100 * k + 5);
            assert_eq!(c.kind, ConflictKind::Merge, "{ext}");
            assert_eq!(
                yielder(&areas, 100 * k + 3, 100 * k + 5),
                Some(100 * k + 3),
                "{ext}"
            );
        }
        // Round from the south arm to the north arm's outgoing lane.
        let route = graph
            .shortest_route(LaneletId(101), LaneletId(302), 50.0)
            .expect("a route round the ring");
        assert_eq!(
            route.iter().map(|l| l.0).collect::<Vec<_>>(),
            vec![101, 103, 106, 205, 206, 304, 302],
            "{ext}"
        );
    }
}

fn line(a: (f64, f64), b: (f64, f64)) -> Vec<Point2<f64>> {
    (0..=20)
        .map(|k| {
            let t = k as f64 / 20.0;
            Point2::new(a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
        })
        .collect()
}

fn arc(centre: (f64, f64), r: f64, from: f64, to: f64) -> Vec<Point2<f64>> {
    (0..=30)
        .map(|k| {
            let a = from + (to - from) * k as f64 / 30.0;
            Point2::new(centre.0 + r * a.cos(), centre.1 + r * a.sin())
        })
        .collect()
}

fn spec(
    id: i64,
    left: Vec<Point2<f64>>,
    right: Vec<Point2<f64>>,
    pre: &[i64],
    suc: &[i64],
) -> LaneletSpec {
    let mut s = LaneletSpec::new(id, left, right);
    s.predecessors = pre.iter().map(|&i| LaneletId(i)).collect();
    s.successors = suc.iter().map(|&i| LaneletId(i)).collect();
    s
}

/// A junction without signs: 5 the southern approach (northbound, x in [0, 3.5]), forking
/// into 1 (straight on) and 3 (left, into the westbound exit 6); 2 westbound straight on
/// (y in [0, 3.5]) into 6; 4 southbound straight on (x in [-3.5, 0]). Far from it, 7 and 8
/// merge at 8.5 degrees into 9.
fn uncontrolled() -> LaneGraph {
    use std::f64::consts::FRAC_PI_2;
    LaneGraph::new(vec![
        spec(
            5,
            line((0.0, -30.0), (0.0, -10.0)),
            line((3.5, -30.0), (3.5, -10.0)),
            &[],
            &[1, 3],
        ),
        spec(
            1,
            line((0.0, -10.0), (0.0, 10.0)),
            line((3.5, -10.0), (3.5, 10.0)),
            &[5],
            &[],
        ),
        spec(
            2,
            line((10.0, 0.0), (-10.0, 0.0)),
            line((10.0, 3.5), (-10.0, 3.5)),
            &[],
            &[6],
        ),
        spec(
            3,
            arc((-10.0, -10.0), 10.0, 0.0, FRAC_PI_2),
            arc((-10.0, -10.0), 13.5, 0.0, FRAC_PI_2),
            &[5],
            &[6],
        ),
        spec(
            4,
            line((0.0, 10.0), (0.0, -10.0)),
            line((-3.5, 10.0), (-3.5, -10.0)),
            &[],
            &[],
        ),
        spec(
            6,
            line((-10.0, 0.0), (-30.0, 0.0)),
            line((-10.0, 3.5), (-30.0, 3.5)),
            &[2, 3],
            &[],
        ),
        spec(
            7,
            line((-30.0, 103.5), (0.0, 103.5)),
            line((-30.0, 100.0), (0.0, 100.0)),
            &[],
            &[9],
        ),
        spec(
            8,
            line((-30.0, 99.0), (0.0, 103.5)),
            line((-30.0, 95.5), (0.0, 100.0)),
            &[],
            &[9],
        ),
        spec(
            9,
            line((0.0, 103.5), (30.0, 103.5)),
            line((0.0, 100.0), (30.0, 100.0)),
            &[7, 8],
            &[],
        ),
    ])
    .expect("graph")
}

#[test]
fn without_signs_the_rules_of_the_road_decide() {
    let graph = uncontrolled();
    let areas = conflict_areas(&graph, &Controls::default()).expect("areas");
    check_geometry(&graph, &areas);
    // 2 comes from 1's right: 1 gives way.
    assert_eq!(yielder(&areas, 1, 2), Some(1));
    assert_eq!(find(&areas, 1, 2).basis, Basis::RightHandRule);
    assert_eq!(find(&areas, 1, 2).kind, ConflictKind::Crossing);
    // 4 comes from 2's right.
    assert_eq!(yielder(&areas, 2, 4), Some(2));
    // The left turn gives way to oncoming traffic, and to 2 (from its right) where they merge.
    assert_eq!(yielder(&areas, 3, 4), Some(3));
    assert_eq!(find(&areas, 3, 4).basis, Basis::LeftTurnYields);
    assert_eq!(find(&areas, 2, 3).kind, ConflictKind::Merge);
    assert_eq!(yielder(&areas, 2, 3), Some(3));
    // The fork 1 / 3 and the lanes that follow each other are no conflict.
    assert!(!areas
        .iter()
        .any(|c| c.lanelets == [LaneletId(1), LaneletId(3)]));
    assert!(!areas.iter().any(|c| c.lanelets.contains(&LaneletId(5))));
    // The shallow merge: they take turns.
    let zip = find(&areas, 7, 8);
    assert_eq!(
        (zip.kind, zip.precedence, zip.basis),
        (ConflictKind::Merge, Precedence::Alternate, Basis::Zipper)
    );
    assert_eq!(zip.gives_way(LaneletId(7)), Some(false));
}

#[test]
fn posted_signs_override_the_rules_of_the_road() {
    let graph = uncontrolled();
    let mut controls = Controls::default();
    controls.posted.insert(LaneletId(2), Control::Stop);
    controls.posted.insert(LaneletId(1), Control::Priority);
    let areas = conflict_areas(&graph, &controls).expect("areas");
    assert_eq!(yielder(&areas, 1, 2), Some(2));
    assert_eq!(find(&areas, 1, 2).basis, Basis::Posted);
    // The left turn takes its rules from the approach it forks from.
    controls.posted.insert(LaneletId(5), Control::Signal);
    let areas = conflict_areas(&graph, &controls).expect("areas");
    let c = find(&areas, 3, 4);
    assert_eq!(
        c.approaches,
        [LaneletId(3), LaneletId(4)].map(|l| if l == LaneletId(3) { LaneletId(5) } else { l })
    );
    assert_eq!((c.precedence, c.basis), (Precedence::Signal, Basis::Signal));
    assert_eq!(c.gives_way(LaneletId(3)), None);
}

#[test]
fn a_map_too_dense_to_compare_is_refused() {
    // 600 lanelets on top of each other: every box meets every other.
    let specs = (0..600)
        .map(|k| {
            let y = k as f64 * 0.001;
            spec(
                k + 1,
                line((0.0, y + 3.5), (30.0, y + 3.5)),
                line((0.0, y), (30.0, y)),
                &[],
                &[],
            )
        })
        .collect();
    let graph = LaneGraph::new(specs).expect("graph");
    let err = conflict_areas(&graph, &Controls::default()).unwrap_err();
    assert!(err.to_string().contains("more than 512"), "{err}");
}

mod arbitrary_graphs {
    use super::*;
    use proptest::prelude::*;

    fn points() -> impl Strategy<Value = Vec<Point2<f64>>> {
        prop::collection::vec((-40.0..40.0f64, -40.0..40.0f64), 2..8)
            .prop_map(|v| v.into_iter().map(|(x, y)| Point2::new(x, y)).collect())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Any lane graph the checks let through (crossing, folded, zero-width lanelets with
        /// random references) gives conflict areas or a typed error, never a panic, and every
        /// span lies on its lanelet.
        #[test]
        fn any_graph_gives_areas_without_panic(
            lanelets in prop::collection::vec((points(), points(), 0..6i64, 0..6i64), 1..6)
        ) {
            let n = lanelets.len() as i64;
            let specs = lanelets
                .into_iter()
                .enumerate()
                .map(|(k, (l, r, p, s))| {
                    let id = k as i64 + 1;
                    let refs = |x: i64| if x >= 1 && x <= n && x != id { vec![x] } else { vec![] };
                    spec(id, l, r, &refs(p), &refs(s))
                })
                .collect();
            if let Ok(graph) = LaneGraph::new(specs) {
                if let Ok(areas) = conflict_areas(&graph, &Controls::default()) {
                    for c in &areas {
                        for (id, (from, to)) in c.lanelets.iter().zip(c.spans) {
                            let len = graph.get(*id).expect("lanelet").length();
                            prop_assert!(0.0 <= from && from <= to && to <= len + 1e-9);
                        }
                    }
                }
            }
        }
    }
}

/// OpenDRIVE junction `priority` elements decide the conflicts between the connecting roads
/// they name, as an explicit relation of the map; the other pairs keep their rules. The
/// T-junction written here, its stop sign removed (uncontrolled), with the side road's
/// connecting road 11 stated above the main road's 10 (the opposite of what the rules of the
/// road give somewhere, so the relation is seen to decide).
#[test]
fn opendrive_junction_priorities_decide_the_pairs_they_name() {
    use pgame::map::opendrive::{self, OpenDriveOptions};
    let text = read("params/maps/t_junction.xodr");
    let start = text.find("<signals>").expect("the stop sign");
    let end = text.find("</signals>").expect("the stop sign") + "</signals>".len();
    let unsigned = format!("{}{}", &text[..start], &text[end..]);
    let with_priority = unsigned.replace(
        "  </junction>",
        "    <priority high=\"11\" low=\"10\"/>\n    <priority high=\"12\"/>\n  </junction>",
    );
    assert_ne!(with_priority, unsigned);
    let areas_of = |xodr: &str| {
        let map = opendrive::parse(xodr, &OpenDriveOptions::default()).expect("map");
        let controls = Controls::from_opendrive(&map);
        (conflict_areas(&map.graph, &controls).expect("areas"), map)
    };
    let (before, _) = areas_of(&unsigned);
    let (after, map) = areas_of(&with_priority);
    assert_eq!(
        map.junctions[0].priorities,
        vec![("11".to_string(), "10".to_string())],
        "an element without both attributes states nothing"
    );
    let road_of = |id: LaneletId| map.lanes[&id].road.clone();
    assert_eq!(before.len(), after.len());
    let (mut named, mut flipped) = (0, 0);
    for (b, a) in before.iter().zip(&after) {
        assert_eq!(b.lanelets, a.lanelets);
        let roads = a.lanelets.map(road_of);
        match (roads[0].as_str(), roads[1].as_str()) {
            ("10", "11") | ("11", "10") => {
                named += 1;
                let low = a.lanelets[usize::from(roads[1] == "10")];
                assert_eq!(a.gives_way(low), Some(true), "{a:?}");
                assert_eq!(a.basis, Basis::MapRelation, "{a:?}");
                flipped += usize::from(b.gives_way(low) != Some(true));
            }
            _ => assert_eq!(b, a, "a pair the priority does not name"),
        }
    }
    assert!(named > 0 && flipped > 0, "{named} named, {flipped} flipped");
    // A priority naming a road the map does not have is refused, naming the element.
    let bad = unsigned.replace(
        "  </junction>",
        "    <priority high=\"99\" low=\"10\"/>\n  </junction>",
    );
    let err = opendrive::parse(&bad, &OpenDriveOptions::default())
        .expect_err("unknown road")
        .to_string();
    assert!(err.contains("priority") && err.contains("99"), "{err}");
}
