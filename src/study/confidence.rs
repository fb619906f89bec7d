//! Confidence bounds of a table's figures: how far the rate behind a count can be from the
//! count's fraction, given the number of situations.
//!
//! - [`clopper_pearson`]: the exact binomial interval of a rate (collisions, at-fault
//!   collisions out of N situations). It inverts the binomial test, so its coverage is at
//!   least the level for every rate; for 0 events out of N its upper end is
//!   `1 - (alpha/2)^(1/N)`, about `3.69 / N` at 95 % (the "rule of three" is the one-sided
//!   version, `3 / N`).
//! - [`std_error_of_mean`]: the standard error of a sample mean (the average ego speed over
//!   N situations, each situation's time-averaged speed one sample).

use serde::Serialize;
use statrs::distribution::{Beta, ContinuousCDF};

/// The level of the tables' intervals.
pub const LEVEL: f64 = 0.95;

/// A two-sided interval of a rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    pub low: f64,
    pub high: f64,
}

/// The Clopper-Pearson interval at `level` of the rate behind `events` out of `trials`:
/// `[B(alpha/2; x, n-x+1), B(1-alpha/2; x+1, n-x)]` with `B(q; a, b)` the beta quantile,
/// the low end 0 when `x = 0` and the high end 1 when `x = n`. `None` when there are no
/// trials, more events than trials or a level outside (0, 1).
pub fn clopper_pearson(events: usize, trials: usize, level: f64) -> Option<Interval> {
    if trials == 0 || events > trials || !(level > 0.0 && level < 1.0) {
        return None;
    }
    let alpha = 1.0 - level;
    let (x, n) = (events as f64, trials as f64);
    let low = if events == 0 {
        0.0
    } else {
        Beta::new(x, n - x + 1.0).ok()?.inverse_cdf(alpha / 2.0)
    };
    let high = if events == trials {
        1.0
    } else {
        Beta::new(x + 1.0, n - x)
            .ok()?
            .inverse_cdf(1.0 - alpha / 2.0)
    };
    Some(Interval { low, high })
}

/// The standard error of the mean of `values`: the sample standard deviation (divisor
/// `n - 1`) over `sqrt(n)`. `None` for fewer than two values.
pub fn std_error_of_mean(values: &[f64]) -> Option<f64> {
    let n = values.len();
    if n < 2 {
        return None;
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let ss: f64 = values.iter().map(|v| (v - mean) * (v - mean)).sum();
    Some((ss / (n - 1) as f64).sqrt() / (n as f64).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn zero_events_give_the_closed_form_upper_end() {
        let i = clopper_pearson(0, 5000, LEVEL).unwrap();
        assert_eq!(i.low, 0.0);
        // 1 - 0.025^(1/5000) = 7.3751e-4
        let exact = 1.0 - 0.025f64.powf(1.0 / 5000.0);
        assert!(close(i.high, exact, 1e-9), "{}", i.high);
        assert!(close(i.high, 7.376e-4, 1e-3), "{}", i.high);
    }

    #[test]
    fn known_intervals() {
        // 5 of 100 (e.g. R's binom.test(5, 100)): [0.01643, 0.11283].
        let i = clopper_pearson(5, 100, LEVEL).unwrap();
        assert!(close(i.low, 0.016431, 1e-4), "{}", i.low);
        assert!(close(i.high, 0.112835, 1e-4), "{}", i.high);
        // All events: the mirror image of none.
        let all = clopper_pearson(10, 10, LEVEL).unwrap();
        let none = clopper_pearson(0, 10, LEVEL).unwrap();
        assert_eq!(all.high, 1.0);
        assert!(close(all.low, 1.0 - none.high, 1e-9));
        // 1 of 1: [0.025, 1].
        let one = clopper_pearson(1, 1, LEVEL).unwrap();
        assert!(close(one.low, 0.025, 1e-9), "{}", one.low);
    }

    #[test]
    fn refuses_what_has_no_interval() {
        assert_eq!(clopper_pearson(0, 0, LEVEL), None);
        assert_eq!(clopper_pearson(3, 2, LEVEL), None);
        assert_eq!(clopper_pearson(1, 2, 1.0), None);
        assert_eq!(clopper_pearson(1, 2, f64::NAN), None);
    }

    #[test]
    fn standard_error_of_a_known_sample() {
        // 1..=4: mean 2.5, sample variance 5/3, SE sqrt(5/3)/2.
        let se = std_error_of_mean(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert!(close(se, (5.0f64 / 3.0).sqrt() / 2.0, 1e-12));
        assert_eq!(std_error_of_mean(&[1.0]), None);
        assert_eq!(std_error_of_mean(&[2.0, 2.0]), Some(0.0));
    }
}
