//! The README's library example: run lane-change scenario 1 in the closed-loop simulator and
//! print its summary. From the repository root: `cargo run --example quickstart`.

use pgame::sim::{run_episode, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = Scenario::load("params/scenarios/lane_change_1.yaml")?;
    let mut world = scenario.build_world(Default::default())?;
    let summary = run_episode(&mut world, scenario.duration)?.summary();
    println!(
        "{:.1} s, {} collisions, ego mean speed {:.2} m/s, lane changes {:?}",
        summary.duration, summary.collision_count, summary.ego_mean_speed, summary.ego_lane_changes
    );
    Ok(())
}
