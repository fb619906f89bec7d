//! Collision detection, scenario-file validation and determinism of the closed loop.

use pgame::sim::scenario::RunOptions;
use pgame::sim::{run_episode, Scenario, ScenarioError};

const HIGHWAY: &str = "
name: rear_end
duration: 4.0
road:
  highway: {lanes: 3, lane_width: 5.0}
vehicles:
  - id: 1
    lane: 1
    s: 0.0
    speed: 20.0
    desired_speed: 20.0
    behaviour:
      scripted: [{at: 0.0, accel: 0.0}]
  - {id: 2, lane: 1, s: 20.0, speed: 10.0, desired_speed: 10.0, behaviour: constant_speed}
";

#[test]
fn scripted_rear_end_is_detected_with_the_right_relative_speed() {
    let sc = Scenario::parse(HIGHWAY).expect("valid scenario");
    let mut world = sc.build_world(RunOptions::default()).unwrap();
    let ep = run_episode(&mut world, sc.duration).unwrap();
    let c = ep.collisions();
    assert_eq!(c.len(), 1, "one contact event: {c:?}");
    // Gap 20 m - 4.5 m car length closes at 10 m/s: contact at 1.55 s (0.05 s steps).
    assert!((c[0].time - 1.55).abs() < 0.051, "t = {}", c[0].time);
    assert!((c[0].relative_speed - 10.0).abs() < 1e-9);
    assert!((c[0].ego_speed - 20.0).abs() < 1e-9);
    assert_eq!(ep.summary().ego_collisions, 1);
}

#[test]
fn scripted_crossing_collision_uses_the_velocity_difference() {
    let text = "
name: crossing
duration: 10.0
road:
  intersection: {}
vehicles:
  - {id: 1, route: south_straight, s: 20.0, speed: 5.0, desired_speed: 5.0, behaviour: {scripted: []}}
  - {id: 2, route: west_straight,  s: 26.0, speed: 5.0, desired_speed: 5.0, behaviour: constant_speed}
";
    let sc = Scenario::parse(text).unwrap();
    let mut world = sc.build_world(RunOptions::default()).unwrap();
    let ep = run_episode(&mut world, sc.duration).unwrap();
    let c = ep.collisions();
    assert_eq!(c.len(), 1, "{c:?}");
    // Perpendicular paths at 5 m/s each.
    assert!((c[0].relative_speed - 50f64.sqrt()).abs() < 1e-6, "{c:?}");
}

fn refused(text: &str) -> String {
    match Scenario::parse(text) {
        Ok(_) => panic!("accepted a bad scenario:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_files_are_refused_naming_the_problem() {
    let unknown = HIGHWAY.replace("duration: 4.0", "duration: 4.0\nhorizn: 8");
    let e = refused(&unknown);
    assert!(e.contains("horizn"), "{e}");

    let negative = format!("{HIGHWAY}vehicle_size: {{length: -4.5, width: 2.0}}\n");
    let e = refused(&negative);
    assert!(
        e.contains("vehicle_size.length") && e.contains("-4.5"),
        "{e}"
    );

    let zero = HIGHWAY.replace(
        "speed: 10.0, desired_speed: 10.0",
        "speed: 10.0, desired_speed: 0.0",
    );
    let e = refused(&zero);
    assert!(e.contains("vehicles[1] (id 2).desired_speed"), "{e}");

    let route = "
name: bad_route
road:
  intersection: {}
vehicles:
  - {id: 1, route: south_uturn, s: 0.0, speed: 5.0, desired_speed: 5.0}
";
    let e = refused(route);
    assert!(
        e.contains("unknown route 'south_uturn'") && e.contains("south_straight"),
        "{e}"
    );

    let overlap = HIGHWAY.replace("lane: 1, s: 20.0", "lane: 1, s: 3.0");
    assert!(matches!(
        Scenario::parse(&overlap),
        Err(ScenarioError::Overlap { a: 1, b: 2 })
    ));
    assert!(refused(&overlap).contains("vehicles 1 and 2 overlap"));

    let lane = HIGHWAY.replace("lane: 1, s: 20.0", "lane: 4, s: 20.0");
    assert!(refused(&lane).contains("must be in 1..=3"));

    let pair = HIGHWAY.replace(
        "desired_speed: 10.0, behaviour",
        "desired_speed: 10.0, weights: {speed: 1.0, off_road: 1.0, pair: 5.0}, behaviour",
    );
    assert!(refused(&pair).contains("common"), "{}", refused(&pair));

    let ghost = format!("{HIGHWAY}non_strategic: [7]\n");
    assert!(
        refused(&ghost).contains("non_strategic"),
        "{}",
        refused(&ghost)
    );
    let belief = HIGHWAY.replace(
        "desired_speed: 10.0, behaviour",
        "desired_speed: 10.0, assumed_others_speed_weight: -1.0, behaviour",
    );
    let e = refused(&belief);
    assert!(e.contains("assumed_others_speed_weight"), "{e}");
    let body = format!("{HIGHWAY}inverse_distance: {{body: {{length: 0.0, width: 2.0}}}}\n");
    assert!(refused(&body).contains("inverse_distance.body.length"));

    let e = refused("name: [unclosed");
    assert!(e.starts_with("scenario file:"), "{e}");
    assert!(Scenario::load("/nonexistent/scenario.yaml")
        .unwrap_err()
        .to_string()
        .contains("/nonexistent/scenario.yaml"));
}

#[test]
fn two_runs_give_identical_logs_and_summaries() {
    let path = format!(
        "{}/params/scenarios/intersection.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut sc = Scenario::load(path).unwrap();
    // Random traffic exercises the seeded behaviours as well.
    for v in sc.vehicles.iter_mut().filter(|v| v.id != 1) {
        v.behaviour = pgame::sim::scenario::BehaviourSpec::RandomAcceleration;
    }
    let once = |seed: u64| {
        let mut w = sc
            .build_world(RunOptions {
                solver: None,
                seed: Some(seed),
            })
            .unwrap();
        let ep = run_episode(&mut w, 6.0).unwrap();
        (serde_json::to_string(&ep.summary()).unwrap(), ep.to_csv())
    };
    let (a, b) = (once(7), once(7));
    assert_eq!(a.0, b.0);
    assert_eq!(a.1, b.1);
    assert_ne!(once(8).1, a.1, "the seed changes the random traffic");
}

#[test]
fn external_vehicles_apply_the_command_they_are_given() {
    let text = HIGHWAY.replace("scripted: [{at: 0.0, accel: 0.0}]", "external");
    let sc = Scenario::parse(&text).unwrap();
    let mut world = sc.build_world(RunOptions::default()).unwrap();
    let ego = pgame::game::AgentId(1);
    world.set_external_command(ego, -2.0, 0.0).unwrap();
    assert!(world.set_external_command(ego, f64::NAN, 0.0).is_err());
    for _ in 0..20 {
        world.step().unwrap();
    }
    let v = world.vehicles()[0].speed();
    assert!((v - 18.0).abs() < 1e-9, "1 s at -2 m/s^2 from 20 m/s: {v}");
}

#[test]
fn the_planner_api_decides_like_the_ne_behaviour() {
    let path = format!(
        "{}/params/scenarios/lane_change_1.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sc = Scenario::load(path).unwrap();
    let mut world = sc.build_world(RunOptions::default()).unwrap();
    let ego = pgame::game::AgentId(1);
    let solver = pgame::sim::scenario::make_solver(
        pgame::sim::SolverKind::Pfo,
        pgame::sim::ActionKind::Finite,
    );
    for _ in 0..8 {
        // Decide from the snapshot as a planner node would, then let the world step.
        let plan = pgame::sim::plan(
            world.env(),
            ego,
            &world.observed(),
            &world.config().planner,
            solver.as_ref(),
        )
        .unwrap();
        let rec = world.run(10).unwrap();
        let decided = rec[0].decisions.iter().find(|d| d.id == ego).unwrap();
        assert_eq!(decided.action, plan.action);
        assert_eq!(plan.players.len(), 5);
        assert!(plan.solution.max_ne_gap() <= 1e-9);
    }
}

/// A non-strategic vehicle (an ego under a baseline controller) enters the others' games with
/// the single strategy "hold the current speed"; the deciding vehicle itself still plays.
#[test]
fn non_strategic_vehicles_are_predicted_at_constant_speed() {
    use pgame::game::{ActionSpace, AgentId};
    use pgame::planner::build_game;
    let path = format!(
        "{}/params/scenarios/intersection.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut sc = Scenario::load(path).unwrap();
    sc.non_strategic = vec![1];
    let world = sc.build_world(RunOptions::default()).unwrap();
    let cfg = &world.config().planner;
    let others_view = build_game(world.env(), AgentId(3), &world.observed(), cfg).unwrap();
    let ego = others_view.index_of(AgentId(1)).unwrap();
    assert_eq!(
        others_view.agents()[ego].actions,
        ActionSpace::Interval { lo: 0.0, hi: 0.0 }
    );
    let own_view = build_game(world.env(), AgentId(1), &world.observed(), cfg).unwrap();
    let me = own_view.index_of(AgentId(1)).unwrap();
    assert_eq!(
        own_view.agents()[me].actions,
        ActionSpace::Interval { lo: -3.0, hi: 3.0 }
    );
}
