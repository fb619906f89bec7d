//! A map's junction as the planner's intersection: the routes through the T-junction and the
//! 4-arm junction written in `params/maps/`, who gives way to whom as their rules say, and a
//! short junction study in which the planner is never at fault.

use pgame::game::{ActionSpace, AgentId, BoxDims, GameConfig, Kinematics, Weights};
use pgame::map::conflict::conflict_areas;
use pgame::map::junction::{junction, junction_groups, JunctionParams};
use pgame::map::{parse_with_controls, LaneGraph};
use pgame::planner::envelope::intersection::{is_safe, route_hypotheses, route_prior, EgoLimits};
use pgame::planner::envelope::EnvelopeParams;
use pgame::road::Intersection;
use pgame::sim::Observed;
use pgame::sim::Scenario;
use pgame::study::junction::{summarise, JunctionConfig, JunctionEgo, JunctionStudy};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn load(name: &str) -> (LaneGraph, pgame::map::junction::Junction) {
    let path = root().join("params/maps").join(name);
    let ext = path.extension().unwrap().to_str().unwrap().to_string();
    let text = std::fs::read_to_string(&path).unwrap();
    let (graph, controls) = parse_with_controls(&ext, &text).unwrap();
    let areas = conflict_areas(&graph, &controls).unwrap();
    let j = junction(&graph, &areas, 0, &JunctionParams::default()).unwrap();
    (graph, j)
}

fn gives_way(ix: &Intersection, a: &str, b: &str) -> Option<bool> {
    let (a, b) = (ix.route_by_name(a).unwrap(), ix.route_by_name(b).unwrap());
    ix.gives_way(&a, &b)
}

#[test]
fn the_t_junction_has_six_routes_and_the_side_road_gives_way() {
    for file in ["t_junction.osm", "t_junction.xml"] {
        let (_, j) = load(file);
        let ix = &j.intersection;
        let mut names: Vec<String> = ix.routes().iter().map(|r| r.name()).collect();
        names.sort();
        assert_eq!(
            names,
            ["11-12-13", "11-44-32", "21-22-23", "21-43-32", "31-41-13", "31-42-23"],
            "{file}"
        );
        assert!(j.fit_error <= 0.1, "{file}: fit {}", j.fit_error);
        // The stop sign: the side road's left and right turns give way to the priority road.
        assert_eq!(gives_way(ix, "31-42-23", "11-12-13"), Some(true), "{file}");
        assert_eq!(gives_way(ix, "31-42-23", "21-22-23"), Some(true), "{file}");
        assert_eq!(gives_way(ix, "31-41-13", "11-12-13"), Some(true), "{file}");
        assert_eq!(gives_way(ix, "11-12-13", "31-41-13"), Some(false), "{file}");
        // On the priority road the left turn gives way to oncoming traffic.
        assert_eq!(gives_way(ix, "21-43-32", "11-12-13"), Some(true), "{file}");
        assert_eq!(gives_way(ix, "21-43-32", "11-44-32"), Some(true), "{file}");
        // Routes that never meet have no rule; routes of one approach follow each other.
        assert_eq!(gives_way(ix, "21-22-23", "31-41-13"), None, "{file}");
        assert_eq!(gives_way(ix, "11-12-13", "11-44-32"), None, "{file}");
        // Routes of one approach share their path up to the junction.
        let (a, b) = (
            ix.route_by_name("31-41-13").unwrap(),
            ix.route_by_name("31-42-23").unwrap(),
        );
        assert_eq!(a.approach, b.approach);
        for s in [0.0, 20.0, a.box_entry] {
            let (pa, pb) = (a.path.pose(s), b.path.pose(s));
            assert!((pa.x - pb.x).hypot(pa.y - pb.y) < 1e-9, "{file} at {s}");
        }
    }
}

#[test]
fn the_four_arm_junction_is_right_before_left() {
    let (graph, j) = load("four_arm.osm");
    let ix = &j.intersection;
    // Two lanes each way on four arms: straight on from both lanes, a left turn from the
    // inner lane, a right turn from the outer one.
    assert_eq!(ix.routes().len(), 16);
    // South straight on gives way to east straight on (from its right), and has priority
    // over west straight on (from its left).
    assert_eq!(gives_way(ix, "101-111-303", "201-211-403"), Some(true));
    assert_eq!(gives_way(ix, "101-111-303", "401-411-203"), Some(false));
    assert_eq!(gives_way(ix, "201-211-403", "101-111-303"), Some(false));
    // A junction is found in the map's conflict areas without any hint.
    let text = std::fs::read_to_string(root().join("params/maps/four_arm.osm")).unwrap();
    let (_, controls) = parse_with_controls("osm", &text).unwrap();
    let groups = junction_groups(&graph, &conflict_areas(&graph, &controls).unwrap());
    assert_eq!(groups.len(), 1);
    assert_eq!(groups[0].len(), 16);
}

fn study(map: &str) -> JunctionStudy {
    let (graph, j) = load(map);
    let base = Scenario::parse(
        &std::fs::read_to_string(root().join("params/scenarios/intersection.yaml")).unwrap(),
    )
    .unwrap();
    JunctionStudy::new(
        j.intersection.clone(),
        &graph,
        &j.lanelets,
        base,
        JunctionConfig::default(),
    )
    .unwrap()
}

#[test]
fn the_planner_gets_through_the_t_junction_and_is_never_at_fault() {
    let st = study("t_junction.osm");
    let n = 60;
    let res = st.run(&JunctionEgo::ALL, 0, n, 7, &|| {}).unwrap();
    let planner = summarise(JunctionEgo::Planner, &res[0]);
    let idm = summarise(JunctionEgo::Idm, &res[1]);
    assert_eq!(planner.episodes, n);
    assert_eq!(planner.ego_at_fault, 0, "{:?}", res[0]);
    assert!(planner.completed >= n - 2, "{planner:?}");
    // Through the junction no slower than the IDM driver obeying the same rules (10 %).
    let (both, tp, ti) = pgame::study::junction::paired_times(&res[0], &res[1]);
    assert!(both >= n - 4, "{both}");
    assert!(tp <= 1.1 * ti, "planner {tp:.2} s, idm {ti:.2} s");
    // The same situation gives the same episode, whatever ran before it.
    let again = st.episode(JunctionEgo::Planner, 7, 5).unwrap();
    assert_eq!(again.time_through, res[0][5].time_through);
    assert_eq!(again.ego_route, res[0][5].ego_route);
    assert!(idm.episodes == n);
}

#[test]
fn situations_start_without_a_collision_and_stay_on_their_routes() {
    let st = study("four_arm.osm");
    let ix = st.intersection().clone();
    for k in 0..50 {
        let sc = st.scenario(JunctionEgo::Idm, 3, k).unwrap();
        assert_eq!(sc.vehicles.len(), 5);
        for v in &sc.vehicles {
            let r = ix.route_by_name(v.route.as_deref().unwrap()).unwrap();
            assert!(
                v.s >= 0.0 && v.s <= r.box_entry,
                "{k}: {} at {}",
                r.name(),
                v.s
            );
            assert!(v.speed > 0.0 && v.speed <= v.desired_speed);
        }
    }
}

#[test]
fn a_junction_that_is_not_there_is_named() {
    let path = root().join("params/maps/t_junction.osm");
    let text = std::fs::read_to_string(path).unwrap();
    let (graph, controls) = parse_with_controls("osm", &text).unwrap();
    let areas = conflict_areas(&graph, &controls).unwrap();
    let err = junction(&graph, &areas, 3, &JunctionParams::default()).unwrap_err();
    assert_eq!(err.to_string(), "there is no junction 3: the map has 1");
    let err = junction(&graph, &[], 0, &JunctionParams::default()).unwrap_err();
    assert!(err.to_string().contains("no junction"), "{err}");
}

fn car_on(ix: &Intersection, id: u32, route: &str, s: f64, v: f64, accel: Option<f64>) -> Observed {
    Observed {
        id: AgentId(id),
        kinematics: Kinematics::Route {
            route: ix.route_by_name(route).unwrap(),
            s,
            v,
        },
        desired_speed: 13.9,
        weights: Weights::default(),
        dims: BoxDims::default(),
        believed_player: false,
        accel,
    }
}

/// The ego with priority on the T-junction's main road, and a car coming the other way that
/// may still turn left across it (it has not reached the fork) and is not slowing: without
/// route hypotheses its straight-on route leaves the ego free, with them the left turn binds
/// the ego; once the car slows, it is trusted to give way; once it waits, the ego may go but
/// not stop in its path.
#[test]
fn an_exit_not_yet_known_is_guarded_against_and_a_waiting_car_trusted() {
    let (_, j) = load("t_junction.osm");
    let ix = &j.intersection;
    let ego = car_on(ix, 1, "11-12-13", 35.0, 12.0, None);
    let straight = |accel| car_on(ix, 2, "21-22-23", 30.0, 9.0, accel);
    let known = EnvelopeParams::default();
    let unknown = EnvelopeParams {
        route_hypotheses: true,
        ..EnvelopeParams::default()
    };
    let space = ActionSpace::paper_interval();
    let game = GameConfig::default();
    let safe = |others: &[&Observed], p: &EnvelopeParams, a: f64| {
        is_safe(ix, &ego, others, a, &EgoLimits::new(&space, &game, p), p)
    };
    let hyps = route_hypotheses(ix, &straight(None), &unknown);
    let mut names: Vec<String> = hyps
        .iter()
        .map(|h| match &h.kinematics {
            Kinematics::Route { route, .. } => route.name(),
            _ => unreachable!(),
        })
        .collect();
    names.sort();
    assert_eq!(names, ["21-22-23", "21-43-32"]);
    let prior = route_prior(ix, &straight(None), &unknown);
    assert!(
        matches!(&prior.kinematics, Kinematics::Route { route, .. } if route.name() == "21-22-23")
    );
    // Holding its speed: known straight on it is no constraint; an unknown exit is.
    assert!(safe(&[&straight(Some(0.0))], &known, 0.0));
    assert!(!safe(&[&straight(Some(0.0))], &unknown, 0.0));
    // Seen slowing and still able to stop: trusted to give way.
    assert!(safe(&[&straight(Some(-2.5))], &unknown, 0.0));
    // Past the fork on its own route its exit is known.
    let past = car_on(ix, 2, "21-22-23", 55.0, 9.0, Some(0.0));
    assert_eq!(route_hypotheses(ix, &past, &unknown).len(), 1);
}
