//! PCCA (the CBF baseline): when every vehicle runs it (all adhere to the barrier
//! constraints), two-vehicle conflicts end without collision; its QP respects the bounds.

use pgame::baselines::pcca::{centralized_qp, Pcca, PccaParams, RouteVehicle};
use pgame::game::advance_1d;
use pgame::road::Intersection;
use pgame::road::{BoxDims, OrientedBox};
use std::sync::Arc;

fn ix() -> Arc<Intersection> {
    Arc::new(Intersection::new((0.0, 0.0), 5.0, 40.0, 40.0, 2.5).unwrap())
}

/// Closed loop of vehicles that all run PCCA, each observing the others' accelerations from
/// their speed changes over the last control period. Returns the smallest centre distance and
/// whether two 4.5 m x 2 m bodies ever overlapped (the simulator's collision test).
fn all_pcca(
    ix: &Arc<Intersection>,
    mut cars: Vec<RouteVehicle>,
    period: f64,
    seconds: f64,
) -> (f64, bool) {
    let params = PccaParams::default();
    let mut hosts: Vec<Pcca> = cars
        .iter()
        .map(|c| Pcca::new(params, ix.clone(), c.id).unwrap())
        .collect();
    let mut prev_v: Option<Vec<f64>> = None;
    let mut min_d = f64::INFINITY;
    let mut collided = false;
    let body = |p: &pgame::road::PathPose| OrientedBox {
        x: p.x,
        y: p.y,
        heading: p.heading,
        dims: BoxDims::default(),
    };
    let steps = (seconds / period).round() as usize;
    for _ in 0..steps {
        let observed: Vec<Option<f64>> = match &prev_v {
            None => vec![None; cars.len()],
            Some(pv) => cars
                .iter()
                .zip(pv)
                .map(|(c, v)| Some((c.v - v) / period))
                .collect(),
        };
        let accels: Vec<f64> = hosts
            .iter_mut()
            .map(|h| {
                let d = h.decide(&cars, &observed).unwrap();
                assert!(d.accel >= params.accel_min && d.accel <= params.accel_max);
                d.accel
            })
            .collect();
        prev_v = Some(cars.iter().map(|c| c.v).collect());
        for (c, a) in cars.iter_mut().zip(&accels) {
            (c.s, c.v) = advance_1d(c.s, c.v, *a, period);
        }
        for i in 0..cars.len() {
            for j in (i + 1)..cars.len() {
                let (p, q) = (
                    cars[i].route.path.pose(cars[i].s),
                    cars[j].route.path.pose(cars[j].s),
                );
                min_d = min_d.min((p.x - q.x).hypot(p.y - q.y));
                collided |= body(&p).overlaps(&body(&q));
            }
        }
    }
    (min_d, collided)
}

fn car(ix: &Intersection, id: u32, route: &str, dist_to_box: f64, v: f64) -> RouteVehicle {
    let r = ix.route_by_name(route).unwrap();
    RouteVehicle {
        id,
        s: r.box_entry - dist_to_box,
        route: r,
        v,
        desired_speed: 5.0,
    }
}

#[test]
fn two_vehicle_conflicts_end_without_collision_when_all_run_pcca() {
    let ix = ix();
    let mut cases = 0;
    for other in [
        "west_straight",
        "east_straight",
        "north_left",
        "east_left",
        "west_left",
    ] {
        for d_ego in [8.0, 15.0, 22.0, 30.0] {
            for d_other in [8.0, 12.0, 15.0, 18.0, 22.0, 30.0] {
                let cars = vec![
                    car(&ix, 1, "south_straight", d_ego, 5.0),
                    car(&ix, 2, other, d_other, 5.0),
                ];
                let (min_d, collided) = all_pcca(&ix, cars, 0.05, 14.0);
                assert!(
                    !collided,
                    "{other}: ego {d_ego} m, other {d_other} m from the box: collision (min centre distance {min_d:.2} m)"
                );
                cases += 1;
            }
        }
    }
    // Same-lane follower faster than its leader.
    let cars = vec![
        car(&ix, 1, "south_straight", 20.0, 6.0),
        car(&ix, 2, "south_left", 10.0, 2.0),
    ];
    assert!(!all_pcca(&ix, cars, 0.05, 14.0).1);
    assert_eq!(cases, 120);
}

#[test]
fn qp_respects_the_bounds_even_when_the_barrier_cannot_hold() {
    let ix = ix();
    let p = PccaParams::default();
    // Two vehicles 3 m from the centre, closing at 8 m/s: no bounded input satisfies the
    // barrier, so the slack takes the rest and the inputs stay inside [-3, 3].
    for (da, db, va, vb) in [
        (3.0, 3.0, 8.0, 8.0),
        (10.0, 9.0, 6.0, 7.0),
        (30.0, 30.0, 5.0, 5.0),
    ] {
        let cars = vec![
            car(&ix, 1, "south_straight", da, va),
            car(&ix, 2, "west_straight", db, vb),
            car(&ix, 3, "north_left", db + 2.0, vb),
        ];
        for offsets in [[0.0, 0.0, 0.0], [0.0, 6.0, -6.0]] {
            let qp = centralized_qp(&p, &ix, &cars, &offsets).unwrap();
            assert_eq!(qp.inputs.len(), 3);
            for u in &qp.inputs {
                assert!(
                    *u >= p.accel_min - 1e-6 && *u <= p.accel_max + 1e-6,
                    "input {u} outside the bounds"
                );
            }
            assert!(qp.slacks.iter().all(|s| *s >= 0.0));
        }
    }
    // Far apart: the barrier is inactive and every vehicle gets its nominal input.
    let cars = vec![
        car(&ix, 1, "south_straight", 38.0, 3.0),
        car(&ix, 2, "west_straight", 5.0, 5.0),
    ];
    let qp = centralized_qp(&p, &ix, &cars, &[0.0, 0.0]).unwrap();
    let nominal = (p.speed_gain * (5.0 - 3.0)).min(p.accel_max);
    assert!((qp.inputs[0] - nominal).abs() < 1e-4, "{:?}", qp.inputs);
    assert!(qp.inputs[1].abs() < 1e-4, "{:?}", qp.inputs);
}

#[test]
fn corrector_learns_that_a_vehicle_ignores_the_barrier() {
    let ix = ix();
    let mut host = Pcca::new(PccaParams::default(), ix.clone(), 1).unwrap();
    let mut cars = vec![
        car(&ix, 1, "south_straight", 6.0, 5.0),
        car(&ix, 2, "west_straight", 6.0, 5.0),
    ];
    let mut observed = vec![None, None];
    let mut predicted_other = Vec::new();
    for _ in 0..10 {
        let d = host.decide(&cars, &observed).unwrap();
        predicted_other.push(d.qp.inputs[1]);
        let (s, v) = advance_1d(cars[0].s, cars[0].v, d.accel, 0.1);
        cars[0].s = s;
        cars[0].v = v;
        cars[1].s += cars[1].v * 0.1; // constant speed: ignores the barrier
        observed = vec![None, Some(0.0)];
    }
    // The other was predicted to help (brake or accelerate); the corrector now carries the
    // difference between what it did (0) and what was predicted.
    assert!(predicted_other[9].abs() > 0.1, "{predicted_other:?}");
    assert!(
        (host.correction(2) + predicted_other[8]).abs() < 1e-9,
        "e = observed - predicted at the previous decision"
    );
    assert!(Pcca::new(
        PccaParams {
            lambda: -1.0,
            ..Default::default()
        },
        ix,
        1
    )
    .is_err());
}
