# Copy of the upstream ROS 2 definition (visualization_msgs/msg/UVCoordinate, Jazzy).
float32 u
float32 v
