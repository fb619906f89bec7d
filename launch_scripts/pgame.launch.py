"""ROS 2 (Jazzy) launch file: the pgame planner and traffic nodes with the parameter files.

    ros2 launch launch_scripts/pgame.launch.py
    ros2 launch launch_scripts/pgame.launch.py scenario:=params/scenarios/lane_change_2.yaml \
        mode:=lockstep use_sim_time:=true

The nodes are plain executables (pure Rust, no ament package): build them with
`cargo build --release --bins`; the launch file finds them in $PGAME_BIN_DIR, else in
<repo>/target/release. Build msg/ (pgame_msgs) with colcon to echo the topics with
`ros2 topic echo`. Run it from the repository root (paths in the parameter files are
relative to it).
"""

import os
import pathlib

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess
from launch.substitutions import LaunchConfiguration

REPO = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(os.environ.get("PGAME_BIN_DIR", REPO / "target" / "release"))


def generate_launch_description():
    scenario = LaunchConfiguration("scenario")
    mode = LaunchConfiguration("mode")
    use_sim_time = LaunchConfiguration("use_sim_time")
    return LaunchDescription([
        DeclareLaunchArgument("scenario", default_value=str(REPO / "params/scenarios/lane_change_1.yaml")),
        DeclareLaunchArgument("mode", default_value="realtime", description="realtime | lockstep"),
        DeclareLaunchArgument("use_sim_time", default_value="true"),
        ExecuteProcess(
            cmd=[str(BIN / "pgame_planner"), "--ros-args",
                 "--params-file", str(REPO / "params/planner.yaml"),
                 "-p", ["use_sim_time:=", use_sim_time], "-p", ["scenario:=", scenario]],
            name="pgame_planner", output="screen",
            # The memory ceiling aborts the node on a runaway allocation in the DDS library
            # (README, "Known limits"): start it again.
            respawn=True, respawn_delay=0.2),
        ExecuteProcess(
            cmd=[str(BIN / "pgame_traffic"), "--ros-args",
                 "--params-file", str(REPO / "params/traffic.yaml"),
                 "-p", ["scenario:=", scenario], "-p", ["mode:=", mode],
                 "-p", ["publish_clock:=", use_sim_time]],
            name="pgame_traffic", output="screen"),
    ])
