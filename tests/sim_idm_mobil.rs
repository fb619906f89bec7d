//! The highway IDM/MOBIL behaviour against the models' own formulas (Treiber et al. 2000,
//! Kesting et al. 2007).

use pgame::game::Environment;
use pgame::sim::traffic::{idm_mobil_decide, IdmMobilParams, IdmModel, Leader};
use pgame::sim::{Motion, Scenario, World};
use pgame::vehicle::LaneChoice;

fn world(lanes: usize, vehicles: &str) -> World {
    let text = format!(
        "name: t\nduration: 60.0\nroad:\n  highway:\n    lanes: {lanes}\n    lane_width: 5.0\n    \
         segments:\n      - {{length: 5000.0, curvature: 0.0}}\nvehicles:\n{vehicles}"
    );
    Scenario::parse(&text)
        .expect("valid scenario")
        .build_world(Default::default())
        .expect("world")
}

fn frenet(w: &World, i: usize) -> (f64, f64) {
    let Environment::Highway(road) = w.env() else {
        panic!("highway")
    };
    let p = w.vehicles()[i].pose();
    let f = road.to_frenet(p.x, p.y);
    (f.s, f.d)
}

#[test]
fn free_road_acceleration_is_the_idm_formula() {
    let w = world(
        3,
        "  - {id: 1, lane: 2, s: 0.0, speed: 20.0, desired_speed: 30.0, behaviour: idm_mobil}\n",
    );
    let p = IdmMobilParams::car();
    let a = idm_mobil_decide(&w, 0, &p);
    let expected = 0.73 * (1.0 - (20.0_f64 / 30.0).powi(4));
    assert!(
        (a.accel - expected).abs() < 1e-12,
        "{} vs {expected}",
        a.accel
    );
    assert_eq!(a.lane, LaneChoice::Keep);
}

#[test]
fn idm_braking_term_uses_the_gap_between_bumpers() {
    // A 12 m truck 30 m ahead (centres): the gap is 30 - (4.5 + 12) / 2 = 21.75 m.
    let w = world(
        1,
        "  - {id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 30.0, behaviour: idm_mobil}\n  \
         - {id: 2, lane: 1, s: 30.0, speed: 22.0, desired_speed: 22.0, behaviour: constant_speed, size: {length: 12.0, width: 2.5}}\n",
    );
    let a = idm_mobil_decide(&w, 0, &IdmMobilParams::car());
    let m = IdmModel::treiber2000_car();
    let s_star = 2.0 + 25.0 * 1.6 + 25.0 * 3.0 / (2.0 * (0.73_f64 * 1.67).sqrt());
    let expected = 0.73 * (1.0 - (25.0_f64 / 30.0).powi(4) - (s_star / 21.75).powi(2));
    let model = m.accel(
        25.0,
        30.0,
        Some(Leader {
            gap: 21.75,
            speed: 22.0,
        }),
    );
    assert!((model - expected).abs() < 1e-12);
    assert!((a.accel - expected.max(-9.0)).abs() < 1e-9, "{}", a.accel);
}

#[test]
fn follower_settles_at_the_idm_equilibrium_gap() {
    // One lane, so nobody can pass: the follower ends at s_e(20) behind the 20 m/s leader.
    let mut w = world(
        1,
        "  - {id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 30.0, behaviour: idm_mobil}\n  \
         - {id: 2, lane: 1, s: 120.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}\n",
    );
    w.run((180.0 / 0.05) as u64).expect("runs");
    let gap = frenet(&w, 1).0 - frenet(&w, 0).0 - 4.5;
    let expected = IdmModel::treiber2000_car()
        .equilibrium_gap(20.0, 30.0)
        .expect("below the desired speed");
    // (2 + 20 * 1.6) / sqrt(1 - (2/3)^4) = 37.95 m
    assert!((expected - 37.954).abs() < 1e-2, "{expected}");
    assert!((gap - expected).abs() < 0.3, "gap {gap} vs {expected}");
    assert!((w.vehicles()[0].speed() - 20.0).abs() < 0.05);
}

const SLOW_TRUCK: &str = "  - {id: 1, lane: 1, s: 0.0, speed: 28.0, desired_speed: 30.0, behaviour: idm_mobil}\n  \
     - {id: 2, lane: 1, s: 80.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed, size: {length: 12.0, width: 2.5}}\n";

#[test]
fn mobil_passes_a_slow_truck_when_the_gap_is_safe() {
    let mut w = world(3, SLOW_TRUCK);
    let a = idm_mobil_decide(&w, 0, &IdmMobilParams::car());
    assert_eq!(a.lane, LaneChoice::Left);
    // The change completes into lane 2 only (one change at a time), and the car passes.
    let mut seen_change_under_way = false;
    for _ in 0..(40.0 / 0.05) as u64 {
        let rec = w.step().expect("step");
        assert!(rec.collisions.is_empty());
        if let Motion::Highway { driver, .. } = &w.vehicles()[0].motion {
            assert!(driver.target_lane <= 1, "never beyond the adjacent lane");
            seen_change_under_way |= driver.changing != 0;
        }
    }
    assert!(seen_change_under_way);
    let (s_car, d_car) = frenet(&w, 0);
    assert!((d_car - 7.5).abs() < 0.3, "centred in lane 2, d = {d_car}");
    assert!(s_car > frenet(&w, 1).0, "passed the truck");
}

#[test]
fn mobil_refuses_when_the_new_follower_would_brake_harder_than_b_safe() {
    let fast_follower =
        "  - {id: 3, lane: 2, s: -8.0, speed: 33.0, desired_speed: 33.0, behaviour: idm_mobil}\n";
    let w = world(2, &format!("{SLOW_TRUCK}{fast_follower}"));
    // The follower's IDM acceleration behind the changer would be below -b_safe = -4 m/s^2.
    let imposed = IdmModel::treiber2000_car().accel(
        33.0,
        33.0,
        Some(Leader {
            gap: 8.0 - 4.5,
            speed: 28.0,
        }),
    );
    assert!(imposed < -4.0, "{imposed}");
    let a = idm_mobil_decide(&w, 0, &IdmMobilParams::car());
    assert_eq!(a.lane, LaneChoice::Keep);
    // With a follower far enough back, the same change is taken.
    let far = fast_follower.replace("s: -8.0", "s: -150.0");
    let w = world(2, &format!("{SLOW_TRUCK}{far}"));
    assert_eq!(
        idm_mobil_decide(&w, 0, &IdmMobilParams::car()).lane,
        LaneChoice::Left
    );
}

#[test]
fn a_vehicle_can_carry_its_own_idm_mobil_parameters() {
    let w = world(
        3,
        "  - {id: 1, lane: 1, s: 0.0, speed: 20.0, desired_speed: 22.0, behaviour: idm_mobil, \
         idm_mobil: {idm: {max_accel: 0.3, comfort_decel: 2.0, time_headway: 2.0}}}\n",
    );
    let mut w = w;
    let rec = w.step().expect("step");
    let expected = 0.3 * (1.0 - (20.0_f64 / 22.0).powi(4));
    assert!((rec.vehicles[0].accel - expected).abs() < 1e-12);
    let bad = "name: t\nroad: {highway: {}}\nvehicles:\n  - {id: 1, lane: 1, s: 0.0, speed: 20.0, \
               desired_speed: 22.0, behaviour: idm_mobil, idm_mobil: {idm: {max_accel: -1.0}}}\n";
    let err = Scenario::parse(bad).unwrap_err().to_string();
    assert!(err.contains("idm_mobil.idm.max_accel"), "{err}");
}

#[test]
fn two_drivers_do_not_merge_side_by_side_into_the_middle_lane() {
    // Both are stuck behind slow trucks in the outer lanes with the middle lane free: each
    // alone would change, but not into the same gap beside the other.
    let pair = |s3: f64| {
        world(
            3,
            &format!(
                "  - {{id: 1, lane: 1, s: 0.0, speed: 28.0, desired_speed: 30.0, behaviour: idm_mobil}}\n  \
                 - {{id: 2, lane: 1, s: 80.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}}\n  \
                 - {{id: 3, lane: 3, s: {s3}, speed: 28.0, desired_speed: 30.0, behaviour: idm_mobil}}\n  \
                 - {{id: 4, lane: 3, s: {}, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}}\n",
                s3 + 80.0
            ),
        )
    };
    let p = IdmMobilParams::car();
    let w = pair(2.0);
    assert_eq!(idm_mobil_decide(&w, 0, &p).lane, LaneChoice::Keep);
    assert_eq!(idm_mobil_decide(&w, 2, &p).lane, LaneChoice::Keep);
    // Far apart, each goes.
    let w = pair(300.0);
    assert_eq!(idm_mobil_decide(&w, 0, &p).lane, LaneChoice::Left);
    assert_eq!(idm_mobil_decide(&w, 2, &p).lane, LaneChoice::Right);
}

/// A 3-lane road whose rightmost lane is an acceleration lane from 50 m to 300 m.
fn world_with_ramp(vehicles: &str) -> World {
    let text = format!(
        "name: t\nduration: 60.0\nroad:\n  highway:\n    lanes: 3\n    lane_width: 5.0\n    \
         segments:\n      - {{length: 5000.0, curvature: 0.0}}\n    \
         lane_extents:\n      - {{lane: 0, from: 50.0, to: 300.0}}\nvehicles:\n{vehicles}"
    );
    Scenario::parse(&text)
        .expect("valid scenario")
        .build_world(Default::default())
        .expect("world")
}

#[test]
fn a_driver_leaves_a_lane_that_ends_and_never_drives_past_its_end() {
    // Alone on the acceleration lane (no incentive to change but the lane's end), then with
    // a car beside it in lane 2 that it must let pass.
    for vehicles in [
        "  - {id: 1, lane: 1, s: 60.0, speed: 20.0, desired_speed: 30.0, behaviour: idm_mobil}\n",
        "  - {id: 1, lane: 1, s: 60.0, speed: 20.0, desired_speed: 30.0, behaviour: idm_mobil}\n  \
         - {id: 2, lane: 2, s: 60.0, speed: 20.0, desired_speed: 20.0, behaviour: constant_speed}\n",
    ] {
        let mut w = world_with_ramp(vehicles);
        let mut left_at = None;
        for _ in 0..(30.0 / 0.05) as u64 {
            let rec = w.step().expect("step");
            assert!(rec.collisions.is_empty(), "{vehicles}");
            let (s, d) = frenet(&w, 0);
            assert!(
                d > 5.0 - 1.0 || s + 2.25 <= 300.0 + 0.5,
                "{vehicles}: in the ended lane at s {s}, d {d}"
            );
            if left_at.is_none() && d - 1.0 >= 5.0 {
                left_at = Some(s);
            }
            assert!(!rec.vehicles[0].off_road, "{vehicles}: off the road at s {s}, d {d}");
        }
        assert!(left_at.is_some_and(|s| s < 300.0), "{vehicles}: left at {left_at:?}");
    }
    // Nobody moves into a lane that ends ahead: a car in lane 2 keeps out of the ramp's lane
    // however slow its leader (MOBIL's keep-right bias would otherwise take it there).
    let mut w = world_with_ramp(
        "  - {id: 1, lane: 2, s: 60.0, speed: 25.0, desired_speed: 30.0, behaviour: idm_mobil}\n  \
         - {id: 2, lane: 2, s: 90.0, speed: 10.0, desired_speed: 10.0, behaviour: constant_speed}\n  \
         - {id: 3, lane: 3, s: 75.0, speed: 10.0, desired_speed: 10.0, behaviour: constant_speed}\n",
    );
    for _ in 0..(10.0 / 0.05) as u64 {
        w.step().expect("step");
        let (_, d) = frenet(&w, 0);
        assert!(d > 5.0 - 1.0, "entered the ending lane: d {d}");
    }
}
