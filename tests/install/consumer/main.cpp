#include <quadfuzz/fuzzy/flc.hpp>
#include <quadfuzz/gait/walk_engine.hpp>
#include <quadfuzz/lcmtypes/channels.hpp>
#include <quadfuzz/lcmtypes/validate.hpp>

int main() {
  quadfuzz::step_command_t cmd{};
  cmd.command = quadfuzz::step_command_t::STOP;
  unsigned char buf[64];
  const int n = cmd.encode(buf, 0, sizeof buf);
  quadfuzz::step_command_t back{};
  quadfuzz::gait::WalkEngine walk(quadfuzz::gait::RobotModel{}, quadfuzz::gait::GaitParams{});
  if (walk.step(quadfuzz::gait::WalkInput{}).plan_rejected) return 1;
  quadfuzz::fuzzy::FlcSpec spec;
  if (quadfuzz::fuzzy::validate(spec).empty()) return 1;  // an empty spec is invalid
  return (n > 0 && quadfuzz::msg::decode(buf, n, back) && back.command == cmd.command &&
          quadfuzz::channels::kStepCommand[0] == 'Q')
             ? 0
             : 1;
}
