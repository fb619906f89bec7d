//! The `pgame_traffic` node: runs a scenario with the closed-loop simulator; the other
//! vehicles follow their scenario behaviours, the ego what the planner publishes:
//! - `ego_plant:=command` (default): the ego is a kinematic bicycle (`vehicle.lf/lr`,
//!   `vehicle.max_steer`) integrated at the simulation step, applying the latest
//!   `/ego/command` as received (acceleration and steering clamped to the limits, steering
//!   rate-limited to `vehicle.max_steer_rate`), `command_latency` after its stamp
//!   ([`crate::planner::control::Actuator`]). On an intersection route the ego is 1-D: the
//!   command's acceleration through the same actuator.
//! - `ego_plant:=lane_driver`: the shortcut that reproduces `pgame simulate`: the command's
//!   acceleration and the lane choice of the same decision from `/planner/status`, executed
//!   by the vehicle's lane driver. `AckermannDrive.acceleration` is a `float32`; when the
//!   same decision's `PlannerStatus.acceleration` (`float64`) rounds to it, the simulator
//!   applies the double (continuous games' accelerations are not `float32` numbers).
//!
//! Publishes `/ego/state`, `/traffic/vehicles` and, in sim-time mode, `/clock`.
//!
//! `lockstep` mode advances the world step by step and waits for the planner: with the
//! command plant, at every control instant (`control_rate`, 20 Hz = every 0.05 s step) it
//! publishes the states and the clock, then waits for the command stamped for that
//! instant; with the lane driver, at each decision instant, so that the closed loop over
//! DDS reproduces `pgame simulate` exactly. `realtime` mode steps at wall-clock pace (times
//! `speedup`) and publishes at `publish_rate`, applying the latest command.

use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use futures::StreamExt;
use ros2_client::dds::Publisher;

use super::args::{checks, ParamDecl, ParamValue, Params, Range};
use super::dds::logging;
use super::dds::node::RosNode;
use super::msgs::*;
use crate::game::{Action, Environment};
use crate::planner::control::ActuatorParams;
use crate::sim::log::{self as episode_log, RunningSummary};
use crate::sim::scenario::{RunOptions, Scenario, SolverKind};
use crate::sim::world::StepRecord;
use crate::sim::world::{CommandPlant, Motion};
use crate::sim::{Behaviour, Controller, Decision, SimError, Summary, World};
use crate::vehicle::BicycleParams;
use crate::vehicle::LaneChoice;

/// Node name.
pub const NODE_NAME: &str = "pgame_traffic";

fn check_mode(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("" | "lockstep" | "realtime") => Ok(()),
        _ => Err(format!("must be \"lockstep\" or \"realtime\", got {v}")),
    }
}
fn check_plant_or_empty(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("" | "command" | "lane_driver") => Ok(()),
        _ => Err(format!("must be \"command\" or \"lane_driver\", got {v}")),
    }
}
fn check_latency(v: &ParamValue) -> Result<(), String> {
    match v.as_f64() {
        Some(x) if (0.0..=1.0).contains(&x) => Ok(()),
        _ => Err(format!("must be in [0, 1] s, got {v}")),
    }
}
fn check_solver(v: &ParamValue) -> Result<(), String> {
    match v.as_str() {
        Some("" | "pfo" | "brd") => Ok(()),
        _ => Err(format!("must be \"\", \"pfo\" or \"brd\", got {v}")),
    }
}

/// The traffic node's declared parameters.
pub static TRAFFIC_PARAMS: &[ParamDecl] = &[
    ParamDecl {
        name: "scenario",
        default: ParamValue::String(String::new()),
        description: "scenario file to run (params/scenarios/*.yaml); required",
        range: Range::MaxLen(4096),
        check: checks::non_empty,
        read_only: true,
    },
    ParamDecl {
        name: "mode",
        default: ParamValue::String(String::new()),
        description: "lockstep (wait for each decision's command; reproduces pgame simulate) or realtime (\"\" = realtime)",
        range: Range::MaxLen(16),
        check: check_mode,
        read_only: true,
    },
    ParamDecl {
        name: "publish_rate",
        default: ParamValue::Double(20.0),
        description: "[Hz] state publication rate (realtime mode)",
        range: Range::above_zero(1000.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "speedup",
        default: ParamValue::Double(1.0),
        description: "realtime mode: simulated seconds per wall-clock second",
        range: Range::above_zero(100.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "publish_clock",
        default: ParamValue::Bool(true),
        description: "publish /clock (sim time) and stamp messages with sim time",
        range: Range::Unbounded,
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "command_timeout",
        default: ParamValue::Double(10.0),
        description: "[s] lockstep: give up when no command arrives for this long (wall time)",
        range: Range::above_zero(3600.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "seed",
        default: ParamValue::Integer(-1),
        description: "random seed (-1 = the scenario's)",
        range: Range::Integer { from: -1, to: i64::MAX },
        check: checks::any,
        read_only: true,
    },
    ParamDecl {
        name: "solver",
        default: ParamValue::String(String::new()),
        description: "solver of the simulated ne vehicles (\"\" = the scenario's)",
        range: Range::MaxLen(16),
        check: check_solver,
        read_only: true,
    },
    ParamDecl {
        name: "duration",
        default: ParamValue::Double(0.0),
        description: "[s] simulated time to run (0 = the scenario's)",
        range: Range::closed(0.0, 86400.0),
        check: checks::non_negative,
        read_only: true,
    },
    ParamDecl {
        name: "ego_plant",
        default: ParamValue::String(String::new()),
        description: "command (\"\" = this): the ego is a kinematic bicycle applying the latest /ego/command (acceleration and steering, clamped, steering rate-limited, after command_latency); lane_driver: the ego's lane driver executes the lane choice of /planner/status (reproduces pgame simulate)",
        range: Range::MaxLen(16),
        check: check_plant_or_empty,
        read_only: true,
    },
    ParamDecl {
        name: "command_latency",
        default: ParamValue::Double(0.0),
        description: "[s] ego_plant command: delay from a command's stamp to its effect, in [0, 1]",
        range: Range::closed(0.0, 1.0),
        check: check_latency,
        read_only: true,
    },
    ParamDecl {
        name: "control_rate",
        default: ParamValue::Double(20.0),
        description: "[Hz] ego_plant command, lockstep: the planner's command rate; the simulation waits for a command at each of these instants",
        range: Range::above_zero(1000.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.lf",
        default: ParamValue::Double(1.5),
        description: "[m] ego_plant command: centre of mass to front axle",
        range: Range::above_zero(10.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.lr",
        default: ParamValue::Double(1.5),
        description: "[m] ego_plant command: centre of mass to rear axle",
        range: Range::above_zero(10.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.max_steer",
        default: ParamValue::Double(0.3490658503988659),
        description: "[rad] ego_plant command: steering limit (20 deg)",
        range: Range::above_zero(1.5),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "vehicle.max_steer_rate",
        default: ParamValue::Double(0.5),
        description: "[rad/s] ego_plant command: steering rate limit",
        range: Range::above_zero(10.0),
        check: checks::positive,
        read_only: true,
    },
    ParamDecl {
        name: "summary_dir",
        default: ParamValue::String(String::new()),
        description: "write summary.json and log.csv here at episode end (empty = none)",
        range: Range::MaxLen(4096),
        check: checks::any,
        read_only: true,
    },
];

/// What the subscription tasks hand to the simulation thread.
#[derive(Debug, Clone, Copy)]
struct Received {
    stamp_ns: i64,
    accel: f64,
    steer: f64,
    lane: Option<LaneChoice>,
}

struct Pubs {
    ego: Publisher<VehicleState>,
    traffic: Publisher<VehicleStateArray>,
    clock: Publisher<Clock>,
    diag: Publisher<DiagnosticArray>,
    publish_clock: bool,
}

impl Pubs {
    fn stamp(&self, t: f64) -> Time {
        if self.publish_clock {
            Time::from_secs_f64(t)
        } else {
            let now = std::time::SystemTime::now()
                .duration_since(std::time::SystemTime::UNIX_EPOCH)
                .map(|d| d.as_secs_f64())
                .unwrap_or(0.0);
            Time::from_secs_f64(now)
        }
    }

    /// Publishes the world's states at its current time (then the clock).
    fn publish_world(&self, world: &World) {
        let stamp = self.stamp(world.time());
        let header = Header::new(stamp, "road");
        let (ego, others) = vehicle_states(world, &header);
        if let Err(e) = self.traffic.publish(VehicleStateArray {
            header: header.clone(),
            vehicles: others,
        }) {
            log::warn!(target: "pgame::traffic", "/traffic/vehicles publish failed: {e:?}");
        }
        if let Some(e) = ego {
            if let Err(e) = self.ego.publish(e) {
                log::warn!(target: "pgame::traffic", "/ego/state publish failed: {e:?}");
            }
        }
        if self.publish_clock {
            if let Err(e) = self.clock.publish(Clock { clock: stamp }) {
                log::warn!(target: "pgame::traffic", "/clock publish failed: {e:?}");
            }
        }
    }

    fn diagnostic(&self, world: &World, level: u8, message: String, values: Vec<KeyValue>) {
        let d = DiagnosticArray {
            header: Header::new(self.stamp(world.time()), "road"),
            status: vec![DiagnosticStatus {
                level,
                name: "pgame_traffic: episode".into(),
                message,
                hardware_id: String::new(),
                values,
            }],
        };
        if let Err(e) = self.diag.publish(d) {
            log::warn!(target: "pgame::traffic", "/diagnostics publish failed: {e:?}");
        }
    }
}

/// The ego's controller: the planner's commands, received over DDS.
struct DdsEgo {
    pubs: Arc<Pubs>,
    rx: mpsc::Receiver<Received>,
    lockstep: bool,
    timeout: Duration,
    latest: Action,
}

impl Controller for DdsEgo {
    fn name(&self) -> &str {
        "ros_command"
    }

    fn decide(&mut self, world: &World, _me: usize) -> Result<Decision, SimError> {
        if !self.lockstep {
            while let Ok(r) = self.rx.try_recv() {
                self.latest = Action {
                    accel: r.accel,
                    lane: r.lane.unwrap_or(LaneChoice::Keep),
                };
            }
            return Ok(Decision::action(self.latest));
        }
        let want = self.pubs.stamp(world.time()).to_nanos();
        let started = Instant::now();
        // Publish, then wait for this instant's command; re-publish every 0.5 s in case a
        // subscriber was still being discovered.
        loop {
            self.pubs.publish_world(world);
            let round = Instant::now() + Duration::from_millis(500);
            while Instant::now() < round {
                let left = round.saturating_duration_since(Instant::now());
                match self.rx.recv_timeout(left) {
                    Ok(r) if r.stamp_ns == want => {
                        self.latest = Action {
                            accel: r.accel,
                            lane: r.lane.unwrap_or(LaneChoice::Keep),
                        };
                        return Ok(Decision::action(self.latest));
                    }
                    Ok(_) => {} // an older decision's command
                    Err(mpsc::RecvTimeoutError::Timeout) => break,
                    Err(mpsc::RecvTimeoutError::Disconnected) => {
                        return Err(SimError::Controller {
                            id: world.ego().0,
                            reason: "command subscription closed".into(),
                        })
                    }
                }
            }
            if started.elapsed() > self.timeout {
                return Err(SimError::Controller {
                    id: world.ego().0,
                    reason: format!(
                        "no /ego/command stamped {:.3} s within {:.1} s",
                        world.time(),
                        self.timeout.as_secs_f64()
                    ),
                });
            }
        }
    }
}

/// Validated traffic parameters.
#[derive(Debug, Clone)]
struct TrafficConfig {
    scenario: String,
    lockstep: bool,
    publish_rate: f64,
    speedup: f64,
    publish_clock: bool,
    command_timeout: f64,
    seed: Option<u64>,
    solver: Option<SolverKind>,
    duration: f64,
    summary_dir: String,
    /// `Some`: the ego is the command-driven bicycle (ego_plant command).
    plant: Option<(BicycleParams, ActuatorParams)>,
    control_rate: f64,
}

fn config(p: &Params) -> anyhow::Result<TrafficConfig> {
    let mode = p.string("mode")?;
    let seed = p.i64("seed")?;
    Ok(TrafficConfig {
        scenario: p.string("scenario")?,
        lockstep: mode == "lockstep",
        publish_rate: p.f64("publish_rate")?,
        speedup: p.f64("speedup")?,
        publish_clock: p.bool("publish_clock")?,
        command_timeout: p.f64("command_timeout")?,
        seed: u64::try_from(seed).ok(),
        solver: match p.string("solver")?.as_str() {
            "pfo" => Some(SolverKind::Pfo),
            "brd" => Some(SolverKind::Brd),
            _ => None,
        },
        duration: p.f64("duration")?,
        summary_dir: p.string("summary_dir")?,
        plant: (p.string("ego_plant")? != "lane_driver")
            .then_some(())
            .map(|()| {
                Ok::<_, anyhow::Error>((
                    BicycleParams {
                        lf: p.f64("vehicle.lf")?,
                        lr: p.f64("vehicle.lr")?,
                        max_steer: p.f64("vehicle.max_steer")?,
                    },
                    ActuatorParams {
                        latency: p.f64("command_latency")?,
                        max_steer_rate: p.f64("vehicle.max_steer_rate")?,
                        ..ActuatorParams::default()
                    },
                ))
            })
            .transpose()?,
        control_rate: p.f64("control_rate")?,
    })
}

/// Entry point of the binary: `pgame_traffic --ros-args -p scenario:=FILE -p mode:=lockstep`.
pub fn main_with_args(argv: Vec<String>) -> anyhow::Result<()> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let r = rt.block_on(async move {
        let mut ros = RosNode::create(NODE_NAME, TRAFFIC_PARAMS, argv)?;
        let cfg = config(&ros.params())?;
        run(&mut ros, cfg).await
    });
    logging::quiet_transport();
    rt.shutdown_timeout(Duration::from_millis(300));
    r
}

async fn run(ros: &mut RosNode, cfg: TrafficConfig) -> anyhow::Result<()> {
    if cfg.scenario.is_empty() {
        anyhow::bail!("parameter `scenario` is required: -p scenario:=params/scenarios/NAME.yaml");
    }
    let scenario =
        Scenario::load(&cfg.scenario).map_err(|e| anyhow::anyhow!("parameter `scenario`: {e}"))?;
    let mut world = scenario.build_world(RunOptions {
        solver: cfg.solver,
        seed: cfg.seed,
    })?;
    let duration = if cfg.duration > 0.0 {
        cfg.duration
    } else {
        scenario.duration
    };
    let pubs = Arc::new(Pubs {
        ego: ros.publisher("ego/state")?,
        traffic: ros.publisher("traffic/vehicles")?,
        clock: ros.publisher("/clock")?,
        diag: ros.publisher("/diagnostics")?,
        publish_clock: cfg.publish_clock,
    });
    let cmd_sub = ros.subscription::<AckermannDriveStamped>("ego/command")?;
    let status_sub = ros.subscription::<PlannerStatus>("planner/status")?;
    ros.start()?;

    // Commands and the same decisions' lane choices, joined by stamp.
    let (tx, rx) = mpsc::channel::<Received>();
    let lanes: Arc<Mutex<Vec<(i64, LaneChoice, f64)>>> = Arc::default();
    {
        let lanes = Arc::clone(&lanes);
        tokio::spawn(async move {
            let s = status_sub.async_stream();
            futures::pin_mut!(s);
            // An undecodable sample is skipped, not the end of the stream: `while let
            // Some(Ok(..))` would stop reading statuses for good at the first bad one.
            while let Some(m) = s.next().await {
                let Ok((m, _)) = m else { continue };
                let lane = match m.lane_change {
                    PredictedTrajectory::LANE_CHANGE_LEFT => LaneChoice::Left,
                    PredictedTrajectory::LANE_CHANGE_RIGHT => LaneChoice::Right,
                    _ => LaneChoice::Keep,
                };
                if let Ok(mut l) = lanes.lock() {
                    l.push((m.header.stamp.to_nanos(), lane, m.acceleration));
                    let n = l.len();
                    if n > 64 {
                        l.drain(..n - 64);
                    }
                }
            }
        });
    }
    {
        let lanes = Arc::clone(&lanes);
        let join_status = cfg.plant.is_none();
        tokio::spawn(async move {
            let s = cmd_sub.async_stream();
            futures::pin_mut!(s);
            while let Some(m) = s.next().await {
                let Ok((m, _)) = m else { continue };
                let stamp_ns = m.header.stamp.to_nanos();
                let mut accel = f64::from(m.drive.acceleration);
                let steer = f64::from(m.drive.steering_angle);
                if !(accel.is_finite() && steer.is_finite()) {
                    log::warn!(target: "pgame::traffic", "non-finite command ignored");
                    continue;
                }
                if !join_status {
                    // The command plant applies the command as received.
                    if tx
                        .send(Received {
                            stamp_ns,
                            accel,
                            steer,
                            lane: None,
                        })
                        .is_err()
                    {
                        break;
                    }
                    continue;
                }
                // The status follows its command; give it a moment.
                let mut found = None;
                for _ in 0..50 {
                    found = lanes.lock().ok().and_then(|l| {
                        l.iter()
                            .rev()
                            .find(|(s, _, _)| *s == stamp_ns)
                            .map(|(_, c, a)| (*c, *a))
                    });
                    if found.is_some() {
                        break;
                    }
                    tokio::time::sleep(Duration::from_millis(2)).await;
                }
                let lane = found.map(|(c, _)| c);
                if let Some((_, precise)) = found {
                    if precise.is_finite() && precise as f32 == m.drive.acceleration {
                        accel = precise;
                    }
                }
                let r = Received {
                    stamp_ns,
                    // The plant's limits (the planner may brake beyond the game's -3 when its
                    // safety envelope commands the minimal-risk action).
                    accel: accel.clamp(
                        -ActuatorParams::default().max_brake,
                        ActuatorParams::default().max_accel,
                    ),
                    steer,
                    lane,
                };
                if tx.send(r).is_err() {
                    break;
                }
            }
        });
    }

    let ego_id = world.ego();
    let commands = match cfg.plant {
        Some((bicycle, actuator)) => {
            world.set_ego_plant(CommandPlant::external(bicycle, actuator));
            world.set_behaviour(ego_id, Behaviour::External)?;
            Some(rx)
        }
        None => {
            world.set_behaviour(
                ego_id,
                Behaviour::Custom(Box::new(DdsEgo {
                    pubs: Arc::clone(&pubs),
                    rx,
                    lockstep: cfg.lockstep,
                    timeout: Duration::from_secs_f64(cfg.command_timeout),
                    latest: Action {
                        accel: 0.0,
                        lane: LaneChoice::Keep,
                    },
                })),
            )?;
            None
        }
    };
    log::info!(
        target: "pgame::traffic",
        "scenario {} ({:.1} s) in {} mode; ego {} {}",
        scenario.name,
        duration,
        if cfg.lockstep { "lockstep" } else { "realtime" },
        ego_id.0,
        match cfg.plant {
            Some((b, a)) => format!(
                "is a kinematic bicycle (lf {} m, lr {} m) driven by /ego/command (latency {} s)",
                b.lf, b.lr, a.latency
            ),
            None => "follows /ego/command with its lane driver".to_string(),
        }
    );

    // The log streams to `log.csv` as the episode runs; only the running summary stays in
    // memory (an hour of steps kept whole was about 53 MB).
    let csv = if cfg.summary_dir.is_empty() {
        None
    } else {
        let dir = std::path::Path::new(&cfg.summary_dir);
        std::fs::create_dir_all(dir)?;
        Some(std::io::BufWriter::new(std::fs::File::create(
            dir.join("log.csv"),
        )?))
    };
    let recorder = Recorder::new(world.ego(), world.config().sim_dt, csv)?;
    let cfg2 = cfg.clone();
    let pubs2 = Arc::clone(&pubs);
    let sim = tokio::task::spawn_blocking(move || {
        simulate(world, duration, &cfg2, &pubs2, commands, recorder)
    });
    let summary = tokio::select! {
        r = sim => r??,
        _ = tokio::signal::ctrl_c() => {
            log::info!(target: "pgame::traffic", "interrupted");
            return Ok(());
        }
    };
    let collisions = summary.collision_count;
    if collisions > 0 {
        log::error!(target: "pgame::traffic", "{collisions} collision(s) in the episode");
    }
    log::info!(
        target: "pgame::traffic",
        "episode end at {:.2} s: ego final speed {:.2} m/s, lane changes at {:?}, {collisions} collision(s)",
        summary.duration,
        summary.ego_final_speed,
        summary.ego_lane_changes.iter().map(|c| c.time).collect::<Vec<_>>()
    );
    if !cfg.summary_dir.is_empty() {
        let dir = std::path::Path::new(&cfg.summary_dir);
        std::fs::write(
            dir.join("summary.json"),
            serde_json::to_string_pretty(&summary)? + "\n",
        )?;
    }
    Ok(())
}

/// The world's vehicles as published at its current time: the ego's `/ego/state` and the
/// others' `/traffic/vehicles` entries, each from its state whatever its behaviour (a replayed
/// vehicle is published as an integrated one).
fn vehicle_states(world: &World, header: &Header) -> (Option<VehicleState>, Vec<VehicleState>) {
    let road = match world.env() {
        Environment::Highway(r) => Some(r.clone()),
        Environment::Intersection(_) => None,
    };
    let mut others = Vec::new();
    let mut ego = None;
    for v in world.vehicles() {
        let (x, y, speed, phi, beta) = match &v.motion {
            Motion::Highway { state, .. } => (state.x, state.y, state.v, state.phi, state.beta),
            Motion::Route { .. } => {
                let p = v.pose();
                (p.x, p.y, v.speed(), p.heading, 0.0)
            }
        };
        let lane = road
            .as_ref()
            .map_or(VehicleState::LANE_UNKNOWN, |r| lane_index(r, x, y));
        let (route, station) = match &v.motion {
            Motion::Route { route, s, .. } => (route.name().to_string(), *s),
            Motion::Highway { .. } => (String::new(), f64::NAN),
        };
        let m = VehicleState {
            header: header.clone(),
            id: v.id.0,
            x,
            y,
            speed,
            phi,
            beta,
            length: v.dims.length,
            width: v.dims.width,
            lane,
            route,
            station,
            desired_speed: v.desired_speed,
        };
        if v.id == world.ego() {
            ego = Some(m);
        } else {
            others.push(m);
        }
    }
    (ego, others)
}

/// `VehicleState.lane` of a position: the lane it lies in, or `LANE_UNKNOWN` off the road
/// (left or right of it: there is no lane index to give; the planner rejects indices beyond
/// the road's lanes and derives what it needs from `y`).
fn lane_index(road: &crate::road::Highway, x: f64, y: f64) -> i32 {
    let lane = road.lane_of(road.to_frenet(x, y).d);
    match usize::try_from(lane) {
        Ok(l) if l < road.lanes() => i32::try_from(l).unwrap_or(VehicleState::LANE_UNKNOWN),
        _ => VehicleState::LANE_UNKNOWN,
    }
}

/// What the node keeps of an episode: the running summary, and `log.csv` written step by
/// step when there is a summary directory (the same bytes [`crate::sim::Episode::to_csv`]
/// gives), so its memory does not grow with the episode's length.
struct Recorder<W: std::io::Write> {
    summary: RunningSummary,
    csv: Option<W>,
    /// One step's rows (reused).
    rows: String,
}

impl<W: std::io::Write> Recorder<W> {
    fn new(ego: crate::game::AgentId, sim_dt: f64, mut csv: Option<W>) -> std::io::Result<Self> {
        if let Some(w) = &mut csv {
            w.write_all(episode_log::CSV_HEADER.as_bytes())?;
        }
        Ok(Self {
            summary: RunningSummary::new(ego, sim_dt),
            csv,
            rows: String::new(),
        })
    }

    fn record(&mut self, st: &StepRecord) -> std::io::Result<()> {
        self.summary.push(st);
        if let Some(w) = &mut self.csv {
            self.rows.clear();
            episode_log::csv_rows(&mut self.rows, st);
            w.write_all(self.rows.as_bytes())?;
        }
        Ok(())
    }

    /// The summary, after flushing the log.
    fn finish(mut self) -> std::io::Result<(Summary, Option<W>)> {
        if let Some(w) = &mut self.csv {
            w.flush()?;
        }
        Ok((self.summary.summary(), self.csv))
    }
}

/// Lockstep with the command plant: publishes the states of this instant, then waits for
/// the command stamped for it (re-publishing every 0.5 s while a subscriber may still be
/// being discovered).
fn wait_for_command(
    world: &World,
    pubs: &Pubs,
    rx: &mpsc::Receiver<Received>,
    timeout: f64,
) -> anyhow::Result<Received> {
    let want = pubs.stamp(world.time()).to_nanos();
    let started = Instant::now();
    loop {
        pubs.publish_world(world);
        let round = Instant::now() + Duration::from_millis(500);
        while Instant::now() < round {
            let left = round.saturating_duration_since(Instant::now());
            match rx.recv_timeout(left) {
                Ok(r) if r.stamp_ns == want => return Ok(r),
                Ok(_) => {}
                Err(mpsc::RecvTimeoutError::Timeout) => break,
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    anyhow::bail!("command subscription closed")
                }
            }
        }
        if started.elapsed().as_secs_f64() > timeout {
            anyhow::bail!(
                "no /ego/command stamped {:.3} s within {:.1} s",
                world.time(),
                timeout
            );
        }
    }
}

/// The simulation loop (on a blocking thread).
fn simulate(
    mut world: World,
    duration: f64,
    cfg: &TrafficConfig,
    pubs: &Pubs,
    commands: Option<mpsc::Receiver<Received>>,
    mut recorder: Recorder<impl std::io::Write>,
) -> anyhow::Result<Summary> {
    let dt = world.config().sim_dt;
    let n = (duration / dt).round() as u64;
    let every = ((1.0 / cfg.publish_rate) / dt).round().max(1.0) as u64;
    let control_every = ((1.0 / cfg.control_rate) / dt).round().max(1.0) as u64;
    let start = Instant::now();
    for k in 0..n {
        if !cfg.lockstep {
            let due = start + Duration::from_secs_f64(k as f64 * dt / cfg.speedup);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
            if k.is_multiple_of(every) {
                pubs.publish_world(&world);
            }
        }
        if let Some(rx) = &commands {
            if cfg.lockstep && k.is_multiple_of(control_every) {
                let r = wait_for_command(&world, pubs, rx, cfg.command_timeout)?;
                world.command_ego(world.time(), r.accel, r.steer)?;
            } else {
                while let Ok(r) = rx.try_recv() {
                    // Sim-time stamps are the planner's; wall-clock ones mean "now".
                    let stamp = if pubs.publish_clock {
                        r.stamp_ns as f64 * 1e-9
                    } else {
                        world.time()
                    };
                    world.command_ego(stamp, r.accel, r.steer)?;
                }
            }
        }
        let rec = world.step()?;
        for c in &rec.collisions {
            log::error!(
                target: "pgame::traffic",
                "collision at {:.2} s between {} and {} ({:.1} m/s)",
                c.time, c.a.0, c.b.0, c.relative_speed
            );
            pubs.diagnostic(
                &world,
                DiagnosticStatus::LEVEL_ERROR,
                format!("collision between {} and {}", c.a.0, c.b.0),
                vec![KeyValue::new("time", c.time)],
            );
        }
        recorder.record(&rec)?;
    }
    // Final states, so listeners see where the episode ended.
    pubs.publish_world(&world);
    pubs.diagnostic(
        &world,
        DiagnosticStatus::LEVEL_OK,
        "episode end".into(),
        vec![KeyValue::new("time", world.time())],
    );
    Ok(recorder.finish()?.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Episode;

    const HIGHWAY: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/scenarios/highway_traffic.yaml"
    );

    const LANE_CHANGE: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/scenarios/lane_change_1.yaml"
    );

    fn world_of(file: &str) -> World {
        Scenario::load(file)
            .expect("scenario")
            .build_world(RunOptions {
                solver: None,
                seed: Some(7),
            })
            .expect("world")
    }

    /// The streamed summary and log equal what keeping every step gave (the scenario's own
    /// players: the ego's game, its decisions and its lane change at 3.7 s).
    #[test]
    fn the_streamed_summary_and_log_equal_the_kept_episodes() {
        let mut w = world_of(LANE_CHANGE);
        let mut rec = Recorder::new(w.ego(), w.config().sim_dt, Some(Vec::new())).expect("rec");
        let mut steps = Vec::new();
        for _ in 0..200 {
            let st = w.step().expect("step");
            rec.record(&st).expect("record");
            steps.push(st);
        }
        let kept = Episode {
            ego: w.ego(),
            sim_dt: w.config().sim_dt,
            steps,
        };
        let (summary, csv) = rec.finish().expect("finish");
        let today = kept.summary();
        assert!(today.ego_decisions > 0, "{today:?}");
        assert_eq!(today.ego_lane_changes.len(), 1, "{today:?}");
        assert_eq!(summary, today);
        assert_eq!(
            serde_json::to_string_pretty(&summary).expect("json"),
            serde_json::to_string_pretty(&today).expect("json")
        );
        assert_eq!(
            String::from_utf8(csv.expect("csv")).expect("utf8"),
            kept.to_csv()
        );
    }

    #[test]
    fn a_vehicle_off_the_road_has_no_lane_index() {
        let road = crate::road::Highway::straight(3, 5.0, 1000.0).expect("road");
        assert_eq!(lane_index(&road, 10.0, 2.5), 0);
        assert_eq!(lane_index(&road, 10.0, 14.9), 2);
        assert_eq!(lane_index(&road, 10.0, 15.5), VehicleState::LANE_UNKNOWN);
        assert_eq!(lane_index(&road, 10.0, -0.5), VehicleState::LANE_UNKNOWN);
    }

    /// A replayed vehicle is published like any other, at its samples, with the lane its
    /// replayed lane change reaches: the node runs the scenario's behaviours as they are, its
    /// ego driven by commands as `ego_plant:=command` drives it.
    #[test]
    fn a_replayed_vehicle_is_published_at_its_samples() {
        let text = "name: replay\nroad:\n  highway: {}\nvehicles:\n  \
            - {id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 25.0}\n  \
            - {id: 2, lane: 1, s: 40.0, speed: 20.0, desired_speed: 25.0, behaviour: {replay: \
               {samples: [{t: 0.0, s: 40.0, v: 20.0}, {t: 2.0, s: 80.0, d: 2.5, v: 20.0}, \
               {t: 5.0, s: 150.0, d: 7.5, v: 26.0}]}}}\n";
        let mut w = Scenario::parse(text)
            .expect("scenario")
            .build_world(RunOptions::default())
            .expect("world");
        let ego = w.ego();
        w.set_ego_plant(CommandPlant::external(
            BicycleParams::default(),
            ActuatorParams::default(),
        ));
        w.set_behaviour(ego, Behaviour::External).expect("ego");
        // (t, x, y, speed, lane index) on the straight road along +x.
        let samples = [
            (0.0, 40.0, 2.5, 20.0, 0),
            (2.0, 80.0, 2.5, 20.0, 0),
            (5.0, 150.0, 7.5, 26.0, 1),
            (6.0, 176.0, 7.5, 26.0, 1),
        ];
        let mut seen = 0;
        loop {
            let t = w.time();
            let header = Header::new(Time::from_secs_f64(t), "road");
            let (ego_state, others) = vehicle_states(&w, &header);
            assert_eq!(ego_state.map(|m| m.id), Some(1));
            let m = others
                .iter()
                .find(|m| m.id == 2)
                .expect("vehicle 2 published");
            if let Some(&(_, x, y, speed, lane)) = samples.iter().find(|p| (p.0 - t).abs() < 1e-9) {
                assert!((m.x - x).abs() < 1e-9, "{t} s: x {}", m.x);
                assert!((m.y - y).abs() < 1e-9, "{t} s: y {}", m.y);
                assert!((m.speed - speed).abs() < 1e-9, "{t} s: speed {}", m.speed);
                assert_eq!(m.lane, lane, "{t} s");
                seen += 1;
            }
            if t > 2.0 + 1e-9 && t < 5.0 - 1e-9 {
                // Moving left: a heading off the road's.
                assert!(m.phi > 0.0, "{t} s: phi {}", m.phi);
            }
            if t >= 6.0 - 1e-9 {
                break;
            }
            w.step().expect("step");
        }
        assert_eq!(seen, samples.len());
    }

    /// An hour of episode (the ego held to its lane as the node's ego is without commands,
    /// the others the scenario's MOBIL and constant-speed cars): what the recorder keeps
    /// does not grow with the steps.
    #[test]
    fn an_hours_episode_keeps_bounded_state() {
        let mut w = world_of(HIGHWAY);
        let ego = w.ego();
        w.set_behaviour(ego, Behaviour::External).expect("ego");
        let mut rec = Recorder::new(ego, w.config().sim_dt, Some(std::io::sink())).expect("rec");
        let steps = (3600.0 / w.config().sim_dt).round() as usize;
        for _ in 0..steps {
            rec.record(&w.step().expect("step")).expect("record");
        }
        let kept = rec.summary.retained_events();
        let (summary, _) = rec.finish().expect("finish");
        assert_eq!(summary.duration, 3600.0);
        assert_eq!(
            kept,
            summary.collisions.len() + summary.ego_lane_changes.len()
        );
        // Only the events the summary lists are kept (a handful), not the 72000 steps.
        assert!(kept < 50, "{kept} events kept over {steps} steps");
    }
}
