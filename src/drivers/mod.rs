//! Models of other drivers from the literature, with their published parameters: the
//! intelligent driver model (IDM) for following and MOBIL for lane changes. Pure models of
//! one driver's choice; the planner's beliefs (its *follower*
//! hypothesis) and the simulator's IDM/MOBIL traffic use the same ones.
//!
//! # Models
//! - **IDM** (M. Treiber, A. Hennecke, D. Helbing, "Congested traffic states in empirical
//!   observations and microscopic simulations", Phys. Rev. E 62, 1805, 2000, eqs. (1)-(2)):
//!   `a_IDM = a [1 - (v/v0)^delta - (s*/s)^2]`, `s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))`,
//!   with `s` the gap between bumpers (each vehicle's own length, its footprint) and
//!   `dv = v - v_leader`. Car parameters of that paper's Table I: `a = 0.73 m/s^2`,
//!   `b = 1.67 m/s^2`, `T = 1.6 s`, `s0 = 2 m`, `delta = 4` ([`IdmModel::treiber2000_car`]).
//! - **Trucks** ([`IdmModel::truck`]): the truck set of A. Kesting, M. Treiber, D. Helbing,
//!   "General lane-changing model MOBIL for car-following models", Transportation Research
//!   Record 1999, 86-94, 2007 (Table 1: `T = 2.0 s`, `a = 0.3 m/s^2`,
//!   `b = 2.0 m/s^2`, `s0 = 2 m`, `v0 = 80 km/h`; the Treiber 2000 paper has one vehicle class
//!   only). Their desired speed is the vehicle's own `desired_speed`.
//! - **MOBIL** (same 2007 paper, eqs. (2)-(6), symmetric passing rule): a change to lane `t` is
//!   *safe* when the new follower's IDM acceleration behind the changer is at least `-b_safe`
//!   (`b_safe = 4 m/s^2`) and both new gaps are positive, and *worth it* when
//!   `a~_me - a_me + p [(a~_n - a_n) + (a~_o - a_o)] > Delta a_th` (`n` the new follower, `o`
//!   the old one, `~` after the change), `Delta a_th = 0.1 m/s^2`, politeness `p = 0.2` (the
//!   paper's "realistic" range is `0 < p <= 0.5`). The European keep-right bias is left out:
//!   traffic here passes on either side, which is the harder case for an ego. All drivers
//!   decide from the same snapshot (the simulator's synchronous update), so the safety
//!   criterion also counts the vehicles two lanes over, which may pick the same target lane at
//!   the same instant (otherwise pairs could merge side by side into the middle lane).

mod idm;
mod mobil;

pub use idm::{IdmModel, Leader};
pub use mobil::{IdmMobilParams, MobilParams};
