//! `pgame study` refuses bad arguments with a clear message and writes the table files.

use std::process::Command;

fn pgame(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pgame"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("RUST_BACKTRACE", "0")
        .output()
        .unwrap()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn bad_arguments_fail_with_a_clear_message() {
    let dir = std::env::temp_dir().join(format!("pgame-study-cli-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let o = pgame(&["study", "--table", "1", "--episodes", "0", "--out", out]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("--episodes must be at least 1"),
        "{}",
        stderr(&o)
    );
    let o = pgame(&["study", "--table", "4", "--episodes", "2", "--out", out]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("unknown table 4"), "{}", stderr(&o));
    // A path below a regular file cannot be a directory.
    let file = std::env::temp_dir().join(format!("pgame-study-file-{}", std::process::id()));
    std::fs::write(&file, b"x").unwrap();
    let below = file.join("out");
    let o = pgame(&[
        "study",
        "--table",
        "3",
        "--episodes",
        "2",
        "--out",
        below.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("cannot create output directory"),
        "{}",
        stderr(&o)
    );
    let o = pgame(&[
        "study",
        "--table",
        "3",
        "--episodes",
        "2",
        "--out",
        out,
        "--methods",
        "magic",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no method 'magic'"), "{}", stderr(&o));
    std::fs::remove_file(&file).ok();
}

#[test]
fn a_small_table_writes_every_output() {
    let dir = std::env::temp_dir().join(format!("pgame-study-run-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let o = pgame(&[
        "study",
        "--table",
        "3",
        "--episodes",
        "3",
        "--seed",
        "2",
        "--out",
        out,
        "--jobs",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["table.md", "table.csv", "table.json", "collisions.csv"] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(!text.is_empty(), "{f} is empty");
    }
    let csv = std::fs::read_to_string(dir.join("table.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        9,
        "header + the paper's 6 columns + finite_pfo_rss with NE and constant-speed traffic"
    );
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .contains("ego_at_fault_collisions"));
    // One episodes.csv row per situation and column; each column's mean of the rows is the
    // table's average ego speed.
    let episodes = std::fs::read_to_string(dir.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 1 + 8 * 3, "{episodes}");
    for rec in csv.lines().skip(1) {
        let f: Vec<&str> = rec.split(',').collect();
        let speeds: Vec<f64> = episodes
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .filter(|e| e[0] == f[0] && e[1] == f[1])
            .map(|e| e[3].parse().unwrap())
            .collect();
        assert_eq!(speeds.len(), 3, "{rec}");
        let mean = speeds.iter().sum::<f64>() / 3.0;
        let avg: f64 = f[5].parse().unwrap();
        assert!((mean - avg).abs() < 1e-5, "{rec}: {mean}");
    }
    // Every collision row names a replay scenario that exists.
    let col = std::fs::read_to_string(dir.join("collisions.csv")).unwrap();
    for line in col.lines().skip(1) {
        let replay = line.rsplit(',').next().unwrap();
        assert!(dir.join(replay).exists(), "{replay} missing");
    }
    // The avoidability check gives a verdict for every collision of the table.
    let o = pgame(&["study", "--check-avoidable", out, "--seed", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let verdicts = std::fs::read_to_string(dir.join("avoidability.csv")).unwrap();
    assert_eq!(verdicts.lines().count(), col.lines().count());
    for line in verdicts.lines().skip(1) {
        let v = line.split(',').nth(4).unwrap();
        assert!(
            ["avoidable", "unavoidable", "not_found"].contains(&v),
            "{line}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `--replay-all` writes a replay scenario for every situation of every column (not only for
/// collisions), and `pgame simulate` runs one.
#[test]
fn replay_all_writes_a_scenario_per_situation() {
    let dir = std::env::temp_dir().join(format!("pgame-study-replays-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let o = pgame(&[
        "study",
        "--table",
        "1",
        "--methods",
        "finite_pfo",
        "--episodes",
        "2",
        "--first",
        "7",
        "--out",
        out,
        "--jobs",
        "1",
        "--replay-all",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(dir.join("replay"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let mut want: Vec<String> = ["ne", "constant_speed", "random_acceleration"]
        .iter()
        .flat_map(|t| [7, 8].map(|k| format!("finite_pfo_{t}_{k}.yaml")))
        .collect();
    want.sort();
    assert_eq!(names, want);
    let sim = dir.join("sim");
    let o = pgame(&[
        "simulate",
        "--scenario",
        dir.join("replay/finite_pfo_constant_speed_8.yaml")
            .to_str()
            .unwrap(),
        "--out",
        sim.to_str().unwrap(),
        "--reproducible",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(sim.join("summary.json").exists());
    std::fs::remove_dir_all(&dir).ok();
}

/// The junction study on a map nobody here wrote (CARLA's Town01, OpenDRIVE): both egos over
/// the same situations, every output file, the planner never at fault.
#[test]
fn the_junction_study_runs_on_a_carla_town() {
    let dir = std::env::temp_dir().join(format!("pgame-study-junction-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let o = pgame(&[
        "study",
        "--junction-map",
        "tests/data/opendrive/Town01.xodr",
        "--junction",
        "2",
        "--episodes",
        "12",
        "--seed",
        "5",
        "--out",
        out,
        "--jobs",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("table.json")).unwrap()).unwrap();
    assert_eq!(table["junctions"], 12, "{table}");
    assert!(table["routes"].as_array().unwrap().len() >= 4, "{table}");
    assert!(table["fit_error"].as_f64().unwrap() <= 0.1, "{table}");
    let cols = table["columns"].as_array().unwrap();
    assert_eq!(cols.len(), 2);
    assert_eq!(cols[0]["ego"], "planner");
    assert_eq!(cols[0]["episodes"], 12);
    assert_eq!(cols[0]["ego_at_fault"], 0, "{table}");
    assert!(cols[0]["completed"].as_u64().unwrap() >= 10, "{table}");
    let csv = std::fs::read_to_string(dir.join("episodes.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 12);
    let md = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(md.contains("| planner | 12 |"), "{md}");
    // A junction the map does not have, and a map that is not there, are refused by name.
    let o = pgame(&[
        "study",
        "--junction-map",
        "tests/data/opendrive/Town01.xodr",
        "--junction",
        "99",
        "--out",
        out,
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("there is no junction 99: the map has 12"),
        "{}",
        stderr(&o)
    );
    let o = pgame(&["study", "--junction-map", "no/such/map.osm", "--out", out]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no/such/map.osm"), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).ok();
}

/// The on-ramp study on the motorway map: both egos over the same situations, the merge and
/// the safety counts in the table agree with the episodes, nobody is at fault; a map without
/// an acceleration lane and an on-ramp the map does not have are refused by name.
#[test]
fn on_ramp_study_runs_both_egos_on_the_motorway_map() {
    let dir = std::env::temp_dir().join(format!("pgame-on-ramp-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let o = pgame(&[
        "study",
        "--on-ramp-map",
        "params/maps/motorway_ramps.osm",
        "--episodes",
        "10",
        "--seed",
        "3",
        "--out",
        out,
        "--jobs",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("table.json")).unwrap()).unwrap();
    assert_eq!(
        table["ramp_lanelets"],
        serde_json::json!([102, 103, 104]),
        "{table}"
    );
    assert_eq!(table["target"], 204, "{table}");
    let cols = table["columns"].as_array().unwrap();
    assert_eq!(cols.len(), 2);
    let csv = std::fs::read_to_string(dir.join("episodes.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 2 * 10);
    for (c, ego) in cols.iter().zip(["planner", "idm_mobil"]) {
        assert_eq!(c["ego"], ego);
        assert_eq!(c["episodes"], 10);
        assert_eq!(c["ego_at_fault"], 0, "{table}");
        let merged = rows
            .iter()
            .filter(|r| r[0] == ego && !r[4].is_empty())
            .count();
        assert_eq!(c["merged"], merged as u64, "{table}");
        // A merge is before the lane's end: the ego's front short of it.
        for r in rows.iter().filter(|r| r[0] == ego && !r[5].is_empty()) {
            assert!(r[5].parse::<f64>().unwrap() >= 0.0, "{r:?}");
        }
    }
    // The same situations for both egos: one density per situation.
    for k in 0..10 {
        let d: Vec<&str> = rows
            .iter()
            .filter(|r| r[1] == k.to_string())
            .map(|r| r[2])
            .collect();
        assert_eq!(d.len(), 2);
        assert_eq!(d[0], d[1]);
    }
    let o = pgame(&[
        "study",
        "--on-ramp-map",
        "params/maps/t_junction.osm",
        "--out",
        out,
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("acceleration lanes"), "{}", stderr(&o));
    let o = pgame(&[
        "study",
        "--on-ramp-map",
        "params/maps/motorway_ramps.osm",
        "--on-ramp",
        "3",
        "--out",
        out,
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("there is no number 3"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(&dir).ok();
}
