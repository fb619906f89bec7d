# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/SetParametersResult, Jazzy), comments left out.
bool successful
string reason
