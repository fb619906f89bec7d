# Copy of the upstream ROS 2 definition (type_description_interfaces/msg/TypeSource, Jazzy), comments left out.
string type_name
string encoding
string raw_file_contents
