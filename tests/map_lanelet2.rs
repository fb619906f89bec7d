//! The Lanelet2 reader on real maps (the Lanelet2 project's mapping example in latitude and
//! longitude, an Autoware test map in local_x/local_y) and on the maps in params/maps/.

use pgame::map::lanelet2::{parse, Lanelet2Map, Lanelet2Options, LocalEnu, RegulatoryElement};
use pgame::map::{LaneletId, Neighbour};
use pgame::road::geometry::Point2;
use std::collections::BTreeSet;
use std::f64::consts::PI;

fn read(path: &str) -> Lanelet2Map {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR")))
        .unwrap_or_else(|e| panic!("{path}: {e}"));
    parse(&text, &Lanelet2Options::default()).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn ids(v: &[LaneletId]) -> BTreeSet<i64> {
    v.iter().map(|l| l.0).collect()
}

fn close(a: Point2<f64>, b: Point2<f64>, tol: f64) -> bool {
    (a - b).norm() <= tol
}

/// A point on a lanelet's centreline halfway along, and the heading there.
fn middle_of(map: &Lanelet2Map, id: i64) -> (Point2<f64>, f64) {
    let l = map.graph.get(LaneletId(id)).expect("lanelet");
    l.centre.at(l.length() / 2.0)
}

#[test]
fn the_lanelet2_mapping_example() {
    let map = read("tests/data/lanelet2/mapping_example.osm");
    // 337 road and 8 highway lanelets; the 77 two-way roads get a reversed twin each.
    assert_eq!(map.reversed.len(), 77);
    assert_eq!(map.graph.lanelets().len(), 345 + 77);
    assert_eq!(map.origin, Some((49.00345654351, 8.42427590707)));

    // 44968 is drawn with its left way (nodes 40242 -> 40244, heading west) south of its
    // right way: Lanelet2 turns both bounds, so it runs east, on into 44978.
    let l = map.graph.get(LaneletId(44968)).unwrap();
    assert_eq!(ids(&l.successors), [44978].into());
    assert_eq!(ids(&l.predecessors), [44962].into());
    assert_eq!(l.left_neighbour, same_direction(44970));
    assert_eq!(l.right_neighbour, None);
    // 45014 and 45016 share way 43768, the right bound of 45014.
    assert_eq!(
        map.graph.get(LaneletId(45014)).unwrap().right_neighbour,
        Some(Neighbour {
            id: LaneletId(45016),
            same_direction: true
        })
    );

    let row = map
        .regulatory
        .iter()
        .find(|r| r.id() == 45230)
        .expect("right of way 45230");
    let RegulatoryElement::RightOfWay {
        right_of_way,
        yield_to_others,
        ref_lines,
        ..
    } = row
    else {
        panic!("{row:?}")
    };
    assert_eq!(
        ids(right_of_way),
        [44968, 44970, 44972, 45082, 45088].into()
    );
    assert_eq!(ids(yield_to_others), [45014, 45016].into());
    // The stop line, way 43584, from (49.00491211413, 8.41550415726) to (49.00489552778,
    // 8.41558088412), projected about the first node; the yielding lanelets stop there.
    let enu = LocalEnu::new(49.00345654351, 8.42427590707);
    let a = enu.forward(49.00491211413, 8.41550415726);
    let b = enu.forward(49.00489552778, 8.41558088412);
    assert_eq!(ref_lines.len(), 1);
    assert!(close(ref_lines[0][0], a, 1e-9) && close(ref_lines[0][1], b, 1e-9));
    // ~640 m west and ~160 m north of the first node.
    assert!(
        (a.x + 642.0).abs() < 5.0 && (a.y - 162.0).abs() < 5.0,
        "{a}"
    );
    for y in [45014, 45016] {
        let stop = map.graph.get(LaneletId(y)).unwrap().stop_line.unwrap();
        assert!(close(stop[0], a, 1e-9) && close(stop[1], b, 1e-9));
    }

    let count = |f: fn(&RegulatoryElement) -> bool| map.regulatory.iter().filter(|r| f(r)).count();
    assert_eq!(
        count(|r| matches!(r, RegulatoryElement::RightOfWay { .. })),
        2
    );
    assert_eq!(
        count(|r| matches!(r, RegulatoryElement::TrafficLight { .. })),
        6
    );
    let speed = map.regulatory.iter().find(|r| r.id() == 45390).unwrap();
    match speed {
        RegulatoryElement::SpeedLimit { limit, sign, .. } => {
            assert_eq!(sign.as_deref(), Some("de274_1"));
            assert!((limit.unwrap() - 30.0 / 3.6).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }

    let (p, h) = middle_of(&map, 44968);
    let m = map.graph.locate(p, Some(h), 0.1).expect("located");
    assert_eq!(m.lanelet, LaneletId(44968));
    assert!(m.offset.abs() < 1e-6);
}

#[test]
fn an_autoware_map_in_local_coordinates() {
    let map = read("tests/data/lanelet2/autoware_intersection.osm");
    assert_eq!(map.graph.lanelets().len(), 146);
    assert_eq!(map.origin, None);
    assert!(map.reversed.is_empty());

    let l = map.graph.get(LaneletId(1101)).unwrap();
    assert_eq!(ids(&l.successors), [3501].into());
    assert_eq!(
        l.left_neighbour,
        Some(Neighbour {
            id: LaneletId(1100),
            same_direction: true
        })
    );
    assert!((l.speed_limit.unwrap() - 60.0 / 3.6).abs() < 1e-12);
    // Its first bound points are nodes of ways 3006441 and 3006442, in local_x/local_y.
    assert!(close(l.left.first(), Point2::new(361.6567, 612.655), 1e-9));
    assert!(close(
        l.right.first(),
        Point2::new(364.6346, 612.5915),
        1e-9
    ));
    // The stop line of its traffic light 3010757 (way 3006790).
    let stop = l.stop_line.unwrap();
    assert!(close(stop[0], Point2::new(361.6633, 612.5424), 1e-9));
    assert!(close(stop[1], Point2::new(364.6627, 612.604), 1e-9));

    let row = map.regulatory.iter().find(|r| r.id() == 3007113).unwrap();
    let RegulatoryElement::RightOfWay {
        right_of_way,
        yield_to_others,
        ..
    } = row
    else {
        panic!("{row:?}")
    };
    assert_eq!(ids(right_of_way), [1100, 1101, 1102].into());
    assert_eq!(yield_to_others.len(), 16);
    assert!(ids(yield_to_others).contains(&2101));

    let count = |f: fn(&RegulatoryElement) -> bool| map.regulatory.iter().filter(|r| f(r)).count();
    assert_eq!(
        count(|r| matches!(r, RegulatoryElement::RightOfWay { .. })),
        5
    );
    assert_eq!(
        count(|r| matches!(r, RegulatoryElement::TrafficLight { .. })),
        16
    );
    assert_eq!(count(|r| matches!(r, RegulatoryElement::Other { .. })), 4);

    let (p, h) = middle_of(&map, 1101);
    let m = map.graph.locate(p, Some(h), 0.1).expect("located");
    assert!(m.offset.abs() < m.width / 2.0);
    let on = map.graph.get(m.lanelet).unwrap();
    assert!(on.centre.project(&p).offset.abs() < 0.5, "{m:?}");
    assert!(map.graph.locate(Point2::new(0.0, 0.0), None, 1.0).is_none());
}

fn same_direction(id: i64) -> Option<Neighbour> {
    Some(Neighbour {
        id: LaneletId(id),
        same_direction: true,
    })
}

#[test]
fn the_paper_highway() {
    let map = read("params/maps/paper_highway.osm");
    assert_eq!(map.graph.lanelets().len(), 30);
    let l = map.graph.get(LaneletId(205)).unwrap();
    assert_eq!(l.left_neighbour, same_direction(305));
    assert_eq!(l.right_neighbour, same_direction(105));
    assert_eq!(ids(&l.successors), [206].into());
    assert!((l.width_at(50.0) - 5.0).abs() < 1e-9);
    assert!((l.length() - 100.0).abs() < 1e-9);
    assert!((l.speed_limit.unwrap() - 130.0 / 3.6).abs() < 1e-12);
    assert!(map.graph.get(LaneletId(310)).unwrap().successors.is_empty());
    assert_eq!(map.graph.get(LaneletId(301)).unwrap().left_neighbour, None);
    let route = map
        .graph
        .shortest_route(LaneletId(101), LaneletId(310), 50.0)
        .unwrap();
    assert_eq!(route.len(), 12);
    let m = map
        .graph
        .locate(Point2::new(450.0, 12.0), Some(0.0), 0.0)
        .unwrap();
    assert_eq!(m.lanelet, LaneletId(305));
    assert!((m.offset + 0.5).abs() < 1e-9);
}

#[test]
fn the_motorway_with_ramps_and_a_lane_drop() {
    let map = read("params/maps/motorway_ramps.osm");
    assert_eq!(map.graph.lanelets().len(), 55);
    let g = &map.graph;
    let get = |id: i64| g.get(LaneletId(id)).unwrap();
    // The on-ramp joins beside lane 1 and ends 250 m later.
    assert_eq!(ids(&get(101).successors), [102].into());
    for (ramp, lane) in [(102, 202), (103, 203), (104, 204)] {
        assert_eq!(get(ramp).left_neighbour, same_direction(lane));
        assert_eq!(get(lane).right_neighbour, same_direction(ramp));
    }
    assert!(get(104).successors.is_empty());
    let ramp_len: f64 = [102, 103, 104].iter().map(|&id| get(id).length()).sum();
    assert!((ramp_len - 250.0).abs() < 0.7, "{ramp_len}");
    assert_eq!(get(205).right_neighbour, None);
    // The off-ramp leaves lane 1 at 600 m.
    assert_eq!(ids(&get(207).successors), [208, 601].into());
    assert_eq!(ids(&get(601).predecessors), [207].into());
    assert_eq!(get(601).left_neighbour, None);
    // The left lane is dropped at 900 m.
    assert!(get(510).successors.is_empty());
    assert_eq!(get(410).left_neighbour, same_direction(510));
    assert_eq!(get(411).left_neighbour, None);
    assert!(g.get(LaneletId(511)).is_none());
    // 3.75 m lanes on a 1500 m radius, curving left (the end segments' headings are those of
    // 5 m chords, 3.3 mrad short of the arc's turn).
    let l = get(301);
    assert!((l.width_at(50.0) - 3.75).abs() < 1e-3);
    let turn = l.centre.heading_at(l.length()) - l.centre.heading_at(0.0);
    assert!(
        (turn - l.length() / (1500.0 - 5.625)).abs() < 5e-3,
        "{turn}"
    );
    assert!((get(201).speed_limit.unwrap() - 120.0 / 3.6).abs() < 1e-12);
    assert!((get(103).speed_limit.unwrap() - 80.0 / 3.6).abs() < 1e-12);
    assert_eq!(
        g.same_direction_group(LaneletId(303)),
        ids_vec(&[103, 203, 303, 403, 503])
    );
}

fn ids_vec(v: &[i64]) -> Vec<LaneletId> {
    v.iter().map(|&i| LaneletId(i)).collect()
}

#[test]
fn the_t_junction_gives_way_on_the_side_road() {
    let map = read("params/maps/t_junction.osm");
    assert_eq!(map.graph.lanelets().len(), 12);
    let get = |id: i64| map.graph.get(LaneletId(id)).unwrap();
    let side = get(31);
    assert_eq!(ids(&side.successors), [41, 42].into());
    let stop = side.stop_line.unwrap();
    assert!(close(stop[0], Point2::new(0.0, -10.0), 1e-9));
    assert!(close(stop[1], Point2::new(3.5, -10.0), 1e-9));
    assert!((side.speed_limit.unwrap() - 30.0 / 3.6).abs() < 1e-12);
    assert_eq!(
        side.left_neighbour,
        Some(Neighbour {
            id: LaneletId(32),
            same_direction: false
        })
    );
    assert_eq!(
        get(11).left_neighbour,
        Some(Neighbour {
            id: LaneletId(23),
            same_direction: false
        })
    );
    assert_eq!(ids(&get(11).successors), [12, 44].into());
    assert_eq!(ids(&get(13).predecessors), [12, 41].into());
    assert!(get(11).stop_line.is_none() && get(21).stop_line.is_none());
    assert_eq!(map.regulatory.len(), 1);
    match &map.regulatory[0] {
        RegulatoryElement::RightOfWay {
            id: 9001,
            right_of_way,
            yield_to_others,
            ref_lines,
            lanelets,
        } => {
            assert_eq!(ids(right_of_way), [11, 21].into());
            assert_eq!(ids(yield_to_others), [31].into());
            assert_eq!(ref_lines.len(), 1);
            assert_eq!(ids(lanelets), [11, 21, 31].into());
        }
        other => panic!("{other:?}"),
    }
    // A car heading north on the side road, 20 m before the stop line.
    let m = map
        .graph
        .locate(Point2::new(1.75, -30.0), Some(PI / 2.0), 0.0)
        .unwrap();
    assert_eq!(m.lanelet, LaneletId(31));
    assert!((m.s - 30.0).abs() < 1e-9);
}

/// The CommonRoad twins of the written maps hold the same lanelets with the same successors
/// and neighbours as the Lanelet2 files read here.
#[test]
fn the_written_maps_agree_in_both_formats() {
    for name in [
        "paper_highway",
        "paper_curved",
        "motorway_ramps",
        "t_junction",
        "four_arm",
        "roundabout",
    ] {
        let map = read(&format!("params/maps/{name}.osm"));
        let path = format!("{}/params/maps/{name}.xml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let root = doc.root_element();
        assert_eq!(root.attribute("commonRoadVersion"), Some("2020a"));
        let lanelets: Vec<_> = root
            .children()
            .filter(|n| n.has_tag_name("lanelet"))
            .collect();
        assert_eq!(lanelets.len(), map.graph.lanelets().len(), "{name}");
        for l in lanelets {
            let id: i64 = l.attribute("id").unwrap().parse().unwrap();
            let ours = map
                .graph
                .get(LaneletId(id))
                .unwrap_or_else(|| panic!("{id}"));
            let refs = |tag: &str| -> BTreeSet<i64> {
                l.children()
                    .filter(|c| c.has_tag_name(tag))
                    .map(|c| c.attribute("ref").unwrap().parse().unwrap())
                    .collect()
            };
            assert_eq!(refs("successor"), ids(&ours.successors), "{name} {id}");
            assert_eq!(refs("predecessor"), ids(&ours.predecessors), "{name} {id}");
            let adj = |tag: &str| {
                l.children()
                    .find(|c| c.has_tag_name(tag))
                    .map(|c| Neighbour {
                        id: LaneletId(c.attribute("ref").unwrap().parse().unwrap()),
                        same_direction: c.attribute("drivingDir") == Some("same"),
                    })
            };
            assert_eq!(adj("adjacentLeft"), ours.left_neighbour, "{name} {id}");
            assert_eq!(adj("adjacentRight"), ours.right_neighbour, "{name} {id}");
            assert_eq!(
                l.children().any(|c| c.has_tag_name("stopLine")),
                ours.stop_line.is_some()
            );
        }
    }
}
