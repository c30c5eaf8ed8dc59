# quadfuzz::fuzzy -- the FLC engine (scalar-generic), its spec and validation, the q-value
# rule base, and FLL import/export (host side). Standard library only: cross-compiles as is.
qf_add_module(fuzzy CORE SOURCES spec.cpp flc.cpp q_rule_base.cpp fll.cpp DEPS quadfuzz::core)
