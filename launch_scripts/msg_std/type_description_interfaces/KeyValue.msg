# Copy of the upstream ROS 2 definition (type_description_interfaces/msg/KeyValue, Jazzy), comments left out.
string key
string value
