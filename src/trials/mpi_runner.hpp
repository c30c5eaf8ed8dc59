// The MPI runner (built with QF_HAVE_MPI only): every rank runs its share of a batch, in
// `workers` worker processes of its own, and receives every rank's records.
#pragma once

#include <memory>

#include "quadfuzz/trials/trials.hpp"

namespace quadfuzz::trials {

/// Starts MPI (once per process; finalised at exit). Throws std::runtime_error if it cannot.
std::unique_ptr<Runner> make_mpi_runner(int workers);

}  // namespace quadfuzz::trials
