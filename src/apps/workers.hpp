// Work spread over worker processes, for runs that cannot share a process (ODE's random
// generator is process-wide): fn(i) for every i < n, index i in worker i % workers. Each
// worker is a fork() of this process after its set-up and sends its records back over a pipe
// as JSON lines; the records come back in index order, so a result that depends on i alone
// is the same whatever the worker count. Host side (apps).
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace quadfuzz::apps {

/// workers <= 1 (or n <= 1): every fn(i) in this process. An exception in fn, a worker that
/// dies or a record that does not arrive: std::runtime_error naming the index (the lowest
/// failing one) or the worker, after every worker has ended.
std::vector<nlohmann::json> run_in_workers(size_t n, int workers,
                                           const std::function<nlohmann::json(size_t)>& fn);

}  // namespace quadfuzz::apps
