//! The planner's outputs in the ecosystem's messages: the decision's plan as an
//! `autoware_planning_msgs/Trajectory` and each command as an `autoware_control_msgs/Control`.

use crate::planner::control::PathPoint;
use crate::ros::msgs::{AckermannDriveStamped, Duration, Header, Point, Pose, Quaternion};
use crate::ros::planner::EgoPlan;

use super::wire::{Control, Lateral, Longitudinal, Trajectory, TrajectoryPoint};

fn duration(secs: f64) -> Duration {
    let ns = (secs.max(0.0) * 1e9).round() as i64;
    Duration {
        sec: (ns / 1_000_000_000).min(i64::from(i32::MAX)) as i32,
        nanosec: (ns % 1_000_000_000) as u32,
    }
}

/// The decision's plan as a `Trajectory`: one point per point of `/planner/path` (the same
/// poses), `time_from_start` its planned time, `longitudinal_velocity_mps` its planned
/// speed, `acceleration_mps2` the acceleration the plan applies from it (the first point's is
/// the decision's command, `acceleration`), `heading_rate_rps` the heading's change to
/// the next point. Lateral velocity and wheel angles are not planned (0).
pub fn trajectory_message(header: &Header, plan: &EgoPlan, acceleration: f64) -> Trajectory {
    let p = &plan.path;
    let points = p
        .iter()
        .enumerate()
        .map(|(k, pt)| {
            let next: Option<&PathPoint> = p.get(k + 1);
            let dt = next.map_or(0.0, |n| n.t - pt.t);
            let (accel, heading_rate) = match next {
                _ if k == 0 => (
                    acceleration,
                    next.filter(|_| dt > 0.0)
                        .map_or(0.0, |n| wrap(n.heading - pt.heading) / dt),
                ),
                Some(n) if dt > 0.0 => (
                    plan.acceleration_at(pt.v, dt),
                    wrap(n.heading - pt.heading) / dt,
                ),
                // The last point: the acceleration held, no turn beyond the plan.
                _ => (plan.acceleration_at(pt.v, 0.0), 0.0),
            };
            TrajectoryPoint {
                time_from_start: duration(pt.t),
                pose: Pose {
                    position: Point {
                        x: pt.x,
                        y: pt.y,
                        z: 0.0,
                    },
                    orientation: Quaternion::from_yaw(pt.heading),
                },
                longitudinal_velocity_mps: pt.v as f32,
                lateral_velocity_mps: 0.0,
                acceleration_mps2: accel as f32,
                heading_rate_rps: heading_rate as f32,
                front_wheel_angle_rad: 0.0,
                rear_wheel_angle_rad: 0.0,
            }
        })
        .collect();
    Trajectory {
        header: header.clone(),
        points,
    }
}

/// \[s\] the spacing of the points that carry a fallback's braking on to standstill.
pub const STOP_STEP: f64 = 0.5;

/// The fallback's braking plan as a `Trajectory` that ends at standstill: the plan's points
/// up to the first whose planned speed is 0 and, when the plan ends still moving (it spans
/// the game's horizon), points every [`STOP_STEP`] straight on along its last heading,
/// braking at the plan's deceleration, to the point where the speed reaches 0. That last
/// point has speed 0 and acceleration 0: a stop point, so that a controller tracking the
/// trajectory halts the vehicle even if no newer trajectory comes. Without a usable ego
/// state the plan has no point to start from and the trajectory stays empty (the command
/// still brakes).
pub fn stopping_trajectory_message(
    header: &Header,
    plan: &EgoPlan,
    acceleration: f64,
) -> Trajectory {
    let mut path: Vec<PathPoint> = Vec::with_capacity(plan.path.len());
    for pt in &plan.path {
        path.push(*pt);
        if pt.v <= 1e-6 {
            break;
        }
    }
    let decel = -plan.acceleration;
    if let Some(last) = path.last().copied() {
        if last.v > 1e-6 && decel > 0.0 && decel.is_finite() {
            let t_stop = last.v / decel;
            let (c, s) = (last.heading.cos(), last.heading.sin());
            let steps = (t_stop / STOP_STEP).ceil() as usize;
            for k in 1..=steps {
                let dt = (k as f64 * STOP_STEP).min(t_stop);
                let d = last.v * dt - 0.5 * decel * dt * dt;
                path.push(PathPoint {
                    x: last.x + c * d,
                    y: last.y + s * d,
                    heading: last.heading,
                    v: (last.v - decel * dt).max(0.0),
                    t: last.t + dt,
                });
            }
        }
    }
    let stopping = EgoPlan {
        path,
        ..plan.clone()
    };
    let mut tr = trajectory_message(header, &stopping, acceleration);
    if let Some(stop) = tr.points.last_mut() {
        if stop.longitudinal_velocity_mps.abs() < 1e-3 {
            stop.longitudinal_velocity_mps = 0.0;
            stop.acceleration_mps2 = 0.0;
        }
    }
    tr
}

/// An angle difference in (-pi, pi].
fn wrap(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let r = a.rem_euclid(two_pi);
    if r > std::f64::consts::PI {
        r - two_pi
    } else {
        r
    }
}

/// A command as a `Control`: the steering tire angle and the speed and acceleration of
/// the `/ego/command` it mirrors, stamped alike.
pub fn control_message(cmd: &AckermannDriveStamped) -> Control {
    let stamp = cmd.header.stamp;
    Control {
        stamp,
        control_time: stamp,
        lateral: Lateral {
            stamp,
            control_time: stamp,
            steering_tire_angle: cmd.drive.steering_angle,
            steering_tire_rotation_rate: 0.0,
            is_defined_steering_tire_rotation_rate: false,
        },
        longitudinal: Longitudinal {
            stamp,
            control_time: stamp,
            velocity: cmd.drive.speed,
            acceleration: cmd.drive.acceleration,
            jerk: 0.0,
            is_defined_acceleration: true,
            is_defined_jerk: false,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::msgs::Time;
    use crate::vehicle::LaneChoice;

    #[test]
    fn points_follow_the_path_and_start_with_the_command() {
        let path: Vec<PathPoint> = (0..5)
            .map(|k| {
                let t = 0.1 * k as f64;
                PathPoint {
                    x: 20.0 * t,
                    y: 2.5,
                    heading: 0.01 * k as f64,
                    v: 20.0 + t,
                    t,
                }
            })
            .collect();
        let plan = EgoPlan {
            path,
            acceleration: 1.0,
            lane: LaneChoice::Keep,
            speed_cap: None,
        };
        let h = Header::new(Time { sec: 5, nanosec: 0 }, "road");
        let tr = trajectory_message(&h, &plan, 1.0);
        assert_eq!(tr.points.len(), 5);
        assert_eq!(tr.header, h);
        let p1 = &tr.points[1];
        assert_eq!(
            (p1.time_from_start.sec, p1.time_from_start.nanosec),
            (0, 100_000_000)
        );
        assert_eq!(p1.pose.position.x, 2.0);
        assert_eq!(p1.longitudinal_velocity_mps, 20.1);
        assert_eq!(tr.points[0].acceleration_mps2, 1.0);
        assert!((p1.heading_rate_rps - 0.1).abs() < 1e-5);
        assert_eq!(tr.points[4].heading_rate_rps, 0.0);
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        let empty = EgoPlan {
            path: Vec::new(),
            ..plan
        };
        assert!(trajectory_message(&h, &empty, -3.0).points.is_empty());
    }

    /// A fallback braking at 3 m/s^2 from 25 m/s whose plan spans 4 s: the trajectory goes
    /// on to the stop, 104.2 m and 8.3 s from the start, and ends with a stop point.
    #[test]
    fn a_fallback_trajectory_ends_at_standstill() {
        let path: Vec<PathPoint> = (0..=40)
            .map(|k| {
                let t = 0.1 * k as f64;
                PathPoint {
                    x: 25.0 * t - 1.5 * t * t,
                    y: 7.5,
                    heading: 0.0,
                    v: 25.0 - 3.0 * t,
                    t,
                }
            })
            .collect();
        let plan = EgoPlan {
            path,
            acceleration: -3.0,
            lane: LaneChoice::Keep,
            speed_cap: None,
        };
        let h = Header::new(Time { sec: 5, nanosec: 0 }, "road");
        let tr = stopping_trajectory_message(&h, &plan, -3.0);
        let stop = tr.points.last().expect("points");
        assert_eq!(
            (stop.longitudinal_velocity_mps, stop.acceleration_mps2),
            (0.0, 0.0)
        );
        let d_stop = 25.0 * 25.0 / (2.0 * 3.0);
        assert!((stop.pose.position.x - d_stop).abs() < 1e-6, "{stop:?}");
        let t = |p: &TrajectoryPoint| {
            p.time_from_start.sec as f64 + 1e-9 * p.time_from_start.nanosec as f64
        };
        assert!((t(stop) - 25.0 / 3.0).abs() < 1e-6);
        for w in tr.points.windows(2) {
            assert!(t(&w[1]) > t(&w[0]));
            assert!(w[1].longitudinal_velocity_mps <= w[0].longitudinal_velocity_mps);
            assert!(w[1].pose.position.x >= w[0].pose.position.x);
        }
        assert_eq!(tr.points[0].acceleration_mps2, -3.0);
        // The plan's own points come first, unchanged.
        let plain = trajectory_message(&h, &plan, -3.0);
        assert_eq!(tr.points[..40], plain.points[..40]);
        // A plan that already stops is cut at its stop; an empty one stays empty.
        let mut stopped = plan.clone();
        for p in &mut stopped.path[20..] {
            p.v = 0.0;
        }
        let tr = stopping_trajectory_message(&h, &stopped, -3.0);
        assert_eq!(tr.points.len(), 21);
        let empty = EgoPlan {
            path: Vec::new(),
            ..plan
        };
        assert!(stopping_trajectory_message(&h, &empty, -3.0)
            .points
            .is_empty());
    }
}
