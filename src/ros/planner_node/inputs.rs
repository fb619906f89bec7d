//! What the subscription tasks store for the decision thread: the latest accepted ego
//! state and scene with their arrival times, the rejection counters, and the one snapshot
//! of them that every publication (decision, watchdog, clock silence) is made from.

use crate::ros::msgs::VehicleState;
use crate::ros::planner::Rejection;

pub(super) const KINDS: usize = Rejection::ALL.len();

/// The one rule by which a repeated warning is logged: its `n`th occurrence is, when `n`
/// is a power of `base` (the 1st, the `base`th, the `base²`th, ...). A flood of one event
/// then costs a handful of lines, and each line says how many there were so far.
pub(super) fn log_due(n: u64, base: u64) -> bool {
    if n == 0 || base < 2 {
        return n == 1;
    }
    let mut n = n;
    while n.is_multiple_of(base) {
        n /= base;
    }
    n == 1
}

#[derive(Default)]
pub(super) struct Inputs {
    pub(super) ego: Option<(VehicleState, i64)>,
    /// (accepted vehicles, arrival time, header stamp)
    pub(super) traffic: Option<(Vec<VehicleState>, i64, i64)>,
    rejected: [u64; KINDS],
    ego_rejected: u64,
    /// Why the newest ego state was rejected (cleared by an accepted one): the decision
    /// falls back with this reason rather than planning from the last accepted state.
    ego_rejection: Option<String>,
    last_rejection: String,
    /// An input arrived before the first `/clock` (its arrival time is set to the first
    /// clock's, so that the first decision does not find it "stale" by the whole clock).
    pre_clock: bool,
    /// Who published the current scene (the writer's GID, printed).
    traffic_from: String,
    /// Arrays that did not replace the last good scene (see [`keep_scene`]).
    scenes_kept: u64,
    /// Samples that could not be decoded (both topics).
    undecodable: u64,
    /// Vehicles whose predicted paths could not be read (the vehicle kept without one).
    paths_rejected: u64,
}

/// What the inputs' counters say, as `/planner/status` and `/diagnostics` report them.
#[derive(Clone, Debug, Default)]
pub(super) struct InputReport {
    pub(super) rejected_total: u64,
    pub(super) rejected_by: [u64; KINDS],
    pub(super) last_rejection: String,
    pub(super) scenes_kept: u64,
    pub(super) undecodable: u64,
    pub(super) paths_rejected: u64,
}

/// The inputs as one publication sees them: copies, taken under the lock once.
#[derive(Clone, Debug, Default)]
pub(super) struct Snapshot {
    pub(super) ego: Option<VehicleState>,
    /// The accepted vehicles of the current scene (empty before the first).
    pub(super) traffic: Vec<VehicleState>,
    pub(super) report: InputReport,
}

impl Inputs {
    /// The inputs as they are now.
    pub(super) fn snapshot(&self) -> Snapshot {
        Snapshot {
            ego: self.ego.as_ref().map(|(e, _)| e.clone()),
            traffic: self
                .traffic
                .as_ref()
                .map(|(t, _, _)| t.clone())
                .unwrap_or_default(),
            report: InputReport {
                rejected_total: self.total_rejected(),
                rejected_by: self.rejected,
                last_rejection: self.last_rejection.clone(),
                scenes_kept: self.scenes_kept,
                undecodable: self.undecodable,
                paths_rejected: self.paths_rejected,
            },
        }
    }

    /// Why a decision at `t_ns` cannot plan from these inputs (`None`: it can): the newest
    /// ego state was rejected, an input never came, or one is older than `timeout_ns`.
    pub(super) fn unusable(&self, t_ns: i64, timeout_ns: i64) -> Option<String> {
        let age = |rx: i64| (t_ns - rx) as f64 * 1e-9;
        match (&self.ego, &self.traffic) {
            _ if self.ego_rejection.is_some() => self
                .ego_rejection
                .as_ref()
                .map(|why| format!("ego state rejected: {why}")),
            (None, _) => Some("ego state never received".to_string()),
            (_, None) => Some("traffic never received".to_string()),
            (Some((_, e)), _) if t_ns - e > timeout_ns => {
                Some(format!("ego state stale ({:.2} s old)", age(*e)))
            }
            (_, Some((_, tr, _))) if t_ns - tr > timeout_ns => {
                Some(format!("traffic stale ({:.2} s old)", age(*tr)))
            }
            _ => None,
        }
    }

    /// Counts an undecodable sample; logs the 1st, 10th, 100th, ... (a flood of them must
    /// not become a flood of log).
    pub(super) fn undecodable(&mut self, topic: &str) {
        self.undecodable += 1;
        if log_due(self.undecodable, 10) {
            log::warn!(target: "pgame::planner", "undecodable {topic} sample dropped ({} so far)", self.undecodable);
        }
    }

    /// Counts a vehicle whose predicted paths were not read, for `why`; logs the 1st, 10th,
    /// 100th, ...
    pub(super) fn path_rejected(&mut self, why: String) {
        self.paths_rejected += 1;
        if log_due(self.paths_rejected, 10) {
            log::warn!(target: "pgame::planner", "predicted paths rejected ({} so far): {why}", self.paths_rejected);
        }
        self.last_rejection = why;
    }

    /// Counts a rejected vehicle of `/traffic/vehicles`.
    pub(super) fn count(&mut self, r: Rejection, why: String) {
        let n = &mut self.rejected[r.index()];
        *n += 1;
        // Logged, but not flooding: the 1st, 10th, 100th, ... of each kind.
        if log_due(*n, 10) {
            log::warn!(target: "pgame::planner", "input rejected ({} so far): {why}", r.key());
        }
        self.last_rejection = why;
    }

    fn total_rejected(&self) -> u64 {
        // The ego's rejections are counted per kind in `rejected` as well.
        self.rejected.iter().sum::<u64>()
    }

    /// An acceptable `/ego/state`, arrived at `now` (`None`: before the first clock).
    pub(super) fn ego_accepted(&mut self, msg: VehicleState, now: Option<i64>) {
        self.ego = Some((msg, now.unwrap_or(0)));
        self.pre_clock |= now.is_none();
        self.ego_rejection = None;
    }

    /// A rejected `/ego/state`: the decisions fall back with `why` until a good one comes.
    pub(super) fn ego_rejected(&mut self, kind: Rejection, why: String) {
        self.rejected[kind.index()] += 1;
        self.ego_rejection = Some(why.clone());
        self.ego_rejected += 1;
        if log_due(self.ego_rejected, 2) {
            log::warn!(target: "pgame::planner", "ego state rejected ({} so far): {why}", self.ego_rejected);
        }
        self.last_rejection = format!("ego: {why}");
    }

    /// The current scene's (publisher, header stamp), for [`keep_scene`].
    pub(super) fn current_scene(&self) -> Option<(&str, i64)> {
        self.traffic
            .as_ref()
            .map(|(_, _, st)| (self.traffic_from.as_str(), *st))
    }

    /// A `/traffic/vehicles` array that replaces the scene, arrived at `now`.
    pub(super) fn scene_accepted(
        &mut self,
        accepted: Vec<VehicleState>,
        now: Option<i64>,
        stamp: i64,
        publisher: String,
    ) {
        self.traffic = Some((accepted, now.unwrap_or(0), stamp));
        self.traffic_from = publisher;
        self.pre_clock |= now.is_none();
    }

    /// A `/traffic/vehicles` array that left the last good scene in place, for `why`.
    pub(super) fn scene_kept(&mut self, why: String) {
        self.scenes_kept += 1;
        if log_due(self.scenes_kept, 2) {
            log::warn!(target: "pgame::planner", "/traffic/vehicles: last good scene kept ({} time(s) so far): {why}", self.scenes_kept);
        }
        self.last_rejection = format!("scene: {why}");
    }

    /// A `/clock` sample: if inputs came before the first one, they arrived "now"
    /// (`now()`, read only then).
    pub(super) fn clock_ticked(&mut self, now: impl FnOnce() -> Option<i64>) {
        if !self.pre_clock {
            return;
        }
        if let Some(t) = now() {
            if let Some((_, rx)) = self.ego.as_mut() {
                *rx = t;
            }
            if let Some((_, rx, _)) = self.traffic.as_mut() {
                *rx = t;
            }
            self.pre_clock = false;
        }
    }

    /// A new episode of ROS time: the old ego state and scene mean nothing in it.
    pub(super) fn forget_scene(&mut self) {
        self.ego = None;
        self.traffic = None;
    }
}

/// The inputs without a sample stamped at or after `t_ns` (`"ego"`, `"objects"`): what a
/// sim-time decision at `t_ns` still waits for.
pub(super) fn late_inputs(inp: &Inputs, t_ns: i64) -> Vec<String> {
    let mut late = Vec::new();
    if inp
        .ego
        .as_ref()
        .is_none_or(|(e, _)| e.header.stamp.to_nanos() < t_ns)
    {
        late.push("ego".to_string());
    }
    if inp.traffic.as_ref().is_none_or(|(_, _, st)| *st < t_ns) {
        late.push("objects".to_string());
    }
    late
}

/// Whether an incoming `/traffic/vehicles` array must leave the current scene in place
/// (`Some(why)`), given the current scene's (publisher, header stamp): a non-empty array
/// with no acceptable vehicle (rejected whole, or every vehicle invalid) never replaces
/// it; an empty one only from the current scene's publisher (the road really emptied);
/// an array older than the current scene does not either. The kept scene keeps its
/// arrival time: it goes stale, and the fallback follows, if no good one comes.
pub(super) fn keep_scene(
    current: Option<(&str, i64)>,
    publisher: &str,
    stamp: i64,
    received: usize,
    accepted: usize,
) -> Option<String> {
    let (from, current_stamp) = current?;
    if received > 0 && accepted == 0 {
        return Some(format!(
            "none of the {received} vehicle(s) of the array is acceptable"
        ));
    }
    if received == 0 && from != publisher {
        return Some("an empty array from another publisher than the scene's".into());
    }
    if stamp < current_stamp {
        return Some(format!(
            "stamped {:.3} s, older than the scene's {:.3} s",
            stamp as f64 * 1e-9,
            current_stamp as f64 * 1e-9
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_good_scene_is_kept() {
        // No scene yet: anything is taken.
        assert_eq!(keep_scene(None, "b", 5, 0, 0), None);
        let cur = Some(("a", 10));
        assert_eq!(keep_scene(cur, "a", 11, 3, 3), None);
        assert_eq!(keep_scene(cur, "b", 11, 3, 2), None);
        // Rejected whole, or all invalid, from anyone.
        assert!(keep_scene(cur, "a", 11, 300, 0).is_some());
        assert!(keep_scene(cur, "b", 11, 2, 0).is_some());
        // Empty: only from the scene's publisher.
        assert_eq!(keep_scene(cur, "a", 11, 0, 0), None);
        assert!(keep_scene(cur, "b", 11, 0, 0).is_some());
        // Older than the scene.
        assert!(keep_scene(cur, "a", 9, 3, 3).is_some());
    }

    #[test]
    fn repeated_warnings_are_logged_at_powers() {
        let logged = |base: u64| -> Vec<u64> { (0..=1100).filter(|n| log_due(*n, base)).collect() };
        assert_eq!(logged(10), [1, 10, 100, 1000]);
        assert_eq!(logged(2), [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]);
        // The same counts as the decimal-digits and bit tests they stand for.
        for n in 0..100_000u64 {
            let digits = n.to_string();
            let decade = digits.starts_with('1') && digits[1..].bytes().all(|b| b == b'0');
            assert_eq!(log_due(n, 10), decade, "{n}");
            assert_eq!(log_due(n, 2), n.is_power_of_two(), "{n}");
        }
    }

    #[test]
    fn a_snapshot_copies_what_the_decision_reports() {
        let mut inp = Inputs::default();
        let s = inp.snapshot();
        assert!(s.ego.is_none() && s.traffic.is_empty());
        assert_eq!(inp.unusable(0, 1), Some("ego state never received".into()));
        inp.ego_accepted(VehicleState::default(), Some(1_000));
        assert_eq!(
            inp.unusable(1_000, 10),
            Some("traffic never received".into())
        );
        inp.scene_accepted(
            vec![VehicleState::default()],
            Some(1_000),
            1_000,
            "a".into(),
        );
        assert_eq!(inp.unusable(1_010, 10), None);
        assert!(inp
            .unusable(1_011, 10)
            .is_some_and(|w| w.starts_with("ego state stale")));
        inp.ego_rejected(Rejection::ALL[0], "bad".into());
        assert_eq!(
            inp.unusable(1_000, 10),
            Some("ego state rejected: bad".into())
        );
        inp.scene_kept("old".into());
        inp.undecodable("/ego/state");
        let s = inp.snapshot();
        assert_eq!(s.traffic.len(), 1);
        assert_eq!(s.report.rejected_total, 1);
        assert_eq!(s.report.rejected_by[0], 1);
        assert_eq!(s.report.last_rejection, "scene: old");
        // the ego state is stamped 0, the scene 1 000
        assert_eq!(late_inputs(&inp, 0), Vec::<String>::new());
        assert_eq!(late_inputs(&inp, 1_000), ["ego"]);
        assert_eq!(late_inputs(&inp, 1_001), ["ego", "objects"]);
        assert_eq!(late_inputs(&Inputs::default(), 0), ["ego", "objects"]);
        assert_eq!((s.report.scenes_kept, s.report.undecodable), (1, 1));
    }
}
