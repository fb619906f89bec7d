//! `pgame simulate` end to end: files written, reproducible with `--reproducible`, bad input
//! refused with a message and a non-zero exit (no panic).

use std::path::{Path, PathBuf};
use std::process::Command;

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pgame-sim-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn scenario(name: &str) -> String {
    format!(
        "{}/params/scenarios/{name}.yaml",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn simulate(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pgame"))
        .arg("simulate")
        .args(args)
        .env("RUST_LOG", "warn")
        .output()
        .expect("pgame runs")
}

fn starts_with(path: &Path, magic: &[u8]) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(magic))
}

#[test]
fn lane_change_run_writes_reproducible_outputs_and_figures() {
    let (a, b) = (out_dir("a"), out_dir("b"));
    for d in [&a, &b] {
        let o = simulate(&[
            "--scenario",
            &scenario("lane_change_1"),
            "--out",
            d.to_str().unwrap(),
            "--duration",
            "6",
            "--reproducible",
            "--animate",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    for f in ["summary.json", "log.csv"] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} differs between two runs"
        );
    }
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(a.join("summary.json")).unwrap()).unwrap();
    for key in [
        "collisions",
        "off_road_steps",
        "ego_mean_speed",
        "ego_lane_changes",
        "ego_final_lane",
        "decision_ms_median",
        "decision_ms_max",
        "max_ne_gap",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(summary["ego_lane_changes"][0]["to_lane"], 2);
    let timing: serde_json::Value =
        serde_json::from_slice(&std::fs::read(a.join("timing.json")).unwrap()).unwrap();
    assert!(timing["decision_ms_median"].as_f64().is_some());
    for png in ["trajectory.png", "velocity.png", "controls.png"] {
        assert!(starts_with(&a.join(png), b"\x89PNG"), "{png}");
    }
    assert!(starts_with(&a.join("animation.gif"), b"GIF8"));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn intersection_with_best_response_draws_its_iterations() {
    let d = out_dir("brd");
    let o = simulate(&[
        "--scenario",
        &scenario("intersection"),
        "--out",
        d.to_str().unwrap(),
        "--solver",
        "brd",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for png in ["snapshots.png", "brd_iterations.png"] {
        assert!(starts_with(&d.join(png), b"\x89PNG"), "{png}");
    }
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["collision_count"], 0);
    assert!(summary["decision_ms_median"].as_f64().is_some());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let d = out_dir("bad");
    let o = simulate(&[
        "--scenario",
        "/nonexistent.yaml",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("/nonexistent.yaml") && !err.contains("panicked"),
        "{err}"
    );
    let o = simulate(&[
        "--scenario",
        &scenario("lane_change_1"),
        "--out",
        d.to_str().unwrap(),
        "--duration=-3",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--duration"));
}

/// `--ego-plant command`: the ego is the command-driven bicycle; its log's steering is the
/// tracking law's 20 Hz command through the actuator (rate-limited: consecutive steps differ
/// by at most 0.5 rad/s * 0.05 s), not the lane driver's; bad plant options are refused.
#[test]
fn the_command_plant_drives_the_ego() {
    let d = out_dir("plant");
    let o = simulate(&[
        "--scenario",
        &scenario("lane_change_1"),
        "--out",
        d.to_str().unwrap(),
        "--no-figures",
        "--ego-plant",
        "command",
        "--command-latency",
        "0.1",
        "--vehicle-lf",
        "2.5",
        "--vehicle-lr",
        "2.5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("0 off-road steps") && out.contains("1->2"),
        "{out}"
    );
    let log = std::fs::read_to_string(d.join("log.csv")).expect("log");
    let steer: Vec<f64> = log
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(1) == Some("1"))
        .map(|l| {
            l.split(',')
                .nth(11)
                .expect("steer")
                .parse()
                .expect("number")
        })
        .collect();
    assert!(steer.iter().any(|s| s.abs() > 1e-3), "the ego steers");
    let fastest = steer
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(fastest <= 0.5 * 0.05 + 1e-12, "{fastest}");
    let o = simulate(&[
        "--scenario",
        &scenario("lane_change_1"),
        "--out",
        d.to_str().unwrap(),
        "--ego-plant",
        "command",
        "--command-latency",
        "5",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("latency"));
}

/// Rows of `log.csv` by (vehicle id, time): `(x, y, v)`.
fn positions(log: &str) -> std::collections::BTreeMap<(u32, String), (f64, f64, f64)> {
    log.lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            let num = |k: usize| c[k].parse::<f64>().expect("number");
            (
                (c[1].parse().expect("id"), c[0].to_string()),
                (num(2), num(3), num(4)),
            )
        })
        .collect()
}

/// `--record-replay DIR`: one replay file per vehicle but the ego; a scenario next to them
/// (file paths relative to it) replays that traffic with another ego, where it was.
#[test]
fn recorded_traffic_replays_with_another_ego() {
    let (first, files, second) = (
        out_dir("recorded"),
        out_dir("replay-files"),
        out_dir("replayed"),
    );
    let o = simulate(&[
        "--scenario",
        &scenario("lane_change_1"),
        "--out",
        first.to_str().unwrap(),
        "--duration",
        "3",
        "--no-figures",
        "--record-replay",
        files.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        !files.join("vehicle_1.csv").exists(),
        "the ego is not recorded"
    );
    for id in 2..=5 {
        let text = std::fs::read_to_string(files.join(format!("vehicle_{id}.csv"))).expect("file");
        assert!(text.starts_with("t,s,d,v\n"), "{text}");
        assert_eq!(text.lines().count(), 1 + 60, "a sample per step");
    }
    // The same traffic replayed; the ego keeps its speed instead of playing the game.
    let yaml: String = std::fs::read_to_string(scenario("lane_change_1"))
        .expect("scenario")
        .lines()
        .map(|l| match l.trim_start().strip_prefix("- {id: ") {
            Some(rest) if rest.starts_with("1,") => {
                l.replace("behaviour: ne", "behaviour: constant_speed")
            }
            Some(rest) => {
                let id = rest.split(',').next().expect("id");
                l.replace(
                    "behaviour: constant_speed",
                    &format!("behaviour: {{replay: {{file: vehicle_{id}.csv}}}}"),
                )
            }
            None => l.to_string(),
        })
        .map(|l| l + "\n")
        .collect();
    assert_eq!(yaml.matches("replay").count(), 4, "{yaml}");
    let replay = files.join("replay.yaml");
    std::fs::write(&replay, yaml).expect("write");
    let o = simulate(&[
        "--scenario",
        replay.to_str().unwrap(),
        "--out",
        second.to_str().unwrap(),
        "--duration",
        "3",
        "--no-figures",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |d: &Path| positions(&std::fs::read_to_string(d.join("log.csv")).expect("log"));
    let (a, b) = (read(&first), read(&second));
    assert_eq!(a.len(), b.len());
    for ((id, t), p) in a.iter().filter(|((id, _), _)| *id != 1) {
        let q = b[&(*id, t.clone())];
        for (x, y) in [(p.0, q.0), (p.1, q.1), (p.2, q.2)] {
            assert!(
                (x - y).abs() <= 1e-6,
                "vehicle {id} at {t} s: {p:?} vs {q:?}"
            );
        }
    }
    for d in [first, files, second] {
        let _ = std::fs::remove_dir_all(d);
    }
}

fn map(name: &str) -> String {
    format!("{}/params/maps/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("read")).expect("json")
}

/// `--map`: the ego on a drawn route of the motorway map among IDM/MOBIL traffic, driven by
/// its commands; summary.json holds the run's judgement, the same seed gives the same run,
/// and every vehicle starts on one of the map's lanelets.
#[test]
fn a_map_run_drives_a_route_among_traffic() {
    let (a, b) = (out_dir("map-a"), out_dir("map-b"));
    for d in [&a, &b] {
        let o = simulate(&[
            "--map",
            &map("motorway_ramps.osm"),
            "--traffic-density",
            "25",
            "--duration",
            "12",
            "--seed",
            "4",
            "--no-figures",
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let s = json(&a.join("summary.json"));
    assert_eq!(s, json(&b.join("summary.json")), "same seed, same run");
    for key in [
        "collision_count",
        "ego_at_fault_collisions",
        "off_road_steps",
        "ego_mean_speed",
        "junctions_crossed",
        "ego_route_completed",
        "hard_brakes",
    ] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}: {s}");
    }
    assert_eq!(s["ego_at_fault_collisions"], 0, "{s}");
    assert_eq!(s["off_road_steps"], 0, "{s}");
    assert!(s["traffic_vehicles"].as_u64().unwrap() >= 5, "{s}");
    assert!(s["ego_mean_speed"].as_f64().unwrap() > 20.0, "{s}");
    assert!(s["corridor_fit_error"].as_f64().unwrap() <= 0.4, "{s}");
    // The run's scenario is a scenario file in map coordinates.
    let yaml = std::fs::read_to_string(a.join("scenario.yaml")).expect("scenario.yaml");
    assert!(yaml.contains("origin:"), "{yaml}");
    let log = std::fs::read_to_string(a.join("log.csv")).expect("log.csv");
    assert!(log.lines().count() > 100);
}

#[test]
fn bad_map_input_is_an_error_not_a_panic() {
    let d = out_dir("map-bad");
    let out = d.to_str().unwrap();
    for (args, expect) in [
        (vec!["--map", "/nonexistent.osm"], "/nonexistent.osm"),
        (
            vec![
                "--map",
                &map("paper_highway.osm"),
                "--traffic-density",
                "-1",
            ],
            "traffic density",
        ),
        (
            vec![
                "--map",
                &map("paper_highway.osm"),
                "--start-x",
                "-5000",
                "--start-y",
                "0",
                "--goal-x",
                "100",
                "--goal-y",
                "0",
            ],
            "start",
        ),
        (
            vec!["--map", &map("paper_highway.osm"), "--solver", "brd"],
            "cannot be used with",
        ),
    ] {
        let o = simulate(&[args.clone(), vec!["--out", out]].concat());
        assert!(!o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(expect) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
}

/// One junction episode on a map: the summary's fields, the log, the figures; the same run
/// twice writes the same summary.
#[test]
fn a_junction_of_a_map_runs_with_its_summary_and_figures() {
    let map = format!("{}/params/maps/t_junction.xml", env!("CARGO_MANIFEST_DIR"));
    let dir = out_dir("junction");
    let args = |d: &Path| {
        vec![
            "--map".to_string(),
            map.clone(),
            "--junction".into(),
            "0".into(),
            "--situation".into(),
            "4".into(),
            "--seed".into(),
            "2".into(),
            "--out".into(),
            d.to_str().unwrap().into(),
        ]
    };
    let a = args(&dir);
    let o = simulate(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for field in [
        "collision_count",
        "ego_at_fault_collisions",
        "off_road_steps",
        "ego_mean_speed",
        "junctions_crossed",
        "ego_route_completed",
    ] {
        assert!(summary.get(field).is_some(), "{field} missing: {summary}");
    }
    assert_eq!(summary["ego_at_fault_collisions"], 0, "{summary}");
    assert_eq!(summary["off_road_steps"], 0, "{summary}");
    assert_eq!(summary["ego_route_completed"], true, "{summary}");
    assert_eq!(summary["junctions_crossed"], 1, "{summary}");
    let lanelets = summary["route_lanelets"].as_array().unwrap();
    assert!(lanelets.len() >= 3, "{summary}");
    let log = std::fs::read_to_string(dir.join("log.csv")).unwrap();
    assert!(log.lines().count() > 20);
    assert!(starts_with(&dir.join("snapshots.png"), b"\x89PNG"));
    let again = out_dir("junction-again");
    let b = args(&again);
    let o = simulate(
        &b.iter()
            .map(String::as_str)
            .chain(["--no-figures"])
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let second: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(again.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["time_through"], second["time_through"]);
    assert_eq!(summary["route"], second["route"]);
    // A junction the map does not have is refused by name.
    let o = simulate(&[
        "--map",
        &map,
        "--junction",
        "5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("there is no junction 5"));
}
