//! The scene as a planner sees it: what it knows of each vehicle (itself included) at a
//! decision. The node fills it from messages, the simulator from its world.

use crate::game::{AgentId, BoxDims, Environment, Kinematics, Weights};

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
    /// Its acceleration as observed (m/s^2; None where nothing measures it). At a junction
    /// with rules, a vehicle that must give way is trusted to do so only while it is seen
    /// slowing (the intersection envelope's rule of right of way).
    pub accel: Option<f64>,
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

/// The other vehicles in the order they should join `me`'s game, most relevant first:
///
/// 1. on a highway, the leader and the follower in `me`'s lane, then the leaders and the
///    followers in the lanes next to it (the lanes one decision can reach), nearest gap first;
/// 2. then every other vehicle by time to conflict: the bumper gap along the road over the
///    closing speed (vehicles that are not closing come last), ties by distance and id.
///
/// Straight-line distance alone picks cars two lanes away before `me`'s own leader when the
/// lanes are narrow and the traffic dense; these are the vehicles the game and the envelope
/// need first. At intersections the order is the time to conflict by straight-line distance
/// and the speeds towards each other.
pub fn relevant_first<'a>(
    env: &Environment,
    me: &Observed,
    others: &[&'a Observed],
) -> Vec<&'a Observed> {
    let Environment::Highway(road) = env else {
        return by_time_to_conflict(me, others, |o| {
            let (a, b) = (position(&me.kinematics), position(&o.kinematics));
            (a.0 - b.0).hypot(a.1 - b.1)
        });
    };
    let frenet = |o: &Observed| {
        let (x, y) = position(&o.kinematics);
        road.to_frenet(x, y)
    };
    let f0 = frenet(me);
    let lane = road.lane_of(f0.d);
    let lanes = road.lanes() as i64;
    // (lane offset from me, ahead) -> the nearest such vehicle and its bumper gap.
    let mut neighbours: Vec<(f64, &'a Observed)> = Vec::new();
    for dl in [0, -1, 1] {
        let l = lane + dl;
        if !(0..lanes).contains(&l) {
            continue;
        }
        for ahead in [true, false] {
            let nearest = others
                .iter()
                .filter_map(|o| {
                    let f = frenet(o);
                    let along = f.s - f0.s;
                    (road.lane_of(f.d) == l && (along >= 0.0) == ahead)
                        .then(|| (along.abs() - 0.5 * (o.dims.length + me.dims.length), *o))
                })
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.id.cmp(&b.1.id)));
            if let Some((gap, o)) = nearest {
                // Own lane first (its gaps count as shorter than any other lane's).
                let rank = if dl == 0 { f64::NEG_INFINITY } else { gap };
                neighbours.push((rank, o));
            }
        }
    }
    // Stable: own leader, own follower, then the next lanes' by gap.
    neighbours.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<&'a Observed> = neighbours.into_iter().map(|(_, o)| o).collect();
    let rest: Vec<&'a Observed> = others
        .iter()
        .copied()
        .filter(|o| !out.iter().any(|n| n.id == o.id))
        .collect();
    out.extend(by_time_to_conflict(me, &rest, |o| {
        (frenet(o).s - f0.s).abs() - 0.5 * (o.dims.length + me.dims.length)
    }));
    out
}

/// `others` by time to conflict with `me`: `gap(o)` (m) over the speed at which `me` and `o`
/// close in on each other (not closing: after every closing one), ties by gap and id.
fn by_time_to_conflict<'a>(
    me: &Observed,
    others: &[&'a Observed],
    gap: impl Fn(&Observed) -> f64,
) -> Vec<&'a Observed> {
    let p0 = position(&me.kinematics);
    let v0 = velocity(&me.kinematics);
    let mut keyed: Vec<(f64, f64, AgentId, &'a Observed)> = others
        .iter()
        .map(|o| {
            let p = position(&o.kinematics);
            let v = velocity(&o.kinematics);
            let (dx, dy) = (p.0 - p0.0, p.1 - p0.1);
            let dist = dx.hypot(dy).max(1e-9);
            // Closing speed: the relative velocity towards each other along the line of sight.
            let closing = ((v0.0 - v.0) * dx + (v0.1 - v.1) * dy) / dist;
            let g = gap(o).max(0.0);
            let ttc = if g == 0.0 {
                0.0
            } else if closing > 1e-9 {
                g / closing
            } else {
                f64::INFINITY
            };
            (ttc, g, o.id, *o)
        })
        .collect();
    keyed.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then(a.1.total_cmp(&b.1))
            .then(a.2.cmp(&b.2))
    });
    keyed.into_iter().map(|(.., o)| o).collect()
}

/// Velocity (x, y) of an observed vehicle, m/s.
fn velocity(k: &Kinematics) -> (f64, f64) {
    match k {
        Kinematics::Highway(s) => {
            let v = s.velocity();
            (v.x, v.y)
        }
        Kinematics::Route { route, s, v } => {
            let dir = route.path.pose_and_direction(*s).1;
            (dir.x * v, dir.y * v)
        }
    }
}
