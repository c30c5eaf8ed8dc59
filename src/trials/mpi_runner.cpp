#include "mpi_runner.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace quadfuzz::trials {
namespace {

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

class MpiRunner final : public Runner {
 public:
  explicit MpiRunner(int workers) : workers_(workers) {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      check(MPI_Init(nullptr, nullptr), "MPI_Init");
      std::atexit(finalize_mpi);
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }

  // This rank's share (i % size == rank) in its workers, as one text of JSON lines
  // {"i": ..., "r": ...} or {"i": ..., "error": ...}; then every rank's text to every rank.
  std::vector<nlohmann::json> run(size_t n, const Trial& fn) override {
    std::vector<size_t> mine;
    for (size_t i = static_cast<size_t>(rank_); i < n; i += static_cast<size_t>(size_))
      mine.push_back(i);
    std::string text;
    try {
      const std::vector<nlohmann::json> records =
          run_in_workers(mine.size(), workers_, [&](size_t k) { return fn(mine[k]); });
      for (size_t k = 0; k < mine.size(); ++k)
        text += nlohmann::json{{"i", mine[k]}, {"r", records[k]}}.dump() + "\n";
    } catch (const std::exception& e) {  // told to every rank, so that all stop together
      text = nlohmann::json{{"i", mine.empty() ? n : mine.front()},
                            {"error", "rank " + std::to_string(rank_) + ": " + e.what()}}
                 .dump() +
             "\n";
    }
    const std::string all = all_gather(text);
    std::vector<nlohmann::json> out(n);
    std::vector<bool> have(n, false);
    std::string error;
    size_t error_at = n + 1;
    for (size_t pos = 0; pos < all.size();) {
      const size_t nl = all.find('\n', pos);
      const nlohmann::json line = nlohmann::json::parse(all.substr(pos, nl - pos));
      pos = nl + 1;
      const size_t i = line.at("i").get<size_t>();
      if (line.contains("error")) {
        if (i < error_at) error_at = i, error = line.at("error").get<std::string>();
      } else if (i < n) {
        out[i] = line.at("r");
        have[i] = true;
      }
    }
    if (!error.empty()) throw std::runtime_error(error);
    for (size_t i = 0; i < n; ++i)
      if (!have[i])
        throw std::runtime_error("trial " + std::to_string(i) + ": no record from rank " +
                                 std::to_string(i % static_cast<size_t>(size_)));
    return out;
  }

  bool leader() const override { return rank_ == 0; }
  int parallelism() const override { return size_ * workers_; }
  std::string describe() const override {
    return std::to_string(size_) + " MPI ranks x " + std::to_string(workers_) +
           (workers_ == 1 ? " process" : " worker processes");
  }

 private:
  std::string all_gather(const std::string& mine) const {
    const int len = static_cast<int>(mine.size());
    std::vector<int> lens(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
    check(MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Allgather");
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<size_t>(r)] = total;
      total += lens[static_cast<size_t>(r)];
    }
    std::string all(static_cast<size_t>(total), '\0');
    check(MPI_Allgatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(),
                         MPI_CHAR, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return all;
  }

  int workers_;
  int rank_ = 0, size_ = 1;
};

}  // namespace

std::unique_ptr<Runner> make_mpi_runner(int workers) {
  return std::make_unique<MpiRunner>(workers);
}

}  // namespace quadfuzz::trials
