# Copy of the upstream ROS 2 definition (std_msgs/msg/ColorRGBA, Jazzy).
float32 r
float32 g
float32 b
float32 a
