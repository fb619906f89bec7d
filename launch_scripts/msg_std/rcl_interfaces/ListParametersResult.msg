# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/ListParametersResult, Jazzy), comments left out.
string[] names
string[] prefixes
