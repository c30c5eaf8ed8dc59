// Work spread over threads for the learners: fn(i) for every i < n, each index exactly once,
// on `threads` threads (0: every core). What each call computes must depend only on its
// index (then results are the same whatever the thread count). The first exception thrown
// is rethrown after every thread has stopped; the indices not yet started are skipped.
#pragma once

#include <cstddef>
#include <functional>

namespace quadfuzz::learning {

/// The thread count `threads` stands for (0: std::thread::hardware_concurrency(), >= 1).
int thread_count(int threads);

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& fn);

}  // namespace quadfuzz::learning
