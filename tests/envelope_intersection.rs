//! The intersection safety envelope (RSS at crossings and in shared lanes), on scenes of the
//! study's intersection (lane width 4 m, 40 m approaches, conflict distance 3 m).

use pgame::game::{Action, ActionSpace, AgentId, BoxDims, GameConfig, Kinematics, Weights};
use pgame::planner::envelope::intersection::{arrival_interval, proper_response, restrict};
use pgame::planner::envelope::{EnvelopeParams, Rule};
use pgame::road::{Intersection, Route};
use pgame::sim::{Observed, OrientedBox};
use proptest::prelude::*;
use std::sync::Arc;

fn ix() -> Intersection {
    Intersection::new((0.0, 0.0), 4.0, 40.0, 40.0, 3.0).unwrap()
}

fn car(ix: &Intersection, id: u32, route: &str, s: f64, v: f64) -> Observed {
    Observed {
        id: AgentId(id),
        kinematics: Kinematics::Route {
            route: ix.route_by_name(route).unwrap(),
            s,
            v,
        },
        desired_speed: 5.0,
        weights: Weights::default(),
        dims: BoxDims::default(),
        believed_player: false,
        accel: None,
    }
}

/// The footprint `dims` with its centre at station `s` of route `r`.
fn boxed(r: &Route, s: f64, dims: BoxDims) -> OrientedBox {
    let q = r.path.pose(s);
    OrientedBox {
        x: q.x,
        y: q.y,
        heading: q.heading,
        dims,
    }
}

fn finite() -> ActionSpace {
    ActionSpace::accelerations(&[-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0])
}

fn accels(space: &ActionSpace) -> Vec<f64> {
    match space {
        ActionSpace::Finite(a) => a.iter().map(|x| x.accel).collect(),
        ActionSpace::Interval { lo, hi } => {
            (0..=8).map(|k| lo + (hi - lo) * k as f64 / 8.0).collect()
        }
    }
}

/// The independent check: simulate the ego at 0.05 s (hold `a` for the response time, then
/// accelerate at `ego_max_accel` until a switch time on a 0.5 s grid, then brake at
/// `ego_brake`: every "go, then stop" plan, pure braking included) against every position
/// each other vehicle can reach by then (between braking at `others_max_brake` and
/// accelerating at `others_max_accel` from now, sampled every 0.2 m), with the true
/// footprints. Safe iff one plan never touches any reachable position of any vehicle.
fn independently_safe(me: &Observed, others: &[Observed], a: f64, p: &EnvelopeParams) -> bool {
    independently_safe_capped(me, others, a, p, None)
}

/// [`independently_safe`] for an ego whose positive accelerations stop at `cap` (m/s): its
/// strategies saturate at the desired speed (`GameConfig::saturate_at_desired`), the held
/// action and every "go" alike.
fn independently_safe_capped(
    me: &Observed,
    others: &[Observed],
    a: f64,
    p: &EnvelopeParams,
    cap: Option<f64>,
) -> bool {
    let Kinematics::Route { route, s, v } = &me.kinematics else {
        unreachable!()
    };
    let (hold, dt, horizon) = (p.response_time.max(0.5), 0.05, 10.0);
    // Each other's footprints every 0.2 m along its route (and 60 m beyond its end).
    let tracks: Vec<(&Observed, f64, f64, EnvelopeParams, Vec<OrientedBox>)> = others
        .iter()
        .map(|o| {
            let Kinematics::Route {
                route: ro,
                s: so,
                v: vo,
            } = &o.kinematics
            else {
                unreachable!()
            };
            let n = ((ro.path.length() + 60.0) / 0.2) as usize;
            let boxes = (0..=n).map(|k| boxed(ro, k as f64 * 0.2, o.dims)).collect();
            (o, *so, *vo, p.for_vehicle(o), boxes)
        })
        .collect();
    let switches = (0..=((horizon - hold) / 0.5) as usize).map(|k| hold + k as f64 * 0.5);
    switches.into_iter().any(|switch| {
        let (mut se, mut ve) = (*s, *v);
        // Time as a step count: summing 0.05 s steps would hold the action one step too
        // long (ten of them add up to just under 0.5 s).
        let (hold_steps, switch_steps) =
            ((hold / dt).round() as usize, (switch / dt).round() as usize);
        for step in 0..(horizon / dt).round() as usize {
            let acc = if step < hold_steps {
                a
            } else if step < switch_steps {
                p.ego_max_accel
            } else {
                -p.ego_brake
            };
            (se, ve) = pgame::game::advance_1d_capped(se, ve, acc, cap, dt);
            let t = (step + 1) as f64 * dt;
            if se > route.box_exit + 15.0 {
                break;
            }
            let me_box = boxed(route, se, me.dims);
            for (o, so, vo, po, boxes) in &tracks {
                let near = pgame::game::advance_1d(*so, *vo, -po.others_max_brake, t).0;
                let far = reach(*so, *vo, po, t);
                // The reachable stations [near, far]: both ends exactly, every 0.2 m between.
                let Kinematics::Route { route: ro, .. } = &o.kinematics else {
                    unreachable!()
                };
                let ends = [boxed(ro, near, o.dims), boxed(ro, far, o.dims)];
                if ends.iter().any(|ob| me_box.overlaps(ob)) {
                    return false;
                }
                let (k0, k1) = ((near / 0.2).ceil() as usize, (far / 0.2).floor() as usize);
                for ob in boxes.iter().take(k1 + 1).skip(k0) {
                    if (ob.x - me_box.x).hypot(ob.y - me_box.y) < 6.0 && me_box.overlaps(ob) {
                        return false;
                    }
                }
            }
        }
        true
    })
}

/// The farthest station another vehicle at `(s, v)` reaches after `t` s: accelerating at
/// `others_max_accel` for `others_accel_time`, then holding that speed.
fn reach(s: f64, v: f64, p: &EnvelopeParams, t: f64) -> f64 {
    let (a, ta) = (p.others_max_accel, p.others_accel_time.min(t));
    s + v * ta + 0.5 * a * ta * ta + (v + a * ta) * (t - ta)
}

/// Does the ego, accelerating at `a` from `me`, touch `other` holding its speed, within 10 s?
fn contact_at_constant_speed(me: &Observed, other: &Observed, a: f64) -> bool {
    let (
        Kinematics::Route { route, s, v },
        Kinematics::Route {
            route: ro,
            s: so,
            v: vo,
        },
    ) = (&me.kinematics, &other.kinematics)
    else {
        unreachable!()
    };
    let (mut se, mut ve) = (*s, *v);
    (1..=200).any(|k| {
        (se, ve) = pgame::game::advance_1d(se, ve, a, 0.05);
        let t = k as f64 * 0.05;
        se < route.path.length()
            && so + vo * t < ro.path.length()
            && boxed(route, se, me.dims).overlaps(&boxed(ro, so + vo * t, other.dims))
    })
}

/// With `others_accel_time` at the response time, a crosser is assumed to stop gaining speed
/// after 0.5 s (RSS's reasonable other, which need not brake). Over a sweep of crosser
/// positions, the ego 12 m before its box then keeps every action the unbounded worst case
/// (3 m/s^2 for as long as it takes) keeps, and for some positions also going first at full
/// acceleration, which the worst case forbids. What is kept is safe by the independent check
/// with the same assumption.
#[test]
fn a_crosser_that_stops_gaining_speed_after_its_response_time_lets_the_ego_go_first() {
    let ix = ix();
    let me = car(&ix, 1, "south_straight", 28.0, 5.0);
    let unbounded = EnvelopeParams::default();
    let reasonable = EnvelopeParams {
        others_accel_time: 0.5,
        ..EnvelopeParams::default()
    };
    let mut first_only_if_reasonable = 0;
    for k in 0..=80 {
        let other = car(&ix, 3, "west_straight", 0.5 * k as f64, 5.0);
        let game = GameConfig::default();
        let strict = accels(&restrict(&ix, &me, &[&other], &finite(), &game, &unbounded).actions);
        let r = restrict(&ix, &me, &[&other], &finite(), &game, &reasonable);
        // The default parameters give a crosser believed to play the game (0.5 s,
        // `players_accel_time`) exactly that assumption, and any other the worst case.
        let player = Observed {
            believed_player: true,
            accel: None,
            ..other.clone()
        };
        let trusted = restrict(&ix, &me, &[&player], &finite(), &game, &unbounded);
        assert_eq!(trusted, r);
        let left = accels(&r.actions);
        assert!(
            strict.iter().all(|a| left.contains(a)),
            "{strict:?} {left:?}"
        );
        if left.contains(&3.0) && !strict.contains(&3.0) {
            first_only_if_reasonable += 1;
        }
        if r.minimal_risk {
            continue;
        }
        for a in left {
            assert!(
                independently_safe(&me, std::slice::from_ref(&other), a, &reasonable),
                "{a} with the crosser at {}",
                0.5 * k as f64
            );
        }
    }
    assert!(first_only_if_reasonable > 0);
}

/// An ego that can no longer stop before a crossing zone (its strongest braking ends inside
/// it) and for which nothing is safe evacuates the zone at full acceleration when that clears
/// it before the crosser, holding its speed, arrives; braking would leave it standing in the
/// crosser's path. When full acceleration cannot clear first it brakes. Over a sweep of
/// crosser positions both happen, and every evacuation avoids the crosser at constant speed
/// (simulated independently with the true footprints) while braking does not.
#[test]
fn an_ego_past_the_point_of_no_return_evacuates_the_zone_when_that_clears_it() {
    let ix = ix();
    let p = EnvelopeParams::default();
    let me = car(&ix, 1, "south_straight", 36.0, 6.0);
    let (mut evacuated, mut braked) = (0, 0);
    for k in 0..=80 {
        let other = car(&ix, 3, "west_straight", 0.5 * k as f64, 6.0);
        for space in [finite(), ActionSpace::paper_interval()] {
            let r = restrict(&ix, &me, &[&other], &space, &GameConfig::default(), &p);
            if !r.minimal_risk {
                continue;
            }
            let a = accels(&r.actions)[0];
            // RSS blame takes the same view: the evacuation is a proper response, full
            // acceleration is not when braking is the minimal-risk action.
            let proper = proper_response(&ix, &me, &other, 3.0, &space, &GameConfig::default(), &p);
            assert_eq!(proper, a == 3.0, "{r:?}");
            if a == 3.0 {
                evacuated += 1;
                assert!(!contact_at_constant_speed(&me, &other, 3.0), "{other:?}");
                assert!(contact_at_constant_speed(&me, &other, -3.0), "{other:?}");
            } else {
                assert_eq!(a, -3.0, "{r:?}");
                braked += 1;
            }
        }
    }
    assert!(evacuated > 0 && braked > 0, "{evacuated} {braked}");
}

#[test]
fn envelope_refuses_entering_ahead_of_a_constant_speed_crosser() {
    let ix = ix();
    // The ego 12 m before its box entry at 5 m/s; a crosser from the west 10 m before its own.
    let me = car(&ix, 1, "south_straight", 28.0, 5.0);
    let other = car(&ix, 3, "west_straight", 30.0, 5.0);
    let p = EnvelopeParams::default();
    let r = restrict(&ix, &me, &[&other], &finite(), &GameConfig::default(), &p);
    let left = accels(&r.actions);
    assert!(r.bound && !r.minimal_risk, "{r:?}");
    assert!(
        !left.contains(&3.0),
        "full acceleration would enter ahead of it: {left:?}"
    );
    assert!(left.contains(&0.0) && left.contains(&-3.0), "{left:?}");
    assert_eq!(r.binding.len(), 1);
    assert_eq!(
        (r.binding[0].by, r.binding[0].rule),
        (AgentId(3), Rule::Crossing)
    );
    // What is left stops before the zone: safe whatever the crosser does.
    for a in left {
        assert!(
            independently_safe(&me, std::slice::from_ref(&other), a, &p),
            "{a}"
        );
    }
}

/// An ego whose strategies stop accelerating at its desired speed (5 m/s) cannot clear a zone
/// by going faster: the envelope must not count on it. Somewhere between "far enough to clear
/// at 5 m/s" and "near enough to stop for", full acceleration is safe for the uncapped ego
/// only; every action kept for the capped one is safe by the independent check with the cap.
#[test]
fn a_saturating_ego_does_not_count_on_speed_beyond_its_desired() {
    let ix = ix();
    let p = EnvelopeParams::default();
    let capped = GameConfig {
        saturate_at_desired: true,
        ..GameConfig::default()
    };
    let mut cap_mattered = false;
    for k in 0..=60 * 12 {
        let me = car(&ix, 1, "south_straight", 15.0 + 2.0 * (k / 61) as f64, 5.0);
        let other = car(&ix, 3, "west_straight", 0.5 * (k % 61) as f64, 5.0);
        let free = restrict(&ix, &me, &[&other], &finite(), &GameConfig::default(), &p);
        let sat = restrict(&ix, &me, &[&other], &finite(), &capped, &p);
        cap_mattered |=
            accels(&free.actions).contains(&3.0) && !accels(&sat.actions).contains(&3.0);
        if sat.minimal_risk {
            continue;
        }
        for a in accels(&sat.actions) {
            assert!(
                independently_safe_capped(&me, std::slice::from_ref(&other), a, &p, Some(5.0)),
                "{me:?}, crosser at {}: {a} kept but unsafe with the cap",
                0.5 * (k % 61) as f64
            );
        }
    }
    assert!(
        cap_mattered,
        "no crosser position where the cap changes the decision"
    );
}

#[test]
fn envelope_allows_crossing_when_the_other_is_far() {
    let ix = ix();
    let me = car(&ix, 1, "south_straight", 28.0, 5.0);
    let other = car(&ix, 3, "west_straight", 0.0, 5.0);
    let p = EnvelopeParams::default();
    let r = restrict(&ix, &me, &[&other], &finite(), &GameConfig::default(), &p);
    assert!(!r.bound, "{r:?}");
    assert_eq!(accels(&r.actions).len(), 7);
    assert!(r.binding.is_empty());
    // Keeping the speed crosses before the other can arrive.
    assert!(independently_safe(&me, &[other], 0.0, &p));
}

#[test]
fn envelope_waits_at_the_line_while_a_crosser_is_in_the_zone() {
    let ix = ix();
    // The ego stopped just before its zone, the crosser in the middle of the box.
    let me = car(&ix, 1, "south_straight", 41.0, 0.0);
    let other = car(&ix, 4, "east_straight", 44.0, 5.0);
    let p = EnvelopeParams::default();
    let r = restrict(&ix, &me, &[&other], &finite(), &GameConfig::default(), &p);
    let left = accels(&r.actions);
    assert!(
        r.bound && !left.contains(&3.0) && left.contains(&0.0),
        "{r:?}"
    );
    for a in left {
        assert!(
            independently_safe(&me, std::slice::from_ref(&other), a, &p),
            "{a}"
        );
    }
    // Once it has left the zone, the ego may go.
    let gone = car(&ix, 4, "east_straight", 56.0, 5.0);
    let r = restrict(&ix, &me, &[&gone], &finite(), &GameConfig::default(), &p);
    assert!(!r.bound, "{r:?}");
}

#[test]
fn envelope_keeps_the_rss_distance_to_a_slower_leader_on_the_shared_approach() {
    let ix = ix();
    let me = car(&ix, 1, "south_straight", 6.0, 5.0);
    let leader = car(&ix, 2, "south_left", 17.5, 1.0);
    let p = EnvelopeParams::default();
    let r = restrict(&ix, &me, &[&leader], &finite(), &GameConfig::default(), &p);
    let left = accels(&r.actions);
    assert!(r.bound && !left.contains(&0.0), "{r:?}");
    assert_eq!(r.binding[0].rule, Rule::Longitudinal);
    for a in left {
        assert!(
            independently_safe(&me, std::slice::from_ref(&leader), a, &p),
            "{a}"
        );
    }
    // A follower on the same approach does not restrict the ego (its own responsibility).
    let follower = car(&ix, 2, "south_left", 2.0, 9.0);
    let r = restrict(
        &ix,
        &me,
        &[&follower],
        &finite(),
        &GameConfig::default(),
        &p,
    );
    assert!(!r.bound, "{r:?}");
}

#[test]
fn envelope_falls_back_to_the_strongest_braking_when_nothing_is_safe() {
    let ix = ix();
    // The ego at speed right at its zone, a crosser about to arrive.
    let me = car(&ix, 1, "south_straight", 37.0, 6.0);
    let other = car(&ix, 3, "west_straight", 40.0, 6.0);
    let p = EnvelopeParams::default();
    let r = restrict(&ix, &me, &[&other], &finite(), &GameConfig::default(), &p);
    assert!(r.minimal_risk && r.bound, "{r:?}");
    assert_eq!(r.actions, ActionSpace::Finite(vec![Action::keep(-3.0)]));
    let r = restrict(
        &ix,
        &me,
        &[&other],
        &ActionSpace::paper_interval(),
        &GameConfig::default(),
        &p,
    );
    assert!(r.minimal_risk);
    assert_eq!(r.actions, ActionSpace::Interval { lo: -3.0, hi: -3.0 });
}

#[test]
fn continuous_restriction_is_one_safe_interval() {
    let ix = ix();
    let me = car(&ix, 1, "south_straight", 28.0, 5.0);
    let other = car(&ix, 3, "west_straight", 30.0, 5.0);
    let p = EnvelopeParams::default();
    let r = restrict(
        &ix,
        &me,
        &[&other],
        &ActionSpace::paper_interval(),
        &GameConfig::default(),
        &p,
    );
    let ActionSpace::Interval { lo, hi } = r.actions else {
        panic!("{r:?}")
    };
    assert!(lo == -3.0 && hi > 0.0 && hi < 3.0, "{lo} {hi}");
    for a in accels(&r.actions) {
        assert!(
            independently_safe(&me, std::slice::from_ref(&other), a, &p),
            "{a}"
        );
    }
}

/// The envelope is invariant along its own boundary: an ego that holds the highest kept
/// yielding action (it stops exactly at the zone entry) can still stop before the zone at
/// the next decision, also when the station observed then is off by up to half a
/// millimetre (stations are projected from positions). Without the comparison's
/// tolerance, a micrometre of that error left nothing safe, and the ego at the line
/// counted itself committed to the zone.
#[test]
fn holding_the_edge_of_the_yielding_set_leaves_braking_safe_at_the_next_decision() {
    let ix = ix();
    let p = EnvelopeParams::default();
    let space = ActionSpace::paper_interval();
    let game = GameConfig::default();
    // The crosser too near to go first: the set is "yield", [-3, hi], where holding hi and
    // then braking stops the ego exactly at the zone entry.
    let me = car(&ix, 1, "south_straight", 30.0, 5.0);
    let other = car(&ix, 3, "west_straight", 32.0, 5.0);
    let r = restrict(&ix, &me, &[&other], &space, &game, &p);
    let ActionSpace::Interval { lo, hi } = r.actions else {
        panic!("{r:?}")
    };
    assert!(
        !r.minimal_risk && lo == -3.0 && hi > -3.0 && hi < 3.0,
        "{r:?}"
    );
    let (s1, v1) = pgame::game::advance_1d(30.0, 5.0, hi, 0.5);
    for error in [0.0, 1e-6, 1e-5, 1e-4, 5e-4] {
        let me = car(&ix, 1, "south_straight", s1 + error, v1);
        let other = car(&ix, 3, "west_straight", 32.0 + 2.5, 5.0);
        let r = restrict(&ix, &me, &[&other], &space, &game, &p);
        assert!(!r.minimal_risk, "station error {error}: {r:?}");
        assert!(
            accels(&r.actions).contains(&-3.0),
            "station error {error}: {r:?}"
        );
        assert!(
            independently_safe(&me, std::slice::from_ref(&other), -3.0, &p),
            "station error {error}"
        );
    }
}

#[test]
fn the_others_arrival_interval_is_bounded_by_their_limits() {
    let p = EnvelopeParams::default();
    // 12 m to go at 5 m/s: at +3 m/s^2 it arrives after 1.6 s; it can still stop (4.2 m).
    let (early, late) = arrival_interval(28.0, 5.0, 40.0, &p);
    assert!((early - (-5.0 + (25.0f64 + 72.0).sqrt()) / 3.0).abs() < 1e-9);
    assert!(late.is_infinite());
    // 2 m to go at 8 m/s: it cannot stop before (10.7 m), it arrives by 0.26 s.
    let (early, late) = arrival_interval(38.0, 8.0, 40.0, &p);
    assert!(
        early < late && late.is_finite() && late < 0.3,
        "{early} {late}"
    );
}

/// Routes of other vehicles in the random scenes: the ego goes straight from the south, the
/// others cross it or lead it in its approach lane (merging routes and followers are left
/// out: the independent check knows no blame, and a follower may always run into the ego).
const CROSSING: [&str; 5] = [
    "west_straight",
    "east_straight",
    "north_left",
    "east_left",
    "south_left",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// Over random scenes, the restriction is never empty and, unless it is the minimal-risk
    /// action, every action in it is safe by the independent check.
    #[test]
    fn every_action_in_the_restriction_is_safe_by_an_independent_check(
        s in 5.0f64..40.0,
        v in 0.0f64..9.0,
        others in proptest::collection::vec((0usize..5, 0.0f64..45.0, 0.0f64..9.0, any::<bool>()), 1..4),
        continuous in any::<bool>(),
        saturating in any::<bool>(),
        reasonable in any::<bool>(),
    ) {
        let ix = ix();
        let me = car(&ix, 1, "south_straight", s, v);
        let mut cars = Vec::new();
        for (k, (r, so, vo, player)) in others.iter().enumerate() {
            let route = CROSSING[*r];
            if route == "south_left" && *so <= s {
                continue; // a follower in the ego's lane
            }
            // Some crossers are believed to play (the shorter `players_accel_time` applies).
            let c = Observed { believed_player: *player, ..car(&ix, k as u32 + 2, route, *so, *vo) };
            // Skip scenes that start in contact.
            let b = |o: &Observed| {
                let Kinematics::Route { route, s, .. } = &o.kinematics else { unreachable!() };
                let q = route.path.pose(*s);
                OrientedBox { x: q.x, y: q.y, heading: q.heading, dims: o.dims }
            };
            if b(&c).overlaps(&b(&me)) || cars.iter().any(|x: &Observed| b(x).overlaps(&b(&c))) {
                continue;
            }
            cars.push(c);
        }
        // Half the scenes assume crossers stop gaining speed after 0.5 s; the independent
        // check then reaches as far as that assumption lets them.
        let p = EnvelopeParams {
            others_accel_time: if reasonable { 0.5 } else { EnvelopeParams::default().others_accel_time },
            ..EnvelopeParams::default()
        };
        let space = if continuous { ActionSpace::paper_interval() } else { finite() };
        let refs: Vec<&Observed> = cars.iter().collect();
        let game = GameConfig { saturate_at_desired: saturating, ..GameConfig::default() };
        let cap = saturating.then_some(me.desired_speed);
        let r = restrict(&ix, &me, &refs, &space, &game, &p);
        let left = accels(&r.actions);
        prop_assert!(!left.is_empty());
        if !r.minimal_risk {
            for a in left {
                prop_assert!(
                    independently_safe_capped(&me, &cars, a, &p, cap),
                    "{} in {:?}", a, r
                );
            }
        }
    }
}

#[test]
fn a_route_of_the_scene_exists() {
    let ix = ix();
    for name in CROSSING {
        let r: Arc<Route> = ix.route_by_name(name).unwrap();
        let ego = ix.route_by_name("south_straight").unwrap();
        assert!(ix.conflict(&ego, &r).is_some(), "{name}");
    }
}
