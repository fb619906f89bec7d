//! Predictor–corrector collision avoidance (PCCA), the paper's CBF baseline.
//!
//! # Method (Santillo & Jankovic, ACC 2021, arXiv 2008.12092; Jankovic, Santillo & Wang,
//! arXiv 2012.10261)
//! The host (ego) does not know the others' objectives and cannot command them, but it
//! *computes* everyone's inputs as the centralized CBF controller would:
//!
//! 1. **Predictor**: one quadratic programme over all agents' inputs `nu_j`,
//!    `min sum_j (nu_j - u_j^nom)^2` subject to one control-barrier constraint per pair of
//!    agents whose routes can still meet. Each agent's nominal input is speed tracking,
//!    `u_j^nom = k_v (v_j^d - v_j)`.
//! 2. **Corrector**: in the constraints, another agent's input is modelled as
//!    `nu_j + e_j`, where `e_j = a_j^observed - nu_j^predicted` is the difference between the
//!    acceleration that agent was actually seen to apply over the last period and what the
//!    host's previous QP predicted for it. An agent that does follow the barrier constraints
//!    has `e_j -> 0` (the centralized solution is recovered); one that ignores them (constant
//!    speed) has its real behaviour fed back into the host's prediction.
//! 3. Only the host's own input is applied, clipped to the action bounds (paper, V-D).
//!
//! # Barrier
//! Vehicles move along fixed routes with tangential acceleration `u`; their planar
//! acceleration is `u t + v^2 kappa n`. For a pair, `h = |p_i - p_j|^2 - D^2` has relative
//! degree two; the exponential CBF condition `h'' + k1 h' + k0 h >= 0`
//! (`k1 = 2 lambda`, `k0 = lambda^2`, a double pole at `-lambda`) is affine in the inputs:
//! `2 dp.(t_i u_i - t_j u_j) + 2 dp.(c_i - c_j) + 2 |dv|^2 + k1 2 dp.dv + k0 h >= 0`.
//!
//! # Deviations from the source, stated
//! **Footprint barrier (default).** The source's agents are points (or discs) separated by a
//! centre distance `D`. Cars are 4.5 x 2 m boxes: a centre distance cannot tell a car passing
//! alongside from one about to hit a corner, so a centre barrier must use a large `D` (9 m as
//! tuned for the study), which brakes the ego early and often, and still missed the corner of a
//! left-turner sweeping across the ego's lane (8 of 5000 study situations with NE traffic).
//! With `footprint` set, each body is covered by three discs at `-L/3, 0, L/3` along its axis
//! (the game's footprint cost uses the same cover) and every pair of discs of two vehicles is
//! one barrier constraint of the same form, with `D` between disc centres. A disc ahead of the
//! centre by `o` turns with the body, so its acceleration is `u (t + o kappa n) + c` (see
//! `planar`): still affine in the input, so the QP keeps its shape, with nine rows per pair
//! sharing one slack. `footprint: None` restores the centre barrier.
//!
//! The paper's driving setting bounds every input to `[-3, 3]` m/s^2, which PCCA does not
//! model (it assumes unbounded inputs for recursive feasibility). This implementation keeps
//! the bounds inside the QP for every agent and relaxes each barrier constraint with a
//! non-negative slack penalised by `slack_weight`, so the QP is always feasible and its answer
//! always respects the bounds; the host's input is clipped as well (a no-op up to solver
//! tolerance).

use super::BaselineError;
use crate::game::BoxDims;
use crate::road::{Intersection, Route};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::Arc;

/// Parameters of PCCA.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PccaParams {
    /// Safe distance `D` between barrier points, m: between the vehicles' centres, or with
    /// `footprint` between the centres of the discs that cover the bodies (contact at twice
    /// the disc radius, 2.5 m for 4.5 x 2 m bodies).
    pub safe_distance: f64,
    /// Cover each body by three discs along its axis and constrain every pair of discs
    /// (nine barrier constraints per vehicle pair) instead of the centre distance.
    pub footprint: Option<BoxDims>,
    /// Pole `lambda` of the exponential CBF, 1/s.
    pub lambda: f64,
    /// Gain of the nominal speed-tracking input, 1/s.
    pub speed_gain: f64,
    /// Input bounds, m/s^2.
    pub accel_min: f64,
    pub accel_max: f64,
    /// Weight of the squared slack of each relaxed barrier constraint.
    pub slack_weight: f64,
    /// A pair stops being constrained once one vehicle is this far past its conflict zone, m.
    pub clearance: f64,
}

impl Default for PccaParams {
    fn default() -> Self {
        Self {
            // Footprint barrier, D = 3.5 m between disc centres (1 m more than contact),
            // lambda = 2 /s, speed gain 2 /s: tuned on the study's situations 0..5000 of seed 1
            // with NE traffic (no collision, ego mean speed 4.14 m/s) and checked on the unseen
            // situations 5000..10000 (no collision, 4.13 m/s). The neighbours are worse on one
            // side or the other: lambda = 4 lets two vehicles that both run PCCA collide
            // (tests/study_pcca.rs; the bounded inputs cannot keep up with a fast barrier),
            // D = 3 m or lambda = 2.5 collide with NE traffic (10 and 8 of 2000), D = 4 m
            // slows the ego to 3.50 m/s. The centre barrier of the source (`footprint: None`)
            // needed D = 9 m and reached 3.75 m/s with 8 collisions in 5000.
            safe_distance: 3.5,
            lambda: 2.0,
            speed_gain: 2.0,
            accel_min: -3.0,
            accel_max: 3.0,
            slack_weight: 1e3,
            clearance: 2.5,
            footprint: Some(BoxDims::default()),
        }
    }
}

impl PccaParams {
    pub fn validate(&self) -> Result<(), BaselineError> {
        for (field, v) in [
            ("safe_distance", self.safe_distance),
            ("lambda", self.lambda),
            ("speed_gain", self.speed_gain),
            ("slack_weight", self.slack_weight),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(BaselineError::BadParameter {
                    field,
                    reason: format!("must be finite and > 0, got {v}"),
                });
            }
        }
        if let Some(b) = &self.footprint {
            if !(b.length.is_finite() && b.length > 0.0 && b.width.is_finite() && b.width > 0.0) {
                return Err(BaselineError::BadParameter {
                    field: "footprint",
                    reason: format!("length and width must be finite and > 0, got {b:?}"),
                });
            }
        }
        if !(self.clearance.is_finite() && self.clearance >= 0.0) {
            return Err(BaselineError::BadParameter {
                field: "clearance",
                reason: format!("must be finite and >= 0, got {}", self.clearance),
            });
        }
        if !(self.accel_min.is_finite() && self.accel_max.is_finite())
            || self.accel_min > self.accel_max
        {
            return Err(BaselineError::BadParameter {
                field: "accel_min/accel_max",
                reason: format!("invalid bounds [{}, {}]", self.accel_min, self.accel_max),
            });
        }
        Ok(())
    }
}

/// What PCCA knows about one vehicle on a route.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteVehicle {
    pub id: u32,
    pub route: Arc<Route>,
    /// Station, m.
    pub s: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Desired speed, m/s.
    pub desired_speed: f64,
}

/// The centralized QP's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct QpSolution {
    /// `nu_j` for every vehicle, in input order, as the solver returned them (inside the
    /// bounds up to the solver's tolerance, about 1e-8).
    pub inputs: Vec<f64>,
    /// Slack of every constrained pair's barrier rows (0 when the barrier holds exactly).
    pub slacks: Vec<f64>,
    /// Pairs `(i, j)` (input indices) with a barrier row that can bind (in conflict, and
    /// not satisfied by every input inside the bounds), one slack each.
    pub pairs: Vec<(usize, usize)>,
}

/// One decision of the host.
#[derive(Debug, Clone, PartialEq)]
pub struct PccaDecision {
    /// Acceleration to apply, m/s^2 (clipped to the bounds).
    pub accel: f64,
    pub qp: QpSolution,
}

/// A host running PCCA: its own id and its memory of the last predictions.
#[derive(Debug, Clone)]
pub struct Pcca {
    params: PccaParams,
    ix: Arc<Intersection>,
    host: u32,
    /// The host's last QP prediction `nu_j` of every other vehicle.
    predicted: HashMap<u32, f64>,
    /// Corrector terms `e_j`.
    corrections: HashMap<u32, f64>,
}

impl Pcca {
    pub fn new(
        params: PccaParams,
        ix: Arc<Intersection>,
        host: u32,
    ) -> Result<Self, BaselineError> {
        params.validate()?;
        Ok(Self {
            params,
            ix,
            host,
            predicted: HashMap::new(),
            corrections: HashMap::new(),
        })
    }

    pub fn params(&self) -> &PccaParams {
        &self.params
    }
    pub fn host(&self) -> u32 {
        self.host
    }
    /// Current corrector term of vehicle `id` (0 before any observation).
    pub fn correction(&self, id: u32) -> f64 {
        self.corrections.get(&id).copied().unwrap_or(0.0)
    }

    /// One decision. `observed[j]` is the acceleration vehicle `j` was seen to apply over the
    /// last period (None when unknown, e.g. at the first decision); the host's own entry is
    /// ignored.
    pub fn decide(
        &mut self,
        vehicles: &[RouteVehicle],
        observed: &[Option<f64>],
    ) -> Result<PccaDecision, BaselineError> {
        if observed.len() != vehicles.len() {
            return Err(BaselineError::BadInput(format!(
                "{} observations for {} vehicles",
                observed.len(),
                vehicles.len()
            )));
        }
        let host = vehicles
            .iter()
            .position(|v| v.id == self.host)
            .ok_or_else(|| {
                BaselineError::BadInput(format!("host {} not among the vehicles", self.host))
            })?;
        // Corrector: e_j = observed - predicted, for the vehicles predicted last time.
        for (veh, obs) in vehicles.iter().zip(observed) {
            if veh.id == self.host {
                continue;
            }
            if let (Some(a), Some(p)) = (obs, self.predicted.get(&veh.id)) {
                if a.is_finite() {
                    self.corrections.insert(veh.id, a - p);
                }
            }
        }
        let offsets: Vec<f64> = vehicles
            .iter()
            .map(|v| {
                if v.id == self.host {
                    0.0
                } else {
                    self.correction(v.id)
                }
            })
            .collect();
        let qp = centralized_qp(&self.params, &self.ix, vehicles, &offsets)?;
        self.predicted.clear();
        for (veh, nu) in vehicles.iter().zip(&qp.inputs) {
            if veh.id != self.host {
                self.predicted.insert(veh.id, *nu);
            }
        }
        let accel = qp.inputs[host].clamp(self.params.accel_min, self.params.accel_max);
        Ok(PccaDecision { accel, qp })
    }
}

/// Planar kinematics of a point rigidly attached to a route vehicle, `offset` m ahead of its
/// centre along the body axis: position, velocity, the vector that multiplies the vehicle's
/// tangential input in the point's acceleration, and the input-independent rest of it.
///
/// With heading rate `phi' = v kappa` (and `phi'' = u kappa`, curvature piecewise constant):
/// `p_o = p + o t`, `v_o = v t + o v kappa n`,
/// `a_o = u (t + o kappa n) + v^2 kappa n - o v^2 kappa^2 t`.
struct Planar {
    p: (f64, f64),
    vel: (f64, f64),
    t: (f64, f64),
    c: (f64, f64),
}

fn planar(v: &RouteVehicle, offset: f64) -> Planar {
    let pose = v.route.path.pose(v.s);
    let (sn, cs) = pose.heading.sin_cos();
    let (t, n) = ((cs, sn), (-sn, cs));
    let k = pose.curvature;
    let w = v.v * k; // heading rate
    let o = offset;
    Planar {
        p: (pose.x + o * t.0, pose.y + o * t.1),
        vel: (v.v * t.0 + o * w * n.0, v.v * t.1 + o * w * n.1),
        t: (t.0 + o * k * n.0, t.1 + o * k * n.1),
        c: (
            v.v * w * n.0 - o * w * w * t.0,
            v.v * w * n.1 - o * w * w * t.1,
        ),
    }
}

/// Barrier points of a vehicle: its centre, or the centres of the three discs that cover its
/// footprint.
fn barrier_points(params: &PccaParams, v: &RouteVehicle) -> Vec<Planar> {
    match &params.footprint {
        None => vec![planar(v, 0.0)],
        Some(b) => {
            let step = b.length / 3.0;
            [-step, 0.0, step].iter().map(|&o| planar(v, o)).collect()
        }
    }
}

fn dot(a: (f64, f64), b: (f64, f64)) -> f64 {
    a.0 * b.0 + a.1 * b.1
}

/// The centralized barrier QP over all vehicles' inputs, with others' inputs in the barrier
/// constraints shifted by `offsets` (the corrector terms). `QpSolution::slacks` has one
/// slack per constrained pair (shared by its rows when the footprint barrier is on).
pub fn centralized_qp(
    params: &PccaParams,
    ix: &Intersection,
    vehicles: &[RouteVehicle],
    offsets: &[f64],
) -> Result<QpSolution, BaselineError> {
    let n = vehicles.len();
    for v in vehicles {
        if !(v.s.is_finite() && v.v.is_finite() && v.desired_speed.is_finite()) || v.v < 0.0 {
            return Err(BaselineError::BadInput(format!(
                "vehicle {}: non-finite or negative state (s = {}, v = {})",
                v.id, v.s, v.v
            )));
        }
    }
    if offsets.len() != n || offsets.iter().any(|o| !o.is_finite()) {
        return Err(BaselineError::BadInput("invalid corrector offsets".into()));
    }
    let pl: Vec<Vec<Planar>> = vehicles.iter().map(|v| barrier_points(params, v)).collect();
    let (k1, k0) = (2.0 * params.lambda, params.lambda * params.lambda);
    let d2 = params.safe_distance * params.safe_distance;
    // Barrier rows: coefficients on (nu_i, nu_j) and the constant part g, so that the
    // condition reads ci nu_i + cj nu_j + g >= -slack. One row per pair of barrier points
    // (one, or nine with footprints), all relaxed by the pair's single slack.
    let mut pairs = Vec::new();
    let mut rows: Vec<(usize, usize, usize, f64, f64, f64)> = Vec::new();
    // Smallest value of `c nu` over the input bounds.
    let worst = |c: f64| {
        c * if c > 0.0 {
            params.accel_min
        } else {
            params.accel_max
        }
    };
    for i in 0..n {
        for j in (i + 1)..n {
            let (a, b) = (&vehicles[i], &vehicles[j]);
            if !ix.in_conflict(&a.route, a.s, &b.route, b.s, params.clearance) {
                continue;
            }
            let slack = pairs.len();
            let before = rows.len();
            for pa in &pl[i] {
                for pb in &pl[j] {
                    let dp = (pa.p.0 - pb.p.0, pa.p.1 - pb.p.1);
                    let dv = (pa.vel.0 - pb.vel.0, pa.vel.1 - pb.vel.1);
                    let h = dot(dp, dp) - d2;
                    let hdot = 2.0 * dot(dp, dv);
                    let dc = (pa.c.0 - pb.c.0, pa.c.1 - pb.c.1);
                    let ci = 2.0 * dot(dp, pa.t);
                    let cj = -2.0 * dot(dp, pb.t);
                    let g = 2.0 * dot(dp, dc)
                        + 2.0 * dot(dv, dv)
                        + k1 * hdot
                        + k0 * h
                        + ci * offsets[i]
                        + cj * offsets[j];
                    // Normalise each row by |dp| (well conditioned whatever the distance), but
                    // never scale up: two points on top of each other would otherwise produce
                    // rows of size 1e4 and numerical infeasibility.
                    let scale = 1.0 / dot(dp, dp).sqrt().max(1.0);
                    // A row that every pair of inputs inside the bounds satisfies cannot bind
                    // (the bounds are constraints of the same QP): leaving it out changes
                    // nothing but the size of the QP, which is mostly made of such rows.
                    if g + worst(ci) + worst(cj) >= 0.0 {
                        continue;
                    }
                    rows.push((i, j, slack, ci * scale, cj * scale, g * scale));
                }
            }
            if rows.len() > before {
                pairs.push((i, j));
            }
        }
    }
    let nominal: Vec<f64> = vehicles
        .iter()
        .map(|v| {
            (params.speed_gain * (v.desired_speed - v.v)).clamp(params.accel_min, params.accel_max)
        })
        .collect();
    if rows.is_empty() {
        // Only the bounds: the minimiser is the clamped nominal input, exactly.
        return Ok(QpSolution {
            inputs: nominal,
            slacks: Vec::new(),
            pairs,
        });
    }
    let m = pairs.len();
    let nx = n + m;
    // Objective: sum (nu - u_nom)^2 + W sum slack^2 (clarabel minimises 1/2 x'Px + q'x).
    let mut pi = Vec::with_capacity(nx);
    let mut pv = Vec::with_capacity(nx);
    let mut q = vec![0.0; nx];
    for (k, &nom) in nominal.iter().enumerate() {
        pi.push(k);
        pv.push(2.0);
        q[k] = -2.0 * nom;
    }
    for k in 0..m {
        pi.push(n + k);
        pv.push(2.0 * params.slack_weight);
    }
    let p = CscMatrix::new_from_triplets(nx, nx, pi.clone(), pi, pv);
    // Constraints b - A x >= 0.
    let (mut ar, mut ac, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    for &(i, j, k, ci, cj, g) in &rows {
        // -(ci nu_i + cj nu_j + slack_k) <= g
        ar.extend([row, row, row]);
        ac.extend([i, j, n + k]);
        av.extend([-ci, -cj, -1.0]);
        b.push(g);
        row += 1;
    }
    for k in 0..m {
        // -slack <= 0
        ar.push(row);
        ac.push(n + k);
        av.push(-1.0);
        b.push(0.0);
        row += 1;
    }
    for k in 0..n {
        ar.push(row);
        ac.push(k);
        av.push(1.0);
        b.push(params.accel_max);
        row += 1;
        ar.push(row);
        ac.push(k);
        av.push(-1.0);
        b.push(-params.accel_min);
        row += 1;
    }
    let a = CscMatrix::new_from_triplets(row, nx, ar, ac, av);
    let cones = [NonnegativeConeT(row)];
    // Interior-point iterations can stall on the degenerate problems that saturated bounds
    // produce (a bound and a relaxed barrier active together); shorter steps settle them.
    let mut last = SolverStatus::Unsolved;
    let mut x = None;
    for (max_iter, step) in [(200u32, 0.99), (500, 0.9), (1000, 0.8), (2000, 0.6)] {
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(max_iter)
            .max_step_fraction(step)
            .build()
            .map_err(|e| BaselineError::Qp(format!("settings: {e:?}")))?;
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
            .map_err(|e| BaselineError::Qp(format!("setup: {e:?}")))?;
        solver.solve();
        last = solver.solution.status;
        if matches!(last, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            x = Some(solver.solution.x.clone());
            break;
        }
    }
    let Some(x) = x else {
        return Err(BaselineError::Qp(format!(
            "solver status {last:?} (rows {rows:?}, states {:?})",
            vehicles
                .iter()
                .map(|v| (v.id, v.s, v.v))
                .collect::<Vec<_>>()
        )));
    };
    let inputs = x[..n].to_vec();
    let slacks = x[n..].iter().map(|s| s.max(0.0)).collect();
    Ok(QpSolution {
        inputs,
        slacks,
        pairs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::game::advance_1d;

    /// The disc kinematics the barrier rows are built from match finite differences of the
    /// disc's position along a turning route (velocity, and acceleration for a given input).
    #[test]
    fn disc_kinematics_match_finite_differences_on_an_arc() {
        let ix = Intersection::new((0.0, 0.0), 4.0, 40.0, 40.0, 3.0).unwrap();
        let route = ix.route_by_name("north_left").unwrap();
        // Middle of the left turn: on the arc.
        let s0 = route.box_entry + 4.0;
        assert!(route.path.pose(s0).curvature.abs() > 1e-3, "not on the arc");
        let (v0, u, dt) = (4.0, -1.5, 1e-4);
        let at = |s: f64, v: f64, o: f64| {
            planar(
                &RouteVehicle {
                    id: 1,
                    route: route.clone(),
                    s,
                    v,
                    desired_speed: 5.0,
                },
                o,
            )
        };
        for o in [-1.5, 0.0, 1.5] {
            let here = at(s0, v0, o);
            let (s1, v1) = advance_1d(s0, v0, u, dt);
            let (sm, vm) = (s0 - v0 * dt + 0.5 * u * dt * dt, v0 - u * dt);
            let (ahead, behind) = (at(s1, v1, o), at(sm, vm, o));
            let vel = (
                (ahead.p.0 - behind.p.0) / (2.0 * dt),
                (ahead.p.1 - behind.p.1) / (2.0 * dt),
            );
            let acc = (
                (ahead.p.0 - 2.0 * here.p.0 + behind.p.0) / (dt * dt),
                (ahead.p.1 - 2.0 * here.p.1 + behind.p.1) / (dt * dt),
            );
            let model = (u * here.t.0 + here.c.0, u * here.t.1 + here.c.1);
            assert!(
                (vel.0 - here.vel.0).abs() < 1e-5 && (vel.1 - here.vel.1).abs() < 1e-5,
                "offset {o}: velocity {vel:?} vs {:?}",
                here.vel
            );
            assert!(
                (acc.0 - model.0).abs() < 1e-3 && (acc.1 - model.1).abs() < 1e-3,
                "offset {o}: acceleration {acc:?} vs {model:?}"
            );
        }
    }

    /// A car following another 8 m behind (3.5 m between bumpers) at the same speed is
    /// within the centre barrier's reach but not the footprint barrier's.
    #[test]
    fn footprint_barrier_leaves_a_safe_follower_alone() {
        let ix = Arc::new(Intersection::new((0.0, 0.0), 4.0, 40.0, 40.0, 3.0).unwrap());
        let p = PccaParams::default();
        let ego = ix.route_by_name("south_straight").unwrap();
        let other = ix.route_by_name("south_left").unwrap();
        // Same approach lane: the other 8 m ahead, both at their desired speed.
        let cars = vec![
            RouteVehicle {
                id: 1,
                route: ego.clone(),
                s: 10.0,
                v: 5.0,
                desired_speed: 5.0,
            },
            RouteVehicle {
                id: 2,
                route: other.clone(),
                s: 18.0,
                v: 5.0,
                desired_speed: 5.0,
            },
        ];
        // Footprint: the nearest discs are 5 m apart (> D = 3.5 m) and not closing: no braking.
        let qp = centralized_qp(&p, &ix, &cars, &[0.0, 0.0]).unwrap();
        assert!(qp.inputs[0].abs() < 1e-4, "{:?}", qp.inputs);
        // Centre barrier with the D it needs (9 m): the follower is made to brake.
        let centres = PccaParams {
            footprint: None,
            safe_distance: 9.0,
            ..p
        };
        let qp = centralized_qp(&centres, &ix, &cars, &[0.0, 0.0]).unwrap();
        assert!(qp.inputs[0] < -0.5, "{:?}", qp.inputs);
    }
}
