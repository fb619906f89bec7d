//! Fuzz target (proptest over raw CDR bytes) for everything the nodes take from the DDS
//! domain: the serialized payload of each incoming sample goes through the same decoding
//! the nodes' readers use (rustdds' `SerializedPayload` + `CDRDeserializerAdapter`, as
//! `ros2_client::Subscription` does) and then through the nodes' validation:
//! - `/ego/state` (`VehicleState`): `Planner::check` and `Planner::locate`, and the
//!   decision (`Planner::decide`, or the fallback) when it passes;
//! - `/traffic/vehicles` (`VehicleStateArray`): `Planner::screen`;
//! - `input.ego:=odometry` (`nav_msgs/Odometry`) and `input.objects:=predicted_objects`
//!   (`autoware_perception_msgs/PredictedObjects`): read as vehicle states
//!   (`ros::ecosystem::inputs`), then checked and screened as the native ones;
//! - `/clock` (`rosgraph_msgs/Clock`): `ClockFilter::offer`;
//! - `/ego/command` (`AckermannDriveStamped`, the traffic node): the command plant's
//!   `Actuator::command` and `Actuator::apply`; `/planner/status` (`PlannerStatus`, the
//!   traffic node's lane driver join) decoded;
//! - parameter service requests (`rq/.../set_parameters[_atomically]Request`, the other
//!   four): `service::classify` for the request/reply mapping, the body decoded, then
//!   `ParamStore::set_each` / `set_atomically` with the planner's declarations and rules;
//!   and parameter values directly (every declared name, every type, NaN/inf, extremes).
//!
//! Inputs: arbitrary bytes, and valid encodings mutated (truncated, a 32-bit word replaced
//! by a lying length such as 2^32-1, NaN/inf written over a double, huge strings, bytes
//! flipped or inserted). Property: nothing panics; each input gives a typed error or a
//! value that passed validation (and what passed is what the checks promise: finite,
//! within the declared ranges; the stored parameters still make a valid configuration).
//!
//! In the suite each target runs a few hundred cases. A long run is a command:
//!   PGAME_FUZZ_CASES=200000 cargo test --test fuzz_decode -- --nocapture
//! (the test profile is optimised, opt-level 2)
//! (each target prints its executions and time).
#![cfg(feature = "ros")]

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use pgame::ros::args::{parse_ros_args, ParamValue, Params, Range};
use pgame::ros::dds::clock::ClockFilter;
use pgame::ros::dds::params_srv::{from_raw, list_names, ParamStore};
use pgame::ros::dds::service::{classify, RawPayload};
use pgame::ros::ecosystem::inputs::{ego_from_odometry, from_predicted_objects};
use pgame::ros::ecosystem::wire::*;
use pgame::ros::msgs::*;
use pgame::ros::planner::{apply_scenario_defaults, Planner, PlannerConfig, PLANNER_PARAMS};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use ros2_client::dds::rustdds::bytes::Bytes;
use ros2_client::dds::rustdds::no_key::DeserializerAdapter;
use ros2_client::dds::rustdds::serialization::to_writer_with_rep_id;
use ros2_client::dds::rustdds::{
    CDRDeserializerAdapter, RepresentationIdentifier, SequenceNumber, SerializedPayload, GUID,
};
use ros2_client::rcl_interfaces as rcl;
use serde::de::DeserializeOwned;
use serde::Serialize;

use pgame::planner::control::{Actuator, ActuatorParams};
use pgame::vehicle::BicycleParams;

// ---------------------------------------------------------------------------------------
// The decoding the nodes' readers do

/// What a reader does with a sample's serialized payload: the 4-byte encapsulation header
/// (representation identifier and options), an encoding the CDR adapter supports, then
/// the CDR body. `Err` is what the node counts as undecodable.
fn decode<M: DeserializeOwned>(raw: &[u8]) -> Result<M, String> {
    let payload = SerializedPayload::from_bytes(&Bytes::copy_from_slice(raw))
        .map_err(|e| format!("payload: {e}"))?;
    let rep = *CDRDeserializerAdapter::<M>::supported_encodings()
        .iter()
        .find(|r| **r == payload.representation_identifier)
        .ok_or("unsupported encoding")?;
    CDRDeserializerAdapter::<M>::from_bytes(&payload.value, rep).map_err(|e| e.to_string())
}

/// A valid sample payload (little-endian CDR with its header), as a writer sends it.
fn encode<M: Serialize>(m: &M) -> Vec<u8> {
    // The header: CDR_LE, no options; then the body.
    let mut out = vec![0x00, 0x01, 0x00, 0x00];
    to_writer_with_rep_id(&mut out, m, RepresentationIdentifier::CDR_LE).expect("encodes");
    out
}

// ---------------------------------------------------------------------------------------
// Inputs

/// Doubles a hostile peer would send: the special values, extremes, and ordinary ones.
fn wild_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(-0.0),
        Just(f64::MIN_POSITIVE / 4.0), // a denormal
        Just(5e-324),
        Just(f64::MAX),
        Just(f64::MIN),
        Just(1e300),
        -1e4..1e4f64,
        -100.0..3100.0f64,
        any::<f64>(),
    ]
}

fn wild_string() -> impl Strategy<Value = String> {
    prop_oneof![
        16 => "[a-z_/]{0,12}",
        4 => any::<String>(),
        1 => (0usize..70_000).prop_map(|n| "r".repeat(n)),
    ]
}

fn time() -> impl Strategy<Value = Time> {
    prop_oneof![
        (0i32..100_000, 0u32..1_000_000_000).prop_map(|(sec, nanosec)| Time { sec, nanosec }),
        (any::<i32>(), any::<u32>()).prop_map(|(sec, nanosec)| Time { sec, nanosec }),
    ]
}

prop_compose! {
    fn vehicle()(
        stamp in time(), frame in wild_string(), id in 0u32..8,
        x in wild_f64(), y in prop_oneof![wild_f64(), 0.0..15.0f64], speed in wild_f64(),
        phi in wild_f64(), beta in wild_f64(), length in wild_f64(), width in wild_f64(),
        lane in prop_oneof![-2i32..5, any::<i32>()], route in prop_oneof![
            Just(String::new()), Just("south_north".to_string()), wild_string()],
        station in wild_f64(), desired_speed in wild_f64(),
    ) -> VehicleState {
        VehicleState { header: Header { stamp, frame_id: frame }, id, x, y, speed, phi, beta,
            length, width, lane, route, station, desired_speed }
    }
}

/// Mostly plausible vehicles (so validation gets past its first checks and the decision
/// runs), some wild.
fn plausible_vehicle() -> impl Strategy<Value = VehicleState> {
    (0u32..8, 0.0..400.0f64, 0i32..3, 0.0..35.0f64, -0.2..0.2f64).prop_map(
        |(id, x, lane, speed, phi)| VehicleState {
            id,
            x,
            y: (f64::from(lane) + 0.5) * 5.0,
            speed,
            phi,
            length: 4.5,
            width: 1.8,
            lane,
            station: f64::NAN,
            desired_speed: f64::NAN,
            ..Default::default()
        },
    )
}

fn any_vehicle() -> impl Strategy<Value = VehicleState> {
    prop_oneof![plausible_vehicle(), vehicle()]
}

/// A change to a valid encoding.
#[derive(Debug, Clone)]
enum Mutation {
    Truncate(usize),
    /// A 32-bit word (at a 4-byte aligned body offset) replaced: lengths that lie.
    Word(usize, u32),
    /// A double (8-byte aligned body offset) replaced by a special value.
    Double(usize, f64),
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    /// The encapsulation header: another representation (big-endian, PL_CDR, unknown).
    Header([u8; 2]),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let lie = prop_oneof![
        Just(u32::MAX),
        Just(0x7fff_ffff),
        Just(0x8000_0000),
        Just(0x0100_0000),
        0u32..70,
        any::<u32>(),
    ];
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), lie).prop_map(|(i, v)| Mutation::Word(i, v)),
        (
            any::<usize>(),
            prop_oneof![
                Just(f64::NAN),
                Just(f64::INFINITY),
                Just(f64::NEG_INFINITY),
                Just(5e-324),
                Just(1e308)
            ]
        )
            .prop_map(|(i, v)| Mutation::Double(i, v)),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::Flip(i, b)),
        (
            any::<usize>(),
            proptest::collection::vec(any::<u8>(), 1..16)
        )
            .prop_map(|(i, b)| Mutation::Insert(i, b)),
        prop_oneof![
            Just([0x00, 0x00]),
            Just([0x00, 0x02]),
            Just([0x00, 0x03]),
            any::<[u8; 2]>()
        ]
        .prop_map(Mutation::Header),
    ]
}

fn mutate(mut b: Vec<u8>, muts: &[Mutation]) -> Vec<u8> {
    const H: usize = 4;
    for m in muts {
        let body = b.len().saturating_sub(H);
        match m {
            Mutation::Truncate(n) => b.truncate(n % (b.len() + 1)),
            Mutation::Word(i, v) if body >= 4 => {
                let at = H + (i % (body / 4)) * 4;
                b[at..at + 4].copy_from_slice(&v.to_le_bytes());
            }
            Mutation::Double(i, v) if body >= 8 => {
                let at = H + (i % (body / 8)) * 8;
                b[at..at + 8].copy_from_slice(&v.to_le_bytes());
            }
            Mutation::Flip(i, x) if !b.is_empty() => {
                let at = i % b.len();
                b[at] ^= x;
            }
            Mutation::Insert(i, bytes) => {
                let at = i % (b.len() + 1);
                b.splice(at..at, bytes.iter().copied());
            }
            Mutation::Header(h) if b.len() >= 2 => b[..2].copy_from_slice(h),
            _ => {}
        }
    }
    b
}

/// Raw sample payloads for a message: arbitrary bytes (with and without a valid header, so
/// the body decoder is reached), a valid encoding of `valid`, or one mutated.
fn payloads<M: Serialize + std::fmt::Debug + 'static>(
    valid: BoxedStrategy<M>,
) -> BoxedStrategy<Vec<u8>> {
    let bytes = || proptest::collection::vec(any::<u8>(), 0..256);
    prop_oneof![
        1 => bytes(),
        1 => bytes().prop_map(|b| [vec![0x00, 0x01, 0x00, 0x00], b].concat()),
        2 => valid.clone().prop_map(|m| encode(&m)),
        4 => (valid.prop_map(|m| encode(&m)), proptest::collection::vec(mutation(), 1..4))
            .prop_map(|(b, m)| mutate(b, &m)),
    ]
    .boxed()
}

// ---------------------------------------------------------------------------------------
// The runs

fn cases() -> u32 {
    std::env::var("PGAME_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

/// How deep the inputs of one target went: decoded, and accepted by validation (so a run
/// that never gets past the decoder shows as such).
#[derive(Default)]
struct Tally {
    decoded: AtomicU64,
    accepted: AtomicU64,
}

impl Tally {
    fn decoded(&self) {
        self.decoded.fetch_add(1, Ordering::Relaxed);
    }
    fn accepted(&self) {
        self.accepted.fetch_add(1, Ordering::Relaxed);
    }
}

/// Runs `check` on `cases()` inputs of `inputs` (proptest shrinks a failure, a panic
/// included, to a minimal input) and prints the executions and the time.
fn fuzz<T: std::fmt::Debug>(
    name: &str,
    inputs: impl Strategy<Value = T>,
    check: impl Fn(T, &Tally) -> Result<(), TestCaseError>,
) {
    let tally = Tally::default();
    let n = cases();
    let mut runner = TestRunner::new(Config {
        cases: n,
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    });
    let executions = AtomicU64::new(0);
    let t0 = Instant::now();
    let r = runner.run(&inputs, |x| {
        executions.fetch_add(1, Ordering::Relaxed);
        check(x, &tally)
    });
    let took = t0.elapsed();
    let execs = executions.load(Ordering::Relaxed);
    println!(
        "fuzz {name}: {execs} executions ({n} cases) in {:.2} s ({:.0}/s); decoded {}, accepted {}",
        took.as_secs_f64(),
        execs as f64 / took.as_secs_f64().max(1e-9),
        tally.decoded.load(Ordering::Relaxed),
        tally.accepted.load(Ordering::Relaxed),
    );
    if let Err(e) = r {
        panic!("fuzz {name}: {e}");
    }
}

fn planner_from(args: &[&str]) -> Planner {
    let args = parse_ros_args(args.iter().copied()).expect("args");
    let mut p = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("params");
    apply_scenario_defaults(&mut p).expect("scenario");
    Planner::new(PlannerConfig::from_params(&p).expect("config")).expect("planner")
}

/// The planner with its default road, and one on the intersection scenario (routes and
/// stations are validated there).
fn planners() -> &'static [Planner; 2] {
    static P: OnceLock<[Planner; 2]> = OnceLock::new();
    P.get_or_init(|| {
        let ix = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/params/scenarios/intersection.yaml"
        );
        [
            planner_from(&["--ros-args", "-p", "time_budget:=0.02"]),
            planner_from(&[
                "--ros-args",
                "-p",
                &format!("scenario:={ix}"),
                "-p",
                "time_budget:=0.02",
            ]),
        ]
    })
}

/// What validation promises of a vehicle it accepted.
fn assert_validated(v: &VehicleState) -> Result<(), TestCaseError> {
    for (name, x) in [("x", v.x), ("y", v.y), ("speed", v.speed), ("phi", v.phi)] {
        prop_assert!(x.is_finite(), "accepted vehicle with {name} = {x}: {v:?}");
    }
    prop_assert!(
        v.length >= 0.1 && v.length <= 30.0,
        "length {}: {v:?}",
        v.length
    );
    prop_assert!(v.width >= 0.1 && v.width <= 5.0, "width {}: {v:?}", v.width);
    prop_assert!(v.route.len() <= 4096 && v.header.frame_id.len() <= 4096);
    Ok(())
}

/// A decision on an accepted ego: a command within the planner's bounds, or a typed error
/// (then the node publishes the fallback, which must be finite too).
fn decide_on(
    p: &Planner,
    ego: &VehicleState,
    others: &[VehicleState],
) -> Result<(), TestCaseError> {
    let deadline = Some(Instant::now() + Duration::from_millis(20));
    let (lo, hi) = p.accel_bounds();
    let cmd = match p.decide(ego, others, 10.0, deadline) {
        Ok(d) => d.command,
        Err(e) => {
            let _typed: &dyn std::error::Error = &e;
            p.fallback(Some(ego), &e.to_string()).command
        }
    };
    prop_assert!(
        cmd.acceleration.is_finite()
            && cmd.acceleration >= lo - 1e-9
            && cmd.acceleration <= hi + 1e-9,
        "acceleration {} outside [{lo}, {hi}]",
        cmd.acceleration
    );
    prop_assert!(
        cmd.steering_angle.is_finite(),
        "steering {}",
        cmd.steering_angle
    );
    Ok(())
}

#[test]
fn ego_state_samples() {
    fuzz(
        "/ego/state VehicleState",
        payloads(any_vehicle().boxed()),
        |raw, tally| {
            let Ok(v) = decode::<VehicleState>(&raw) else {
                return Ok(());
            };
            tally.decoded();
            for p in planners() {
                if p.check(&v).is_ok() {
                    tally.accepted();
                    assert_validated(&v)?;
                    let k = p.locate(&v);
                    prop_assert!(k.is_ok(), "checked but not located: {k:?}");
                    decide_on(p, &v, &[])?;
                } else {
                    // A rejected ego gives the fallback with the reason.
                    let d = p.fallback(Some(&v), "rejected");
                    prop_assert!(
                        d.command.acceleration.is_finite() && d.command.steering_angle.is_finite()
                    );
                }
            }
            Ok(())
        },
    );
}

fn arrays() -> BoxedStrategy<VehicleStateArray> {
    (
        time(),
        wild_string(),
        proptest::collection::vec(any_vehicle(), 0..10),
    )
        .prop_map(|(stamp, frame_id, vehicles)| VehicleStateArray {
            header: Header { stamp, frame_id },
            vehicles,
        })
        .boxed()
}

#[test]
fn traffic_array_samples() {
    fuzz(
        "/traffic/vehicles VehicleStateArray",
        payloads(arrays()),
        |raw, tally| {
            let Ok(a) = decode::<VehicleStateArray>(&raw) else {
                return Ok(());
            };
            tally.decoded();
            for p in planners() {
                let ego_id = a.vehicles.first().map(|v| v.id);
                let s = p.screen(&a.vehicles, ego_id);
                prop_assert!(s.accepted.len() <= a.vehicles.len());
                if !s.accepted.is_empty() {
                    tally.accepted();
                }
                for v in &s.accepted {
                    assert_validated(v)?;
                    prop_assert!(
                        Some(v.id) != ego_id,
                        "the ego screened in as another vehicle"
                    );
                }
                // The screened scene around a plausible ego decides within bounds.
                let ego = VehicleState {
                    id: 99,
                    x: 50.0,
                    y: 7.5,
                    speed: 25.0,
                    length: 4.5,
                    width: 1.8,
                    lane: 1,
                    station: f64::NAN,
                    desired_speed: f64::NAN,
                    ..Default::default()
                };
                if !p.is_intersection() && !s.accepted.is_empty() {
                    p.observe(&s.accepted, 10.0);
                    decide_on(p, &ego, &s.accepted)?;
                }
            }
            Ok(())
        },
    );
}

/// Mostly a value in `lo..hi` (so that validation is passed and the decision reached),
/// sometimes a wild one.
fn near(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    prop_oneof![3 => lo..hi, 1 => wild_f64()].boxed()
}

fn odometry() -> BoxedStrategy<Odometry> {
    (
        time(),
        (near(0.0, 200.0), near(0.5, 14.5), near(-0.05, 0.05)),
        (near(-1.0, 40.0), near(-1.0, 1.0)),
    )
        .prop_map(|(stamp, (x, y, yaw), (vx, vy))| {
            let q = Quaternion::from_yaw(yaw);
            let (qz, qw) = (q.z, q.w);
            let mut o = Odometry {
                header: Header {
                    stamp,
                    frame_id: "road".into(),
                },
                ..Default::default()
            };
            o.pose.pose.position = Point { x, y, z: 0.0 };
            o.pose.pose.orientation = Quaternion {
                x: 0.0,
                y: 0.0,
                z: qz,
                w: qw,
            };
            o.twist.twist.linear = Vector3 {
                x: vx,
                y: vy,
                z: 0.0,
            };
            o
        })
        .boxed()
}

#[test]
fn odometry_samples() {
    fuzz(
        "/localization/kinematic_state Odometry",
        payloads(odometry()),
        |raw, tally| {
            let Ok(o) = decode::<Odometry>(&raw) else {
                return Ok(());
            };
            tally.decoded();
            for p in planners() {
                let Ok(v) = ego_from_odometry(&o, p.cfg.ego_dims) else {
                    continue;
                };
                if p.check(&v).is_ok() {
                    tally.accepted();
                    assert_validated(&v)?;
                    decide_on(p, &v, &[])?;
                }
            }
            Ok(())
        },
    );
}

fn objects() -> BoxedStrategy<PredictedObjects> {
    let object = (
        any::<[u8; 16]>(),
        (
            near(0.0, 200.0),
            near(0.5, 14.5),
            near(-0.05, 0.05),
            near(-1.0, 40.0),
        ),
        (any::<u8>(), near(0.0, 6.0), near(0.0, 3.0)),
        proptest::collection::vec((any::<f32>(), any::<f32>()), 0..5),
    )
        .prop_map(|(uuid, (x, y, yaw, v), (shape_type, l, w), pts)| {
            let mut o = PredictedObject {
                object_id: Uuid { uuid },
                shape: Shape {
                    shape_type: shape_type % 4,
                    footprint: Polygon {
                        points: pts
                            .into_iter()
                            .map(|(x, y)| Point32 { x, y, z: 0.0 })
                            .collect(),
                    },
                    dimensions: Vector3 { x: l, y: w, z: 1.5 },
                },
                ..Default::default()
            };
            let k = &mut o.kinematics;
            k.initial_pose_with_covariance.pose.position = Point { x, y, z: 0.0 };
            k.initial_pose_with_covariance.pose.orientation = Quaternion::from_yaw(yaw);
            k.initial_twist_with_covariance.twist.linear.x = v;
            o
        });
    (time(), proptest::collection::vec(object, 0..8))
        .prop_map(|(stamp, objects)| PredictedObjects {
            header: Header {
                stamp,
                frame_id: "road".into(),
            },
            objects,
        })
        .boxed()
}

#[test]
fn predicted_objects_samples() {
    fuzz(
        "/perception/object_recognition/objects PredictedObjects",
        payloads(objects()),
        |raw, tally| {
            let Ok(m) = decode::<PredictedObjects>(&raw) else {
                return Ok(());
            };
            tally.decoded();
            for p in planners() {
                let c = from_predicted_objects(&m, p.cfg.max_vehicles);
                prop_assert_eq!(c.vehicles.len() + c.rejected.len(), m.objects.len());
                let s = p.screen(&c.vehicles, Some(0));
                if !s.accepted.is_empty() {
                    tally.accepted();
                }
                for v in &s.accepted {
                    assert_validated(v)?;
                }
            }
            Ok(())
        },
    );
}

#[test]
fn clock_samples() {
    let clocks = time().prop_map(|clock| Clock { clock }).boxed();
    fuzz(
        "/clock Clock",
        proptest::collection::vec(payloads(clocks), 1..12),
        |raws, tally| {
            // A sequence of samples through one filter, as the node's clock sees them.
            let mut f = ClockFilter::default();
            for raw in raws {
                let Ok(c) = decode::<Clock>(&raw) else {
                    continue;
                };
                tally.decoded();
                let before = f.last();
                let t = c.clock.to_nanos();
                let v = f.offer(t);
                if v.accepted() {
                    tally.accepted();
                    prop_assert_eq!(f.last(), Some(t));
                    prop_assert!(t >= 0);
                } else {
                    prop_assert_eq!(f.last(), before, "a rejected sample moved ROS time");
                }
            }
            Ok(())
        },
    );
}

#[test]
fn command_and_status_samples() {
    let cmds = (
        time(),
        wild_string(),
        any::<[f32; 5]>(),
        prop_oneof![Just(f32::NAN), Just(f32::INFINITY), -10.0..10.0f32],
    )
        .prop_map(|(stamp, frame_id, f, a)| AckermannDriveStamped {
            header: Header { stamp, frame_id },
            drive: AckermannDrive {
                steering_angle: f[0],
                steering_angle_velocity: f[1],
                speed: f[2],
                acceleration: a,
                jerk: f[4],
            },
        })
        .boxed();
    let bike = BicycleParams::default();
    fuzz(
        "/ego/command AckermannDriveStamped",
        payloads(cmds),
        |raw, tally| {
            let Ok(c) = decode::<AckermannDriveStamped>(&raw) else {
                return Ok(());
            };
            tally.decoded();
            // The traffic node's command plant: refuses non-finite commands, clamps the rest.
            let params = ActuatorParams::default();
            let mut act = Actuator::new(params);
            let stamp = c.header.stamp.to_secs_f64();
            let taken = act.command(
                stamp,
                f64::from(c.drive.acceleration),
                f64::from(c.drive.steering_angle),
            );
            let (a, s) = act.apply(stamp.max(0.0) + 1.0, 0.05, &bike);
            if taken {
                tally.accepted();
            } else {
                prop_assert_eq!((a, s), (0.0, 0.0), "a refused command took effect");
            }
            prop_assert!(
                a.is_finite() && a >= -params.max_brake && a <= params.max_accel,
                "accel {a}"
            );
            prop_assert!(s.is_finite() && s.abs() <= bike.max_steer, "steer {s}");
            Ok(())
        },
    );
    let statuses = (time(), any::<u64>(), any::<i8>(), wild_f64())
        .prop_map(
            |(stamp, decision, lane_change, acceleration)| PlannerStatus {
                header: Header {
                    stamp,
                    frame_id: String::new(),
                },
                decision,
                lane_change,
                acceleration,
                ..Default::default()
            },
        )
        .boxed();
    fuzz(
        "/planner/status PlannerStatus",
        payloads(statuses),
        |raw, tally| {
            if decode::<PlannerStatus>(&raw).is_ok() {
                tally.decoded();
            }
            Ok(())
        },
    );
}

/// The planner's parameter store with its rules between parameters, as the node builds it.
fn planner_store() -> ParamStore {
    let args = parse_ros_args(["--ros-args"]).expect("args");
    let p = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner").expect("params");
    let base = planner_from(&["--ros-args"]);
    let store = ParamStore::new(p, PLANNER_PARAMS);
    store.set_validator(Box::new(move |p| {
        let c = PlannerConfig::from_params(p)?;
        base.reconfigure(c).map(|_| ())
    }));
    store
}

fn param_value() -> impl Strategy<Value = ParamValue> {
    prop_oneof![
        any::<bool>().prop_map(ParamValue::Bool),
        prop_oneof![
            Just(1i64 << 40),
            Just(100_000),
            Just(i64::MIN),
            -5i64..100,
            any::<i64>()
        ]
        .prop_map(ParamValue::Integer),
        wild_f64().prop_map(ParamValue::Double),
        wild_string().prop_map(ParamValue::String),
        proptest::collection::vec(any::<bool>(), 0..4).prop_map(ParamValue::BoolArray),
        proptest::collection::vec(any::<i64>(), 0..4).prop_map(ParamValue::IntegerArray),
        proptest::collection::vec(wild_f64(), 0..4).prop_map(ParamValue::DoubleArray),
        proptest::collection::vec(wild_string(), 0..4).prop_map(ParamValue::StringArray),
    ]
}

fn param_name() -> impl Strategy<Value = String> {
    let declared: Vec<String> = PLANNER_PARAMS.iter().map(|d| d.name.to_string()).collect();
    prop_oneof![
        8 => proptest::sample::select(declared),
        1 => Just("use_sim_time".to_string()),
        1 => wild_string(),
    ]
}

/// Every stored value is within its declared range and the whole set is a configuration
/// the planner accepts.
fn assert_store_valid(store: &ParamStore) -> Result<(), TestCaseError> {
    let p = store.snapshot();
    for d in PLANNER_PARAMS {
        let v = p.get(d.name).expect("declared");
        prop_assert!(
            d.range.check(v).is_ok(),
            "{} = {v} outside {:?}",
            d.name,
            d.range
        );
        if let (Range::Float { .. }, Some(x)) = (&d.range, v.as_f64()) {
            prop_assert!(x.is_finite(), "{} = {x}", d.name);
        }
    }
    prop_assert!(
        PlannerConfig::from_params(&p).is_ok(),
        "stored parameters no longer configure a planner"
    );
    Ok(())
}

#[test]
fn parameter_values() {
    let store = planner_store();
    let writes = proptest::collection::vec(
        (
            param_name(),
            proptest::option::weighted(0.95, param_value()),
        ),
        1..5,
    );
    fuzz(
        "parameter values set_parameters",
        (writes, any::<bool>()),
        |(w, atomic), tally| {
            tally.decoded();
            let n = w.len();
            let ok = if atomic {
                usize::from(store.set_atomically(w).0.is_ok()) * n
            } else {
                let (results, _) = store.set_each(w);
                prop_assert_eq!(results.len(), n);
                results.iter().filter(|r| r.is_ok()).count()
            };
            if ok > 0 {
                tally.accepted();
            }
            assert_store_valid(&store)
        },
    );
    // The same values as `--ros-args -p name:=text` at start-up.
    let overrides = proptest::collection::vec(
        (
            param_name(),
            prop_oneof![wild_string(), wild_f64().prop_map(|x| x.to_string())],
        ),
        1..4,
    );
    fuzz("parameter values --ros-args -p", overrides, |o, tally| {
        let mut argv = vec!["--ros-args".to_string()];
        for (n, v) in &o {
            argv.push("-p".into());
            argv.push(format!("{n}:={v}"));
        }
        let Ok(args) = parse_ros_args(argv) else {
            return Ok(());
        };
        tally.decoded();
        if let Ok(p) = Params::resolve(PLANNER_PARAMS, &args, "/", "pgame_planner") {
            tally.accepted();
            for d in PLANNER_PARAMS {
                prop_assert!(
                    d.range.check(p.get(d.name).expect("declared")).is_ok(),
                    "{}",
                    d.name
                );
            }
        }
        Ok(())
    });
}

fn set_requests() -> BoxedStrategy<rcl::SetParametersRequest> {
    proptest::collection::vec((param_name(), param_value()), 0..4)
        .prop_map(|w| rcl::SetParametersRequest {
            parameter: w
                .into_iter()
                .map(|(name, v)| ros2_client::parameters::raw::Parameter {
                    name,
                    value: to_raw(&v),
                })
                .collect(),
        })
        .boxed()
}

fn to_raw(v: &ParamValue) -> ros2_client::parameters::raw::ParameterValue {
    use ros2_client::parameters::raw::{ParameterType as T, ParameterValue as R};
    let mut r = R {
        ptype: T::NOT_SET,
        boolean_value: false,
        int_value: 0,
        double_value: 0.0,
        string_value: String::new(),
        byte_array: Vec::new(),
        bool_array: Vec::new(),
        int_array: Vec::new(),
        double_array: Vec::new(),
        string_array: Vec::new(),
    };
    match v {
        ParamValue::Bool(b) => (r.ptype, r.boolean_value) = (T::BOOL, *b),
        ParamValue::Integer(i) => (r.ptype, r.int_value) = (T::INTEGER, *i),
        ParamValue::Double(x) => (r.ptype, r.double_value) = (T::DOUBLE, *x),
        ParamValue::String(s) => (r.ptype, r.string_value) = (T::STRING, s.clone()),
        ParamValue::BoolArray(a) => (r.ptype, r.bool_array) = (T::BOOL_ARRAY, a.clone()),
        ParamValue::IntegerArray(a) => (r.ptype, r.int_array) = (T::INTEGER_ARRAY, a.clone()),
        ParamValue::DoubleArray(a) => (r.ptype, r.double_array) = (T::DOUBLE_ARRAY, a.clone()),
        ParamValue::StringArray(a) => (r.ptype, r.string_array) = (T::STRING_ARRAY, a.clone()),
    }
    r
}

/// A request as a parameter service's reader gets it: the raw payload, its mapping
/// classified (with and without Cyclone's 16-byte header), the body decoded.
fn request_body<R: DeserializeOwned>(raw: &[u8], cyclone_header: bool) -> Option<R> {
    let payload: RawPayload = decode(raw).ok()?;
    let bytes = if cyclone_header {
        [[7u8; 16].to_vec(), payload.0].concat()
    } else {
        payload.0
    };
    let writer = GUID::GUID_UNKNOWN;
    let c = classify::<R>(&bytes, None, writer, SequenceNumber::from(1), None)?;
    ros2_client::dds::rustdds::serialization::deserialize_from_cdr_with_rep_id::<R>(
        c.body,
        RepresentationIdentifier::CDR_LE,
    )
    .ok()
    .map(|(r, _)| r)
}

#[test]
fn parameter_service_requests() {
    let store = planner_store();
    fuzz(
        "rq/set_parameters SetParametersRequest",
        (payloads(set_requests()), any::<bool>(), any::<bool>()),
        |(raw, header, atomic), tally| {
            let Some(req) = request_body::<rcl::SetParametersRequest>(&raw, header) else {
                return Ok(());
            };
            tally.decoded();
            let writes: Vec<_> = req
                .parameter
                .iter()
                .map(|p| (p.name.clone(), from_raw(&p.value)))
                .collect();
            let ok = if atomic {
                store.set_atomically(writes).0.is_ok() && !req.parameter.is_empty()
            } else {
                let (results, _) = store.set_each(writes);
                prop_assert_eq!(results.len(), req.parameter.len());
                results.iter().any(|r| r.is_ok())
            };
            if ok {
                tally.accepted();
            }
            assert_store_valid(&store)
        },
    );
    let names = proptest::collection::vec(param_name(), 0..4)
        .prop_map(|names| rcl::GetParametersRequest { names })
        .boxed();
    fuzz(
        "rq/get_parameters (and types, describe) GetParametersRequest",
        payloads(names),
        |raw, tally| {
            if let Some(req) = request_body::<rcl::GetParametersRequest>(&raw, false) {
                tally.decoded();
                let p = store.snapshot();
                if req.names.iter().any(|n| p.get(n).is_some()) {
                    tally.accepted();
                }
            }
            Ok(())
        },
    );
    let lists = (proptest::collection::vec(wild_string(), 0..3), any::<u64>())
        .prop_map(|(prefixes, depth)| rcl::ListParametersRequest { prefixes, depth })
        .boxed();
    fuzz(
        "rq/list_parameters ListParametersRequest",
        payloads(lists),
        |raw, tally| {
            if let Some(req) = request_body::<rcl::ListParametersRequest>(&raw, true) {
                tally.decoded();
                let names: Vec<String> = store.snapshot().iter().map(|(n, _)| n.clone()).collect();
                let (out, _) = list_names(&names, &req.prefixes, req.depth);
                prop_assert!(out.len() <= names.len());
            }
            Ok(())
        },
    );
}
