//! The scene as a planner sees it: what it knows of each vehicle (itself included) at a
//! decision. The node fills it from messages, the simulator from its world.

use crate::game::{AgentId, BoxDims, Kinematics, Weights};

/// What a planner knows about one vehicle (itself included).
#[derive(Debug, Clone, PartialEq)]
pub struct Observed {
    pub id: AgentId,
    /// Current state: bicycle state on a highway, station and speed on an intersection route.
    pub kinematics: Kinematics,
    /// Desired speed assumed for this vehicle, m/s.
    pub desired_speed: f64,
    /// Cost weights assumed for this vehicle.
    pub weights: Weights,
    /// Footprint (the vehicle's own length and width; defaults only where none is known).
    pub dims: BoxDims,
    /// Its observed behaviour has shown it to play the game: the decision core's beliefs
    /// make *player* its most likely kind, firmly (`beliefs::Belief::trusted`).
    /// Only then may the safety envelope assume it responds to the others
    /// (`envelope::EnvelopeParams::players_accel_time`). Always false
    /// without tracks and beliefs (the world's and the node's raw observations).
    pub believed_player: bool,
}

/// Position (x, y) of an observed vehicle.
pub fn position(k: &Kinematics) -> (f64, f64) {
    match k {
        Kinematics::Highway(s) => (s.x, s.y),
        Kinematics::Route { route, s, .. } => {
            let p = route.path.pose(*s);
            (p.x, p.y)
        }
    }
}

/// The vehicles that may join a game around `origin` (x, y in m): within `range` m of it
/// (`range <= 0`: at any distance), nearest first (ties by id, so every decider that sees the
/// same traffic picks the same players), at most `max`. `locate` gives a vehicle's position
/// and id.
pub fn nearest_first<'a, T: 'a>(
    origin: (f64, f64),
    vehicles: impl IntoIterator<Item = &'a T>,
    locate: impl Fn(&T) -> (f64, f64, u32),
    range: f64,
    max: usize,
) -> Vec<&'a T> {
    let mut near: Vec<(f64, u32, &T)> = vehicles
        .into_iter()
        .map(|v| {
            let (x, y, id) = locate(v);
            ((x - origin.0).hypot(y - origin.1), id, v)
        })
        .filter(|(d, _, _)| range <= 0.0 || *d <= range)
        .collect();
    near.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    near.truncate(max);
    near.into_iter().map(|(_, _, v)| v).collect()
}
