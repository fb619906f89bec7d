//! `/planner/status` of a decision or a fallback: the manoeuvre, the solver's evidence
//! (potential, equilibrium gap, status, optimality gap), the envelope's restriction, the
//! beliefs and every player's predicted trajectory.

use crate::game::{Action, Game};
use crate::planner::command::{EgoCommand, Target};
use crate::planner::decider::Decided;
use crate::planner::envelope::Restriction;
use crate::planner::intentions::BeliefReport;
use crate::planner::Plan;
use crate::ros::msgs::{PlannerStatus, PredictedTrajectory, VehicleBelief};
use crate::solve::Status;
use crate::vehicle::LaneChoice;

/// `PredictedTrajectory.LANE_CHANGE_*` of a lane choice.
pub(super) fn lane_code(l: LaneChoice) -> i8 {
    match l {
        LaneChoice::Left => PredictedTrajectory::LANE_CHANGE_LEFT,
        LaneChoice::Keep => PredictedTrajectory::LANE_CHANGE_KEEP,
        LaneChoice::Right => PredictedTrajectory::LANE_CHANGE_RIGHT,
    }
}

/// What the status says about the planner itself.
pub(super) struct Context<'a> {
    /// The solver's name (`pfo`, `brd`).
    pub solver: &'a str,
    /// \[s\] the game's planning step (the predicted trajectories' sample interval).
    pub dt: f64,
    /// The ego follows a route (an intersection), not lanes.
    pub on_route: bool,
}

/// The status of a decision of vehicle `ego` that solved `game` with `plan` and published
/// `command` towards `target`; every player's equilibrium rollout is a predicted
/// trajectory, the ego's first.
pub(super) fn decision_status(
    game: &Game,
    plan: &Plan,
    ego: u32,
    command: &EgoCommand,
    target: Target,
    ctx: &Context<'_>,
) -> PlannerStatus {
    let sol = &plan.solution;
    let mut predictions: Vec<PredictedTrajectory> = game
        .agents()
        .iter()
        .enumerate()
        .zip(&sol.profile)
        .map(|((i, a), act)| {
            let traj = game.rollout(i, act);
            PredictedTrajectory {
                id: a.id.0,
                acceleration: act.accel,
                lane_change: lane_code(act.lane),
                dt: ctx.dt,
                x: traj.iter().map(|p| p.x).collect(),
                y: traj.iter().map(|p| p.y).collect(),
                speed: traj.iter().map(|p| p.v).collect(),
                phi: traj.iter().map(|p| p.phi).collect(),
            }
        })
        .collect();
    if let Some(k) = predictions.iter().position(|p| p.id == ego) {
        predictions[..=k].rotate_right(1);
    }
    let (target_lane, route) = match target {
        Target::Lane(lane) => (
            i32::try_from(lane).unwrap_or(PlannerStatus::NO_LANE),
            String::new(),
        ),
        Target::Route(name) => (PlannerStatus::NO_LANE, name),
        Target::None => (PlannerStatus::NO_LANE, String::new()),
    };
    let envelope = plan.envelope.as_ref();
    let gap = sol.optimality_gap();
    PlannerStatus {
        manoeuvre: if envelope.is_some_and(|r| r.minimal_risk) {
            // No action of the game's set was safe: the envelope's last resort, its causes
            // in `envelope_binding_ids` and `envelope_rules`.
            format!("minimal_risk_brake a={:+.1}", plan.action.accel)
        } else {
            manoeuvre_name(&plan.action, ctx.on_route)
        },
        acceleration: command.acceleration,
        steering_angle: command.steering_angle,
        lane_change: lane_code(command.lane),
        solver: ctx.solver.to_string(),
        solver_status: status_name(sol.status).to_string(),
        potential: sol.potential,
        ne_gap: sol.max_ne_gap(),
        num_agents: game.n() as u32,
        iterations: u32::try_from(sol.iterations).unwrap_or(u32::MAX),
        budget_exceeded: sol.status == Status::BudgetExhausted,
        optimality_gap: if gap.is_nan() { f64::INFINITY } else { gap },
        target_lane,
        route,
        envelope_bound: envelope.is_some_and(|r| r.bound),
        envelope_binding_ids: envelope
            .map(|r| r.binding.iter().map(|b| b.by.0).collect())
            .unwrap_or_default(),
        envelope_rules: envelope.map(rule_names).unwrap_or_default(),
        predictions,
        ..Default::default()
    }
}

/// The status of the fallback brake published for `reason`.
pub(super) fn fallback_status(command: &EgoCommand, solver: &str, reason: &str) -> PlannerStatus {
    PlannerStatus {
        manoeuvre: "fallback_brake".into(),
        acceleration: command.acceleration,
        steering_angle: command.steering_angle,
        lane_change: 0,
        solver: solver.to_string(),
        solver_status: "not_run".into(),
        potential: f64::NAN,
        ne_gap: f64::NAN,
        optimality_gap: f64::NAN,
        fallback: true,
        fallback_reason: reason.to_string(),
        target_lane: PlannerStatus::NO_LANE,
        reference_speed: f64::NAN,
        ..Default::default()
    }
}

/// The beliefs about the vehicles in this decision's game, by id.
pub(super) fn belief_messages(d: &Decided) -> Vec<VehicleBelief> {
    d.beliefs
        .iter()
        .filter(|b| d.vehicles.iter().any(|v| v.id == b.id))
        .map(|b| vehicle_belief(b, d.is_predicted(b.id)))
        .collect()
}

/// One belief as its message; `predicted`: whether the decision held the vehicle to its
/// predicted action.
pub fn vehicle_belief(b: &BeliefReport, predicted: bool) -> VehicleBelief {
    let [p, f, c] = b.belief.probabilities;
    VehicleBelief {
        id: b.id.0,
        p_player: p,
        p_follower: f,
        p_constant_speed: c,
        p_predicted_path: b.belief.p_predicted_path,
        most_likely: b.most_likely.name().to_string(),
        desired_speed: b.belief.desired_speed,
        updates: b.belief.updates,
        predicted,
        trusted: b.trusted,
    }
}

/// The envelope's rule names ([`crate::planner::envelope::Rule::name`]), one per binding vehicle.
fn rule_names(r: &Restriction) -> Vec<String> {
    r.binding
        .iter()
        .map(|b| b.rule.name().to_string())
        .collect()
}

/// `keep_lane a=+1.0`, `change_left a=-2.0`, ...; on routes `follow_route a=+1.23`.
pub fn manoeuvre_name(a: &Action, route: bool) -> String {
    if route {
        return format!("follow_route a={:+.2}", a.accel);
    }
    let lane = match a.lane {
        LaneChoice::Left => "change_left",
        LaneChoice::Keep => "keep_lane",
        LaneChoice::Right => "change_right",
    };
    format!("{lane} a={:+.1}", a.accel)
}

/// The name of a solver status on `/planner/status`.
pub fn status_name(s: Status) -> &'static str {
    match s {
        Status::Optimal => "optimal",
        Status::BudgetExhausted => "budget_exhausted",
        Status::Converged => "converged",
        Status::MaxIterations => "max_iterations",
        Status::LocalOptimum => "local_optimum",
    }
}
