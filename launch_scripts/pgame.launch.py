"""ROS 2 (Jazzy) launch file of the ament package `pgame`: the planner and traffic nodes as
launch_ros `Node`s with the package's parameter files.

    ros2 launch pgame pgame.launch.py
    ros2 launch pgame pgame.launch.py scenario:=lane_change_2.yaml mode:=lockstep \
        use_sim_time:=true namespace:=/car1 log_level:=debug rviz:=true

Arguments: scenario (a file name in the package's params/scenarios, or a path), mode
(realtime | lockstep), use_sim_time (the planner follows the traffic node's /clock),
namespace (both nodes: every topic but /clock and /diagnostics moves with it), log_level,
episode (true: when the traffic node ends its episode, the launch shuts down; false: the
planner keeps running), rviz (also start rviz2 with the package's configuration).
The planner is respawned if it dies.

Everything is found through the package's share directory (ament_index), never through
the repository: build the workspace with colcon (`colcon build`, then `source
install/setup.bash`; the nodes are pure Rust, built by the package's CMakeLists.txt with
cargo). Machines without ROS: launch_scripts/demo.sh.
"""

import pathlib

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, EmitEvent, RegisterEventHandler
from launch.conditions import IfCondition
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

SHARE = pathlib.Path(get_package_share_directory("pgame"))
PARAMS = SHARE / "params"
SCENARIOS = PARAMS / "scenarios"

ARGUMENTS = [
    ("scenario", "lane_change_1.yaml",
     f"scenario both nodes use: a file name in {SCENARIOS}, or an absolute path"),
    ("mode", "realtime", "traffic node: realtime | lockstep (waits for each decision's command)"),
    ("use_sim_time", "true", "the planner follows /clock, which the traffic node publishes"),
    ("namespace", "", "namespace of both nodes (e.g. /car1); empty: the root"),
    ("log_level", "info", "log level of both nodes (debug, info, warn, error)"),
    ("episode", "true", "shut the launch down when the traffic node's episode ends"),
    ("rviz", "false", "also start rviz2 with the package's rviz/pgame.rviz"),
]


def generate_launch_description():
    arg = LaunchConfiguration
    use_sim_time = ParameterValue(arg("use_sim_time"), value_type=bool)
    # An absolute path stays as it is (PathJoinSubstitution, like os.path.join).
    scenario = ParameterValue(PathJoinSubstitution([str(SCENARIOS), arg("scenario")]), value_type=str)
    planner = Node(
        package="pgame",
        executable="pgame_planner",
        name="pgame_planner",
        namespace=arg("namespace"),
        parameters=[
            str(PARAMS / "planner.yaml"),
            {"use_sim_time": use_sim_time, "scenario": scenario},
        ],
        ros_arguments=["--log-level", arg("log_level")],
        # The memory ceiling aborts the node on a runaway allocation in the DDS library
        # (docs/known-issues.md), and the liveness watchdog may exit: start it again.
        respawn=True,
        respawn_delay=0.2,
        output="screen",
    )
    traffic = Node(
        package="pgame",
        executable="pgame_traffic",
        name="pgame_traffic",
        namespace=arg("namespace"),
        parameters=[
            str(PARAMS / "traffic.yaml"),
            {
                "scenario": scenario,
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
    rviz = Node(
        package="rviz2",
        executable="rviz2",
        name="rviz2",
        arguments=["-d", str(SHARE / "rviz" / "pgame.rviz")],
        condition=IfCondition(arg("rviz")),
        output="screen",
    )
    return LaunchDescription(
        [DeclareLaunchArgument(n, default_value=d, description=h) for n, d, h in ARGUMENTS]
        + [planner, traffic, end_of_episode, rviz]
    )
