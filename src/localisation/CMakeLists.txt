# quadfuzz::localisation -- where the robot is on the pitch: the field's landmarks as the
# robot knows them and a Monte-Carlo particle filter over its pose. Standard library only.
qf_add_module(localisation CORE SOURCES field_map.cpp particle_filter.cpp DEPS quadfuzz::core)
