#include <stdexcept>

#include "mpi_runner.hpp"
#include "quadfuzz/trials/trials.hpp"

namespace quadfuzz::trials {
namespace {

class WorkerRunner final : public Runner {
 public:
  explicit WorkerRunner(int workers) : workers_(worker_count(workers)) {}
  std::vector<nlohmann::json> run(size_t n, const Trial& fn) override {
    return run_in_workers(n, workers_, fn);
  }
  int parallelism() const override { return workers_; }
  std::string describe() const override {
    return workers_ <= 1 ? "in process" : std::to_string(workers_) + " worker processes";
  }

 private:
  int workers_;
};

}  // namespace

std::unique_ptr<Runner> make_runner(const RunnerOptions& o) {
  if (!o.mpi) return std::make_unique<WorkerRunner>(o.workers);
#ifdef QF_HAVE_MPI
  return make_mpi_runner(o.workers == 0 ? 1 : o.workers);
#else
  throw std::runtime_error(
      "--mpi: this build has no MPI (install Open MPI, tools/install-deps, and build again)");
#endif
}

bool mpi_available() {
#ifdef QF_HAVE_MPI
  return true;
#else
  return false;
#endif
}

}  // namespace quadfuzz::trials
