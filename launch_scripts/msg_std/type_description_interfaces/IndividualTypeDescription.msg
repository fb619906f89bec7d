# Copy of the upstream ROS 2 definition (type_description_interfaces/msg/IndividualTypeDescription, Jazzy), comments left out.
string<=255 type_name
Field[] fields
