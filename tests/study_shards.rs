//! Sharded table studies through the CLI and deploy/run-shard.sh: shards run as a
//! Kubernetes Indexed Job or a Slurm array would run them (the same environment variables),
//! merged, give the outputs of one run of the whole range (timing aside); a killed run
//! resumed gives the outputs of one never killed; merge refuses what does not belong
//! together, naming it.
//!
//! Table I's envelope columns (`finite_pfo_rss`, `continuous_pfo_rss` among NE,
//! constant-speed and random traffic) on situations 40..46.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const FIRST: &str = "40";
const EPISODES: &str = "6";
const COLUMNS: usize = 6;

fn study_args() -> Vec<&'static str> {
    vec![
        "--table",
        "1",
        "--methods",
        "finite_pfo_rss,continuous_pfo_rss",
        "--envelope",
        "params/scenarios/intersection_envelope.yaml",
        "--first",
        FIRST,
        "--episodes",
        EPISODES,
        "--seed",
        "1",
    ]
}

fn pgame(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_pgame"));
    c.args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("RUST_BACKTRACE", "0");
    c
}

fn run(mut c: Command) -> Output {
    c.output().expect("the command starts")
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn err(o: &Output) -> String {
    assert!(
        !o.status.success(),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pgame-shards-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    d
}

fn single_run(out: &Path, jobs: &str) {
    let mut args = vec!["study"];
    args.extend(study_args());
    args.extend(["--jobs", jobs, "--out", out.to_str().unwrap()]);
    ok(&run(pgame(&args)));
}

/// `table.json` without its wall-clock fields.
fn table_without_timing(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("table.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for rec in v.as_array_mut().expect("one record per column") {
        let o = rec.as_object_mut().unwrap();
        assert!(o.remove("avg_decision_ms").is_some());
        assert!(o.remove("max_decision_ms").is_some());
    }
    v
}

/// `episodes.csv` without its last two (wall-clock) columns.
fn episodes_without_timing(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("episodes.csv")).unwrap();
    let mut out = String::new();
    for (i, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        if i == 0 {
            assert_eq!(&f[f.len() - 2..], ["decision_ms_sum", "decision_ms_max"]);
        }
        out.push_str(&f[..f.len() - 2].join(","));
        out.push('\n');
    }
    out
}

fn assert_same_outputs(a: &Path, b: &Path) {
    assert_eq!(
        table_without_timing(a),
        table_without_timing(b),
        "{a:?} vs {b:?}"
    );
    let ea = episodes_without_timing(a);
    assert_eq!(ea.lines().count(), 1 + COLUMNS * 6);
    assert_eq!(ea, episodes_without_timing(b), "{a:?} vs {b:?}");
    let ca = std::fs::read_to_string(a.join("collisions.csv")).unwrap();
    assert_eq!(
        ca,
        std::fs::read_to_string(b.join("collisions.csv")).unwrap()
    );
    for line in ca.lines().skip(1) {
        let replay = line.rsplit(',').next().unwrap();
        assert!(b.join(replay).exists(), "{replay} missing in {b:?}");
    }
}

fn shard_script(env: &[(&str, String)], jobs: &str) -> Output {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("deploy/run-shard.sh");
    let mut c = Command::new("sh");
    c.arg(script)
        .args(study_args())
        .args(["--jobs", jobs])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("PGAME", env!("CARGO_BIN_EXE_pgame"))
        .env("RUST_BACKTRACE", "0")
        .env_remove("JOB_COMPLETION_INDEX")
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("SLURM_ARRAY_TASK_COUNT")
        .env_remove("SHARDS");
    for (k, v) in env {
        c.env(k, v);
    }
    run(c)
}

fn merge(dirs: &[PathBuf], out: &Path) -> Output {
    let mut args: Vec<String> = vec!["study".into(), "merge".into()];
    args.extend(dirs.iter().map(|d| d.display().to_string()));
    args.extend(["--out".into(), out.display().to_string()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    run(pgame(&args))
}

fn edit_manifest(dir: &Path, f: impl FnOnce(&mut serde_json::Value)) {
    let p = dir.join("manifest.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    f(&mut v);
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.path().is_file() {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn shards_run_by_job_engine_variables_merge_into_the_single_run() {
    let single = tmp("single");
    single_run(&single, "2");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(single.join("manifest.json")).unwrap())
            .unwrap();
    assert_eq!(manifest["first"], 40);
    assert_eq!(manifest["episodes"], 6);
    assert!(manifest["finished"].is_string());
    assert_eq!(manifest["counts"].as_array().unwrap().len(), COLUMNS);
    assert_eq!(manifest["commit"].as_str().unwrap().len(), 40, "{manifest}");

    // A Kubernetes Indexed Job of 4 completions, one thread per pod.
    let k8s = tmp("k8s");
    for i in 0..4 {
        let o = shard_script(
            &[
                ("JOB_COMPLETION_INDEX", i.to_string()),
                ("SHARDS", "4".into()),
                ("STUDY_OUT", k8s.display().to_string()),
            ],
            "1",
        );
        ok(&o);
    }
    let shards: Vec<PathBuf> = (0..4).map(|i| k8s.join(format!("shard-{i}"))).collect();
    // 6 situations in 4 contiguous shards: 2, 2, 1, 1.
    let m3: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(shards[3].join("manifest.json")).unwrap())
            .unwrap();
    assert_eq!(
        (m3["first"].as_u64(), m3["episodes"].as_u64()),
        (Some(45), Some(1))
    );
    let merged = k8s.join("merged");
    ok(&merge(&shards, &merged));
    assert_same_outputs(&single, &merged);
    // Merging again (inputs in another order) gives the same files.
    let before = std::fs::read_to_string(merged.join("table.json")).unwrap();
    let rev: Vec<PathBuf> = shards.iter().rev().cloned().collect();
    ok(&merge(&rev, &merged));
    assert_eq!(
        before,
        std::fs::read_to_string(merged.join("table.json")).unwrap()
    );
    assert!(std::fs::read_to_string(merged.join("table.md"))
        .unwrap()
        .contains("Clopper-Pearson"));

    // A Slurm array of 3 tasks, two threads each.
    let slurm = tmp("slurm");
    for i in 0..3 {
        ok(&shard_script(
            &[
                ("SLURM_ARRAY_TASK_ID", i.to_string()),
                ("SLURM_ARRAY_TASK_COUNT", "3".into()),
                ("STUDY_OUT", slurm.display().to_string()),
            ],
            "2",
        ));
    }
    let sshards: Vec<PathBuf> = (0..3).map(|i| slurm.join(format!("shard-{i}"))).collect();
    ok(&merge(&sshards, &slurm.join("merged")));
    assert_same_outputs(&single, &slurm.join("merged"));

    // Without an index the script says which variable it needs.
    let o = shard_script(&[("STUDY_OUT", slurm.display().to_string())], "1");
    assert!(err(&o).contains("JOB_COMPLETION_INDEX"));

    // What merge refuses, naming the shards.
    let bad = tmp("bad");
    let e = err(&merge(
        &[shards[0].clone(), shards[1].clone(), shards[3].clone()],
        &bad,
    ));
    assert!(e.contains("situations 44..45 are missing"), "{e}");
    let e = err(&merge(
        &[shards[0].clone(), shards[1].clone(), shards[2].clone()],
        &bad,
    ));
    assert!(e.contains("shards 3/4 not given"), "{e}");
    let e = err(&merge(&[single.clone(), shards[0].clone()], &bad));
    assert!(e.contains("overlap"), "{e}");
    let other = tmp("other-seed");
    copy_dir(&shards[1], &other);
    edit_manifest(&other, |m| m["seed"] = 2.into());
    let e = err(&merge(&[shards[0].clone(), other.clone()], &bad));
    assert!(
        e.contains("seed is 1 in") && e.contains("other-seed"),
        "{e}"
    );
    edit_manifest(&other, |m| {
        m["seed"] = 1.into();
        m["commit"] = "0000000".into();
    });
    let e = err(&merge(&[shards[0].clone(), other.clone()], &bad));
    assert!(e.contains("commit is"), "{e}");
    edit_manifest(&other, |m| {
        m["commit"] = manifest["commit"].clone();
        m["columns"].as_array_mut().unwrap().pop();
    });
    let e = err(&merge(&[shards[0].clone(), other.clone()], &bad));
    assert!(e.contains("methods is"), "{e}");
    edit_manifest(&other, |m| {
        m["columns"] = manifest["columns"].clone();
        m["finished"] = serde_json::Value::Null;
    });
    let e = err(&merge(&[shards[0].clone(), other.clone()], &bad));
    assert!(e.contains("unfinished"), "{e}");
    let e = err(&merge(&[shards[0].clone()], &shards[0]));
    assert!(e.contains("is one of the inputs"), "{e}");
    let e = err(&merge(&[PathBuf::from("params")], &bad));
    assert!(e.contains("is not a study output"), "{e}");
    assert!(!bad.join("table.json").exists());

    // The same split run again is refused into another run's directory.
    let o = run(pgame(&[
        "study",
        "--table",
        "1",
        "--methods",
        "finite_pfo_rss",
        "--episodes",
        "2",
        "--out",
        single.to_str().unwrap(),
    ]));
    assert!(err(&o).contains("holds another run"));
    for d in [single, k8s, slurm, other, bad] {
        std::fs::remove_dir_all(d).ok();
    }
}

#[test]
fn a_killed_run_resumes_to_the_outputs_of_one_never_killed() {
    let whole = tmp("whole");
    single_run(&whole, "2");
    let killed = tmp("killed");
    let mut args = vec!["study"];
    args.extend(study_args());
    args.extend(["--jobs", "1", "--out", killed.to_str().unwrap()]);
    let mut c = pgame(&args);
    let mut child = c
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let rows = killed.join("episodes.csv");
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let n = std::fs::read_to_string(&rows)
            .map(|t| t.lines().count())
            .unwrap_or(0);
        if n > 4 || Instant::now() > deadline {
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success(), "the run finished before it was killed");
    let manifest = std::fs::read_to_string(killed.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"finished\": null"), "{manifest}");
    let done = std::fs::read_to_string(&rows).unwrap().lines().count() - 1;
    assert!(done < COLUMNS * 6, "{done}");
    // A row cut short by the kill.
    let mut text = std::fs::read_to_string(&rows).unwrap();
    text.push_str("continuous_pfo_rss,ne,4");
    std::fs::write(&rows, text).unwrap();

    let o = run(pgame(&args));
    ok(&o);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains(&format!("{done} of {} episodes already done", COLUMNS * 6)),
        "{stdout}"
    );
    assert_same_outputs(&whole, &killed);
    // Re-running a finished run changes nothing.
    ok(&run(pgame(&args)));
    assert_same_outputs(&whole, &killed);
    for d in [whole, killed] {
        std::fs::remove_dir_all(d).ok();
    }
}
