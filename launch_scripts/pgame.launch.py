"""ROS 2 (Jazzy) launch file: the pgame planner and traffic nodes as launch_ros `Node`s with
the parameter files.

    ros2 launch launch_scripts/pgame.launch.py
    ros2 launch launch_scripts/pgame.launch.py scenario:=params/scenarios/lane_change_2.yaml \
        mode:=lockstep use_sim_time:=true namespace:=/car1 log_level:=debug

Arguments: scenario, mode (realtime | lockstep), use_sim_time (the planner follows the
traffic node's /clock), namespace (both nodes), log_level, episode (true: when the traffic
node ends its episode, the launch shuts down; false: the planner keeps running).
The planner is respawned if it dies.

The nodes are plain executables (pure Rust, no ament package): build them with
`cargo build --release --bins`; the launch file finds them in $PGAME_BIN_DIR, else in
<repo>/target/release. Build msg/ (pgame_msgs) with colcon to echo the topics with
`ros2 topic echo`. Machines without ROS: launch_scripts/demo.sh.
"""

import os
import pathlib

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, EmitEvent, RegisterEventHandler
from launch.conditions import IfCondition
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

REPO = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(os.environ.get("PGAME_BIN_DIR", REPO / "target" / "release"))
PARAMS = REPO / "params"

ARGUMENTS = [
    ("scenario", str(PARAMS / "scenarios" / "lane_change_1.yaml"), "scenario file both nodes use"),
    ("mode", "realtime", "traffic node: realtime | lockstep (waits for each decision's command)"),
    ("use_sim_time", "true", "the planner follows /clock, which the traffic node publishes"),
    ("namespace", "", "namespace of both nodes (e.g. /car1); empty: the root"),
    ("log_level", "info", "log level of both nodes (debug, info, warn, error)"),
    ("episode", "true", "shut the launch down when the traffic node's episode ends"),
]


def generate_launch_description():
    arg = LaunchConfiguration
    use_sim_time = ParameterValue(arg("use_sim_time"), value_type=bool)
    planner = Node(
        executable=str(BIN / "pgame_planner"),
        name="pgame_planner",
        namespace=arg("namespace"),
        parameters=[
            str(PARAMS / "planner.yaml"),
            {"use_sim_time": use_sim_time, "scenario": ParameterValue(arg("scenario"), value_type=str)},
        ],
        ros_arguments=["--log-level", arg("log_level")],
        # The memory ceiling aborts the node on a runaway allocation in the DDS library
        # (docs/known-issues.md), and the liveness watchdog may exit: start it again.
        respawn=True,
        respawn_delay=0.2,
        output="screen",
    )
    traffic = Node(
        executable=str(BIN / "pgame_traffic"),
        name="pgame_traffic",
        namespace=arg("namespace"),
        parameters=[
            str(PARAMS / "traffic.yaml"),
            {
                "scenario": ParameterValue(arg("scenario"), value_type=str),
                "mode": ParameterValue(arg("mode"), value_type=str),
                "publish_clock": use_sim_time,
            },
        ],
        ros_arguments=["--log-level", arg("log_level")],
        output="screen",
    )
    end_of_episode = RegisterEventHandler(
        OnProcessExit(
            target_action=traffic,
            on_exit=[EmitEvent(event=Shutdown(reason="the traffic episode ended"))],
        ),
        condition=IfCondition(arg("episode")),
    )
    return LaunchDescription(
        [DeclareLaunchArgument(n, default_value=d, description=h) for n, d, h in ARGUMENTS]
        + [planner, traffic, end_of_episode]
    )
