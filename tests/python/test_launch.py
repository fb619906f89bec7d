"""launch_scripts/pgame.launch.py as ROS users write it. launch_ros is not on PyPI, so its
structure is checked by running generate_launch_description() against recording stand-ins
for the launch / launch_ros classes it uses, and ament_index_python (not on PyPI either)
by a stand-in that looks packages up in AMENT_PREFIX_PATH as the real one does; and the nodes
are started with the command line launch_ros builds from such a description (--ros-args,
--log-level, __node/__ns remaps, the parameter file, then a generated `/**` parameter file
with the launch arguments), as a ROS user's `ros2 launch` would. The installed copy of the
launch file, in a colcon install tree: test_colcon.py."""

import importlib.util
import os
import pathlib
import py_compile
import subprocess
import sys
import time
import types

import pytest

from conftest import REPO

LAUNCH = REPO / "launch_scripts" / "pgame.launch.py"


class Recorded:
    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class LaunchConfiguration(Recorded):
    def __repr__(self):
        return f"LC({self.args[0]})"


class PackageNotFoundError(KeyError):
    pass


def get_package_share_directory(name):
    """ament_index_python.packages.get_package_share_directory: the first prefix of
    AMENT_PREFIX_PATH whose ament index has the package's marker, then its share/NAME."""
    for prefix in filter(None, os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)):
        marker = pathlib.Path(prefix, "share", "ament_index", "resource_index", "packages", name)
        if marker.is_file():
            return str(pathlib.Path(prefix, "share", name))
    raise PackageNotFoundError(f"package '{name}' not found, searching AMENT_PREFIX_PATH")


def fake_modules():
    mods = {}

    def mod(name, **classes):
        m = types.ModuleType(name)
        for k, v in classes.items():
            setattr(m, k, v)
        mods[name] = m

    def cls(n):
        return type(n, (Recorded,), {})

    mod("ament_index_python")
    mod("ament_index_python.packages", get_package_share_directory=get_package_share_directory,
        PackageNotFoundError=PackageNotFoundError)
    mod("launch", LaunchDescription=cls("LaunchDescription"))
    mod("launch.actions", DeclareLaunchArgument=cls("DeclareLaunchArgument"),
        EmitEvent=cls("EmitEvent"), RegisterEventHandler=cls("RegisterEventHandler"))
    mod("launch.conditions", IfCondition=cls("IfCondition"))
    mod("launch.event_handlers", OnProcessExit=cls("OnProcessExit"))
    mod("launch.events", Shutdown=cls("Shutdown"))
    mod("launch.substitutions", LaunchConfiguration=LaunchConfiguration,
        PathJoinSubstitution=cls("PathJoinSubstitution"))
    mod("launch_ros")
    mod("launch_ros.actions", Node=cls("Node"))
    mod("launch_ros.parameter_descriptions", ParameterValue=cls("ParameterValue"))
    return mods


def load_description(launch_file, monkeypatch):
    """generate_launch_description() of `launch_file` against the stand-ins."""
    py_compile.compile(str(launch_file), doraise=True)
    for name, m in fake_modules().items():
        monkeypatch.setitem(sys.modules, name, m)
    spec = importlib.util.spec_from_file_location("pgame_launch", launch_file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.generate_launch_description()


def entities_by_type(description):
    by_type = {}
    for e in description.args[0]:
        by_type.setdefault(type(e).__name__, []).append(e)
    return by_type


def lc(x):
    """The launch argument a value stands for (through ParameterValue)."""
    if type(x).__name__ == "ParameterValue":
        x = x.args[0]
    return x.args[0] if isinstance(x, LaunchConfiguration) else x


def scenario_of(value):
    """(directory, launch argument) of the scenario parameter: PathJoinSubstitution of the
    package's scenario directory and the `scenario` argument."""
    join = value.args[0]
    assert type(join).__name__ == "PathJoinSubstitution", join
    directory, argument = join.args[0]
    return directory, lc(argument)


@pytest.fixture
def share(tmp_path, monkeypatch):
    """An install prefix with `pgame`'s ament index marker, on AMENT_PREFIX_PATH."""
    prefix = tmp_path / "prefix"
    (prefix / "share" / "ament_index" / "resource_index" / "packages").mkdir(parents=True)
    (prefix / "share" / "ament_index" / "resource_index" / "packages" / "pgame").touch()
    monkeypatch.setenv("AMENT_PREFIX_PATH", f"/nonexistent{os.pathsep}{prefix}")
    return prefix / "share" / "pgame"


def test_launch_file_declares_nodes_arguments_respawn_and_episode_shutdown(share, monkeypatch):
    by_type = entities_by_type(load_description(LAUNCH, monkeypatch))
    declared = {a.args[0]: a.kwargs for a in by_type["DeclareLaunchArgument"]}
    assert {"scenario", "mode", "use_sim_time", "namespace", "log_level", "episode", "rviz"} <= set(declared)
    assert all(d.get("description") for d in declared.values()), declared
    assert declared["namespace"]["default_value"] == ""

    nodes = {n.kwargs["name"]: n.kwargs for n in by_type["Node"]}
    assert set(nodes) == {"pgame_planner", "pgame_traffic", "rviz2"}
    for name in ("pgame_planner", "pgame_traffic"):
        n = nodes[name]
        assert (n["package"], n["executable"]) == ("pgame", name), n
        assert lc(n["namespace"]) == "namespace"
        assert [lc(x) for x in n["ros_arguments"]] == ["--log-level", "log_level"]
        files, overrides = n["parameters"]
        # The parameter files and scenarios come from the package's share directory.
        assert files == str(share / "params" / f"{name.split('_')[1]}.yaml")
        assert scenario_of(overrides["scenario"]) == (str(share / "params" / "scenarios"), "scenario")
    planner, traffic, rviz = nodes["pgame_planner"], nodes["pgame_traffic"], nodes["rviz2"]
    assert planner["respawn"] is True and not traffic.get("respawn")
    assert lc(planner["parameters"][1]["use_sim_time"]) == "use_sim_time"
    assert lc(traffic["parameters"][1]["mode"]) == "mode"
    assert rviz["arguments"] == ["-d", str(share / "rviz" / "pgame.rviz")]
    assert lc(rviz["condition"].args[0]) == "rviz"

    (handler,) = by_type["RegisterEventHandler"]
    assert lc(handler.kwargs["condition"].args[0]) == "episode"
    on_exit = handler.args[0]
    assert on_exit.kwargs["target_action"].kwargs["name"] == "pgame_traffic"
    (emit,) = on_exit.kwargs["on_exit"]
    assert type(emit.kwargs["event"]).__name__ == "Shutdown"


def test_launch_file_refuses_without_the_installed_package(monkeypatch):
    """Without `pgame` on AMENT_PREFIX_PATH the launch file does not fall back to the
    repository's files: it stops with ament_index's error."""
    monkeypatch.setenv("AMENT_PREFIX_PATH", "/nonexistent")
    with pytest.raises(PackageNotFoundError):
        load_description(LAUNCH, monkeypatch)


def test_nodes_accept_the_command_line_launch_ros_builds(ns, bin_dir, tmp_path):
    scenario = REPO / "params" / "scenarios" / "lane_change_1.yaml"
    procs = []
    for node, extra in (("planner", f"    use_sim_time: true\n    scenario: {scenario}\n"),
                        ("traffic", f"    scenario: {scenario}\n    mode: lockstep\n    publish_clock: true\n")):
        generated = tmp_path / f"launch_params_{node}.yaml"
        generated.write_text("/**:\n  ros__parameters:\n" + extra)
        argv = [bin_dir / f"pgame_{node}", "--ros-args", "--log-level", "info",
                "-r", f"__node:=pgame_{node}", "-r", "__ns:=/car1",
                "--params-file", REPO / "params" / f"{node}.yaml", "--params-file", generated]
        procs.append(ns.popen(argv, cwd=REPO, stdout=subprocess.DEVNULL))
    wanted = ("node /car1/pgame_planner", "node /car1/pgame_traffic", "/car1/pgame_planner ready")
    deadline = time.monotonic() + 15
    while time.monotonic() < deadline and not all(w in ns.logs() for w in wanted):
        time.sleep(0.05)
    logs = ns.logs()
    assert all(w in logs for w in wanted), logs
    assert all(p.poll() is None for p in procs), logs
