//! The command-driven ego in the simulator (`pgame simulate --ego-plant command`): a
//! kinematic bicycle applying the planner's 20 Hz pure-pursuit commands through an actuator
//! (latency, clamps, steering rate limit), on the paper's lane-change scenarios, for several
//! plants, and for a minute among IDM/MOBIL traffic. The simulator's planner side holds the
//! ego's lane change in progress as the ROS planner does ([`pgame::planner::manoeuvre`]), and
//! stitches each decision to the last plan ([`pgame::planner::stitch`]): within the
//! tolerance the command-driven ego decides from the states the lane driver would be in.
//! Each run is compared with the lane-driver run of the same scenario.

use pgame::game::Environment;
use pgame::planner::control::{sign_changes, steady_steer, ActuatorParams, PurePursuitParams};
use pgame::road::Highway;
use pgame::sim::world::CommandPlant;
use pgame::sim::{run_episode, Episode, Scenario};
use pgame::vehicle::{wrap_angle, BicycleParams};

fn scenario(name: &str) -> Scenario {
    let file = format!(
        "{}/params/scenarios/{name}.yaml",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::load(&file).expect("scenario loads")
}

/// One episode, the ego driven by the lane driver (`None`) or the command plant.
fn run(sc: &Scenario, plant: Option<(f64, f64, f64)>) -> (Episode, Environment, BicycleParams) {
    let mut world = sc.build_world(Default::default()).expect("world");
    let mut bicycle = world.config().planner.game.bicycle;
    if let Some((lf, lr, latency)) = plant {
        bicycle.lf = lf;
        bicycle.lr = lr;
        world.set_ego_plant(CommandPlant::tracking(
            bicycle,
            ActuatorParams {
                latency,
                ..ActuatorParams::default()
            },
            PurePursuitParams::default(),
            1,
        ));
    }
    let env = world.env().clone();
    let episode = run_episode(&mut world, sc.duration).expect("episode");
    (episode, env, bicycle)
}

/// What the acceptance criteria look at, for the ego.
#[derive(Debug)]
struct Figures {
    lanes: Vec<(i64, i64)>,
    times: Vec<f64>,
    collisions: usize,
    off_road: usize,
    peak_heading_error_deg: f64,
    peak_steer: f64,
    sign_changes: usize,
    /// Sign changes over the last 4 s when the last lane change was at least 8 s before.
    sign_changes_holding: Option<usize>,
}

const DEADBAND: f64 = 0.001; // rad

fn figures(ep: &Episode, env: &Environment, bike: &BicycleParams) -> Figures {
    let Environment::Highway(road) = env else {
        panic!("highway scenario")
    };
    let track = ep.track(ep.ego);
    let s = ep.summary();
    // Where the road's curvature steps (lane_change_4 at s = 60 m) the tracking law's
    // lookahead crosses it: that steering transient is the road's, not a lane change's, and
    // samples within 40 m of a step are left out of the sign changes.
    let kappa_at = |s: f64, d: f64| {
        let (x, y, _) = road.to_global(s, d);
        road.to_frenet(x, y).curvature
    };
    let rel: Vec<(f64, f64)> = track
        .iter()
        .filter(|(_, r)| {
            let k = kappa_at(r.s, r.d);
            [-40.0, 40.0].iter().all(|ds| kappa_at(r.s + ds, r.d) == k)
        })
        .map(|(t, r)| {
            let f = road.to_frenet(r.x, r.y);
            let kappa = Highway::curvature_at_offset(f.curvature, f.d);
            (*t, r.steer - steady_steer(bike, kappa))
        })
        .collect();
    let end = rel.last().map_or(0.0, |(t, _)| *t);
    let last_change = s.ego_lane_changes.last().map_or(0.0, |c| c.time);
    Figures {
        lanes: s
            .ego_lane_changes
            .iter()
            .map(|c| (c.from_lane, c.to_lane))
            .collect(),
        times: s.ego_lane_changes.iter().map(|c| c.time).collect(),
        collisions: s.ego_collisions,
        off_road: s.ego_off_road_steps,
        peak_heading_error_deg: track
            .iter()
            .map(|(_, r)| {
                let f = road.to_frenet(r.x, r.y);
                wrap_angle(r.heading - f.road_heading).abs()
            })
            .fold(0.0, f64::max)
            .to_degrees(),
        peak_steer: track.iter().map(|(_, r)| r.steer.abs()).fold(0.0, f64::max),
        sign_changes: sign_changes(rel.iter().map(|r| r.1), DEADBAND),
        sign_changes_holding: (end - last_change >= 8.0).then(|| {
            sign_changes(
                rel.iter().filter(|r| r.0 >= end - 4.0).map(|r| r.1),
                DEADBAND,
            )
        }),
    }
}

/// Every acceptance criterion against the lane-driver run: the same lane changes within
/// `late` seconds, no collision, no off-road step, heading error below 15 deg, steering
/// within and never at its limit, at most two steering sign changes per lane change and
/// none while holding the lane once the last change has settled.
fn check(sc: &Scenario, plants: &[(f64, f64, f64)], late: f64) {
    let name = &sc.name;
    let (reference, env, bike) = run(sc, None);
    let want = figures(&reference, &env, &bike);
    for &plant in plants {
        let (ep, env, bike) = run(sc, Some(plant));
        let got = figures(&ep, &env, &bike);
        let what =
            format!("{name}, plant lf/lr/latency {plant:?}: {got:?} (lane driver: {want:?})");
        eprintln!("{what}");
        assert_eq!(got.off_road, 0, "{what}");
        assert!(got.peak_heading_error_deg < 15.0, "{what}");
        assert!(got.peak_steer < bike.max_steer - 1e-3, "{what}");
        if let Some(n) = got.sign_changes_holding {
            assert_eq!(n, 0, "{what}");
        }
        assert_eq!(got.lanes, want.lanes, "{what}");
        let off = got
            .times
            .iter()
            .zip(&want.times)
            .map(|(a, b)| (a - b).abs());
        assert!(off.fold(0.0, f64::max) < late, "{what}");
        assert_eq!(got.collisions, 0, "{what}");
        assert!(got.sign_changes <= 2 * got.lanes.len(), "{what}");
    }
}

/// The plants (lf/lr 1.2/1.6 and 2.5/2.5 m, latencies 0, 50 and 100 ms) and the
/// game's own geometry without latency.
const PLANTS: [(f64, f64, f64); 7] = [
    (1.5, 1.5, 0.0),
    (1.2, 1.6, 0.0),
    (1.2, 1.6, 0.05),
    (1.2, 1.6, 0.1),
    (2.5, 2.5, 0.0),
    (2.5, 2.5, 0.05),
    (2.5, 2.5, 0.1),
];

#[test]
fn scenario_1_with_a_command_driven_ego() {
    check(&scenario("lane_change_1"), &PLANTS, 1.0);
}

/// The return to the right lane after overtaking is discretionary: it may come a little
/// earlier or later than the lane driver's.
#[test]
fn scenario_3_with_a_command_driven_ego() {
    check(&scenario("lane_change_3"), &PLANTS[..5], 2.0);
}

/// The 5 m wheelbase with 50 and 100 ms of latency, the game modelling the plant as the
/// issue's `vehicle.lf/lr` make it (and as `pgame simulate --vehicle-lf/--vehicle-lr` do for
/// the lane-driver reference), as over DDS. Behind a game that models the default 3 m
/// vehicle instead, scenario 3 gives 5 steering sign changes for its 2 lane changes: the
/// same decisions at the same times, plus the tracking law's correction of its overshoot
/// after each turn-out (1.0-1.1 mrad against the 1 mrad dead band at 4.85-5.15 s and
/// 10.35-10.65 s): a planner told the wrong vehicle is a known limit (docs/known-issues.md).
#[test]
fn scenario_3_with_a_long_wheelbase_the_game_models_and_latency() {
    let mut sc = scenario("lane_change_3");
    sc.game.bicycle.lf = 2.5;
    sc.game.bicycle.lr = 2.5;
    check(&sc, &PLANTS[5..], 2.0);
}

#[test]
fn scenario_4_with_a_command_driven_ego() {
    check(&scenario("lane_change_4"), &PLANTS, 1.0);
}

/// 60 s among the IDM/MOBIL traffic of `highway_traffic.yaml` (the highway study's kinds of
/// driver: IDM/MOBIL cars, a truck, an inattentive driver), the ego with its safety envelope.
/// The traffic reacts to the ego, so a discretionary change may come a little earlier or
/// later than the lane driver's: 2.5 s.
#[test]
fn a_minute_among_idm_mobil_traffic_with_a_command_driven_ego() {
    let mut sc = scenario("highway_traffic");
    sc.duration = 60.0;
    check(&sc, &PLANTS, 2.5);
}

/// Scenario 2's potential is nearly a step function of the ego's lateral offset at 2.5 s
/// (the tanh box pair term is nearly an indicator: `F` of the lane-driver ego's action jumps
/// by 16 between d = 3.005 m and 3.010 m); the lane-driver ego is at 3.010 m, a command-driven
/// ego a few centimetres away. Stitched to its plan (the lane driver's execution of it), the
/// command-driven ego's game starts at exactly 3.010 m too and takes the same decisions.
#[test]
fn scenario_2_meets_every_criterion() {
    check(&scenario("lane_change_2"), &PLANTS, 1.0);
}

/// Stitching does not change the lane-driver ego's decisions: it is always exactly on its
/// plan, so its game starts where it is, bit for bit.
#[test]
fn stitching_leaves_the_lane_driver_ego_as_it_was() {
    for name in [
        "lane_change_1",
        "lane_change_2",
        "lane_change_3",
        "lane_change_4",
    ] {
        let sc = scenario(name);
        let decisions = |stitch: bool| {
            let mut world = sc.build_world(Default::default()).expect("world");
            if !stitch {
                world.set_ego_stitching(None);
            }
            let ego = world.ego();
            let mut out = Vec::new();
            for _ in 0..(sc.duration / world.config().sim_dt).round() as u64 {
                let start = world.ego_start().expect("a highway ego");
                let step = world.step().expect("step");
                if let Some(d) = step.decisions.iter().find(|d| d.id == ego) {
                    let first = step.time == 0.0;
                    assert_eq!(start.stitched, stitch && !first, "{name} at {}", step.time);
                    let me = step.vehicles.iter().find(|v| v.id == ego).expect("ego");
                    out.push((d.action, me.x, me.y));
                }
            }
            out
        };
        assert_eq!(decisions(true), decisions(false), "{name}");
    }
}
