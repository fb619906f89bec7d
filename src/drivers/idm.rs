//! The intelligent driver model (IDM): how a driver follows the vehicle ahead.
//!
//! See the [module overview](super) for the published parameters.

use serde::{Deserialize, Serialize};

/// The longitudinal IDM parameters of one driver class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IdmModel {
    /// Maximum acceleration `a`, m/s^2.
    pub max_accel: f64,
    /// Comfortable deceleration `b`, m/s^2.
    pub comfort_decel: f64,
    /// Desired time headway `T`, s.
    pub time_headway: f64,
    /// Jam distance `s0` between bumpers, m.
    pub min_gap: f64,
    /// Acceleration exponent `delta`.
    pub exponent: f64,
}

impl Default for IdmModel {
    fn default() -> Self {
        Self::treiber2000_car()
    }
}

/// The vehicle ahead as a driver sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leader {
    /// Gap between the driver's front bumper and the leader's rear bumper, m.
    pub gap: f64,
    /// Its speed, m/s.
    pub speed: f64,
}

impl IdmModel {
    /// Treiber, Hennecke and Helbing 2000, Table I (the highway car).
    pub const fn treiber2000_car() -> Self {
        Self {
            max_accel: 0.73,
            comfort_decel: 1.67,
            time_headway: 1.6,
            min_gap: 2.0,
            exponent: 4.0,
        }
    }

    /// Trucks of Kesting, Treiber and Helbing 2007 (Table 1).
    pub const fn truck() -> Self {
        Self {
            max_accel: 0.3,
            comfort_decel: 2.0,
            time_headway: 2.0,
            min_gap: 2.0,
            exponent: 4.0,
        }
    }

    /// The IDM acceleration at speed `v` with desired speed `v0` behind `leader` (m/s^2,
    /// unclamped; a gap at or below 0 counts as a 1 cm gap, i.e. the strongest braking).
    pub fn accel(&self, v: f64, v0: f64, leader: Option<Leader>) -> f64 {
        let free = self.max_accel * (1.0 - (v / v0.max(0.1)).powf(self.exponent));
        match leader {
            None => free,
            Some(l) => {
                let dv = v - l.speed;
                let s_star = self.min_gap
                    + (v * self.time_headway
                        + v * dv / (2.0 * (self.max_accel * self.comfort_decel).sqrt()))
                    .max(0.0);
                free - self.max_accel * (s_star / l.gap.max(0.01)).powi(2)
            }
        }
    }

    /// The steady-state gap behind a leader at constant speed `v < v0` (where the IDM
    /// acceleration is 0): `s_e = (s0 + v T) / sqrt(1 - (v/v0)^delta)`.
    pub fn equilibrium_gap(&self, v: f64, v0: f64) -> Option<f64> {
        let r = 1.0 - (v / v0).powf(self.exponent);
        (r > 0.0).then(|| (self.min_gap + v * self.time_headway) / r.sqrt())
    }

    /// The first field outside its range, with the reason.
    pub fn invalid_field(&self) -> Option<(&'static str, String)> {
        [
            ("max_accel", self.max_accel),
            ("comfort_decel", self.comfort_decel),
            ("time_headway", self.time_headway),
            ("exponent", self.exponent),
        ]
        .into_iter()
        .find(|(_, v)| !(v.is_finite() && *v > 0.0))
        .map(|(n, v)| (n, format!("must be finite and > 0, got {v}")))
        .or_else(|| {
            (!(self.min_gap.is_finite() && self.min_gap >= 0.0)).then(|| {
                (
                    "min_gap",
                    format!("must be finite and >= 0, got {}", self.min_gap),
                )
            })
        })
    }
}
