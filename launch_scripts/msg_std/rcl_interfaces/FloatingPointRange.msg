# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/FloatingPointRange, Jazzy), comments left out.
float64 from_value
float64 to_value
float64 step
