# Copy of the upstream ROS 2 definition (type_description_interfaces/msg/TypeDescription, Jazzy), comments left out.
IndividualTypeDescription type_description
IndividualTypeDescription[] referenced_type_descriptions
