//! The publishing end of the node: each decision instant goes out once, by the decision
//! thread or the watchdog, whichever comes first, as `/ego/command`, `/planner/status`,
//! `/planner/path`, `/diagnostics` and `/planner/markers`; the control loop's commands
//! between decisions go out through it too, so that the command statistics see both.

use std::time::Instant;

use ros2_client::dds::Publisher;

use super::inputs::{log_due, InputReport, Snapshot};
use super::stats::Stats;
use crate::game::BoxDims;
use crate::ros::dds::clock::ClockCounts;
use crate::ros::dds::discovery::NameCheck;
use crate::ros::ecosystem::outputs::{
    control_message, stopping_trajectory_message, trajectory_message,
};
use crate::ros::ecosystem::wire::{Control, Trajectory};
use crate::ros::markers;
use crate::ros::msgs::*;
use crate::ros::planner::{Command, Decision, EgoPlan, PlannerConfig, Rejection};

/// A published decision's plan, as the control loop tracks it.
#[derive(Debug, Clone)]
pub(super) struct ActivePlan {
    /// Stamp of the decision (ns of ROS time).
    pub(super) t_ns: i64,
    pub(super) frame: String,
    pub(super) plan: EgoPlan,
    /// Steering of the last command sent for it (the rate limit's start).
    pub(super) steer: f64,
}

pub(super) struct Pubs {
    pub(super) cmd: Publisher<AckermannDriveStamped>,
    pub(super) status: Publisher<PlannerStatus>,
    pub(super) diag: Publisher<DiagnosticArray>,
    pub(super) path: Publisher<Path>,
    pub(super) markers: Publisher<MarkerArray>,
    /// The decision's plan as an `autoware_planning_msgs/Trajectory`.
    pub(super) trajectory: Publisher<Trajectory>,
    /// Every command as an `autoware_control_msgs/Control` too (`output.control`).
    pub(super) control: Option<Publisher<Control>>,
    /// What `PlannerStatus.inputs` says: the input types and topics in use.
    pub(super) inputs: String,
    /// One name, one node: its status goes with every `/diagnostics`.
    pub(super) names: NameCheck,
    /// The live view (`live.port`), if on.
    #[cfg(feature = "live")]
    pub(super) live: Option<crate::ros::live::LiveView>,
}

/// Where a decision goes: the four topics (a recorder in the tests).
pub(super) trait Sink: Send {
    /// Publishes the four; returns when the command went out.
    fn send(
        &self,
        cmd: AckermannDriveStamped,
        status: PlannerStatus,
        diag: DiagnosticArray,
        path: Path,
    ) -> Instant;
    /// Publishes a command between decisions; returns when it went out.
    fn send_command(&self, cmd: AckermannDriveStamped) -> Instant;
    /// Publishes the decision's `/planner/markers` (after the four).
    fn send_markers(&self, _markers: MarkerArray) {}
    /// Publishes the decision's plan as a `Trajectory` (after the four).
    fn send_trajectory(&self, _trajectory: Trajectory) {}
    /// What the status says about the inputs in use.
    fn inputs(&self) -> String {
        String::new()
    }
    /// Whether there is a live view to show decisions in ([`Sink::send_live`]).
    fn wants_live(&self) -> bool {
        false
    }
    /// Shows the decision in the live view (after the topics).
    fn send_live(&self, _markers: &MarkerArray, _path: &Path, _status: &PlannerStatus) {}
}

impl Sink for Pubs {
    fn send(
        &self,
        cmd: AckermannDriveStamped,
        status: PlannerStatus,
        diag: DiagnosticArray,
        path: Path,
    ) -> Instant {
        // Command first: it is what the vehicle waits for.
        let sent = self.send_command(cmd);
        if let Err(e) = self.status.publish(status) {
            log::warn!(target: "pgame::planner", "/planner/status publish failed: {e:?}");
        }
        if let Err(e) = self.path.publish(path) {
            log::warn!(target: "pgame::planner", "/planner/path publish failed: {e:?}");
        }
        let mut diag = diag;
        diag.status.push(self.names.status());
        if let Err(e) = self.diag.publish(diag) {
            log::warn!(target: "pgame::planner", "/diagnostics publish failed: {e:?}");
        }
        sent
    }

    fn send_command(&self, cmd: AckermannDriveStamped) -> Instant {
        let control = self.control.as_ref().map(|p| (p, control_message(&cmd)));
        #[cfg(feature = "live")]
        let live_cmd = self.live.as_ref().map(|_| cmd.clone());
        if let Err(e) = self.cmd.publish(cmd) {
            log::warn!(target: "pgame::planner", "/ego/command publish failed: {e:?}");
        }
        let sent = Instant::now();
        if let Some((p, c)) = control {
            if let Err(e) = p.publish(c) {
                log::warn!(target: "pgame::planner", "control command publish failed: {e:?}");
            }
        }
        #[cfg(feature = "live")]
        if let (Some(live), Some(cmd)) = (&self.live, live_cmd) {
            live.command(&cmd);
        }
        sent
    }

    fn send_trajectory(&self, trajectory: Trajectory) {
        if let Err(e) = self.trajectory.publish(trajectory) {
            log::warn!(target: "pgame::planner", "/planner/trajectory publish failed: {e:?}");
        }
    }

    fn inputs(&self) -> String {
        self.inputs.clone()
    }

    #[cfg(feature = "live")]
    fn wants_live(&self) -> bool {
        self.live.is_some()
    }

    #[cfg(feature = "live")]
    fn send_live(&self, markers: &MarkerArray, path: &Path, status: &PlannerStatus) {
        if let Some(live) = &self.live {
            live.decision(markers, path, status);
        }
    }

    fn send_markers(&self, markers: MarkerArray) {
        if let Err(e) = self.markers.publish(markers) {
            log::warn!(target: "pgame::planner", "/planner/markers publish failed: {e:?}");
        }
    }
}

/// `nav_msgs/Path` of a plan: one pose per path point, stamped at its planned time.
fn path_message(header: &Header, plan: &EgoPlan) -> Path {
    let t0 = header.stamp.to_nanos();
    Path {
        header: header.clone(),
        poses: plan
            .path
            .iter()
            .map(|p| PoseStamped {
                header: Header {
                    stamp: Time::from_nanos(t0 + (p.t * 1e9).round() as i64),
                    frame_id: header.frame_id.clone(),
                },
                pose: Pose {
                    position: Point {
                        x: p.x,
                        y: p.y,
                        z: 0.0,
                    },
                    orientation: Quaternion::from_yaw(p.heading),
                },
            })
            .collect(),
    }
}

fn command_message(header: Header, c: &Command) -> AckermannDriveStamped {
    AckermannDriveStamped {
        header,
        drive: AckermannDrive {
            steering_angle: c.steering_angle as f32,
            steering_angle_velocity: 0.0,
            speed: c.speed as f32,
            acceleration: c.acceleration as f32,
            jerk: 0.0,
        },
    }
}

/// What goes with a decision when it is published.
pub(super) struct Meta {
    pub(super) t_ns: i64,
    pub(super) frame: String,
    /// The inputs' counters when the decision was taken.
    pub(super) inputs: InputReport,
    pub(super) solve_time: f64,
    pub(super) time_budget: f64,
    /// The solve hit its budget, or no answer came in time.
    pub(super) overrun: bool,
    /// When the decision thread started on this instant (None: published by the watchdog).
    pub(super) trigger: Option<Instant>,
    /// `/clock` anomalies so far (sim time).
    pub(super) clock: ClockCounts,
    /// What `/planner/markers` draws besides the status.
    pub(super) scene: markers::Scene,
    /// Sim time: the inputs whose sample of the instant had not come when the wait ended.
    pub(super) late_inputs: Vec<String>,
}

impl Meta {
    /// What goes with a decision for instant `t_ns` in `frame` taken from `inputs`, with
    /// no solve, no trigger and no clock anomalies (the callers that have them set them).
    pub(super) fn new(
        t_ns: i64,
        frame: String,
        inputs: Snapshot,
        ego_dims: BoxDims,
        time_budget: f64,
    ) -> Self {
        Self {
            t_ns,
            frame,
            inputs: inputs.report,
            solve_time: 0.0,
            time_budget,
            overrun: false,
            trigger: None,
            clock: ClockCounts::default(),
            scene: markers::Scene {
                ego: inputs.ego,
                ego_dims,
                others: inputs.traffic,
            },
            late_inputs: Vec::new(),
        }
    }
}

/// The publishing end, shared by the decision thread and the watchdog: each decision
/// instant is published once, by whichever comes first.
pub(super) struct Outbox {
    sink: Box<dyn Sink>,
    /// Stamp of the last published decision (ns of ROS time).
    pub(super) last_stamp: Option<i64>,
    decision: u64,
    overruns: u64,
    last_pub: Option<Instant>,
    was_fallback: Option<String>,
    pub(super) stats: Stats,
    use_sim_time: bool,
    /// The last published plan, which the control loop tracks.
    pub(super) active: Option<ActivePlan>,
    /// When the last command (decision or control tick) went out.
    last_command: Option<Instant>,
    /// Episodes of ROS time (a backward jump starts one; the control loop follows).
    pub(super) episode: u64,
}

impl Outbox {
    /// An outbox that has published nothing yet.
    pub(super) fn new(sink: Box<dyn Sink>, use_sim_time: bool) -> Self {
        Self {
            sink,
            last_stamp: None,
            decision: 0,
            overruns: 0,
            last_pub: None,
            was_fallback: None,
            stats: Stats::default(),
            use_sim_time,
            active: None,
            last_command: None,
            episode: 0,
        }
    }

    /// ROS time went back: stamps start again (the decision counter goes on).
    pub(super) fn new_episode(&mut self) {
        self.last_stamp = None;
        self.active = None;
        self.episode += 1;
    }

    /// Publishes `d` even if its instant is not after the last published one (the
    /// clock-silence fallback, stamped with the time the clock is stuck at); the grid of
    /// decisions is not moved by it.
    pub(super) fn publish_regardless(&mut self, d: Decision, m: Meta) -> bool {
        let keep = self.last_stamp.take();
        let published = self.publish(d, m);
        self.last_stamp = keep;
        published
    }

    fn command_sent(&mut self, at: Instant) {
        if let (Some(prev), false) = (self.last_command, self.use_sim_time) {
            self.stats
                .command_periods
                .push(at.duration_since(prev).as_secs_f64());
        }
        self.last_command = Some(at);
    }

    /// Publishes a control-tick command stamped `t_ns` (between decisions).
    pub(super) fn publish_command(&mut self, t_ns: i64, frame: &str, c: &Command) {
        let at = self.sink.send_command(command_message(
            Header::new(Time::from_nanos(t_ns), frame),
            c,
        ));
        self.stats.control_commands += 1;
        self.command_sent(at);
    }

    /// Publishes `d` for instant `m.t_ns` unless that instant is already published;
    /// returns whether it did.
    pub(super) fn publish(&mut self, mut d: Decision, m: Meta) -> bool {
        if self.last_stamp.is_some_and(|last| m.t_ns <= last) {
            return false;
        }
        self.last_stamp = Some(m.t_ns);
        self.overruns += u64::from(m.overrun);
        let header = Header::new(Time::from_nanos(m.t_ns), &m.frame);
        d.status.header = header.clone();
        d.status.decision = self.decision;
        d.status.solve_time = m.solve_time;
        d.status.time_budget = m.time_budget;
        d.status.rejected_vehicles = m.inputs.rejected_total;
        d.status.deadline_overruns = self.overruns;
        d.status.inputs = self.sink.inputs();
        d.status.late_inputs = m.late_inputs.clone();
        let cmd = command_message(header.clone(), &d.command);
        let path = path_message(&header, &d.plan);
        let first_accel = f64::from(cmd.drive.acceleration);
        // A fallback's trajectory goes on to standstill (a stop point at its end).
        let trajectory = if d.status.fallback {
            stopping_trajectory_message(&header, &d.plan, first_accel)
        } else {
            trajectory_message(&header, &d.plan, first_accel)
        };
        let markers = markers::marker_array(&header, &m.scene, &d.status);
        self.active = Some(ActivePlan {
            t_ns: m.t_ns,
            frame: m.frame.clone(),
            plan: d.plan.clone(),
            steer: d.command.steering_angle,
        });
        let fallback = d.status.fallback;
        let budget_exceeded = d.status.budget_exceeded;
        let reason = d.status.fallback_reason.clone();
        let diag = diagnostics(header, &d.status, &m, self.overruns);
        let live = self
            .sink
            .wants_live()
            .then(|| (markers.clone(), path.clone(), d.status.clone()));
        let published = self.sink.send(cmd, d.status, diag, path);
        self.sink.send_markers(markers);
        self.sink.send_trajectory(trajectory);
        if let Some((markers, path, status)) = live {
            self.sink.send_live(&markers, &path, &status);
        }
        self.command_sent(published);

        self.log_transition(fallback, budget_exceeded, reason, m.time_budget);
        self.record(published, fallback, budget_exceeded, &m);
        self.decision += 1;
        true
    }

    /// Logs a change between planning and the fallback (and of the fallback's reason), and
    /// the solves that hit their budget (throttled).
    fn log_transition(
        &mut self,
        fallback: bool,
        budget_exceeded: bool,
        reason: String,
        budget: f64,
    ) {
        match (&self.was_fallback, fallback) {
            (None, true) => log::error!(target: "pgame::planner", "fallback brake: {reason}"),
            (Some(old), true) if *old != reason => {
                log::error!(target: "pgame::planner", "fallback brake: {reason}")
            }
            (Some(_), false) => log::info!(target: "pgame::planner", "normal planning resumed"),
            _ => {}
        }
        let n = self.stats.budget_exceeded + 1;
        if budget_exceeded && log_due(n, 2) {
            log::warn!(
                target: "pgame::planner",
                "solve hit the {budget} s budget: published the best solution found so far ({n} time(s) so far)",
            );
        }
        self.was_fallback = fallback.then_some(reason);
    }

    /// Keeps the statistics of a decision published at `published`.
    fn record(&mut self, published: Instant, fallback: bool, budget_exceeded: bool, m: &Meta) {
        let st = &mut self.stats;
        st.decisions += 1;
        st.fallbacks += u64::from(fallback);
        st.budget_exceeded += u64::from(budget_exceeded);
        if let (false, Some(trigger)) = (fallback, m.trigger) {
            st.solves.push(m.solve_time);
            st.overheads
                .push((published.duration_since(trigger).as_secs_f64() - m.solve_time).max(0.0));
        }
        if let Some(prev) = self.last_pub {
            if !self.use_sim_time {
                st.periods
                    .push(published.duration_since(prev).as_secs_f64());
            }
        }
        self.last_pub = Some(published);
    }
}

/// The frame of everything the planner publishes: `frame_id` when set, else the ego state's.
pub(super) fn output_frame(cfg: &PlannerConfig, ego: Option<&VehicleState>) -> String {
    if cfg.frame_id.is_empty() {
        ego.map(|e| e.header.frame_id.clone()).unwrap_or_default()
    } else {
        cfg.frame_id.clone()
    }
}

fn diagnostics(header: Header, s: &PlannerStatus, m: &Meta, overruns: u64) -> DiagnosticArray {
    let (rejected_by, last_rejection, solve_time, clock) = (
        m.inputs.rejected_by,
        m.inputs.last_rejection.as_str(),
        m.solve_time,
        m.clock,
    );
    let (scenes_kept, undecodable) = (m.inputs.scenes_kept, m.inputs.undecodable);
    let mut input_values = vec![KeyValue::new("rejected_total", s.rejected_vehicles)];
    for (k, n) in Rejection::ALL.iter().zip(rejected_by) {
        input_values.push(KeyValue::new(k.key(), n));
    }
    input_values.push(KeyValue::new("clock_rejected", clock.rejected));
    input_values.push(KeyValue::new("clock_back_jumps", clock.back_jumps));
    input_values.push(KeyValue::new("clock_forward_jumps", clock.forward_jumps));
    input_values.push(KeyValue::new("scenes_kept", scenes_kept));
    input_values.push(KeyValue::new("undecodable_samples", undecodable));
    input_values.push(KeyValue::new(
        "rejected_predicted_paths",
        m.inputs.paths_rejected,
    ));
    input_values.push(KeyValue::new("last_rejection", last_rejection));
    let (level, message) = if s.fallback {
        (
            DiagnosticStatus::LEVEL_ERROR,
            format!("fallback brake: {}", s.fallback_reason),
        )
    } else if s.rejected_vehicles > 0 {
        (
            DiagnosticStatus::LEVEL_WARN,
            format!("{} input vehicle(s) rejected so far", s.rejected_vehicles),
        )
    } else {
        (
            DiagnosticStatus::LEVEL_OK,
            "inputs fresh and valid".to_string(),
        )
    };
    let solver_level = if s.budget_exceeded || overruns > 0 {
        DiagnosticStatus::LEVEL_WARN
    } else {
        DiagnosticStatus::LEVEL_OK
    };
    DiagnosticArray {
        header,
        status: vec![
            DiagnosticStatus {
                level,
                name: "pgame_planner: inputs".into(),
                message,
                hardware_id: String::new(),
                values: input_values,
            },
            DiagnosticStatus {
                level: solver_level,
                name: "pgame_planner: solver".into(),
                message: format!(
                    "{} {} in {:.3} ms{}",
                    s.solver,
                    s.solver_status,
                    solve_time * 1e3,
                    if s.budget_exceeded {
                        " (budget exceeded: best solution so far)"
                    } else {
                        ""
                    }
                ),
                hardware_id: String::new(),
                values: vec![
                    KeyValue::new("solve_time_s", solve_time),
                    KeyValue::new("time_budget_s", s.time_budget),
                    KeyValue::new("budget_exceeded", s.budget_exceeded),
                    KeyValue::new("deadline_overruns", overruns),
                    KeyValue::new("num_agents", s.num_agents),
                    KeyValue::new("potential", s.potential),
                    KeyValue::new("optimality_gap", s.optimality_gap),
                    KeyValue::new("ne_gap", s.ne_gap),
                    KeyValue::new("decision", s.decision),
                ],
            },
        ],
    }
}

/// A recording sink and what the tests of the publishing end build on.
#[cfg(test)]
pub(super) mod testing {
    use std::sync::{Arc, Mutex};
    use std::time::Instant;

    use super::{Meta, Outbox, Sink};
    use crate::ros::args::{parse_ros_args, Params};
    use crate::ros::msgs::*;
    use crate::ros::planner::{Planner, PlannerConfig, PLANNER_PARAMS};
    use crate::ros::planner_node::inputs::InputReport;
    use crate::ros::planner_node::shared::{lock, NODE_NAME};

    /// Records the (stamp, status) of every decision sent.
    #[derive(Clone, Default)]
    pub(crate) struct Recorder(pub(crate) Arc<Mutex<Vec<(i64, PlannerStatus)>>>);

    impl Sink for Recorder {
        fn send(
            &self,
            cmd: AckermannDriveStamped,
            status: PlannerStatus,
            _: DiagnosticArray,
            _: Path,
        ) -> Instant {
            lock(&self.0).push((cmd.header.stamp.to_nanos(), status));
            Instant::now()
        }

        fn send_command(&self, _: AckermannDriveStamped) -> Instant {
            Instant::now()
        }
    }

    /// The planner of the default parameters.
    pub(crate) fn planner() -> Arc<Planner> {
        let args = parse_ros_args(Vec::<String>::new()).expect("args");
        let p = Params::resolve(PLANNER_PARAMS, &args, "/", NODE_NAME).expect("params");
        Arc::new(Planner::new(PlannerConfig::from_params(&p).expect("cfg")).expect("planner"))
    }

    pub(crate) fn meta(t_ns: i64) -> Meta {
        Meta {
            t_ns,
            frame: "road".into(),
            inputs: InputReport::default(),
            solve_time: 0.001,
            time_budget: 0.2,
            overrun: false,
            trigger: Some(Instant::now()),
            clock: Default::default(),
            scene: Default::default(),
            late_inputs: Vec::new(),
        }
    }

    pub(crate) fn outbox(rec: &Recorder) -> Arc<Mutex<Outbox>> {
        Arc::new(Mutex::new(Outbox::new(Box::new(rec.clone()), true)))
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{meta, outbox, planner, Recorder};
    use crate::ros::planner_node::shared::lock;

    #[test]
    fn each_instant_is_published_once_and_in_order() {
        let rec = Recorder::default();
        let out = outbox(&rec);
        let p = planner();
        assert!(lock(&out).publish(p.fallback(None, "a"), meta(1_000)));
        assert!(!lock(&out).publish(p.fallback(None, "again"), meta(1_000)));
        assert!(!lock(&out).publish(p.fallback(None, "older"), meta(500)));
        assert!(lock(&out).publish(p.fallback(None, "b"), meta(2_000)));
        let got = lock(&rec.0).clone();
        assert_eq!(
            got.iter().map(|(t, _)| *t).collect::<Vec<_>>(),
            [1_000, 2_000]
        );
        assert_eq!(got[1].1.decision, 1);
        assert_eq!(got[1].1.fallback_reason, "b");
    }
}
