//! Recorded traffic on its own map: CommonRoad's NGSIM scenarios (US 101, Lankershim,
//! Peachtree; `tests/data/commonroad`, not written here) with the planning problem's ego
//! driven by the planner through the command plant, every recorded vehicle replaying its
//! trajectory without reacting. The planner must cause no collision, stay on the road, reach
//! the goal wherever the IDM/MOBIL baseline reaches it, brake hard only as the envelope's
//! minimal-risk action, and write a solution file with one state per scenario time step.

use pgame::map::commonroad;
use pgame::sim::recorded::EgoDriver;
use pgame::study::recorded::{replay, solution_xml, Replay};

const RECORDED: [&str; 4] = [
    "USA_US101-3_3_T-1",
    "USA_US101-4_1_T-1",
    "USA_Lanker-1_1_T-1",
    "USA_Peach-4_8_T-1",
];

fn load(name: &str) -> commonroad::Scenario {
    let path = format!(
        "{}/tests/data/commonroad/{name}.xml",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    commonroad::parse(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn run(cr: &commonroad::Scenario, driver: EgoDriver) -> Replay {
    replay(cr, driver).unwrap_or_else(|e| panic!("{}: {e}", cr.benchmark_id))
}

#[test]
fn the_planner_drives_recorded_traffic_without_fault_and_reaches_the_goals_the_baseline_reaches() {
    for name in RECORDED {
        let cr = load(name);
        let planner = run(&cr, EgoDriver::Planner);
        let baseline = run(&cr, EgoDriver::IdmMobil);
        let (p, b) = (&planner.result, &baseline.result);
        eprintln!(
            "{name}: planner goal {:?} speed {:.2} hard brakes {} | baseline goal {:?} speed {:.2} \
             collision {:?} | replayed {} left out {} fit {:.3} m",
            p.goal_time,
            p.ego_mean_speed,
            p.hard_brakes,
            b.goal_time,
            b.ego_mean_speed,
            b.collision.as_ref().map(|c| c.blame),
            p.replayed_vehicles,
            p.left_out.len(),
            p.corridor_fit_error
        );
        assert!(
            p.replayed_vehicles > 0,
            "{name}: recorded traffic is replayed"
        );
        assert_eq!(p.ego_at_fault_collisions, 0, "{name}: {:?}", p.collision);
        assert_eq!(p.collision_count, 0, "{name}: {:?}", p.collision);
        assert!(!p.off_road, "{name}: the planner's ego stays on the road");
        if b.goal_reached {
            assert!(
                p.goal_reached,
                "{name}: the baseline reaches the goal, the planner must"
            );
        }
        assert!(p.decisions > 0);
        assert_eq!(
            p.hard_brakes, p.hard_brakes_minimal_risk,
            "{name}: every hard brake is the envelope's minimal-risk action: {:?}",
            p.hard_brake_causes
        );
        assert!(
            p.corridor_fit_error < 1.0,
            "{name}: fit {}",
            p.corridor_fit_error
        );
    }
}

#[test]
fn the_solution_file_holds_one_state_per_time_step_from_the_initial_state() {
    let cr = load("USA_US101-3_3_T-1");
    let r = run(&cr, EgoDriver::Planner);
    let xml = solution_xml(&cr, &r);
    let doc = roxmltree_free_count(&xml, "<ksState>");
    let steps = (r.result.duration / cr.time_step).round() as usize;
    // The initial state and one per step, the last step's state being the log's last row's
    // successor (not logged).
    assert_eq!(doc, steps, "{xml:.400}");
    let init = &r.recorded.problem.initial;
    assert!(xml.contains(&format!("<x>{}</x>", init.position.x)));
    assert!(xml.contains(&format!("planningProblem=\"{}\"", r.recorded.problem.id)));
    assert!(xml.contains(&format!("KS2:SM1:{}:{}", cr.benchmark_id, cr.version)));
}

/// Occurrences of `needle` in `text`.
fn roxmltree_free_count(text: &str, needle: &str) -> usize {
    text.matches(needle).count()
}
