// Trials anywhere (docs/architecture.md §4): a batch of independent trials -- fn(i) for every
// i < n, each returning its record as JSON -- run in this process, in worker processes on
// this machine, or across MPI ranks on many machines, with the records back in index order.
// A record that depends on its index alone (its start, its seed, its genome) is then the
// same whatever the worker or rank count; the learners and `quadfuzz eval` rely on that.
//
// Worker processes are fork()s of the caller after its set-up (one ODE world each: ODE's
// random generator and error handlers are process-wide), sending their records back over a
// pipe. Under MPI every rank runs the same program to the same point (SPMD); each rank runs
// the indices i with i % ranks == rank (in its own worker processes, if asked), and every
// rank receives every record, so all ranks keep the same state and only the leader (rank 0)
// writes files and prints. Host side.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace quadfuzz::trials {

using Trial = std::function<nlohmann::json(size_t)>;

class Runner {
 public:
  virtual ~Runner() = default;
  /// Every fn(i), i < n, its records in index order. A trial that throws, a worker or rank
  /// that dies, or a record that does not arrive: std::runtime_error naming the trial (the
  /// lowest failing index) or the worker, after every worker has ended -- nothing is dropped
  /// in silence. Under MPI a rank that dies ends the whole job (mpirun reports it).
  virtual std::vector<nlohmann::json> run(size_t n, const Trial& fn) = 0;
  /// Rank 0 (and every runner without MPI): the process that writes files and prints.
  virtual bool leader() const { return true; }
  /// Processes that run trials at once (workers x ranks).
  virtual int parallelism() const = 0;
  /// "in process", "2 worker processes", "3 MPI ranks x 1 worker process".
  virtual std::string describe() const = 0;
};

struct RunnerOptions {
  int workers = 0;   // worker processes per machine (or per rank under MPI); 0: one per core
                     // (under MPI: 1, a rank per core being the usual launch)
  bool mpi = false;  // across the ranks of an MPI job (mpirun -n N ... --mpi)
};

/// Throws std::runtime_error when MPI is asked for and this build has none
/// (mpi_available()), or MPI cannot start.
std::unique_ptr<Runner> make_runner(const RunnerOptions& options);

/// This build was made with MPI (QF_WITH_MPI, Open MPI found).
bool mpi_available();

/// fn(i) for every i < n in worker processes (workers <= 1 or n <= 1: in this process).
std::vector<nlohmann::json> run_in_workers(size_t n, int workers, const Trial& fn);

/// The worker count `workers` stands for (0: every core).
int worker_count(int workers);

}  // namespace quadfuzz::trials
