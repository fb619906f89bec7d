//! docs/parameters.md is generated from the nodes' parameter declarations
//! (`PLANNER_PARAMS`, `TRAFFIC_PARAMS`) and must equal what they render: a changed default,
//! unit, range, description or live flag fails here until the file is regenerated with
//! `PGAME_BLESS=1 cargo test --test parameter_reference`.
#![cfg(feature = "ros")]

use pgame::ros::args::parameter_reference;
use pgame::ros::planner::PLANNER_PARAMS;
use pgame::ros::traffic_node::TRAFFIC_PARAMS;

const HEADER: &str = "\
# Parameters

Generated from the parameter declarations of the two nodes (`PLANNER_PARAMS`,
`TRAFFIC_PARAMS`) by `tests/parameter_reference.rs`, which fails when this file and the
declarations disagree. Do not edit by hand; regenerate with

```
PGAME_BLESS=1 cargo test --test parameter_reference
```

Ranges are those of each parameter's ROS descriptor (`ros2 param describe`): `(a, b]`
excludes `a`. A value outside is refused with the reason, at start-up and on a live write.
*live* parameters can be changed while the node runs (`ros2 param set`; they take effect
at the next decision), *read-only* ones only at start-up (`--params-file`, `-p`). Both
nodes also have `use_sim_time` (bool, default `false`, read-only). The parameter files
[params/planner.yaml](../params/planner.yaml) and [params/traffic.yaml](../params/traffic.yaml)
hold the same defaults with comments; [ros-interface.md](ros-interface.md#parameters)
explains how a scenario sets the planner's starting values.
";

fn expected() -> String {
    format!(
        "{HEADER}\n{}\n{}",
        parameter_reference("`pgame_planner`", PLANNER_PARAMS),
        parameter_reference("`pgame_traffic`", TRAFFIC_PARAMS)
    )
}

#[test]
fn docs_parameters_md_is_the_rendered_declarations() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/parameters.md");
    let want = expected();
    if std::env::var_os("PGAME_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(path, &want).expect("write docs/parameters.md");
        return;
    }
    let got = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        got == want,
        "docs/parameters.md is out of date with the parameter declarations; regenerate it with \
         `PGAME_BLESS=1 cargo test --test parameter_reference`"
    );
}

#[test]
fn a_changed_default_changes_the_reference() {
    use pgame::ros::args::{checks, ParamDecl, ParamValue, Range};
    let decl = |default: f64| ParamDecl {
        name: "decision_period",
        default: ParamValue::Double(default),
        description: "[s] time between decisions",
        range: Range::above_zero(5.0),
        check: checks::positive,
        read_only: true,
    };
    let row = parameter_reference("t", &[decl(0.5)]);
    assert!(
        row.ends_with(
            "| `decision_period` | `0.5` | s | (0, 5] | read-only | time between decisions |\n"
        ),
        "{row}"
    );
    assert_ne!(row, parameter_reference("t", &[decl(0.25)]));
}
