# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/IntegerRange, Jazzy), comments left out.
int64 from_value
int64 to_value
uint64 step
