// The match: its file's errors named; the two teams' frames; the wireless's loss and delay;
// the game controller's kick-offs, goals at both ends and throw-ins; a short match that is
// the same for a seed and plays the roles.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/gait/walk_engine.hpp"
#include "quadfuzz/lcmtypes/validate.hpp"
#include "quadfuzz/match/game_controller.hpp"
#include "quadfuzz/match/match.hpp"

namespace quadfuzz::match {
namespace {

const std::string kConfig = QF_SOURCE_DIR "/config";

MatchLoad parse(const std::string& text) {
  return parse_match(text, "m.toml", kConfig, QF_SOURCE_DIR "/models/quadfuzz_ers7.urdf");
}

bool has(const MatchLoad& l, const std::string& what) {
  for (const std::string& e : l.errors)
    if (e.find(what) != std::string::npos) return true;
  return false;
}

TEST(MatchFile, TheShippedOneReadsAndBadOnesAreNamed) {
  const MatchLoad ok = load_match(kConfig + "/match.toml", "");
  ASSERT_TRUE(ok.match) << (ok.errors.empty() ? "" : ok.errors[0]);
  EXPECT_EQ(ok.match->robots(), 8);
  EXPECT_TRUE(ok.match->teams[kRed].coordinated);
  EXPECT_FALSE(ok.match->teams[kBlue].coordinated);
  // Both teams play config/match_robot.toml over the base: the search's 4 s back-off.
  for (int team : {kRed, kBlue})
    EXPECT_DOUBLE_EQ(player_setup(*ok.match, {}, team, 2).config.behavior.look.back_off_s, 4.0);
  const std::string head = "[match]\nscenario = \"attacker.toml\"\n";
  EXPECT_TRUE(has(parse(head + "[red]\nrobots = [1, 2, 2]\n"),
                  "m.toml:4: red.robots: robot number 2 twice"));
  EXPECT_TRUE(has(parse(head + "[red]\nrobots = [1, 2, 3, 4, 1]\n"),
                  "red.robots: expected at most 4 robots: the legged2005 field has start places"));
  EXPECT_TRUE(
      has(parse(head + "[blue]\nrobots = [5]\n"), "blue.robots: expected player numbers 1..4"));
  EXPECT_TRUE(has(parse(head + "[blue]\nrobots = \"all\"\n"), "blue.robots: expected an array"));
  EXPECT_TRUE(has(parse(head + "[radio]\nloss = 1.5\n"), "m.toml:4: radio.loss"));
  EXPECT_TRUE(has(parse(head + "[radio]\nlos = 0.3\n"), "radio.los"));
  EXPECT_TRUE(has(parse("[match]\nseconds = 10\n"), "match.scenario: expected the scenario file"));
  EXPECT_EQ(ok.match->first_kickoff, kRed);
  EXPECT_TRUE(has(parse("[match]\nscenario = \"attacker.toml\"\nfirst_kickoff = \"green\"\n"),
                  "m.toml:3: match.first_kickoff: expected \"red\" or \"blue\""));
  // The names the command lines take (quadfuzz match --first-kickoff, quadfuzz-robot --team).
  EXPECT_EQ(team_of("red"), kRed);
  EXPECT_EQ(team_of("blue"), kBlue);
  EXPECT_EQ(team_of("green"), std::nullopt);
  EXPECT_EQ(team_of(team_name(kBlue)), kBlue);
  EXPECT_TRUE(has(parse("[match]\nscenario = \"nothing.toml\"\n"), "nothing.toml: cannot open"));
  // The goalie's Block FLC: read with the file, its problems named under the team's key.
  EXPECT_TRUE(has(parse(head + "[red]\ngoalie_block_flc = \"none.fll\"\n"),
                  "m.toml: red.goalie_block_flc: "));
  EXPECT_TRUE(has(parse(head + "[red]\ngoalie_block_flc = \"none.fll\"\n"), "cannot open"));
  const MatchLoad block = parse(head + "[red]\ngoalie_block_flc = \"block.fll\"\n");
  ASSERT_TRUE(block.match) << (block.errors.empty() ? "" : block.errors[0]);
  EXPECT_TRUE(block.match->teams[kRed].goalie_block.has_value());
  EXPECT_FALSE(block.match->teams[kBlue].goalie_block.has_value());
  EXPECT_FALSE(ok.match->teams[kRed].goalie_block.has_value());
  // Passing: off in the shipped file, on in match_pass.toml (red only), a team key that
  // reaches every robot's team layer.
  EXPECT_FALSE(ok.match->teams[kRed].pass);
  EXPECT_TRUE(has(parse(head + "[red]\npass = 1\n"), "m.toml:4: red.pass"));
  const MatchLoad pass = load_match(kConfig + "/match_pass.toml", "");
  ASSERT_TRUE(pass.match) << (pass.errors.empty() ? "" : pass.errors[0]);
  EXPECT_TRUE(pass.match->teams[kRed].pass);
  EXPECT_FALSE(pass.match->teams[kBlue].pass);
  EXPECT_DOUBLE_EQ(pass.match->teams[kRed].supporter_x_m, 0.8);
  EXPECT_TRUE(player_setup(*pass.match, {}, kRed, 2).team_params.pass);
  EXPECT_FALSE(player_setup(*pass.match, {}, kBlue, 2).team_params.pass);
  // The defender marking the ball: team keys in mm, reaching the team layer.
  const MatchLoad mark = parse(head + "[red]\ndefender_mark_mm = 600\ndefender_max_x_mm = 0\n");
  ASSERT_TRUE(mark.match) << (mark.errors.empty() ? "" : mark.errors[0]);
  EXPECT_DOUBLE_EQ(player_setup(*mark.match, {}, kRed, 3).team_params.defender_mark_m, 0.6);
  EXPECT_DOUBLE_EQ(player_setup(*mark.match, {}, kRed, 3).team_params.defender_max_x_m, 0.0);
  EXPECT_DOUBLE_EQ(player_setup(*mark.match, {}, kBlue, 3).team_params.defender_mark_m, 0.0);
  EXPECT_TRUE(has(parse(head + "[red]\ndefender_max_x_mm = -2500\n"), "red.defender_max_x_mm"));
  // The goalie's search: off unless the team's file sets it; mm and s, reaching the team layer.
  EXPECT_DOUBLE_EQ(player_setup(*ok.match, {}, kRed, 1).team_params.goalie_search_m, 0.0);
  const MatchLoad search = parse(head + "[red]\ngoalie_search_mm = 1000\ngoalie_search_s = 6\n");
  ASSERT_TRUE(search.match) << (search.errors.empty() ? "" : search.errors[0]);
  EXPECT_DOUBLE_EQ(player_setup(*search.match, {}, kRed, 1).team_params.goalie_search_m, 1.0);
  EXPECT_DOUBLE_EQ(player_setup(*search.match, {}, kRed, 1).team_params.goalie_search_s, 6.0);
  EXPECT_DOUBLE_EQ(player_setup(*search.match, {}, kBlue, 1).team_params.goalie_search_m, 0.0);
  const MatchLoad sprint = parse(head + "[red]\nsprint_to_place_mm = 1500\n");
  ASSERT_TRUE(sprint.match) << (sprint.errors.empty() ? "" : sprint.errors[0]);
  EXPECT_DOUBLE_EQ(player_setup(*sprint.match, {}, kRed, 2).team_params.sprint_to_place_m, 1.5);
  EXPECT_DOUBLE_EQ(player_setup(*sprint.match, {}, kBlue, 2).team_params.sprint_to_place_m, 0.0);
  EXPECT_DOUBLE_EQ(player_setup(*ok.match, {}, kRed, 2).team_params.sprint_to_place_m, 0.0);
  EXPECT_TRUE(has(parse(head + "[red]\ngoalie_search_mm = -1\n"), "red.goalie_search_mm"));
}

// A team's own robot file: read and checked with the match file (its errors named under the
// team's key, with its own file and line), its keys over the robot file every robot plays with.
TEST(MatchFile, ATeamsRobotFileIsReadOverTheBaseForThatTeamOnly) {
  const std::string head = "[match]\nscenario = \"attacker.toml\"\n";
  EXPECT_TRUE(
      has(parse(head + "[blue]\nrobot_config = \"none.toml\"\n"), "m.toml: blue.robot_config: "));
  EXPECT_TRUE(has(parse(head + "[blue]\nrobot_config = \"none.toml\"\n"), "cannot open"));
  // A match file is no robot file: its keys are unknown there, named with that file's lines.
  const MatchLoad wrong = parse(head + "[red]\nrobot_config = \"match.toml\"\n");
  EXPECT_FALSE(wrong.match);
  EXPECT_TRUE(has(wrong, "m.toml: red.robot_config: "));
  EXPECT_TRUE(has(wrong, "match.toml:"));
  const MatchLoad paw = parse(head + "[red]\nrobot_config = \"paw_kick.toml\"\n");
  ASSERT_TRUE(paw.match) << (paw.errors.empty() ? "" : paw.errors[0]);
  runtime::RobotConfig base;
  base.behavior.look.too_close_m = 0.5;  // the base's own keys stay
  const PlayerSetup red = player_setup(*paw.match, base, kRed, 2);
  const PlayerSetup blue = player_setup(*paw.match, base, kBlue, 2);
  EXPECT_TRUE(red.config.behavior.kick.paw);
  EXPECT_FALSE(blue.config.behavior.kick.paw);
  EXPECT_DOUBLE_EQ(red.config.behavior.look.too_close_m, 0.5);
  EXPECT_DOUBLE_EQ(blue.config.behavior.look.too_close_m, 0.5);
  // The world's facts still win (the scenario's ball and camera, not the robot file's); the
  // caller's actuation delay stays (quadfuzz-robot's --delay).
  EXPECT_DOUBLE_EQ(red.config.behavior.map.focal_px, blue.config.behavior.map.focal_px);
  EXPECT_EQ(red.config.behavior.task, behaviors::Task::kAttack);
  runtime::RobotConfig delayed = base;
  delayed.delay_steps = base.delay_steps + 2;
  EXPECT_EQ(player_setup(*paw.match, delayed, kRed, 2).config.delay_steps, delayed.delay_steps);
  // The team's robots are checked as --config's are: the paw kick with a gait it does not fit
  // is named with the team's file.
  EXPECT_TRUE(team_config_errors(*paw.match, base).empty());
  runtime::RobotConfig low = base;
  low.motion.gait.kick.strike_x_m = 0.30;  // beyond the leg's reach
  const std::vector<std::string> e = team_config_errors(*paw.match, low);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("paw_kick.toml: kick.paw: expected a gait the paw kick fits"),
            std::string::npos)
      << e[0];
}

TEST(Frames, BlueSeesTheFieldTurnedAndTurningTwiceIsTheIdentity) {
  const sim::FieldSpec f;
  const sim::FieldSpec b = turned_field(f);
  EXPECT_EQ(b.opponent_goal, f.own_goal);
  EXPECT_EQ(b.own_goal, f.opponent_goal);
  EXPECT_DOUBLE_EQ(b.beacons[0].x_m, -f.beacons[0].x_m);
  const sim::RobotPose2D p{1.0, -0.5, 0.3};
  const sim::RobotPose2D q = to_team(kBlue, to_team(kBlue, p));
  EXPECT_NEAR(q.x_m, p.x_m, 1e-12);
  EXPECT_NEAR(q.heading_rad, p.heading_rad, 1e-12);
  EXPECT_NEAR(to_team(kBlue, p).heading_rad, 0.3 - M_PI, 1e-12);
  sim::Pose cam = sim::Pose::Identity();
  cam.translation() = sim::Vec3(1, 2, 0.3);
  EXPECT_TRUE(to_team(kBlue, cam).translation().isApprox(sim::Vec3(-1, -2, 0.3)));
  // The places: the kicking team's number 2 behind the ball, all in the own half.
  EXPECT_NEAR(kickoff_place(f, 2, true).x_m, -0.35, 1e-12);
  for (int n = 1; n <= kPlaces; ++n)
    EXPECT_LT(kickoff_place(f, n, false).x_m, -0.5) << n;
}

team_t message(int32_t seq) {
  team_t m{};
  m.seq = seq;
  m.team = team_t::RED;
  m.robot = 2;
  return m;
}

TEST(Radio, LosesItsShareAndDeliversAfterTheDelayDeterministically) {
  RadioSpec spec;
  spec.loss = 0.3;
  auto run = [&] {
    TeamRadio radio(spec, 7);
    std::vector<std::pair<int, int32_t>> got;
    for (int i = 0; i < 1000; ++i)
      radio.send(message(i), {1, 2, 3}, i * 200'000);
    radio.deliver(INT64_MAX, [&](int to, const team_t& m) { got.push_back({to, m.seq}); });
    EXPECT_EQ(radio.sent(), 1000);
    EXPECT_EQ(radio.copies(), 3000);
    EXPECT_EQ(static_cast<int64_t>(got.size()) + radio.lost(), 3000);
    return std::make_pair(got, radio.lost());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first, b.first);
  // 3000 copies at 0.3: 900 +- 25 (one standard deviation); 4 of them.
  EXPECT_NEAR(static_cast<double>(a.second), 900, 100);
  // Nothing arrives before its delay, everything by delay + jitter, in due order.
  spec.loss = 0;
  TeamRadio radio(spec, 3);
  radio.send(message(1), {1}, 1'000'000);
  int n = 0;
  radio.deliver(1'000'000 + static_cast<int64_t>(spec.delay_s * 1e6) - 1,
                [&](int, const team_t&) { ++n; });
  EXPECT_EQ(n, 0);
  radio.deliver(1'000'000 + static_cast<int64_t>((spec.delay_s + spec.jitter_s) * 1e6) + 1,
                [&](int to, const team_t& m) {
                  ++n;
                  EXPECT_EQ(to, 1);
                  EXPECT_EQ(m.seq, 1);
                });
  EXPECT_EQ(n, 1);
}

struct Rig {
  MatchSpec spec;
  sim::RobotDescription robot;
  runtime::RobotConfig config;
  behaviors::ApproachBall flc;
};

Rig rig(std::vector<int> red, std::vector<int> blue, double seconds) {
  const MatchLoad l = load_match(kConfig + "/match.toml", "");
  EXPECT_TRUE(l.match);
  Rig r{*l.match, *sim::load_robot(l.match->scenario.model_path).robot, {}, [] {
          auto f = fuzzy::read_fll_file(kConfig + "/approach_learned.fll");
          return *behaviors::ApproachBall::build(*f.spec, nullptr);
        }()};
  r.spec.teams[kRed].numbers = std::move(red);
  r.spec.teams[kBlue].numbers = std::move(blue);
  r.spec.seconds = seconds;
  r.config.delay_steps = r.spec.scenario.task.delay_steps;
  return r;
}

// The three robots of the referee's tests somewhere on the pitch, standing; their stance.
sim::JointArray reset_anywhere(sim::World& w) {
  const sim::JointArray stance =
      gait::WalkEngine(gait::RobotModel{}, gait::GaitParams{}).stance_pose();
  const std::vector<sim::RobotPose2D> anywhere = {{-1, 1, 0}, {0, 1, 0}, {1, 1, 0}};
  w.reset(anywhere, stance, sim::Vec3(0.5, 0.5, 0));
  return stance;
}

// k physics steps, the referee after each.
void play(sim::World& w, GameController& g, int k) {
  for (int i = 0; i < k; ++i) {
    w.step();
    g.after_step(w);
  }
}

TEST(GameController, KicksOffCountsGoalsAtBothEndsAndThrowsTheBallIn) {
  Rig r = rig({1, 2}, {2}, 60);
  sim::World w(r.robot, r.spec.scenario.world, 3);
  const sim::JointArray stance = reset_anywhere(w);
  GameController g(r.spec, {kRed, kRed, kBlue}, {1, 2, 2}, stance);
  g.start(w);
  EXPECT_TRUE(g.take_kickoff());
  EXPECT_FALSE(g.take_kickoff());
  EXPECT_FALSE(g.playing());
  // On their places: red's 2 behind the ball at (-0.35, 0); blue's 2 at +0.9 (its -0.9).
  EXPECT_NEAR(w.truth(1).body.translation().x(), -0.35, 0.01);
  EXPECT_NEAR(w.truth(2).body.translation().x(), 0.9, 0.01);
  EXPECT_NEAR(w.truth(0).body.translation().x(), -2.45, 0.01);
  EXPECT_NEAR(w.truth().ball.norm(), 0.042, 1e-3);
  play(w, g, static_cast<int>(r.spec.set_s / 0.008) + 1);
  EXPECT_TRUE(g.playing());
  // Red scores into the sky-blue goal at +x: blue kicks off.
  ASSERT_TRUE(w.place_ball(sim::Vec3(2.85, 0, 0)));
  play(w, g, 1);
  EXPECT_EQ(g.goals()[kRed], 1);
  EXPECT_EQ(g.kickoff_team(), kBlue);
  EXPECT_TRUE(g.take_kickoff());
  EXPECT_NEAR(w.truth(2).body.translation().x(), 0.35, 0.01);  // blue's kicker behind the ball
  play(w, g, static_cast<int>(r.spec.set_s / 0.008) + 1);
  ASSERT_TRUE(w.place_ball(sim::Vec3(-2.85, 0.1, 0)));
  play(w, g, 1);
  EXPECT_EQ(g.goals()[kBlue], 1);
  EXPECT_EQ(g.goal_teams(), (std::vector<int>{kRed, kBlue}));
  EXPECT_EQ(g.goal_touchers(), (std::vector<int>{-1, -1}));  // placed balls: nobody touched
  // Out over a touch line: back on the pitch, 1 m toward nobody's goal (no one touched it).
  play(w, g, static_cast<int>(r.spec.set_s / 0.008) + 1);
  ASSERT_TRUE(w.place_ball(sim::Vec3(1.0, 1.9, 0)));
  play(w, g, 2);
  EXPECT_EQ(g.outs(), 1);
  EXPECT_NEAR(w.truth().ball.y(), 1.4, 1e-6);
  EXPECT_NEAR(w.truth().ball.x(), 1.0, 1e-6);
  const game_state_t m = g.message(w.utime());
  EXPECT_EQ(msg::validate(m), nullptr);
  EXPECT_EQ(m.score[0], 1);
  EXPECT_EQ(m.score[1], 1);
  EXPECT_EQ(m.outs, 1);
  EXPECT_EQ(g.goal_halves(), (std::vector<int>{1, 1}));
}

// Each goal's half is counted (red kicks off the first half, blue the second, or the other
// way round with first_kickoff): the figure that shows what a half's kick-off is worth
// (docs/match.md, "Measured play").
TEST(GameController, CountsTheHalfOfEachGoal) {
  Rig r = rig({1, 2}, {2}, 4);  // two halves of 2 s
  sim::World w(r.robot, r.spec.scenario.world, 3);
  const sim::JointArray stance = reset_anywhere(w);
  {
    MatchSpec blue_first = r.spec;
    blue_first.first_kickoff = kBlue;
    GameController b(blue_first, {kRed, kRed, kBlue}, {1, 2, 2}, stance);
    b.start(w);
    EXPECT_EQ(b.kickoff_team(), kBlue);
    EXPECT_NEAR(w.truth(2).body.translation().x(), 0.35, 0.01);  // blue's kicker at the ball
    const int set = static_cast<int>(r.spec.set_s / 0.008) + 1;
    for (int i = 0; i < 2 * set + 400 && b.message(w.utime()).half == 1; ++i)
      play(w, b, 1);
    EXPECT_EQ(b.message(w.utime()).half, 2);
    EXPECT_EQ(b.kickoff_team(), kRed);  // the second half's: the other team's
  }
  GameController g(r.spec, {kRed, kRed, kBlue}, {1, 2, 2}, stance);
  g.start(w);
  const int set = static_cast<int>(r.spec.set_s / 0.008) + 1;
  play(w, g, set);
  ASSERT_TRUE(g.playing());
  ASSERT_TRUE(w.place_ball(sim::Vec3(2.85, 0, 0)));  // red's goal in the first half
  play(w, g, 1);
  play(w, g, set);
  for (int i = 0; i < 400 && g.message(w.utime()).half == 1; ++i)
    play(w, g, 1);
  ASSERT_EQ(g.message(w.utime()).half, 2);
  EXPECT_EQ(g.kickoff_team(), kBlue);
  play(w, g, set);
  ASSERT_TRUE(g.playing());
  ASSERT_TRUE(w.place_ball(sim::Vec3(-2.85, 0.1, 0)));  // blue's, in the second
  play(w, g, 1);
  EXPECT_EQ(g.goal_teams(), (std::vector<int>{kRed, kBlue}));
  EXPECT_EQ(g.goal_halves(), (std::vector<int>{1, 2}));
}

// The distributed mode's robot hears the game controller: it stands until play is on and
// while the referee holds it, and restarts from its kick-off place at each kick-off (once,
// however often the state is repeated). Its set-up is its team's: blue's field turned.
TEST(RefereeListener, StandsUntilPlayAndRestartsFromItsPlaceAtEachKickoff) {
  Rig r = rig({1, 2}, {2}, 60);
  sim::World w(r.robot, r.spec.scenario.world, 3);
  const sim::JointArray stance = reset_anywhere(w);
  GameController g(r.spec, {kRed, kRed, kBlue}, {1, 2, 2}, stance);
  const PlayerSetup red2 = player_setup(r.spec, runtime::RobotConfig{}, kRed, 2);
  const PlayerSetup blue2 = player_setup(r.spec, runtime::RobotConfig{}, kBlue, 2);
  EXPECT_EQ(red2.team_params.number, 2);
  EXPECT_EQ(blue2.team_params.team, kBlue);
  EXPECT_EQ(blue2.field.opponent_goal, r.spec.scenario.world.field.own_goal);
  EXPECT_EQ(blue2.config.behavior.task, behaviors::Task::kAttack);
  RefereeListener red(red2.field, kRed, 2), blue(blue2.field, kBlue, 2);
  EXPECT_TRUE(red.stand());  // nothing heard yet
  sim::RobotPose2D place{9, 9, 9};
  g.start(w);
  game_state_t m = g.message(w.utime());
  ASSERT_EQ(m.state, game_state_t::SET);
  ASSERT_TRUE(red.hear(m, place));  // red kicks off: its 2 behind the ball
  EXPECT_NEAR(place.x_m, -0.35, 1e-9);
  EXPECT_TRUE(red.stand());
  EXPECT_FALSE(red.hear(m, place));  // the same kick-off again: no second restart
  ASSERT_TRUE(blue.hear(m, place));  // blue's 2 outside the circle, its own frame
  EXPECT_NEAR(place.x_m, -0.9, 1e-9);
  play(w, g, static_cast<int>(r.spec.set_s / 0.008) + 1);
  m = g.message(w.utime());
  EXPECT_FALSE(red.hear(m, place));
  EXPECT_FALSE(red.stand());  // play is on
  m.held[kRed][1] = 1;        // the referee has red's 2 in hand
  red.hear(m, place);
  EXPECT_TRUE(red.stand());
  ASSERT_TRUE(w.place_ball(sim::Vec3(2.85, 0, 0)));  // red scores: blue kicks off
  play(w, g, 1);
  m = g.message(w.utime());
  ASSERT_TRUE(red.hear(m, place));
  EXPECT_NEAR(place.x_m, -0.9, 1e-9);
  ASSERT_TRUE(blue.hear(m, place));
  EXPECT_NEAR(place.x_m, -0.35, 1e-9);
  EXPECT_TRUE(red.stand());
  EXPECT_EQ(red.messages(), 5);
  // A game controller started again (its sequence back at the start) is a new game, even
  // where its count of kick-offs happens to be the one last heard.
  game_state_t again = m;
  again.seq = 0;
  EXPECT_TRUE(red.hear(again, place));
  EXPECT_FALSE(red.hear(again, place));
}

// The referee's three robots (red's 1 and 2, blue's 2) somewhere on the pitch, play on
// (after a SET of 0.1 s), the match first changed by `tune`.
struct Refereed {
  explicit Refereed(const std::function<void(MatchSpec&)>& tune) : r(rig({1, 2}, {2}, 60)) {
    tune(r.spec);
    r.spec.set_s = 0.1;
    w = std::make_unique<sim::World>(r.robot, r.spec.scenario.world, 3);
    stance = reset_anywhere(*w);
    g = std::make_unique<GameController>(r.spec, std::vector<int>{kRed, kRed, kBlue},
                                         std::vector<int>{1, 2, 2}, stance);
    g->start(*w);
    play(*w, *g, static_cast<int>(r.spec.set_s / 0.008) + 1);
    EXPECT_TRUE(g->playing());
  }
  Rig r;
  std::unique_ptr<sim::World> w;
  sim::JointArray stance{};
  std::unique_ptr<GameController> g;
};

// A robot inside a goal (it cannot turn between the walls) is taken out after in_goal_s:
// 0.5 m in front of the line, facing the field; one outside is left alone; in_goal_s = 0
// never takes one out.
TEST(GameController, TakesARobotOutOfAGoalAfterAWhile) {
  for (const double in_goal_s : {2.0, 0.0}) {
    Refereed f([&](MatchSpec& m) { m.in_goal_s = in_goal_s; });
    sim::World& w = *f.w;
    GameController& g = *f.g;
    const sim::JointArray& stance = f.stance;
    w.stand_robot(1, {2.8, 0.1, 0.0}, stance);    // red's 2 inside the sky-blue goal
    w.stand_robot(2, {-1.0, -1.0, 0.0}, stance);  // blue's 2 on the pitch
    play(w, g, static_cast<int>(1.5 / 0.008));
    EXPECT_GT(w.truth(1).body.translation().x(), 2.7);  // not yet
    play(w, g, static_cast<int>(1.0 / 0.008));
    if (in_goal_s > 0) {
      EXPECT_NEAR(w.truth(1).body.translation().x(), 2.2, 0.05);
      EXPECT_NEAR(std::fabs(w.truth(1).heading_rad), M_PI, 0.1);
      EXPECT_EQ(g.goal_removals_of(1), 1);
    } else {
      EXPECT_GT(w.truth(1).body.translation().x(), 2.7);
      EXPECT_EQ(g.goal_removals_of(1), 0);
    }
    EXPECT_NEAR(w.truth(2).body.translation().x(), -1.0, 0.1);
    EXPECT_EQ(g.goal_removals_of(2), 0);
  }
}

// Two robots standing still in contact (side by side, their centres 0.2 m apart) are parted
// after stuck_s: each moved 0.3 m away from the other; a robot standing still on its own is
// left where it is; stuck_s = 0 never parts them.
TEST(GameController, PartsRobotsStuckTogetherAfterAWhile) {
  for (const double stuck_s : {5.0, 0.0}) {
    Refereed f([&](MatchSpec& m) { m.stuck_s = stuck_s; });
    sim::World& w = *f.w;
    GameController& g = *f.g;
    const sim::JointArray& stance = f.stance;
    w.stand_robot(0, {-1.5, -1.0, 0.0}, stance);  // alone, far from the ball at the spot
    w.stand_robot(1, {1.0, -0.1, 0.0}, stance);   // red's 2 and blue's 2 side by side
    w.stand_robot(2, {1.0, 0.1, 0.0}, stance);
    play(w, g, static_cast<int>(4.0 / 0.008));
    EXPECT_NEAR(w.truth(1).body.translation().y(), -0.1, 0.05);  // not yet
    play(w, g, static_cast<int>(2.0 / 0.008));
    if (stuck_s > 0) {
      EXPECT_NEAR(w.truth(1).body.translation().y(), -0.4, 0.05);  // 0.3 m apart each way
      EXPECT_NEAR(w.truth(2).body.translation().y(), 0.4, 0.05);
      EXPECT_NEAR(w.truth(1).heading_rad, 0.0, 0.1);  // facing as they did
      EXPECT_EQ(g.partings_of(1), 1);
      EXPECT_EQ(g.partings_of(2), 1);
    } else {
      EXPECT_NEAR(w.truth(1).body.translation().y(), -0.1, 0.05);
      EXPECT_EQ(g.partings_of(1), 0);
    }
    EXPECT_NEAR(w.truth(0).body.translation().x(), -1.5, 0.05);
    EXPECT_EQ(g.partings_of(0), 0);
  }
}

TEST(Match, AShortMatchIsTheSameForASeedAndPlaysItsRoles) {
  Rig r = rig({1, 2, 3}, {2, 3}, 12);
  const MatchResult a = run_match(r.spec, r.robot, r.config, r.flc);
  const MatchResult b = run_match(r.spec, r.robot, r.config, r.flc);
  ASSERT_EQ(a.robots.size(), 5u);
  for (size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].distance_m, b.robots[i].distance_m) << i;
    EXPECT_EQ(a.robots[i].role_s, b.robots[i].role_s) << i;
  }
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_NEAR(a.sim_time_s, 12 + 2 * r.spec.set_s, 0.1);  // play and each half's SET
  // Red's three talk (5 Hz, to two mates each) and hear each other; blue's are silent.
  EXPECT_GT(a.messages_sent, 3 * 12 * 4);
  EXPECT_EQ(a.message_copies, 2 * a.messages_sent);
  EXPECT_EQ(a.messages_lost, 0);
  for (const RobotFigures& f : a.robots) {
    EXPECT_EQ(f.messages_rejected, 0);
    if (f.team == kRed) {
      EXPECT_GT(f.messages_heard, 100);
    } else {
      EXPECT_EQ(f.messages_heard, 0);
    }
    EXPECT_GT(f.decisions, 25);
    EXPECT_LT(f.loc_median_m, 0.4) << team_name(f.team) << f.number;
  }
  EXPECT_NEAR(a.robots[0].role_s[static_cast<size_t>(behaviors::Role::kGoalie)], 12, 0.1);
  // Red plays one attacker at a time (never two for long); blue's two both attack, a whole
  // half (a kick-off ends a stretch).
  EXPECT_LT(a.chase_together_max_s[kRed], 2.0);
  EXPECT_NEAR(a.chase_together_max_s[kBlue], 12 / r.spec.halves, 0.1);
}

}  // namespace
}  // namespace quadfuzz::match
