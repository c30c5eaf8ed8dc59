// The trial runner: the same records in index order whatever the worker count; a trial
// that throws, and a worker that dies, are named with their trial and nothing is dropped.
#include <gtest/gtest.h>

#include <unistd.h>
#include <csignal>

#include "quadfuzz/trials/trials.hpp"

namespace quadfuzz::trials {
namespace {

nlohmann::json record(size_t i) {
  return {{"i", i}, {"square", i * i}, {"pid_free", "trial " + std::to_string(i)}};
}

TEST(Trials, TheSameRecordsInIndexOrderWhateverTheWorkerCount) {
  const std::vector<nlohmann::json> one = run_in_workers(11, 1, record);
  ASSERT_EQ(one.size(), 11u);
  for (size_t i = 0; i < one.size(); ++i)
    EXPECT_EQ(one[i], record(i));
  for (int w : {2, 3, 16})
    EXPECT_EQ(run_in_workers(11, w, record), one) << w << " workers";
  auto runner = make_runner({3, false});
  EXPECT_TRUE(runner->leader());
  EXPECT_EQ(runner->parallelism(), 3);
  EXPECT_EQ(runner->describe(), "3 worker processes");
  EXPECT_EQ(runner->run(11, record), one);
  EXPECT_EQ(make_runner({1, false})->describe(), "in process");
  EXPECT_GE(worker_count(0), 1);
  EXPECT_TRUE(run_in_workers(0, 2, record).empty());
}

TEST(Trials, ATrialThatThrowsIsNamed) {
  const Trial fails_at_5 = [](size_t i) -> nlohmann::json {
    if (i == 5) throw std::runtime_error("trial 5: diverged");
    return record(i);
  };
  for (int w : {1, 3}) {
    try {
      run_in_workers(9, w, fails_at_5);
      ADD_FAILURE() << "no error with " << w << " workers";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "trial 5: diverged");
    }
  }
}

TEST(Trials, AWorkerThatDiesIsReportedWithItsTrial) {
  const Trial dies_at_4 = [](size_t i) -> nlohmann::json {
    if (i == 4) ::raise(SIGKILL);
    return record(i);
  };
  try {
    run_in_workers(9, 3, dies_at_4);  // trial 4 is worker 2's (4 % 3 == 1)
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "worker 2 died (signal 9) running trial 4 (run 5)");
  }
}

TEST(Trials, MpiIsRefusedClearlyWhereThisBuildHasNone) {
  if (mpi_available()) GTEST_SKIP() << "this build has MPI (the mpirun tests cover it)";
  EXPECT_THROW(make_runner({0, true}), std::runtime_error);
}

}  // namespace
}  // namespace quadfuzz::trials
