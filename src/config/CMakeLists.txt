# quadfuzz::config -- the configuration files' one TOML reader (toml++: a schema per table,
# each key once, errors with file and line) and the robot's controller parameters
# (config/robot.toml) and the gait's (config/gait.toml). Used by the host programs and quadfuzz-robot; not a core library.
qf_add_module(config SOURCES toml_reader.cpp robot_config.cpp gait_config.cpp DEPS quadfuzz::runtime qf_toml)
