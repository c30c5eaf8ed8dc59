// The checkpoint readers of `quadfuzz learn` (LearningRun::resume) and `quadfuzz learn-gait`
// (GaitRun::resume), through the file a crash or an edit leaves: the input is written as
// DIR/checkpoint.json. The first byte picks the reader; with its bit 1 set, the rest is
// signed first (if it is a JSON object) so that the fuzzer reaches the fields behind the
// checksum -- an edit made to pass it. Every failure is a std::runtime_error naming the file.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "fuzz_common.hpp"
#include "quadfuzz/learning/env.hpp"
#include "quadfuzz/learning/gait_run.hpp"
#include "quadfuzz/learning/run.hpp"
#include "quadfuzz/learning/run_files.hpp"
#include "quadfuzz/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace quadfuzz;

namespace {

struct Rig {
  std::string dir;
  scenario::Scenario scenario;
  std::unique_ptr<learning::StepEnv> env;
  Rig() {
    dir =
        (fs::temp_directory_path() / ("qf_fuzz_checkpoint_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir);
    const std::string src = QF_SOURCE_DIR;
    auto sc =
        scenario::load_scenario(src + "/config/approach.toml", src + "/models/quadfuzz_ers7.urdf");
    auto model = learning::StepModel::load(src + "/config/step_model.toml");
    if (!sc.scenario || !model.model) std::abort();
    scenario = *sc.scenario;
    env = std::make_unique<learning::StepEnv>(
        scenario, *model.model, scenario::controller_config(scenario), learning::StepEnvParams{});
  }
  ~Rig() { fs::remove_all(dir); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Rig rig;
  if (size == 0) return 0;
  std::string text = fuzz::text(data + 1, size - 1);
  if (data[0] & 2) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object()) text = learning::signed_checkpoint(j).dump();
  }
  fs::remove(fs::path(rig.dir) / "checkpoint.prev.json");
  std::ofstream(fs::path(rig.dir) / "checkpoint.json", std::ios::trunc) << text;
  const std::string path = (fs::path(rig.dir) / "checkpoint.json").string();
  try {
    if (data[0] & 1)
      learning::GaitRun::resume(rig.dir, false);
    else
      learning::LearningRun::resume(*rig.env, rig.scenario.task.payoff, rig.dir, 1);
  } catch (const std::runtime_error& e) {
    QF_FUZZ_REQUIRE(std::string(e.what()).find(path) != std::string::npos);
  } catch (const std::invalid_argument& e) {
    // A configuration the learners refuse, said by the learner (run.cpp names the file).
    std::fprintf(stderr, "invalid_argument escaped the reader: %s\n", e.what());
    std::abort();
  }
  return 0;
}
