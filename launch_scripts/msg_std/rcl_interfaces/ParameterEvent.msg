# Copy of the upstream ROS 2 definition (rcl_interfaces/msg/ParameterEvent, Jazzy), comments left out.
builtin_interfaces/Time stamp
string node
Parameter[] new_parameters
Parameter[] changed_parameters
Parameter[] deleted_parameters
