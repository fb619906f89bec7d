//! DDS-liveness watchdog: notices that the DDS library's own threads ended and restarts
//! the node by re-executing it.
//!
//! Why: rustdds (0.15.1) runs each participant on two threads (`RustDDS Participant N
//! event loop` and `RustDDS discovery thread`) that end at the first error of their
//! `poll`. Linux makes `epoll_wait` fail with `EINTR` after a process is stopped and
//! continued (SIGSTOP/SIGCONT: a debugger, `docker pause`, a suspended laptop), even
//! without a signal handler (signal(7)), so a 0.3 s pause leaves a process that decides
//! and "publishes" into a channel nobody drains, forever. pgame does not patch or vendor
//! the library, so the containment is here: a thread looks for the two threads in
//! `/proc/self/task/*/comm` every [`CHECK_PERIOD`]; when one is gone for two checks in a
//! row (not during shutdown) it logs an ERROR and re-executes the process with the same
//! arguments and environment: same PID (a supervisor, a test, `kill` keep tracking it),
//! a fresh participant, parameters as started (live writes are lost), decisions again
//! within a decision period. Rebuilding the participant in-process would keep the
//! traffic node's episode, but every publisher, subscription and task holds the old one;
//! a re-exec cannot leave a half-rebuilt node behind.
//!
//! If the exec itself fails the process exits with [`EXIT_DDS_DEAD`] so that a
//! supervisor (`respawn` in the launch file, the loop in `demo.sh`) restarts it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How often the watchdog looks at the threads.
pub const CHECK_PERIOD: Duration = Duration::from_millis(100);

/// Exit status when the DDS threads died and the re-exec failed (EX_SOFTWARE).
pub const EXIT_DDS_DEAD: i32 = 70;

/// Environment variable counting the restarts of this process (set by the watchdog).
pub const RESTARTS_ENV: &str = "PGAME_DDS_RESTARTS";

/// The thread names (as the kernel keeps them: the first 15 bytes) the node needs alive.
pub const DDS_THREADS: [&str; 2] = ["RustDDS Partici", "RustDDS discove"];

static SHUTTING_DOWN: AtomicBool = AtomicBool::new(false);
static WATCHING: AtomicBool = AtomicBool::new(false);

/// From now on the DDS threads may end: the node is shutting down (a signal arrived, or
/// the node is being dropped). Idempotent.
pub fn shutting_down() {
    SHUTTING_DOWN.store(true, Ordering::Release);
}

fn is_shutting_down() -> bool {
    SHUTTING_DOWN.load(Ordering::Acquire)
}

/// Names of this process's threads (`/proc/self/task/*/comm`).
pub fn thread_names() -> std::io::Result<Vec<String>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir("/proc/self/task")? {
        let path = entry?.path().join("comm");
        // A thread may end between the listing and the read: skip it.
        if let Ok(s) = std::fs::read_to_string(path) {
            out.push(s.trim_end_matches('\n').to_string());
        }
    }
    Ok(out)
}

/// Which of [`DDS_THREADS`] are missing from `names`.
pub fn missing_threads<'a>(names: &[String]) -> Vec<&'a str> {
    DDS_THREADS
        .iter()
        .copied()
        .filter(|want| !names.iter().any(|n| n.starts_with(want)))
        .collect()
}

/// How many times this process was restarted by the watchdog (from [`RESTARTS_ENV`]).
pub fn restarts() -> u64 {
    std::env::var(RESTARTS_ENV)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// Starts the watchdog thread (once per process; later calls do nothing). Call it after
/// the participant exists. Without `/proc` (not Linux) it logs a warning and watches
/// nothing.
pub fn spawn_watchdog(node_name: String) {
    if WATCHING.swap(true, Ordering::AcqRel) {
        return;
    }
    match thread_names() {
        Ok(names) if missing_threads(&names).is_empty() => {}
        Ok(names) => {
            log::warn!(
                target: "pgame::ros",
                "DDS-liveness watchdog off: the DDS threads {:?} are not among this process's threads",
                missing_threads(&names)
            );
            return;
        }
        Err(e) => {
            log::warn!(target: "pgame::ros", "DDS-liveness watchdog off: cannot list threads ({e})");
            return;
        }
    }
    // A SIGINT may also interrupt the DDS threads' poll: say "shutting down" as soon as
    // it arrives, before the node's own handler gets to run.
    if let Ok(handle) = tokio::runtime::Handle::try_current() {
        handle.spawn(async {
            if tokio::signal::ctrl_c().await.is_ok() {
                shutting_down();
            }
        });
    }
    let spawned = std::thread::Builder::new()
        .name("pgame-liveness".into())
        .spawn(move || watch(&node_name));
    if let Err(e) = spawned {
        log::warn!(target: "pgame::ros", "DDS-liveness watchdog off: cannot start its thread ({e})");
    }
}

fn watch(node_name: &str) {
    let mut misses = 0u32;
    loop {
        std::thread::sleep(CHECK_PERIOD);
        if is_shutting_down() {
            return;
        }
        let missing = match thread_names() {
            Ok(names) => missing_threads(&names),
            Err(_) => continue,
        };
        misses = if missing.is_empty() { 0 } else { misses + 1 };
        if misses < 2 || is_shutting_down() {
            continue;
        }
        log::error!(
            target: "pgame::ros",
            "{node_name}: the DDS library's threads {missing:?} ended (their poll fails after a \
             SIGSTOP/SIGCONT): nothing reaches the network any more; restarting the node"
        );
        restart();
    }
}

/// Re-executes this program with its arguments and environment (plus the restart count);
/// exits with [`EXIT_DDS_DEAD`] if that fails. Does not return.
fn restart() -> ! {
    use std::os::unix::process::CommandExt;
    log::logger().flush();
    let mut args = std::env::args_os();
    let program = args.next();
    // /proc/self/exe names this very binary even if the file was replaced since.
    let err = std::process::Command::new("/proc/self/exe")
        .arg0(program.unwrap_or_else(|| "pgame".into()))
        .args(args)
        .env(RESTARTS_ENV, (restarts() + 1).to_string())
        .exec();
    eprintln!("cannot re-execute the node ({err}); exiting for the supervisor to restart it");
    std::process::exit(EXIT_DDS_DEAD);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_dds_thread_is_named() {
        let names: Vec<String> = ["pgame_planner", "RustDDS Partici", "tokio-runtime-w"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(missing_threads(&names), ["RustDDS discove"]);
        let all: Vec<String> = DDS_THREADS.iter().map(|s| s.to_string()).collect();
        assert!(missing_threads(&all).is_empty());
    }

    #[test]
    fn this_process_lists_its_threads() {
        let h = std::thread::Builder::new()
            .name("liveness-probe".into())
            .spawn(|| {
                let names = thread_names().expect("/proc/self/task");
                names.iter().any(|n| n == "liveness-probe")
            })
            .expect("thread");
        assert!(h.join().expect("join"));
    }
}
