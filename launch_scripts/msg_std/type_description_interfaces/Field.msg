# Copy of the upstream ROS 2 definition (type_description_interfaces/msg/Field, Jazzy), comments left out.
string name
FieldType type
string default_value
