// The distributed match: `quadfuzz match --lcm-url` (the world, the cameras, the game
// controller and the wireless) and one `quadfuzz-robot --match` per robot of the 2 v 2
// match (four programs), all on UDP multicast with TTL 0. In 8 s of play every robot must
// take its decisions and its place in the team, the team messages must go round through
// the simulator's wireless, and nothing may be refused on the way.
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <signal.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/spawn.hpp"

namespace quadfuzz {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7741?ttl=0";  // a port of its own (ctest -j)
constexpr const char* kMatch = QF_SOURCE_DIR "/config/match_2v2.toml";

TEST(DistributedMatch, FourRobotProgramsPlayTwoAgainstTwoThroughTheSimulatorsWireless) {
  lcm_t* probe = lcm_create(kUrl);
  if (probe == nullptr) GTEST_SKIP() << "no multicast route: sudo ip route add 239.0.0.0/8 dev lo";
  lcm_destroy(probe);
  constexpr int kPlayS = 8;
  struct Robot {
    std::string team;
    int number;
    test::Child child;
  };
  std::vector<Robot> robots;
  for (const char* team : {"red", "blue"})
    for (int number : {1, 2})  // match_2v2.toml's teams
      robots.push_back({team, number,
                        test::spawn({QF_ROBOT_BIN, "--lcm-url", kUrl, "--match", kMatch, "--team",
                                     team, "--number", std::to_string(number), "--seconds",
                                     "120"})});  // ended below, when the match is over
  test::Child sim = test::spawn({QF_QUADFUZZ_BIN, "match", "--scenario", kMatch, "--lcm-url", kUrl,
                                 "--seconds", std::to_string(kPlayS), "--json"});
  int sim_exit = -1;
  const std::string sim_out = test::finish(sim, &sim_exit);
  ASSERT_EQ(sim_exit, 0) << sim_out;
  const nlohmann::json m = nlohmann::json::parse(sim_out);
  EXPECT_EQ(m["mode"], "distributed");
  EXPECT_EQ(m["falls"].get<int>(), 0);
  // Each robot's team-mate sends 5 a second; the simulator relays them all (no loss here).
  EXPECT_GT(m["messages_sent"].get<int>(), 4 * 5 * (kPlayS - 2));
  EXPECT_EQ(m["messages_lost"].get<int>(), 0);
  ASSERT_EQ(m["robots"].size(), 4u);
  for (const auto& r : m["robots"]) {
    const std::string who =
        r["team"].get<std::string>() + " " + std::to_string(r["number"].get<int>());
    SCOPED_TRACE(who);
    EXPECT_GT(r["decisions"].get<int>(), 15);  // one per 0.384 s step while it runs
    EXPECT_GT(r["bus"]["targets_received"].get<int>(), 100 * kPlayS);  // 125 a second
    EXPECT_EQ(r["bus"]["targets_rejected"].get<int>(), 0);
    EXPECT_EQ(r["bus"]["behaviors_rejected"].get<int>(), 0);
    EXPECT_EQ(r["bus"]["team_rejected"].get<int>(), 0);
    EXPECT_GT(r["messages_heard"].get<int>(), 5 * (kPlayS - 2));  // its mate's, via the wireless
    EXPECT_EQ(r["messages_rejected"].get<int>(), 0);
    // Its pose estimate (from its behavior_t) against the truth: it knows where it is.
    EXPECT_LT(r["loc_median_error_mm"].get<double>(), 300);
    // Number 1 keeps the goal; number 2 plays the ball and walks to it.
    if (r["number"].get<int>() == 1) {
      EXPECT_GT(r["role_s"]["goalie"].get<double>(), kPlayS - 1.0);
    } else {
      EXPECT_GT(r["role_s"]["attacker"].get<double>(), kPlayS - 1.0);
      EXPECT_GT(r["distance_m"].get<double>(), 0.4);
    }
  }
  for (Robot& r : robots) {
    SCOPED_TRACE(r.team + " " + std::to_string(r.number));
    kill(r.child.pid, SIGTERM);  // it prints its summary and ends
    int exit = -1;
    const std::string out = test::finish(r.child, &exit);
    ASSERT_EQ(exit, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_EQ(j["bad_messages"].get<int>(), 0);
    EXPECT_GT(j["frames_received"].get<int>(), 25 * kPlayS);  // its own camera, 30 a second
    EXPECT_GT(j["team_layer"]["game_states"].get<int>(), 2 * kPlayS);  // 2 a second and on changes
    EXPECT_GT(j["team_layer"]["messages_heard"].get<int>(), 5 * (kPlayS - 2));
    EXPECT_EQ(j["team_layer"]["messages_dropped"].get<int>(), 0);
  }
}

}  // namespace
}  // namespace quadfuzz
