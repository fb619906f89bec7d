//! Timing statistics of the node, written to `stats_file` at shutdown for the benchmark.

/// Timing samples for the benchmark.
#[derive(Default)]
pub(super) struct Stats {
    /// \[s\] period between consecutive `/ego/command` publications (wall time).
    pub(super) periods: Vec<f64>,
    /// \[s\] decision trigger → command published, minus the solve.
    pub(super) overheads: Vec<f64>,
    /// \[s\] solve times.
    pub(super) solves: Vec<f64>,
    /// \[s\] how late the decision thread woke after each instant (system clock).
    pub(super) wake_late: Vec<f64>,
    /// \[s\] period between consecutive `/ego/command` publications of the control loop and
    /// the decisions together (wall time, system clock).
    pub(super) command_periods: Vec<f64>,
    /// Commands published between decisions.
    pub(super) control_commands: u64,
    pub(super) fallbacks: u64,
    pub(super) decisions: u64,
    pub(super) budget_exceeded: u64,
}

fn percentile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let idx = ((s.len() - 1) as f64 * q).round() as usize;
    s[idx.min(s.len() - 1)]
}

impl Stats {
    pub(super) fn json(&self, period: f64, control_period: f64) -> serde_json::Value {
        let jitter: Vec<f64> = self.periods.iter().map(|p| (p - period).abs()).collect();
        let command_jitter: Vec<f64> = self
            .command_periods
            .iter()
            .map(|p| (p - control_period).abs())
            .collect();
        let over = |limit: f64| jitter.iter().filter(|j| **j > limit).count();
        serde_json::json!({
            "decisions": self.decisions,
            "fallbacks": self.fallbacks,
            "budget_exceeded": self.budget_exceeded,
            "period_p50_s": percentile(&self.periods, 0.5),
            "jitter_p50_s": percentile(&jitter, 0.5),
            "jitter_p99_s": percentile(&jitter, 0.99),
            "jitter_max_s": percentile(&jitter, 1.0),
            "jitter_over_1ms": over(1e-3),
            "jitter_over_10ms": over(1e-2),
            "overhead_p50_s": percentile(&self.overheads, 0.5),
            "overhead_p99_s": percentile(&self.overheads, 0.99),
            "solve_p50_s": percentile(&self.solves, 0.5),
            "solve_p99_s": percentile(&self.solves, 0.99),
            "solve_max_s": percentile(&self.solves, 1.0),
            "wake_late_p50_s": percentile(&self.wake_late, 0.5),
            "wake_late_p99_s": percentile(&self.wake_late, 0.99),
            "wake_late_max_s": percentile(&self.wake_late, 1.0),
            "control_commands": self.control_commands,
            "command_period_p50_s": percentile(&self.command_periods, 0.5),
            "command_jitter_p50_s": percentile(&command_jitter, 0.5),
            "command_jitter_p99_s": percentile(&command_jitter, 0.99),
            "command_jitter_max_s": percentile(&command_jitter, 1.0),
        })
    }
}
