//! A memory ceiling the node sets for itself (`setrlimit(RLIMIT_DATA)`).
//!
//! Why: one 120-byte RTPS DATA_FRAG announcing a sample of 2^32-1 bytes makes rustdds
//! (0.15.1) allocate and zero a 4 GiB reassembly buffer before any of pgame's code sees a
//! sample (docs/known-issues.md, "One datagram allocates 4 GiB"). The library is used
//! unpatched; with a ceiling the
//! allocation fails at once, the process aborts ("memory allocation of N bytes failed")
//! instead of swapping the machine, and the supervisor (`respawn` in the launch file, the
//! restart loop in `demo.sh`) starts it again within a second.
//!
//! `RLIMIT_DATA` (Linux >= 4.7) counts private writable mappings: the heap, anonymous
//! `mmap`s, thread stacks; not the binary's text, shared libraries, or address space that
//! glibc reserves per malloc arena without using it, which `RLIMIT_AS` would count (a few
//! hundred MB of reservations on a node with a dozen threads). The node itself needs tens
//! of MB; [`DEFAULT_LIMIT_MB`] leaves room for the largest games the planner solves.

/// Environment variable with the ceiling in MiB (`0` or `off`: no ceiling).
pub const LIMIT_ENV: &str = "PGAME_MEMORY_LIMIT_MB";

/// Default ceiling \[MiB\] of private writable memory.
pub const DEFAULT_LIMIT_MB: u64 = 1024;

/// The ceiling asked for by the value of [`LIMIT_ENV`] (None: no ceiling).
pub fn limit_from_env(v: Option<&str>) -> Result<Option<u64>, String> {
    match v.map(str::trim) {
        None | Some("") => Ok(Some(DEFAULT_LIMIT_MB)),
        Some("0") | Some("off") => Ok(None),
        Some(s) => match s.parse::<u64>() {
            Ok(mb) if (16..=1 << 30).contains(&mb) => Ok(Some(mb)),
            _ => Err(format!(
                "{LIMIT_ENV}=`{s}`: want a number of MiB in 16..=2^30, or 0/off for no limit"
            )),
        },
    }
}

/// Lowers the soft `RLIMIT_DATA` to `mb` MiB (never above the hard limit, never raises
/// it). Returns the limit in effect \[bytes\].
pub fn set_data_limit(mb: u64) -> Result<u64, String> {
    let want = mb.saturating_mul(1 << 20);
    let mut cur = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: `cur` is a valid, writable rlimit for the duration of the call.
    if unsafe { libc::getrlimit(libc::RLIMIT_DATA, &mut cur) } != 0 {
        return Err(std::io::Error::last_os_error().to_string());
    }
    let new = want.min(cur.rlim_max).min(cur.rlim_cur);
    let lim = libc::rlimit {
        rlim_cur: new,
        rlim_max: cur.rlim_max,
    };
    // SAFETY: `lim` is a valid rlimit for the duration of the call.
    if unsafe { libc::setrlimit(libc::RLIMIT_DATA, &lim) } != 0 {
        return Err(std::io::Error::last_os_error().to_string());
    }
    Ok(new)
}

/// Applies the ceiling of [`LIMIT_ENV`] (default [`DEFAULT_LIMIT_MB`]) and logs it. A bad
/// value is an error; a failing `setrlimit` only a warning (the node still runs).
pub fn apply_from_env() -> Result<(), String> {
    match limit_from_env(std::env::var(LIMIT_ENV).ok().as_deref())? {
        None => log::info!(target: "pgame::ros", "no memory ceiling ({LIMIT_ENV}=0)"),
        Some(mb) => match set_data_limit(mb) {
            Ok(bytes) => log::debug!(
                target: "pgame::ros",
                "memory ceiling (RLIMIT_DATA) {} MiB",
                bytes >> 20
            ),
            Err(e) => log::warn!(target: "pgame::ros", "cannot set the memory ceiling: {e}"),
        },
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_env_value_is_checked() {
        assert_eq!(limit_from_env(None), Ok(Some(DEFAULT_LIMIT_MB)));
        assert_eq!(limit_from_env(Some(" 256 ")), Ok(Some(256)));
        assert_eq!(limit_from_env(Some("off")), Ok(None));
        assert_eq!(limit_from_env(Some("0")), Ok(None));
        assert!(limit_from_env(Some("8")).is_err());
        assert!(limit_from_env(Some("lots"))
            .unwrap_err()
            .contains(LIMIT_ENV));
    }

    #[test]
    fn a_huge_allocation_fails_under_the_ceiling() {
        // In a child process: the ceiling stays there and the test runner keeps its own.
        let Ok(exe) = std::env::current_exe() else {
            return;
        };
        if std::env::var("PGAME_MEMLIMIT_CHILD").is_ok() {
            set_data_limit(256).expect("setrlimit");
            let mut v: Vec<u8> = Vec::new();
            // try_reserve reports the refusal instead of aborting.
            let refused = v.try_reserve(1 << 32).is_err();
            std::process::exit(if refused { 0 } else { 1 });
        }
        let st = std::process::Command::new(exe)
            .args([
                "--exact",
                "ros::dds::memlimit::tests::a_huge_allocation_fails_under_the_ceiling",
            ])
            .env("PGAME_MEMLIMIT_CHILD", "1")
            .stdout(std::process::Stdio::null())
            .status()
            .expect("child test");
        assert!(
            st.success(),
            "a 4 GiB reservation was granted under a 256 MiB ceiling"
        );
    }
}
