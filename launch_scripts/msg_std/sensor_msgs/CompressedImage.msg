# Copy of the upstream ROS 2 definition (sensor_msgs/msg/CompressedImage, Jazzy).
std_msgs/Header header
string format
uint8[] data
