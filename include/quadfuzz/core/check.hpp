// Invariants of the core (fuzzy, gait, behaviors, the runtime's controller), checked the way
// the real-time path allows: no heap, no exceptions, no I/O on the happy path.
//
//   QF_ASSERT(cond)  a debug check: evaluated in builds without NDEBUG (the asan workflow),
//                    compiled out -- not evaluated -- in release builds and on the robot.
//   QF_DEMAND(cond)  a check that stays in release builds: for invariants whose breach would
//                    make the next line undefined (an index out of its array). Compiled out
//                    with QF_NO_DEMANDS (for a target that cannot spare the code).
//
// A failed check writes "FILE:LINE: check failed: cond" to stderr and aborts: it is a bug,
// never a way to report bad input (bad input gets an error or a counted safe action).
#pragma once

namespace quadfuzz::core {

[[noreturn]] void check_failed(const char* condition, const char* file, int line) noexcept;

}  // namespace quadfuzz::core

#define QF_CHECK_IMPL(cond) \
  ((cond) ? static_cast<void>(0) : ::quadfuzz::core::check_failed(#cond, __FILE__, __LINE__))

#ifdef NDEBUG
#define QF_ASSERT(cond) static_cast<void>(0)
#else
#define QF_ASSERT(cond) QF_CHECK_IMPL(cond)
#endif

#ifdef QF_NO_DEMANDS
#define QF_DEMAND(cond) static_cast<void>(0)
#else
#define QF_DEMAND(cond) QF_CHECK_IMPL(cond)
#endif
