// The starts file of `quadfuzz eval` (CSV): starts the simulator can take, or errors naming
// the source and the line -- never a dropped row.
#include "../../src/apps/csv.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  static const sim::WorldSpec world;
  const apps::StartsLoad r = apps::parse_starts(fuzz::text(data, size), "fuzz.csv", world);
  QF_FUZZ_REQUIRE(!r.starts.empty() || !r.errors.empty());
  for (const std::string& e : r.errors)
    QF_FUZZ_REQUIRE(e.rfind("fuzz.csv", 0) == 0);
  for (const apps::Start& s : r.starts)
    QF_FUZZ_REQUIRE(sim::start_problems(world,
                                        {s.x_mm / 1e3, s.y_mm / 1e3, s.heading_deg * M_PI / 180},
                                        sim::Vec3(s.ball_x_mm / 1e3, s.ball_y_mm / 1e3, 0))
                        .empty());
  return 0;
}
