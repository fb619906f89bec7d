# 3.10 or later: CMake 3.31+ warns that compatibility with < 3.10 will be removed (Jazzy ships 3.28)
cmake_minimum_required(VERSION 3.16)
project(pgame_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/VehicleState.msg"
  "msg/VehicleStateArray.msg"
  "msg/PredictedTrajectory.msg"
  "msg/VehicleBelief.msg"
  "msg/PlannerStatus.msg"
  DEPENDENCIES std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
