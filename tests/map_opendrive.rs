//! The OpenDRIVE reader on public maps (CARLA's Town01, esmini's road networks) and on small
//! maps written here whose geometry has closed forms: facts read from the files come back out
//! of the lane graph, every reference-line kind lands where its formula says, and broken files
//! are refused with the element and line at fault, never with a panic.

use pgame::map::opendrive::{lanelet_id, parse, OpenDriveMap, OpenDriveOptions, SignalRole};
use pgame::map::{LaneletId, ReadError};
use pgame::road::geometry::Point2;
use proptest::prelude::*;

fn data(name: &str) -> String {
    let path = format!("{}/tests/data/opendrive/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn load(name: &str) -> OpenDriveMap {
    parse(&data(name), &OpenDriveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn count(text: &str, pattern: &str) -> usize {
    text.matches(pattern).count()
}

fn close(a: Point2<f64>, b: Point2<f64>, tol: f64) -> bool {
    (a - b).norm() < tol
}

#[test]
fn carla_town01_loads_with_its_roads_junctions_lanes_and_speeds() {
    let text = data("Town01.xodr");
    let t0 = std::time::Instant::now();
    let map = parse(&text, &OpenDriveOptions::default()).unwrap();
    eprintln!(
        "Town01.xodr ({} bytes): parsed and sampled into {} lanelets in {:?}",
        text.len(),
        map.graph.lanelets().len(),
        t0.elapsed()
    );
    assert_eq!(map.roads.len(), count(&text, "<road "));
    assert_eq!(map.roads.len(), 122);
    assert_eq!(map.junctions.len(), 12);
    assert_eq!(map.signals.len(), 36);
    // One lanelet per driving lane (every road has one lane section).
    assert_eq!(map.graph.lanelets().len(), count(&text, "type=\"driving\""));
    assert_eq!(map.header.rev_major, Some(1));
    assert_eq!(map.header.rev_minor, Some(4));
    assert!(map
        .header
        .geo_reference
        .as_deref()
        .is_some_and(|g| g.starts_with("+proj=tmerc")));

    // Road 0: a 36.36 m straight line, lanes 1 and -1 driving (4 m), 25 mph.
    let road0 = map.road("0").unwrap();
    assert_eq!(road0.name, "Road 0");
    let right = map.lanelet("0", 0, -1).unwrap();
    let left = map.lanelet("0", 0, 1).unwrap();
    assert!(map.lanelet("0", 0, 2).is_none(), "lane 2 is a shoulder");
    assert_eq!(right, LaneletId(49));
    let r = map.graph.get(right).unwrap();
    assert!((r.length() - 36.36).abs() < 1e-6, "{}", r.length());
    assert!((r.width_at(18.0) - 4.0).abs() < 1e-9);
    assert!((r.speed_limit.unwrap() - 25.0 * 0.44704).abs() < 1e-9);
    // Across the centre line, in the opposite direction.
    let n = r.left_neighbour.unwrap();
    assert_eq!(n.id, left);
    assert!(!n.same_direction);
    // Lane -1's centre 10 m along the line: start (384.59, -0.02), heading 3.14106, t = -2.
    let start = road0.geometry[0].start;
    let (x0, y0, h) = (start.x, start.y, start.hdg);
    assert!((x0 - 384.59).abs() < 1e-5 && (y0 + 0.02).abs() < 1e-7 && (h - 3.141_061).abs() < 1e-6);
    let p = Point2::new(
        x0 + 10.0 * h.cos() + 2.0 * h.sin(),
        y0 + 10.0 * h.sin() - 2.0 * h.cos(),
    );
    let m = map.graph.locate(p, Some(h), 0.1).unwrap();
    assert_eq!(m.lanelet, right);
    assert!(m.offset.abs() < 1e-6 && (m.s - 10.0).abs() < 1e-6, "{m:?}");

    // A closed town: every lane leads on and is reached, through road links and junctions.
    for l in map.graph.lanelets() {
        assert!(!l.successors.is_empty(), "{} has no successor", l.id);
        assert!(!l.predecessors.is_empty(), "{} has no predecessor", l.id);
    }
    // Every lanelet's centre, sampled, is found back on it.
    for l in map.graph.lanelets() {
        let s = l.length() / 2.0;
        let (c, _) = l.centre.at(s);
        let m = map
            .graph
            .locate(c, Some(l.centre.heading_at(s)), 0.05)
            .unwrap();
        assert_eq!(m.lanelet, l.id);
    }
    // A route across the town exists along successors.
    let far = map.lanelet("1", 0, -1).unwrap();
    assert!(map.graph.shortest_route(right, far, 50.0).is_some());
}

#[test]
fn an_esmini_junction_connects_its_roads_and_its_traffic_light_draws_a_stop_line() {
    let text = data("fabriksgatan_traffic_lights.xodr");
    let map = parse(&text, &OpenDriveOptions::default()).unwrap();
    assert_eq!(map.roads.len(), 16);
    assert_eq!(map.junctions.len(), 1);
    assert_eq!(map.junctions[0].id, "4");
    assert_eq!(map.junctions[0].connections, count(&text, "<connection "));
    // Connection 0: incoming road 0 (linked to the junction at its start), connecting road 8
    // at its start, lane 1 -> lane -1. Lane 1 runs against road 0's reference line, so it
    // leaves road 0 at its start and enters road 8's lane -1.
    let from = map.lanelet("0", 0, 1).unwrap();
    let to = map.lanelet("8", 0, -1).unwrap();
    assert!(map.graph.get(from).unwrap().successors.contains(&to));
    assert!(map.graph.get(to).unwrap().predecessors.contains(&from));
    // The connection's end points meet.
    let a = map.graph.get(from).unwrap().centre.last();
    let b = map.graph.get(to).unwrap().centre.first();
    assert!(close(a, b, 0.05), "{a} {b}");

    // Road 1 is straight (paramPoly3 with cV ~ 1e-17): lane -1's centre at s = 8.
    let start = map.road("1").unwrap().geometry[0].start;
    let (x0, y0, h) = (start.x, start.y, start.hdg);
    assert!(
        (x0 - 33.139_258).abs() < 1e-6
            && (y0 + 1.250_286).abs() < 1e-6
            && (h - 0.192_979).abs() < 1e-6
    );
    let p = Point2::new(
        x0 + 8.0 * h.cos() + 1.75 * h.sin(),
        y0 + 8.0 * h.sin() - 1.75 * h.cos(),
    );
    let m = map.graph.locate(p, Some(h), 0.1).unwrap();
    assert_eq!(m.lanelet, map.lanelet("1", 0, -1).unwrap());
    assert!(
        m.offset.abs() < 1e-6 && (m.width - 3.5).abs() < 1e-6,
        "{m:?}"
    );

    // Signal 1: a traffic light on road 3 at s = 109, for traffic along the reference line.
    let sig = map.signals.iter().find(|s| s.id == "1").unwrap();
    assert_eq!((sig.road.as_str(), sig.s, sig.t), ("3", 109.0, -4.0));
    assert_eq!(sig.kind, "1000001");
    assert!(sig.dynamic);
    assert_eq!(sig.role, SignalRole::TrafficLight);
    let lane = map.graph.get(map.lanelet("3", 0, -1).unwrap()).unwrap();
    let [l, r] = lane.stop_line.unwrap();
    assert!(((l - r).norm() - lane.width_at(109.0)).abs() < 1e-6);
    let mid = Point2::from((l.coords + r.coords) / 2.0);
    let m = map.graph.locate(mid, None, 0.05).unwrap();
    assert_eq!(m.lanelet, lane.id);
    assert!((m.s - 109.0).abs() < 0.05, "{m:?}");
    // The opposite lane does not get it.
    let back = map.graph.get(map.lanelet("3", 0, 1).unwrap()).unwrap();
    assert!(back.stop_line.is_none());
}

#[test]
fn left_hand_traffic_reverses_the_lanes_and_signals_are_classified() {
    let map = load("e6mini-lht.xodr");
    let road = map.road("0").unwrap();
    assert_eq!(road.rule, pgame::map::opendrive::TrafficRule::LeftHand);
    let start = road.geometry[0].start;
    let along = map.graph.get(map.lanelet("0", 0, 2).unwrap()).unwrap();
    let against = map.graph.get(map.lanelet("0", 0, -2).unwrap()).unwrap();
    let s0 = Point2::new(start.x, start.y);
    assert!((along.centre.first() - s0).norm() < (along.centre.last() - s0).norm());
    assert!((against.centre.last() - s0).norm() < (against.centre.first() - s0).norm());

    let multi = load("multi_intersections.xodr");
    assert_eq!(multi.junctions.len(), 5);
    assert_eq!(multi.signals.len(), 127);
    let text = data("multi_intersections.xodr");
    let lines = multi
        .signals
        .iter()
        .filter(|s| s.role == SignalRole::StopLine)
        .count();
    assert_eq!(lines, count(&text, "type=\"294\""));
    assert!(multi.graph.lanelets().iter().any(|l| l.stop_line.is_some()));
    let stops = multi
        .signals
        .iter()
        .filter(|s| s.role == SignalRole::GiveWay)
        .count();
    assert_eq!(stops, count(&text, "type=\"205\""));
}

/// One road of `length` m from (x, y, hdg) with the geometry element `shape`, a right lane
/// `width` and an optional left lane.
fn road_file(shape: &str, length: f64, width: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<OpenDRIVE>
  <header revMajor="1" revMinor="8"><offset x="10" y="20" z="0" hdg="0.5"/></header>
  <road id="1" length="{length}" junction="-1">
    <planView>
      <geometry s="0" x="1" y="2" hdg="0.3" length="{length}">
        {shape}
      </geometry>
    </planView>
    <lanes>
      <laneSection s="0">
        <center><lane id="0" type="none"/></center>
        <right>
          <lane id="-1" type="driving">{width}<speed sOffset="0" max="50" unit="km/h"/></lane>
        </right>
      </laneSection>
    </lanes>
  </road>
</OpenDRIVE>"#
    )
}

const W35: &str = r#"<width sOffset="0" a="3.5" b="0" c="0" d="0"/>"#;

/// The reference line's end: the right lane's left bound (its inner border) ends there.
fn reference_end(shape: &str, length: f64) -> (OpenDriveMap, Point2<f64>) {
    let map = parse(&road_file(shape, length, W35), &OpenDriveOptions::default()).unwrap();
    let l = map.graph.get(lanelet_id(1, 0, -1)).unwrap();
    let end = l.left.last();
    (map, end)
}

fn local(x: f64, y: f64) -> Point2<f64> {
    let (s, c) = 0.3f64.sin_cos();
    Point2::new(1.0 + x * c - y * s, 2.0 + x * s + y * c)
}

#[test]
fn each_reference_line_kind_lands_where_its_closed_form_says() {
    // Line.
    let (map, end) = reference_end("<line/>", 50.0);
    assert!(close(end, local(50.0, 0.0), 1e-9));
    assert_eq!(
        map.header.offset.map(|o| (o.x, o.y, o.hdg)),
        Some((10.0, 20.0, 0.5))
    );
    let l = map.graph.get(lanelet_id(1, 0, -1)).unwrap();
    assert!((l.speed_limit.unwrap() - 50.0 / 3.6).abs() < 1e-12);
    // About a point per metre, end included.
    assert_eq!(l.left.points().len(), 51);

    // Arc of curvature 0.01 over 100 m.
    let k = 0.01;
    let (_, end) = reference_end(r#"<arc curvature="0.01"/>"#, 100.0);
    let want = local((1.0f64).sin() / k, (1.0 - (1.0f64).cos()) / k);
    assert!(close(end, want, 1e-9), "{end} {want}");

    // Clothoid 0 -> 0.02 over 100 m: end heading = start + (k0 + k1) / 2 * L = 0.3 + 1.
    let (map, end) = reference_end(r#"<spiral curvStart="0" curvEnd="0.02"/>"#, 100.0);
    let seg = &map.roads[0].geometry[0];
    let pose = seg.pose_at(100.0);
    assert!((pose.hdg - 1.3).abs() < 1e-12);
    // Position against a fine midpoint integration of (cos, sin) of the heading.
    let n = 200_000;
    let (mut x, mut y) = (0.0, 0.0);
    for i in 0..n {
        let s = (i as f64 + 0.5) * 100.0 / n as f64;
        let th = 0.0001 * s * s;
        x += th.cos() * 100.0 / n as f64;
        y += th.sin() * 100.0 / n as f64;
    }
    assert!(close(end, local(x, y), 1e-3), "{end} {}", local(x, y));
    assert!(close(end, Point2::new(pose.x, pose.y), 1e-9));

    // paramPoly3, normalized: u = 100 p, v = 30 p^2 - 10 p^3, so the end is (100, 20).
    let (_, end) = reference_end(
        r#"<paramPoly3 aU="0" bU="100" cU="0" dU="0" aV="0" bV="0" cV="30" dV="-10" pRange="normalized"/>"#,
        110.0,
    );
    assert!(close(end, local(100.0, 20.0), 1e-9), "{end}");
    // paramPoly3, arcLength: the same curve in p = s.
    let (_, end) = reference_end(
        r#"<paramPoly3 aU="0" bU="1" cU="0" dU="0" aV="0" bV="0" cV="0.003" dV="-0.00001" pRange="arcLength"/>"#,
        100.0,
    );
    assert!(close(end, local(100.0, 20.0), 1e-9), "{end}");

    // poly3 v = 0.002 u^2: every sampled point on the curve, total arc length 60 m.
    let (map, _) = reference_end(r#"<poly3 a="0" b="0" c="0.002" d="0"/>"#, 60.0);
    let l = map.graph.get(lanelet_id(1, 0, -1)).unwrap();
    let (s, c) = 0.3f64.sin_cos();
    for p in l.left.points() {
        let (dx, dy) = (p.x - 1.0, p.y - 2.0);
        let (u, v) = (dx * c + dy * s, -dx * s + dy * c);
        assert!((v - 0.002 * u * u).abs() < 1e-9, "({u}, {v})");
    }
    assert!((l.left.length() - 60.0).abs() < 0.01, "{}", l.left.length());
}

#[test]
fn a_widening_lane_follows_its_width_polynomial() {
    let w = r#"<width sOffset="0" a="3" b="0.02" c="0" d="0"/><width sOffset="50" a="4" b="0" c="0.001" d="-0.00001"/>"#;
    let map = parse(
        &road_file("<line/>", 100.0, w),
        &OpenDriveOptions::default(),
    )
    .unwrap();
    let l = map.graph.get(lanelet_id(1, 0, -1)).unwrap();
    for (s, want) in [
        (20.0, 3.0 + 0.02 * 20.0),
        (50.0, 4.0),
        (80.0, 4.0 + 0.001 * 900.0 - 0.00001 * 27_000.0),
    ] {
        // Points are sampled every metre at the same stations on both bounds.
        let k = s as usize;
        let w = (l.left.points()[k] - l.right.points()[k]).norm();
        assert!((w - want).abs() < 1e-9, "s {s}: {w}");
        assert!((l.width_at(s) - want).abs() < 1e-4);
    }
}

#[test]
fn string_road_ids_are_numbered_and_linked() {
    let text = r#"<OpenDRIVE><header/>
  <road id="north" length="10" junction="-1">
    <link><successor elementType="road" elementId="south" contactPoint="start"/></link>
    <planView><geometry s="0" x="0" y="0" hdg="0" length="10"><line/></geometry></planView>
    <lanes><laneSection s="0"><right>
      <lane id="-1" type="driving"><link><successor id="-1"/></link><width sOffset="0" a="3" b="0" c="0" d="0"/></lane>
    </right></laneSection></lanes>
  </road>
  <road id="south" length="10" junction="-1">
    <link><predecessor elementType="road" elementId="north" contactPoint="end"/></link>
    <planView><geometry s="0" x="10" y="0" hdg="0" length="10"><line/></geometry></planView>
    <lanes><laneSection s="0"><right>
      <lane id="-1" type="driving"><link><predecessor id="-1"/></link><width sOffset="0" a="3" b="0" c="0" d="0"/></lane>
    </right></laneSection></lanes>
  </road>
</OpenDRIVE>"#;
    let map = parse(text, &OpenDriveOptions::default()).unwrap();
    assert_eq!(map.road("north").unwrap().number, 0);
    assert_eq!(map.road("south").unwrap().number, 1);
    let (a, b) = (
        map.lanelet("north", 0, -1).unwrap(),
        map.lanelet("south", 0, -1).unwrap(),
    );
    assert_eq!((a, b), (LaneletId(49), LaneletId(100_049)));
    assert_eq!(map.graph.get(a).unwrap().successors, vec![b]);
    assert_eq!(map.graph.get(b).unwrap().predecessors, vec![a]);
    assert_eq!(map.lanes[&b].road, "south");
}

fn element_at(e: ReadError) -> (String, u32, String) {
    match e {
        ReadError::Element {
            element,
            line,
            reason,
            ..
        } => (element, line, reason),
        other => panic!("not an element error: {other:?}"),
    }
}

#[test]
fn broken_files_are_refused_with_the_element_and_line() {
    let town = data("Town01.xodr");
    let opts = OpenDriveOptions::default();
    // Truncated.
    let cut = &town[..town.len() / 2];
    assert!(matches!(parse(cut, &opts), Err(ReadError::Xml { .. })));
    // NaN width on Road 0's lane 3 (line 36).
    let nan = town.replacen(r#"a="4.0000000000000009e+0""#, r#"a="NaN""#, 1);
    let (el, line, reason) = element_at(parse(&nan, &opts).unwrap_err());
    assert_eq!((el.as_str(), line), ("width", 36));
    assert!(reason.contains("not finite"), "{reason}");
    // Unknown geometry.
    let bad = road_file(r#"<clothoidSpline num="3"/>"#, 10.0, W35);
    let (el, line, reason) = element_at(parse(&bad, &opts).unwrap_err());
    assert_eq!((el.as_str(), line), ("clothoidSpline", 7));
    assert!(reason.contains("unknown geometry"));
    // A lane link to a lane the next road does not have.
    let fab = data("fabriksgatan_traffic_lights.xodr");
    let junction_line = fab
        .lines()
        .position(|l| l.contains("<connection id=\"0\""))
        .unwrap() as u32
        + 1;
    let missing_road = fab.replacen(
        r#"incomingRoad="0" connectingRoad="8""#,
        r#"incomingRoad="0" connectingRoad="99""#,
        1,
    );
    let (el, line, reason) = element_at(parse(&missing_road, &opts).unwrap_err());
    assert_eq!((el.as_str(), line), ("connection", junction_line));
    assert!(reason.contains("`99`"), "{reason}");
    let link_line = junction_line + 1;
    let missing_lane = fab.replacen(
        r#"<laneLink from="1" to="-1"/>"#,
        r#"<laneLink from="1" to="-7"/>"#,
        1,
    );
    let (el, line, reason) = element_at(parse(&missing_lane, &opts).unwrap_err());
    assert_eq!((el.as_str(), line), ("laneLink", link_line));
    assert!(reason.contains("lane -7"), "{reason}");
    // A lane's own successor naming a lane the linked road lacks.
    let text = r#"<OpenDRIVE>
  <road id="1" length="10" junction="-1">
    <planView><geometry s="0" x="0" y="0" hdg="0" length="10"><line/></geometry></planView>
    <lanes>
      <laneSection s="0"><right><lane id="-1" type="driving"><link><successor id="-3"/></link><width sOffset="0" a="3" b="0" c="0" d="0"/></lane></right></laneSection>
      <laneSection s="5"><right><lane id="-1" type="driving"><width sOffset="0" a="3" b="0" c="0" d="0"/></lane></right></laneSection>
    </lanes>
  </road>
</OpenDRIVE>"#;
    let (el, line, _) = element_at(parse(text, &opts).unwrap_err());
    assert_eq!((el.as_str(), line), ("successor", 5));
    // A lane id out of order.
    let gap = road_file("<line/>", 10.0, W35).replace(r#"id="-1" type"#, r#"id="-2" type"#);
    let (el, _, _) = element_at(parse(&gap, &opts).unwrap_err());
    assert_eq!(el, "lane");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, .. ProptestConfig::default() })]

    /// Truncated or mutated maps give a map or a typed error, never a panic.
    #[test]
    fn mutated_maps_never_panic(cut in 0.0f64..1.0, edits in prop::collection::vec((0.0f64..1.0, 0u8..128), 0..8)) {
        let text = data("fabriksgatan_traffic_lights.xodr");
        let mut bytes = text.into_bytes();
        for (at, b) in edits {
            let k = ((bytes.len() as f64 * at) as usize).min(bytes.len() - 1);
            bytes[k] = b;
        }
        let keep = if cut > 0.5 { bytes.len() } else { (bytes.len() as f64 * cut * 2.0) as usize };
        bytes.truncate(keep);
        let text = String::from_utf8_lossy(&bytes);
        let _ = parse(&text, &OpenDriveOptions::default());
    }
}
