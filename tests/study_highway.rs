//! The highway study on a tiny run: its outputs' shape, its replays, its determinism, and the
//! IDM/MOBIL baseline ego in light traffic.

use pgame::sim::Scenario;
use pgame::study::highway::{self, HighwayConfig, HighwayMethod, HighwayResult, HighwayStudy};

fn study(density: f64, duration: f64) -> HighwayStudy {
    let mut cfg = HighwayConfig::new(density);
    cfg.duration = duration;
    HighwayStudy::new(cfg).expect("valid study")
}

fn timing_free(r: &HighwayResult) -> Vec<String> {
    r.columns
        .iter()
        .flat_map(|c| {
            c.outcomes.iter().map(move |o| {
                format!(
                    "{} {} {:.9} {:?} {} {}",
                    c.method.name(),
                    o.situation,
                    o.ego_mean_speed,
                    o.collision.map(|k| (k.other, k.blame, k.time)),
                    o.off_road,
                    o.decisions
                )
            })
        })
        .collect()
}

#[test]
fn a_tiny_study_writes_exactly_the_table_keys_and_loadable_replays() {
    let s = study(1800.0, 3.0);
    let r = s
        .run(&HighwayMethod::ALL, 0, 2, 7, &|| {})
        .expect("study runs");
    let json: serde_json::Value = serde_json::from_str(&highway::json(&r).expect("json")).unwrap();
    let cols = json.as_array().expect("one record per method");
    assert_eq!(cols.len(), 3);
    let mut keys = vec![
        "method",
        "density",
        "lane_width",
        "inattentive_share",
        "episodes",
        "collisions",
        "ego_at_fault_collisions",
        "off_road",
        "avg_ego_speed",
        "avg_decision_ms",
        "max_decision_ms",
        "envelope_bound_fraction",
        "hard_brakes",
        "hard_brakes_minimal_risk",
        "hard_brake_causes",
        "collision_rate_ci95_low",
        "collision_rate_ci95_high",
        "ego_at_fault_rate_ci95_low",
        "ego_at_fault_rate_ci95_high",
        "avg_ego_speed_std_error",
    ];
    keys.sort_unstable();
    for (c, m) in cols.iter().zip(["pfo", "pfo_paper", "idm_mobil"]) {
        let obj = c.as_object().expect("record");
        let mut got: Vec<&str> = obj.keys().map(String::as_str).collect();
        got.sort_unstable();
        assert_eq!(got, keys);
        assert_eq!(obj["method"], m);
        assert_eq!(obj["episodes"], 2);
        assert!(obj["avg_ego_speed"].as_f64().unwrap() > 15.0);
    }
    // Every method's replay file is a scenario `pgame simulate` accepts.
    let dir = std::env::temp_dir().join(format!("pgame_study_highway_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for m in HighwayMethod::ALL {
        let sc = s.scenario(m, 7, 1);
        let path = dir.join(format!("{}.yaml", m.name()));
        std::fs::write(&path, serde_saphyr::to_string(&sc).unwrap()).unwrap();
        let back = Scenario::load(&path).expect("replay loads");
        assert_eq!(back, sc);
        assert!(back.vehicles.len() > 10, "traffic at 1800 veh/h");
    }
    std::fs::remove_dir_all(&dir).ok();
    // Pfo marks the traffic non-strategic; the paper's method does not.
    assert!(!s
        .scenario(HighwayMethod::Pfo, 7, 1)
        .non_strategic
        .is_empty());
    assert!(s
        .scenario(HighwayMethod::PfoPaper, 7, 1)
        .non_strategic
        .is_empty());
}

#[test]
fn episodes_do_not_depend_on_the_number_of_threads() {
    let s = study(2400.0, 8.0);
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| s.run(&[HighwayMethod::IdmMobil], 3, 4, 11, &|| {}))
            .unwrap()
    };
    assert_eq!(timing_free(&run(1)), timing_free(&run(2)));
}

#[test]
fn an_idm_mobil_ego_in_light_traffic_has_no_collision() {
    let r = study(1200.0, 30.0)
        .run(&[HighwayMethod::IdmMobil], 0, 4, 1, &|| {})
        .expect("study runs");
    let m = &r.columns[0].summary;
    assert_eq!(m.collisions, 0, "{:?}", r.columns[0].outcomes);
    assert_eq!(m.off_road, 0);
    assert!(m.avg_ego_speed > 20.0);
}
