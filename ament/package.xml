<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pgame</name>
  <version>0.1.0</version>
  <description>Potential-game decision making for autonomous driving: the pgame_planner and pgame_traffic ROS 2 nodes (pure Rust, built with cargo), their launch file, parameter files and RViz configuration.</description>
  <maintainer email="pgame@example.invalid">pgame developers</maintainer>
  <license>Apache-2.0</license>

  <!-- CMakeLists.txt calls cargo (Rust 1.89 or later) and installs the ament layout itself;
       the nodes link no ROS library, so nothing from ROS is needed to build them. -->
  <buildtool_depend>cmake</buildtool_depend>

  <!-- what the nodes speak and the launch file starts -->
  <exec_depend>pgame_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <export>
    <!-- ament_cmake: colcon builds it with CMake and sources its share/pgame/local_setup.*
         (which put the prefix on AMENT_PREFIX_PATH) as for every ament package. -->
    <build_type>ament_cmake</build_type>
  </export>
</package>
