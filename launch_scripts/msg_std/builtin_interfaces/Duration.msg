# Copy of the upstream ROS 2 definition (builtin_interfaces/msg/Duration, Jazzy).
int32 sec
uint32 nanosec
