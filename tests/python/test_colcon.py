"""The ament package `pgame` (ament/): colcon from PyPI discovers `pgame_msgs` and `pgame` in
the checkout and builds `pgame` from its own base path (its CMakeLists.txt runs cargo; here with the profile and
target directory the suite's binaries came from, so cargo finds them up to date); the
install tree has the ament layout; sourcing colcon's setup.bash puts the package on
AMENT_PREFIX_PATH; the installed launch file resolves every file through the package's share
directory (ament_index, by test_launch.py's stand-in) and nothing through the repository;
and the installed nodes run closed loop on the installed parameter files.

`pgame_msgs` is discovered but not built here: rosidl needs a ROS installation. Neither are
`ros2 run` / `ros2 launch` / `ros2 param load` run: ros2cli is not on PyPI; what they look up
(the index marker, lib/pgame/<executable>, share/pgame/launch/<file>) is checked instead."""

import json
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

from conftest import REPO, _bin_dir, cargo_profile
from test_launch import entities_by_type, load_description, scenario_of

NODES = ("pgame_planner", "pgame_traffic")


def colcon(*args, cwd, env=None):
    r = subprocess.run([sys.executable, "-m", "colcon", *args], cwd=cwd, env=env, text=True,
                       capture_output=True, timeout=900)
    assert r.returncode == 0, f"colcon {' '.join(args)} exited {r.returncode}\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}"
    return r.stdout


@pytest.fixture(scope="module")
def install(bin_dir, tmp_path_factory):
    """`colcon build` of the checkout's `pgame`; returns the install base."""
    if os.environ.get("PGAME_BIN_DIR"):
        pytest.skip("PGAME_BIN_DIR: prebuilt binaries, no cargo target directory to build from")
    ws = tmp_path_factory.mktemp("colcon_ws")
    env = dict(os.environ)
    env["CARGO_TARGET_DIR"] = str(_bin_dir().parent)
    env.pop("AMENT_PREFIX_PATH", None)
    # The suite's binaries: its profile, the crate's default features (a release build would
    # take the package's defaults, the lean `--no-default-features --features ros`).
    # Only ament/ as the base path: pgame_msgs (an exec_depend) cannot be built here, and a
    # discovered but unbuilt dependency would stop colcon; outside the workspace it is taken
    # as installed elsewhere.
    colcon("build", "--base-paths", str(REPO / "ament"),
           "--build-base", str(ws / "build"), "--install-base", str(ws / "install"),
           "--cmake-args", f"-DPGAME_CARGO_PROFILE={cargo_profile()}", "-DPGAME_DEFAULT_FEATURES=ON",
           cwd=ws, env=env)
    return ws / "install"


def test_colcon_discovers_both_packages_of_the_checkout(tmp_path):
    listed = colcon("list", "--base-paths", str(REPO), cwd=tmp_path)
    rows = {line.split("\t")[0]: line.split("\t") for line in listed.splitlines() if line.strip()}
    assert set(rows) == {"pgame", "pgame_msgs"}, listed
    assert pathlib.Path(rows["pgame"][1]).resolve() == REPO / "ament"
    assert pathlib.Path(rows["pgame_msgs"][1]).resolve() == REPO / "msg"
    assert all(r[2].strip() == "(ros.ament_cmake)" for r in rows.values()), listed


def test_install_tree_has_the_ament_layout(install, bin_dir):
    prefix = install / "pgame"
    for node in NODES:
        exe = prefix / "lib" / "pgame" / node
        assert exe.is_file() and os.access(exe, os.X_OK), exe
        assert exe.read_bytes() == (_bin_dir() / node).read_bytes(), f"{exe} is not cargo's {node}"
    assert (prefix / "share" / "ament_index" / "resource_index" / "packages" / "pgame").is_file()
    share = prefix / "share" / "pgame"
    assert (share / "package.xml").read_text() == (REPO / "ament" / "package.xml").read_text()
    assert (share / "launch" / "pgame.launch.py").read_text() == (REPO / "launch_scripts" / "pgame.launch.py").read_text()
    assert (share / "rviz" / "pgame.rviz").is_file()
    for f in ("planner.yaml", "traffic.yaml", "scenarios/lane_change_1.yaml", "scenarios/intersection.yaml"):
        assert (share / "params" / f).read_text() == (REPO / "params" / f).read_text(), f
    assert (share / "local_setup.dsv").read_text().strip() == "prepend-non-duplicate;AMENT_PREFIX_PATH;"


def sourced_env(install):
    """The environment after `source install/setup.bash` (colcon's script, the package's
    local_setup hooks through it)."""
    r = subprocess.run(["bash", "-c", f"source '{install}/setup.bash' && env -0"], text=True,
                       capture_output=True, timeout=60, env={"PATH": os.environ["PATH"], "HOME": "/root"})
    assert r.returncode == 0, r.stderr
    return dict(kv.split("=", 1) for kv in r.stdout.split("\0") if "=" in kv)


def test_setup_bash_puts_the_package_on_ament_prefix_path(install):
    env = sourced_env(install)
    prefixes = env.get("AMENT_PREFIX_PATH", "").split(os.pathsep)
    assert str(install / "pgame") in prefixes, env.get("AMENT_PREFIX_PATH")


def test_installed_launch_file_resolves_its_files_through_the_share_directory(install, monkeypatch):
    share = install / "pgame" / "share" / "pgame"
    monkeypatch.setenv("AMENT_PREFIX_PATH", sourced_env(install)["AMENT_PREFIX_PATH"])
    by_type = entities_by_type(load_description(share / "launch" / "pgame.launch.py", monkeypatch))
    nodes = {n.kwargs["name"]: n.kwargs for n in by_type["Node"]}
    paths = []
    for name in NODES:
        n = nodes[name]
        # `ros2 run`/launch_ros look the executable up as lib/<package>/<executable>.
        assert (share.parent.parent / "lib" / n["package"] / n["executable"]).is_file(), n
        files, overrides = n["parameters"]
        directory, _ = scenario_of(overrides["scenario"])
        paths += [files, directory]
    paths.append(nodes["rviz2"]["arguments"][1])
    for p in paths:
        p = pathlib.Path(p)
        assert p.exists(), p
        assert share in p.parents, f"{p} is not in the package's share directory {share}"
        assert REPO not in p.resolve().parents, f"{p} resolves into the repository"
    default = next(a.kwargs["default_value"] for a in by_type["DeclareLaunchArgument"] if a.args[0] == "scenario")
    assert (share / "params" / "scenarios" / default).is_file(), default


def test_installed_nodes_run_closed_loop_on_the_installed_files(install, ns, tmp_path):
    """The installed executables with the installed parameter files and scenario, lockstep
    in sim time, from a directory outside the repository."""
    prefix = install / "pgame"
    params = prefix / "share" / "pgame" / "params"
    scenario = params / "scenarios" / "lane_change_1.yaml"
    ns.popen([prefix / "lib" / "pgame" / "pgame_planner", "--ros-args", "--params-file", params / "planner.yaml",
              "-p", "use_sim_time:=true", "-p", f"scenario:={scenario}"], cwd=tmp_path)
    out = tmp_path / "out"
    ns.run([prefix / "lib" / "pgame" / "pgame_traffic", "--ros-args", "--params-file", params / "traffic.yaml",
            "-p", f"scenario:={scenario}", "-p", "mode:=lockstep", "-p", "duration:=8.0",
            "-p", f"summary_dir:={out}"], timeout=120, env=None)
    s = json.loads((out / "summary.json").read_text())
    assert s["collision_count"] == 0 and s["duration"] >= 8.0 - 1e-9, s
    assert [c["to_lane"] for c in s["ego_lane_changes"]] == [2], s
