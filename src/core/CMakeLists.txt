# quadfuzz::core -- what every core module shares: the invariant checks (QF_ASSERT,
# QF_DEMAND), and the capped text-file read every parser uses. Standard library only.
qf_add_module(core CORE SOURCES check.cpp text_file.cpp)
