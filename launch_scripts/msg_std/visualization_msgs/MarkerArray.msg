# Copy of the upstream ROS 2 definition (visualization_msgs/msg/MarkerArray, Jazzy).
Marker[] markers
