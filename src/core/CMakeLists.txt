# quadfuzz::core -- what every core module shares: the invariant checks (QF_ASSERT,
# QF_DEMAND). Standard library only.
qf_add_module(core CORE SOURCES check.cpp)
