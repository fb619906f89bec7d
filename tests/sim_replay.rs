//! The `replay` behaviour as a user runs it: scenario YAML text through the public API
//! (`Scenario::parse` / `Scenario::load`, `build_world`, `run_episode`), recorded traffic that
//! follows its samples whatever the ego does, and a run's `log.csv` turned into replay files.

use pgame::game::{AgentId, Environment, Kinematics};
use pgame::sim::replay::{file_name, samples_to_csv, tracks_from_log};
use pgame::sim::{run_episode, Episode, Motion, Scenario, VehicleRecord};
use std::path::PathBuf;

const DT: f64 = 0.05;

/// A 3-lane straight highway scenario of `duration` s with these vehicle lines.
fn highway(duration: f64, vehicles: &str) -> String {
    format!(
        "name: replay\nduration: {duration}\nroad:\n  highway:\n    lanes: 3\n    lane_width: 5.0\n    \
         segments:\n      - {{length: 3000.0, curvature: 0.0}}\nvehicles:\n{vehicles}"
    )
}

fn run(text: &str) -> Episode {
    let sc = Scenario::parse(text).expect("valid scenario");
    let mut world = sc.build_world(Default::default()).expect("world");
    run_episode(&mut world, sc.duration).expect("episode")
}

/// Vehicle `id`'s log row at time `t` (a step time).
fn row_at(ep: &Episode, id: u32, t: f64) -> VehicleRecord {
    ep.track(AgentId(id))
        .into_iter()
        .find(|(time, _)| (time - t).abs() < 1e-9)
        .map(|(_, r)| r)
        .unwrap_or_else(|| panic!("no row of vehicle {id} at {t} s"))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pgame-sim-replay-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// (t, s, d, v) of the replayed vehicle of test (a); `None`: the lane centre (lane 2: 7.5 m).
const SAMPLES: [(f64, f64, Option<f64>, f64); 5] = [
    (0.0, 40.0, Some(7.5), 20.0),
    (1.5, 70.0, Some(7.5), 20.0),
    (4.0, 125.0, Some(6.0), 24.0),
    (6.05, 175.0, Some(7.5), 24.5),
    (9.0, 240.0, None, 22.0),
];

fn samples_yaml() -> String {
    let items: Vec<String> = SAMPLES
        .iter()
        .map(|(t, s, d, v)| match d {
            Some(d) => format!("{{t: {t:?}, s: {s:?}, d: {d:?}, v: {v:?}}}"),
            None => format!("{{t: {t:?}, s: {s:?}, v: {v:?}}}"),
        })
        .collect();
    format!("[{}]", items.join(", "))
}

/// (a) At every sample time the replayed vehicle is at its sample (station, offset, global
/// position, speed), whichever way the ego drives; after the last sample it keeps its speed;
/// its logged acceleration is the finite difference of its speeds.
#[test]
fn a_replayed_vehicle_is_at_its_samples_whatever_the_ego_does() {
    let egos = [
        "ne",
        "constant_speed",
        "idm_mobil",
        "{scripted: [{at: 0.0, accel: 2.0, lane: left}, {at: 3.0, accel: -3.0}]}",
    ];
    for ego in egos {
        let text = highway(
            10.0,
            &format!(
                "  - {{id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 27.0, behaviour: {ego}}}\n  \
                 - {{id: 2, lane: 2, s: 40.0, speed: 20.0, desired_speed: 25.0, behaviour: {{replay: {{samples: {}}}}}}}\n",
                samples_yaml()
            ),
        );
        let ep = run(&text);
        for (t, s, d, v) in SAMPLES {
            let d = d.unwrap_or(7.5);
            let r = row_at(&ep, 2, t);
            for (name, got, want) in [
                ("s", r.s, s),
                ("d", r.d, d),
                ("x", r.x, s),
                ("y", r.y, d),
                ("v", r.v, v),
            ] {
                assert!(
                    (got - want).abs() < 1e-9,
                    "ego {ego}: {name} at {t} s is {got}, sample {want}"
                );
            }
        }
        let last = row_at(&ep, 2, 9.95);
        assert!((last.s - (240.0 + 22.0 * 0.95)).abs() < 1e-9, "{last:?}");
        assert!((last.d - 7.5).abs() < 1e-9 && (last.v - 22.0).abs() < 1e-12);
        let track = ep.track(AgentId(2));
        for w in track.windows(2) {
            let (a, b) = (w[0].1, w[1].1);
            assert!(
                (a.v + a.accel * DT - b.v).abs() < 1e-9,
                "ego {ego}: accel {} at {} s does not lead from {} to {} m/s",
                a.accel,
                w[0].0,
                a.v,
                b.v
            );
        }
    }
}

/// (a) on an intersection: a route vehicle replays `t,s,v` along its route.
#[test]
fn a_replayed_route_vehicle_is_at_its_samples() {
    let text = "name: x\nduration: 6.0\nroad:\n  intersection: {}\nvehicles:\n  \
        - {id: 1, route: south_straight, s: 5.0, speed: 5.0, desired_speed: 5.0, behaviour: idm}\n  \
        - {id: 2, route: west_straight, s: 10.0, speed: 4.0, desired_speed: 5.0, \
           behaviour: {replay: {samples: [{t: 0.0, s: 10.0, v: 4.0}, {t: 2.0, s: 18.0, v: 4.0}, \
           {t: 4.0, s: 20.0, v: 0.0}]}}}\n";
    let sc = Scenario::parse(text).expect("valid");
    let Environment::Intersection(ix) = sc.environment().expect("road") else {
        panic!("intersection")
    };
    let route = ix.route_by_name("west_straight").expect("route");
    let mut world = sc.build_world(Default::default()).expect("world");
    let ep = run_episode(&mut world, sc.duration).expect("episode");
    for (t, s, v) in [
        (0.0, 10.0, 4.0),
        (2.0, 18.0, 4.0),
        (3.0, 19.0, 2.0),
        (5.0, 20.0, 0.0),
    ] {
        let r = row_at(&ep, 2, t);
        let p = route.path.pose(s);
        assert!(
            (r.s - s).abs() < 1e-9 && (r.v - v).abs() < 1e-9,
            "{t} s: {r:?}"
        );
        assert!(
            (r.x - p.x).abs() < 1e-9 && (r.y - p.y).abs() < 1e-9,
            "{t} s: {r:?}"
        );
    }
}

/// (b) A replayed follower at 25 m/s behind an ego that brakes hard does not brake: it runs
/// into the ego, and the collision is recorded as any other. An IDM follower in its place
/// brakes.
#[test]
fn a_replayed_follower_rear_ends_a_braking_ego() {
    let scenario = |follower: &str| {
        highway(
            8.0,
            &format!(
                "  - {{id: 1, lane: 1, s: 60.0, speed: 25.0, desired_speed: 25.0, \
                 behaviour: {{scripted: [{{at: 1.0, accel: -6.0}}]}}}}\n  \
                 - {{id: 2, lane: 1, s: 30.0, speed: 25.0, desired_speed: 25.0, behaviour: {follower}}}\n"
            ),
        )
    };
    let ep = run(&scenario(
        "{replay: {samples: [{t: 0.0, s: 30.0, v: 25.0}, {t: 8.0, s: 230.0, v: 25.0}]}}",
    ));
    let hits: Vec<_> = ep
        .collisions()
        .into_iter()
        .filter(|c| {
            (c.a, c.b) == (AgentId(1), AgentId(2)) || (c.a, c.b) == (AgentId(2), AgentId(1))
        })
        .collect();
    assert_eq!(hits.len(), 1, "{:?}", ep.collisions());
    let hit = hits[0];
    assert!(hit.time > 1.0 && hit.time < 6.0, "{hit:?}");
    assert!(hit.relative_speed > 5.0, "{hit:?}");
    assert!(ep.summary().ego_collisions == 1);
    // It never slowed down, before or after the impact.
    for (t, r) in ep.track(AgentId(2)) {
        assert!((r.v - 25.0).abs() < 1e-12 && (r.s - (30.0 + 25.0 * t)).abs() < 1e-9);
    }
    let idm = run(&scenario("idm"));
    let slowest = idm
        .track(AgentId(2))
        .iter()
        .map(|(_, r)| r.v)
        .fold(f64::INFINITY, f64::min);
    assert!(slowest < 20.0, "the IDM follower reacts: min {slowest} m/s");
}

/// (c) A replayed lane change (lane 1 to lane 2 centre between 2 s and 5 s) is observed with
/// the lateral velocity and heading of the motion and the target lane of a signalling
/// driver, and the log's `lane` column changes when the centre crosses the lane line.
#[test]
fn a_replayed_lane_change_is_observed_and_logged() {
    let text = highway(
        8.0,
        "  - {id: 1, lane: 3, s: 0.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}\n  \
         - {id: 2, lane: 1, s: 50.0, speed: 25.0, desired_speed: 25.0, behaviour: {replay: {samples: [\
            {t: 0.0, s: 50.0, d: 2.5, v: 25.0}, {t: 2.0, s: 100.0, d: 2.5, v: 25.0}, \
            {t: 5.0, s: 175.0, d: 7.5, v: 25.0}, {t: 8.0, s: 250.0, d: 7.5, v: 25.0}]}}}\n",
    );
    let sc = Scenario::parse(&text).expect("valid");
    let mut world = sc.build_world(Default::default()).expect("world");
    let lateral = |world: &pgame::sim::World| {
        let o = world
            .observed()
            .into_iter()
            .find(|o| o.id == AgentId(2))
            .expect("observed");
        let Kinematics::Highway(state) = o.kinematics else {
            panic!("highway kinematics")
        };
        (state.velocity().y, state.phi, state.v)
    };
    let angle = (5.0f64 / 3.0).atan2(25.0);
    let mut steps = Vec::new();
    for k in 0..160 {
        let t = k as f64 * DT;
        let (vy, phi, v) = lateral(&world);
        assert!((v - 25.0).abs() < 1e-12);
        if t > 2.0 + 1e-6 && t < 5.0 - 1e-6 {
            assert!((vy - 25.0 * angle.sin()).abs() < 1e-9, "{t} s: {vy}");
            assert!((phi - angle).abs() < 1e-9, "{t} s: {phi}");
            let i = world.index_of(AgentId(2)).expect("vehicle 2");
            let Motion::Highway { driver, .. } = &world.vehicles()[i].motion else {
                panic!("highway motion")
            };
            assert_eq!((driver.target_lane, driver.changing), (1, 1), "{t} s");
        } else if !(2.0 - 1e-6..=5.0 + 1e-6).contains(&t) {
            assert!(vy.abs() < 1e-12 && phi.abs() < 1e-12, "{t} s: {vy}, {phi}");
        }
        steps.push(world.step().expect("step"));
    }
    let ep = Episode {
        ego: AgentId(1),
        sim_dt: DT,
        steps,
    };
    // The log's lane column (1 = rightmost) of vehicle 2.
    let lanes: Vec<(f64, String)> = ep
        .to_csv()
        .lines()
        .skip(1)
        .filter_map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[1] == "2").then(|| (c[0].parse().expect("time"), c[9].to_string()))
        })
        .collect();
    let changes: Vec<_> = lanes
        .windows(2)
        .filter(|w| w[0].1 != w[1].1)
        .map(|w| (w[1].0, w[0].1.clone(), w[1].1.clone()))
        .collect();
    assert_eq!(changes.len(), 1, "{changes:?}");
    let (t, from, to) = &changes[0];
    assert_eq!((from.as_str(), to.as_str()), ("1", "2"));
    // d = 2.5 + 5/3 (t - 2) reaches the lane line at 5 m at t = 3.5 s.
    assert!((3.45..=3.55).contains(t), "crossed at {t} s");
    // The log records the left lane choice while the change is under way.
    let r = row_at(&ep, 2, 3.0);
    assert_eq!(r.lane_choice, pgame::vehicle::LaneChoice::Left);
    assert!(r.heading > 0.0 && r.accel.abs() < 1e-9);
}

/// The round trip's scenario: IDM/MOBIL traffic (vehicle 2 changes lanes to pass the slow
/// vehicle 3) around an `ne` ego, each non-ego vehicle with `behaviour`.
fn traffic(behaviour: &dyn Fn(u32, &str) -> String) -> String {
    let cars = [
        (2, 1, 30.0, 22.0, 30.0, "idm_mobil"),
        (3, 1, 75.0, 18.0, 18.0, "constant_speed"),
        (4, 2, 0.0, 27.0, 30.0, "idm_mobil"),
        (5, 3, 60.0, 24.0, 26.0, "idm_mobil"),
    ];
    let mut lines = String::from(
        "  - {id: 1, lane: 2, s: 40.0, speed: 25.0, desired_speed: 27.0, behaviour: ne}\n",
    );
    for (id, lane, s, speed, desired, b) in cars {
        lines += &format!(
            "  - {{id: {id}, lane: {lane}, s: {s:?}, speed: {speed:?}, desired_speed: {desired:?}, \
             behaviour: {}}}\n",
            behaviour(id, b)
        );
    }
    highway(12.0, &lines)
}

/// (d) A run's `log.csv`, converted with `tracks_from_log` and written with
/// `samples_to_csv`, replays the recorded vehicles with the same ego behaviour: every
/// non-ego position and speed at every step equals the recorded one (to the log's 6
/// decimals), and the ego, meeting the same traffic, drives the same run.
#[test]
fn a_recorded_run_replays_identically() {
    let original = run(&traffic(&|_, b| b.to_string()));
    let lanes_of_2: std::collections::BTreeSet<i64> = original
        .track(AgentId(2))
        .iter()
        .map(|(_, r)| r.lane)
        .collect();
    assert!(
        lanes_of_2.len() > 1,
        "vehicle 2 changes lanes: {lanes_of_2:?}"
    );

    let dir = temp_dir("round-trip");
    let tracks = tracks_from_log(&original.to_csv()).expect("log converts");
    assert_eq!(tracks.keys().copied().collect::<Vec<_>>(), [1, 2, 3, 4, 5]);
    for (id, samples) in tracks.iter().filter(|(id, _)| **id != 1) {
        assert_eq!(samples.len(), original.steps.len());
        std::fs::write(dir.join(file_name(*id)), samples_to_csv(samples)).expect("write");
    }
    let scenario = dir.join("scenario.yaml");
    std::fs::write(
        &scenario,
        traffic(&|id, _| format!("{{replay: {{file: {}}}}}", file_name(id))),
    )
    .expect("write");
    // Loaded from its file, the scenario finds the replay files next to it.
    let sc = Scenario::load(&scenario).expect("replay scenario");
    let mut world = sc.build_world(Default::default()).expect("world");
    let replayed = run_episode(&mut world, sc.duration).expect("episode");
    assert_eq!(replayed.steps.len(), original.steps.len());
    for (a, b) in original.steps.iter().zip(&replayed.steps) {
        for id in 2..=5 {
            let (ra, rb) = (
                a.vehicles.iter().find(|r| r.id.0 == id).expect("row"),
                b.vehicles.iter().find(|r| r.id.0 == id).expect("row"),
            );
            for (name, x, y) in [
                ("x", ra.x, rb.x),
                ("y", ra.y, rb.y),
                ("s", ra.s, rb.s),
                ("d", ra.d, rb.d),
                ("v", ra.v, rb.v),
            ] {
                assert!(
                    (x - y).abs() <= 1e-6,
                    "vehicle {id} at {} s: {name} {x} recorded, {y} replayed",
                    a.time
                );
            }
            assert_eq!(ra.lane, rb.lane, "vehicle {id} at {} s", a.time);
        }
        // The ego sees the traffic it saw (the same positions and speeds, and discrete
        // decisions): it drives the same run.
        let (ea, eb) = (a.vehicles[0], b.vehicles[0]);
        assert!(
            (ea.x - eb.x).abs() <= 1e-6 && (ea.y - eb.y).abs() <= 1e-6,
            "the ego at {} s: ({}, {}) recorded, ({}, {}) replayed",
            a.time,
            ea.x,
            ea.y,
            eb.x,
            eb.y
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The error of the scenario with vehicle 2 replaying `replay` (YAML), loaded from `dir`.
fn replay_error(dir: &std::path::Path, replay: &str) -> String {
    let text = highway(
        5.0,
        &format!(
            "  - {{id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}}\n  \
             - {{id: 2, lane: 2, s: 40.0, speed: 20.0, desired_speed: 25.0, behaviour: {{replay: {replay}}}}}\n"
        ),
    );
    let file = dir.join("scenario.yaml");
    std::fs::write(&file, text).expect("write");
    match Scenario::load(&file) {
        Ok(_) => panic!("accepted: {replay}"),
        Err(e) => e.to_string(),
    }
}

/// (e) Bad samples, bad files and missing files are errors naming the vehicle and the row,
/// not panics.
#[test]
fn bad_replays_are_clear_errors() {
    let dir = temp_dir("errors");
    let files = [
        ("order.csv", "t,s,v\n0,40,20\n1,60,20\n1,80,20\n"),
        ("nan.csv", "t,s,d,v\n0,40,7.5,20\n1,NaN,7.5,20\n"),
        ("negative.csv", "t,s,v\n0,40,20\n1,60,-1\n"),
        ("empty.csv", ""),
        ("header.csv", "t,s,v\n"),
        ("columns.csv", "t,s,v\n0,40\n"),
        ("text.csv", "t,s,v\n0,40,fast\n"),
        ("unknown.csv", "time,s,v\n0,40,20\n"),
    ];
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
    let cases: [(&str, &[&str]); 17] = [
        (
            "{samples: [{t: 0.0, s: 40.0, v: 20.0}, {t: 0.0, s: 50.0, v: 20.0}]}",
            &["samples[1]", "t = 0 s", "increase strictly"],
        ),
        (
            "{samples: [{t: 0.0, s: 40.0, v: 20.0}, {t: 1.0, s: .nan, v: 20.0}]}",
            &["samples[1]", "s must be finite"],
        ),
        (
            "{samples: [{t: 0.0, s: 40.0, v: 20.0}, {t: 1.0, s: 50.0, v: -2.0}]}",
            &["samples[1]", "negative"],
        ),
        ("{samples: []}", &["no samples"]),
        ("{}", &["needs `samples` or `file`"]),
        (
            "{samples: [{t: 0.0, s: 40.0, v: 20.0}], file: order.csv}",
            &["not both"],
        ),
        (
            "{samples: [{t: 0.0, s: 40.0, v: 20.0}, {t: 1.0, s: 7000.0, v: 20.0}]}",
            &["samples[1]", "outside the road"],
        ),
        (
            "{samples: [{t: 0.0, s: 40.0, v: 22.0}]}",
            &["speed", "22 m/s at t = 0"],
        ),
        ("{file: order.csv}", &["file 'order.csv'", "line 4"]),
        ("{file: nan.csv}", &["line 3", "s must be finite, got NaN"]),
        ("{file: negative.csv}", &["line 3", "negative"]),
        ("{file: empty.csv}", &["no samples"]),
        ("{file: header.csv}", &["no samples"]),
        ("{file: columns.csv}", &["line 2", "expected 3 columns"]),
        ("{file: text.csv}", &["line 2", "'fast' is not a number"]),
        ("{file: unknown.csv}", &["line 1", "unknown column 'time'"]),
        (
            "{file: missing/vehicle_2.csv}",
            &["file 'missing/vehicle_2.csv'", "cannot read"],
        ),
    ];
    for (replay, needles) in cases {
        let e = replay_error(&dir, replay);
        assert!(
            e.contains("vehicle 2") || e.contains("(id 2)"),
            "{replay}: {e}"
        );
        for n in needles {
            assert!(e.contains(n), "{replay}: '{e}' lacks '{n}'");
        }
    }
    // Parsed from text, a relative file is looked up from the working directory.
    let text = highway(
        5.0,
        "  - {id: 1, lane: 1, s: 0.0, speed: 25.0, desired_speed: 25.0, behaviour: constant_speed}\n  \
         - {id: 2, lane: 2, s: 40.0, speed: 20.0, desired_speed: 25.0, \
            behaviour: {replay: {file: no/such/dir/vehicle_2.csv}}}\n",
    );
    let e = Scenario::parse(&text)
        .expect_err("missing file")
        .to_string();
    assert!(
        e.contains("vehicle 2") && e.contains("no/such/dir/vehicle_2.csv"),
        "{e}"
    );
    // A route vehicle's samples have no lateral offset.
    let text = "name: x\nroad:\n  intersection: {}\nvehicles:\n  \
        - {id: 1, route: south_straight, s: 5.0, speed: 5.0, desired_speed: 5.0}\n  \
        - {id: 2, route: west_straight, s: 10.0, speed: 4.0, desired_speed: 5.0, \
           behaviour: {replay: {samples: [{t: 0.0, s: 10.0, d: 1.0, v: 4.0}]}}}\n";
    let e = Scenario::parse(text).expect_err("d on a route").to_string();
    assert!(e.contains("vehicle 2") && e.contains("samples[0]"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
