#include "quadfuzz/learning/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace quadfuzz::learning {

int thread_count(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& fn) {
  if (n == 0) return;
  const int t = std::clamp(thread_count(threads), 1, static_cast<int>(std::min<size_t>(n, 1024)));
  std::atomic<size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;  // the first call that threw; the others stop early
  auto work = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int k = 1; k < t; ++k)
      pool.emplace_back(work);
  } catch (...) {  // no more threads: the ones started finish the work with this one
  }
  work();
  for (std::thread& th : pool)
    th.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace quadfuzz::learning
