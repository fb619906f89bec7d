"""launch_scripts/pgame.launch.py as ROS users write it. launch_ros is not on PyPI, so its
structure is checked by running generate_launch_description() against recording stand-ins
for the launch / launch_ros classes it uses; and the nodes are started with the command
line launch_ros builds from such a description (--ros-args, --log-level, __node/__ns
remaps, the parameter file, then a generated `/**` parameter file with the launch
arguments), as a ROS user's `ros2 launch` would."""

import importlib.util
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


def fake_modules():
    mods = {}

    def mod(name, **classes):
        m = types.ModuleType(name)
        for k, v in classes.items():
            setattr(m, k, v)
        mods[name] = m

    def cls(n):
        return type(n, (Recorded,), {})

    mod("launch", LaunchDescription=cls("LaunchDescription"))
    mod("launch.actions", DeclareLaunchArgument=cls("DeclareLaunchArgument"),
        EmitEvent=cls("EmitEvent"), RegisterEventHandler=cls("RegisterEventHandler"))
    mod("launch.conditions", IfCondition=cls("IfCondition"))
    mod("launch.event_handlers", OnProcessExit=cls("OnProcessExit"))
    mod("launch.events", Shutdown=cls("Shutdown"))
    mod("launch.substitutions", LaunchConfiguration=LaunchConfiguration)
    mod("launch_ros")
    mod("launch_ros.actions", Node=cls("Node"))
    mod("launch_ros.parameter_descriptions", ParameterValue=cls("ParameterValue"))
    return mods


@pytest.fixture
def description(monkeypatch):
    py_compile.compile(str(LAUNCH), doraise=True)
    for name, m in fake_modules().items():
        monkeypatch.setitem(sys.modules, name, m)
    spec = importlib.util.spec_from_file_location("pgame_launch", LAUNCH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.generate_launch_description()


def lc(x):
    """The launch argument a value stands for (through ParameterValue)."""
    if type(x).__name__ == "ParameterValue":
        x = x.args[0]
    return x.args[0] if isinstance(x, LaunchConfiguration) else x


def test_launch_file_declares_nodes_arguments_respawn_and_episode_shutdown(description):
    entities = description.args[0]
    by_type = {}
    for e in entities:
        by_type.setdefault(type(e).__name__, []).append(e)
    declared = {a.args[0]: a.kwargs for a in by_type["DeclareLaunchArgument"]}
    assert {"scenario", "mode", "use_sim_time", "namespace", "log_level"} <= set(declared)
    assert all(d.get("description") for d in declared.values()), declared

    nodes = {n.kwargs["name"]: n.kwargs for n in by_type["Node"]}
    assert set(nodes) == {"pgame_planner", "pgame_traffic"}
    for name, n in nodes.items():
        assert n["executable"].endswith(name), n
        assert lc(n["namespace"]) == "namespace"
        assert [lc(x) for x in n["ros_arguments"]] == ["--log-level", "log_level"]
        files, overrides = n["parameters"]
        assert (REPO / "params" / f"{name.split('_')[1]}.yaml").samefile(files)
        assert lc(overrides["scenario"]) == "scenario"
    planner, traffic = nodes["pgame_planner"], nodes["pgame_traffic"]
    assert planner["respawn"] is True and not traffic.get("respawn")
    assert lc(planner["parameters"][1]["use_sim_time"]) == "use_sim_time"
    assert lc(traffic["parameters"][1]["mode"]) == "mode"

    (handler,) = by_type["RegisterEventHandler"]
    assert lc(handler.kwargs["condition"].args[0]) == "episode"
    on_exit = handler.args[0]
    assert on_exit.kwargs["target_action"].kwargs["name"] == "pgame_traffic"
    (emit,) = on_exit.kwargs["on_exit"]
    assert type(emit.kwargs["event"]).__name__ == "Shutdown"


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
