# Copy of the upstream ROS 2 definition (geometry_msgs/msg/Vector3, Jazzy).
float64 x
float64 y
float64 z
