# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/Parameter, Jazzy), comments left out.
string name
ParameterValue value
