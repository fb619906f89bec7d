//! What the node's threads and tasks share: the inputs and the planner behind one lock and
//! condition variable, the ROS clock, and the timing helpers of the loops.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

use super::inputs::Inputs;
use crate::ros::dds::clock::{system_time_ns, ClockCounts, SimClock};
use crate::ros::msgs::Time;
use crate::ros::planner::Planner;

/// Node name.
pub const NODE_NAME: &str = "pgame_planner";

/// ROS time source: the system clock, or `/clock`.
#[derive(Clone)]
pub(super) enum RosClock {
    System,
    Sim(SimClock),
}

impl RosClock {
    pub(super) fn now_ns(&self) -> Option<i64> {
        match self {
            RosClock::System => Some(system_time_ns()),
            RosClock::Sim(c) => c.now().map(Time::to_nanos),
        }
    }

    /// `/clock` anomalies so far (none with the system clock).
    pub(super) fn counts(&self) -> ClockCounts {
        match self {
            RosClock::Sim(c) => c.counts(),
            RosClock::System => ClockCounts::default(),
        }
    }
}

/// Locks `m`, also when a thread panicked holding it (the data are plain values, valid
/// whatever the panic interrupted).
pub(super) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    match m.lock() {
        Ok(g) => g,
        Err(p) => p.into_inner(),
    }
}

/// What the subscription tasks and the decision thread share.
pub(super) struct Shared {
    pub(super) inputs: Mutex<Inputs>,
    /// Signalled (under `inputs`) when inputs or `/clock` change, or on stop.
    pub(super) wake: Condvar,
    pub(super) planner: Mutex<Arc<Planner>>,
    pub(super) stop: AtomicBool,
}

impl Shared {
    pub(super) fn new(planner: Arc<Planner>) -> Self {
        Self {
            inputs: Mutex::new(Inputs::default()),
            wake: Condvar::new(),
            planner: Mutex::new(planner),
            stop: AtomicBool::new(false),
        }
    }
    pub(super) fn planner(&self) -> Arc<Planner> {
        Arc::clone(&lock(&self.planner))
    }
    pub(super) fn notify(&self) {
        let _g = lock(&self.inputs);
        self.wake.notify_all();
    }
    pub(super) fn stopped(&self) -> bool {
        self.stop.load(Ordering::Acquire)
    }
    /// Waits on [`Shared::wake`] with the inputs' guard `g`, at most `timeout`.
    pub(super) fn wait<'a>(
        &self,
        g: MutexGuard<'a, Inputs>,
        timeout: Duration,
    ) -> MutexGuard<'a, Inputs> {
        match self.wake.wait_timeout(g, timeout) {
            Ok((g, _)) => g,
            Err(p) => p.into_inner().0,
        }
    }
}

/// Waits (on the system clock) until `target_ns`: sleeps in slices of at most 50 ms until
/// `spin_ns` before it, then spins. Returns how late it is at return \[s\], or None on stop.
pub(super) fn sleep_until_wall(target_ns: i64, spin_ns: i64, stop: &AtomicBool) -> Option<f64> {
    loop {
        if stop.load(Ordering::Acquire) {
            return None;
        }
        let now = system_time_ns();
        let left = target_ns - now;
        if left <= 0 {
            return Some(-left as f64 * 1e-9);
        }
        if left > spin_ns {
            let nap = (left - spin_ns).min(50_000_000);
            std::thread::sleep(Duration::from_nanos(nap as u64));
        }
        // Else busy-wait by reading the clock again. Not `std::hint::spin_loop()`: in a
        // virtual machine a tight PAUSE loop makes the hypervisor deschedule the vCPU
        // (pause-loop exiting), which measured tens of milliseconds late here.
    }
}

/// Puts the calling thread under SCHED_FIFO at `priority` (1..=99).
fn set_fifo(priority: i64) -> Result<(), String> {
    let param = libc::sched_param {
        sched_priority: priority.clamp(1, 99) as libc::c_int,
    };
    // SAFETY: pthread_self() is the calling thread's valid handle and `param` is a valid
    // sched_param for the duration of the call.
    let rc = unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) };
    if rc == 0 {
        Ok(())
    } else {
        Err(std::io::Error::from_raw_os_error(rc).to_string())
    }
}

/// Puts the calling thread (`what`, for the log) under SCHED_FIFO at `priority` when it is
/// positive; a refusal is logged and the thread runs with normal scheduling.
pub(super) fn apply_priority(priority: i64, what: &str) {
    if priority <= 0 {
        return;
    }
    match set_fifo(priority) {
        Ok(()) => {
            log::info!(target: "pgame::planner", "{what} thread: SCHED_FIFO priority {priority}")
        }
        Err(e) => log::warn!(
            target: "pgame::planner",
            "{what} thread: cannot use SCHED_FIFO priority {priority} ({e}); running with normal scheduling"
        ),
    }
}
