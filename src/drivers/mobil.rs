//! MOBIL: when a driver changes lanes, and the IDM/MOBIL driver the simulator and the
//! planner's beliefs use.

use super::IdmModel;
use serde::{Deserialize, Serialize};

/// MOBIL's lane-change rule (Kesting, Treiber, Helbing 2007).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MobilParams {
    /// Politeness `p`: weight of the other drivers' advantage (paper: 0 < p <= 0.5 realistic).
    pub politeness: f64,
    /// Changing threshold `Delta a_th`, m/s^2 (paper: 0.1).
    pub threshold: f64,
    /// Safe braking `b_safe`: the most a change may impose on the new follower, m/s^2
    /// (paper: 4).
    pub safe_decel: f64,
}

impl Default for MobilParams {
    fn default() -> Self {
        Self {
            politeness: 0.2,
            threshold: 0.1,
            safe_decel: 4.0,
        }
    }
}

/// An IDM/MOBIL driver: longitudinal model, lane-change rule and the physical braking limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IdmMobilParams {
    pub idm: IdmModel,
    pub mobil: MobilParams,
    /// Commanded accelerations are clamped to `[-max_brake, idm.max_accel]`, m/s^2 (a car's
    /// emergency braking on dry asphalt, about 9 m/s^2: the IDM itself is unbounded).
    pub max_brake: f64,
}

impl Default for IdmMobilParams {
    fn default() -> Self {
        Self::car()
    }
}

impl IdmMobilParams {
    /// A car: Treiber 2000 IDM, MOBIL defaults.
    pub fn car() -> Self {
        Self {
            idm: IdmModel::treiber2000_car(),
            mobil: MobilParams::default(),
            max_brake: 9.0,
        }
    }
    /// A truck: the 2007 paper's truck IDM, MOBIL defaults, weaker emergency braking.
    pub fn truck() -> Self {
        Self {
            idm: IdmModel::truck(),
            mobil: MobilParams::default(),
            max_brake: 6.0,
        }
    }

    /// The first field outside its range, with the reason (dotted name).
    pub fn invalid_field(&self) -> Option<(String, String)> {
        if let Some((n, r)) = self.idm.invalid_field() {
            return Some((format!("idm.{n}"), r));
        }
        let m = &self.mobil;
        for (n, v) in [
            ("mobil.threshold", m.threshold),
            ("mobil.safe_decel", m.safe_decel),
            ("max_brake", self.max_brake),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Some((n.into(), format!("must be finite and >= 0, got {v}")));
            }
        }
        (!m.politeness.is_finite()).then(|| ("mobil.politeness".into(), "must be finite".into()))
    }
}
