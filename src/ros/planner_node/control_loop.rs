//! The control thread: between decisions, a command every control period on the grid of
//! the last published decision, from the latest `/ego/state`.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::outbox::Outbox;
use super::shared::{lock, sleep_until_wall, RosClock, Shared};

/// Starts the control thread at SCHED_FIFO `priority` (if positive).
pub(super) fn spawn(
    outbox: &Arc<Mutex<Outbox>>,
    shared: &Arc<Shared>,
    clock: &RosClock,
    priority: i64,
) -> std::io::Result<std::thread::JoinHandle<()>> {
    let (o, s, c) = (Arc::clone(outbox), Arc::clone(shared), clock.clone());
    std::thread::Builder::new()
        .name("pgame-control".into())
        .spawn(move || {
            super::shared::apply_priority(priority, "control");
            control_loop(s, o, c)
        })
}

/// The control loop: between decisions, a command every control period on the grid of the
/// last published decision (`t_k + j / control_rate`; the decision instants themselves are
/// the decision thread's), each from the latest `/ego/state`: the tracking law's steering
/// on the decision's path, the decision's acceleration. With `use_sim_time` the ticks follow
/// `/clock` and each waits (briefly) for the ego state of its instant, as decisions do.
pub(super) fn control_loop(shared: Arc<Shared>, outbox: Arc<Mutex<Outbox>>, clock: RosClock) {
    let cfg = shared.planner().cfg.clone();
    let ctrl_ns = (1e9 / cfg.control_rate).round() as i64;
    let ctrl_dt = ctrl_ns as f64 * 1e-9;
    let per_decision = (cfg.control_rate * cfg.decision_period).round().max(1.0) as i64;
    let spin_ns = (cfg.spin_before * 1e9).round() as i64;
    let mut current: Option<i64> = None;
    let mut j: i64 = 1;
    // Stamp of the last command sent: stamps only increase (a late decision's plan starts
    // after the ticks already sent with the previous one).
    let mut last_sent = i64::MIN;
    let mut episode = 0;
    while !shared.stopped() {
        let (active, now_episode) = {
            let out = lock(&outbox);
            (out.active.clone(), out.episode)
        };
        if now_episode != episode {
            // ROS time went back: the stamps of the old episode mean nothing now.
            episode = now_episode;
            last_sent = i64::MIN;
            current = None;
        }
        let Some(active) = active else {
            drop(shared.wait(lock(&shared.inputs), Duration::from_millis(10)));
            continue;
        };
        if current != Some(active.t_ns) {
            current = Some(active.t_ns);
            j = 1;
        }
        // Ticks already passed (a late wake-up, a clock jump) are skipped, not made up.
        if let Some(now) = clock.now_ns() {
            let due = (now - active.t_ns).div_euclid(ctrl_ns);
            if due > j {
                j = due;
            }
        }
        if active.t_ns + j * ctrl_ns <= last_sent {
            j = (last_sent - active.t_ns).div_euclid(ctrl_ns) + 1;
        }
        if j % per_decision == 0 {
            // A decision instant: the decision thread publishes it. Wait for it (or for the
            // next tick, when it is late).
            j += 1;
        }
        let tick = active.t_ns + j * ctrl_ns;
        let superseded = |o: &Outbox| o.active.as_ref().is_some_and(|a| a.t_ns != active.t_ns);
        match &clock {
            RosClock::System => {
                if sleep_until_wall(tick, spin_ns, &shared.stop).is_none() {
                    break;
                }
            }
            RosClock::Sim(c) => {
                loop {
                    if shared.stopped() {
                        return;
                    }
                    if c.now().is_some_and(|t| t.to_nanos() >= tick) || superseded(&lock(&outbox)) {
                        break;
                    }
                    drop(shared.wait(lock(&shared.inputs), Duration::from_millis(20)));
                }
                if superseded(&lock(&outbox)) {
                    continue;
                }
                // The states of this instant may trail the clock on another topic.
                let deadline = Instant::now() + Duration::from_millis(200);
                let mut g = lock(&shared.inputs);
                while g
                    .ego
                    .as_ref()
                    .is_none_or(|(e, _)| e.header.stamp.to_nanos() < tick)
                {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() || shared.stopped() {
                        break;
                    }
                    g = shared.wait(g, left);
                }
            }
        }
        let planner = shared.planner();
        let (ego, fresh) = {
            let inp = lock(&shared.inputs);
            let timeout_ns = (planner.cfg.state_timeout * 1e9).round() as i64;
            match &inp.ego {
                Some((e, rx)) => (Some(e.clone()), tick - rx <= timeout_ns),
                None => (None, false),
            }
        };
        let command = ego.as_ref().and_then(|e| {
            let mut c = planner.control_command(&active.plan, e, active.steer, ctrl_dt)?;
            if !fresh {
                // A stale state: brake, steering held (the decision's fallback follows).
                c.acceleration = -planner.cfg.fallback_deceleration;
                c.steering_angle = active.steer;
            }
            Some(c)
        });
        let mut out = lock(&outbox);
        if !superseded(&out) {
            if let Some(c) = command {
                out.publish_command(tick, &active.frame, &c);
                last_sent = tick;
                if let Some(a) = out.active.as_mut() {
                    a.steer = c.steering_angle;
                }
            }
            j += 1;
        }
    }
}
