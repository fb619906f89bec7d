# Copy of the upstream ROS 2 definition (visualization_msgs/msg/MeshFile, Jazzy).
string filename
uint8[] data
