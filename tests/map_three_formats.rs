//! One road, three formats: the paper's highway, scenario 4's curved road, the motorway with
//! its on-ramp, off-ramp and lane drop, the T-junction, the unsigned 4-arm junction and the
//! roundabout written in OpenDRIVE (`params/maps/*.xodr`, by `scripts/gen_maps.py` from the
//! same parameters as the lanelets, not from them; the roundabout's entries and exits as
//! paramPoly3s, the motorway's ramps as width and lane-offset polynomials) read by the
//! OpenDRIVE reader give the lane graph the CommonRoad and Lanelet2 files give: OpenDRIVE's
//! lanelets carry the reader's own ids (road, section, lane), so each is matched to the
//! CommonRoad lanelet whose centreline starts and ends where its does, and then centrelines,
//! widths, lengths, speed limits, stop lines, successors, predecessors and neighbours must
//! agree. On the three junctions and the motorway the conflict areas, who gives way in each
//! and the rule that decided must agree too (the T-junction's stop sign and the roundabout's
//! give-way and priority-road signs as OpenDRIVE signals; the 4-arm junction and the motorway
//! have none).

use pgame::map::conflict::{conflict_areas, Control, Controls};
use pgame::map::opendrive::{self, OpenDriveOptions};
use pgame::map::{commonroad, LaneGraph, LaneletId};
use std::collections::HashMap;

fn read(name: &str) -> String {
    let p = format!("{}/params/maps/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"))
}

/// CommonRoad id of each OpenDRIVE lanelet, by the ends of their centrelines (within 2 cm).
fn match_ids(cr: &LaneGraph, od: &LaneGraph, name: &str) -> HashMap<LaneletId, LaneletId> {
    let mut map = HashMap::new();
    for o in od.lanelets() {
        let found: Vec<_> = cr
            .lanelets()
            .iter()
            .filter(|c| {
                (c.centre.first() - o.centre.first()).norm() < 0.02
                    && (c.centre.last() - o.centre.last()).norm() < 0.02
            })
            .collect();
        assert_eq!(
            found.len(),
            1,
            "{name}: OpenDRIVE lanelet {} matches {found:?}",
            o.id
        );
        map.insert(o.id, found[0].id);
    }
    assert_eq!(map.len(), cr.lanelets().len(), "{name}: every lanelet once");
    map
}

fn same_graph(name: &str) {
    let cr = commonroad::parse(&read(&format!("{name}.xml")))
        .expect("CommonRoad")
        .graph;
    let od = opendrive::parse(
        &read(&format!("{name}.xodr")),
        &OpenDriveOptions {
            step: 0.5,
            ..OpenDriveOptions::default()
        },
    )
    .expect("OpenDRIVE")
    .graph;
    let ids = match_ids(&cr, &od, name);
    let mapped = |v: &[LaneletId]| {
        let mut v: Vec<_> = v.iter().map(|i| ids[i]).collect();
        v.sort();
        v
    };
    for o in od.lanelets() {
        let c = cr.get(ids[&o.id]).expect("matched");
        let what = format!("{name}: {} (CommonRoad {})", o.id, c.id);
        assert!((o.length() - c.length()).abs() < 0.05, "{what}: length");
        for f in [0.1, 0.5, 0.9] {
            let (po, _) = o.centre.at(f * o.length());
            let (pc, _) = c.centre.at(f * c.length());
            assert!(
                (po - pc).norm() < 0.05,
                "{what}: centre at {f}: {po} vs {pc}"
            );
            let (wo, wc) = (o.width_at(f * o.length()), c.width_at(f * c.length()));
            assert!((wo - wc).abs() < 0.02, "{what}: width {wo} vs {wc}");
        }
        let mut succ = c.successors.clone();
        succ.sort();
        assert_eq!(mapped(&o.successors), succ, "{what}: successors");
        let mut pred = c.predecessors.clone();
        pred.sort();
        assert_eq!(mapped(&o.predecessors), pred, "{what}: predecessors");
        for (side, a, b) in [
            ("left", o.left_neighbour, c.left_neighbour),
            ("right", o.right_neighbour, c.right_neighbour),
        ] {
            let a = a.map(|n| (ids[&n.id], n.same_direction));
            let b = b.map(|n| (n.id, n.same_direction));
            assert_eq!(a, b, "{what}: {side} neighbour");
        }
        // The stop sign at the side road's end gives its stop line.
        match (o.stop_line, c.stop_line) {
            (Some(a), Some(b)) => {
                let mid =
                    |l: [pgame::road::geometry::Point2<f64>; 2]| (l[0].coords + l[1].coords) / 2.0;
                assert!(
                    (mid(a) - mid(b)).norm() < 0.5,
                    "{what}: stop line {a:?} vs {b:?}"
                );
            }
            (a, b) => assert_eq!(a.is_some(), b.is_some(), "{what}: stop line {a:?} vs {b:?}"),
        }
        match (o.speed_limit, c.speed_limit) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 0.01, "{what}: limit {a} vs {b}"),
            (a, b) => assert_eq!(a.is_some(), b.is_some(), "{what}: limit {a:?} vs {b:?}"),
        }
    }
}

#[test]
fn the_paper_highway_reads_the_same_in_opendrive() {
    same_graph("paper_highway");
}

/// Scenario 4's curved road: an OpenDRIVE line and arc against the CommonRoad file's 5 m
/// chords of the same curve.
#[test]
fn the_paper_curved_road_reads_the_same_in_opendrive() {
    same_graph("paper_curved");
}

#[test]
fn the_t_junction_reads_the_same_in_opendrive() {
    same_graph("t_junction");
}

/// A conflict area as compared across formats: its lanelets (CommonRoad ids, in order), its
/// kind, the lanelets that give way in it and the rule that decided.
type Summary = (
    [LaneletId; 2],
    pgame::map::conflict::ConflictKind,
    Vec<LaneletId>,
    pgame::map::conflict::Basis,
);

/// The traffic controls of a map's lanelets, by lanelet.
type ControlsById = HashMap<LaneletId, Control>;

/// The conflict areas of a map's CommonRoad file and of its OpenDRIVE file (the lanelets
/// renamed to their CommonRoad ids), each sorted by lanelets; and both files' controls, the
/// OpenDRIVE ones renamed.
fn same_conflicts(name: &str) -> (Vec<Summary>, Vec<Summary>, ControlsById, ControlsById) {
    let cr = commonroad::parse(&read(&format!("{name}.xml"))).expect("CommonRoad");
    let od = opendrive::parse(&read(&format!("{name}.xodr")), &OpenDriveOptions::default())
        .expect("OpenDRIVE");
    let ids = match_ids(&cr.graph, &od.graph, name);
    let summary = |areas: Vec<pgame::map::conflict::ConflictArea>,
                   rename: &dyn Fn(LaneletId) -> LaneletId| {
        let mut v: Vec<Summary> = areas
            .iter()
            .map(|c| {
                let [a, b] = c.lanelets.map(rename);
                let yields: Vec<_> = c
                    .lanelets
                    .iter()
                    .filter(|&&l| c.gives_way(l) == Some(true))
                    .map(|&l| rename(l))
                    .collect();
                ([a.min(b), a.max(b)], c.kind, yields, c.basis)
            })
            .collect();
        v.sort_by_key(|x| x.0);
        v
    };
    let cr_controls = Controls::from_commonroad(&cr);
    let from_cr = summary(
        conflict_areas(&cr.graph, &cr_controls).expect("areas"),
        &|l| l,
    );
    let od_controls = Controls::from_opendrive(&od);
    let from_od = summary(
        conflict_areas(&od.graph, &od_controls).expect("areas"),
        &|l| ids[&l],
    );
    let od_posted = od_controls
        .posted
        .iter()
        .map(|(l, c)| (ids[l], *c))
        .collect();
    (from_cr, from_od, cr_controls.posted, od_posted)
}

/// The T-junction's conflict areas and who gives way in each are the same from its OpenDRIVE
/// file (the stop sign a `206` signal on the side road) as from its CommonRoad file (a stop
/// sign and priority-road signs).
#[test]
fn the_t_junction_gives_way_alike_in_opendrive() {
    let (from_cr, from_od, _, od_posted) = same_conflicts("t_junction");
    assert_eq!(od_posted.len(), 1, "{od_posted:?}");
    assert_eq!(from_cr.len(), 6);
    assert_eq!(from_od, from_cr);
}

/// The unsigned 4-arm junction: its straight roads, arcs and lines as OpenDRIVE roads of
/// junction 100 against the CommonRoad file's polylines.
#[test]
fn the_four_arm_junction_reads_the_same_in_opendrive() {
    same_graph("four_arm");
}

/// No signal on the 4-arm junction: right before left and left turns giving way to oncoming
/// traffic decide every area alike from both files.
#[test]
fn the_four_arm_junction_gives_way_alike_in_opendrive() {
    let (from_cr, from_od, cr_posted, od_posted) = same_conflicts("four_arm");
    assert!(
        cr_posted.is_empty() && od_posted.is_empty(),
        "{od_posted:?}"
    );
    assert_eq!(from_cr.len(), 44);
    assert_eq!(from_od, from_cr);
}

/// The roundabout: its entries and exits OpenDRIVE paramPoly3s (the CommonRoad file's cubic
/// Bezier bounds), the ring arcs.
#[test]
fn the_roundabout_reads_the_same_in_opendrive() {
    same_graph("roundabout");
}

/// Each entry gives way to the ring lanelet it merges with, from the OpenDRIVE file's
/// give-way (`205`) and priority-road (`306`) signals as from the CommonRoad file's signs.
#[test]
fn the_roundabout_gives_way_alike_in_opendrive() {
    let (from_cr, from_od, cr_posted, od_posted) = same_conflicts("roundabout");
    assert_eq!(od_posted, cr_posted);
    assert_eq!(od_posted.len(), 8, "{od_posted:?}");
    assert_eq!(from_cr.len(), 4);
    assert_eq!(from_od, from_cr);
}

/// The motorway: roads 1, 10, 2 and 3 along arcs concentric with the CommonRoad file's bounds;
/// the on-ramp a lane of road 1 beside a restricted gore area whose width is the ramp's
/// shift, then the acceleration lane ending at 350 m; the exit a connecting road of junction
/// 100 (beside road 10, the motorway through it) and a road after it, their lane offsets the
/// exit's shift; the lane drop road 2's lane -1 linking to nothing, road 3 one lane fewer with
/// a lane offset. The one conflict area, the exit across lane 1's 209, is decided alike.
#[test]
fn the_motorway_reads_the_same_in_opendrive() {
    same_graph("motorway_ramps");
    let (from_cr, from_od, cr_posted, od_posted) = same_conflicts("motorway_ramps");
    assert!(
        cr_posted.is_empty() && od_posted.is_empty(),
        "{od_posted:?}"
    );
    assert_eq!(from_cr.len(), 1, "{from_cr:?}");
    assert_eq!(from_od, from_cr);
}
