// Scenario files: the shipped one loads; bad ones name the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "quadfuzz/scenario/scenario.hpp"

namespace quadfuzz::scenario {
namespace {

ScenarioLoad parse(const std::string& text) {
  return parse_scenario(text, "s.toml", "/base", "/default.urdf");
}

// The first error of a load ("" when it read).
std::string first(const ScenarioLoad& r) {
  return r.errors.empty() ? std::string() : r.errors[0];
}

TEST(Scenario, ShippedWalkScenarioLoads) {
  const auto r = load_scenario(std::string(QF_SOURCE_DIR) + "/config/walk.toml", "unused");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const Scenario& s = *r.scenario;
  EXPECT_EQ(s.name, "walk");
  EXPECT_EQ(s.model_path, std::string(QF_SOURCE_DIR) + "/models/quadfuzz_ers7.urdf");
  EXPECT_DOUBLE_EQ(s.robot.x_m, -1.8);
  EXPECT_DOUBLE_EQ(s.ball.y(), -0.3);
  EXPECT_EQ(s.world.field.preset, "legged2005");
  EXPECT_EQ(s.world.physics.solver, sim::PhysicsSpec::Solver::kDantzig);
  EXPECT_DOUBLE_EQ(s.world.physics.step_s, 0.008);
  EXPECT_DOUBLE_EQ(s.seconds, 10.0);
}

TEST(Scenario, DefaultsWhereTheFileIsSilent) {
  const auto r = parse("seconds = 2\n");
  ASSERT_TRUE(r.scenario);
  EXPECT_EQ(r.scenario->model_path, "/default.urdf");
  EXPECT_EQ(r.scenario->world.field.preset, "legged2005");
  EXPECT_DOUBLE_EQ(r.scenario->camera.focal_px, 192.0);
}

TEST(Scenario, ErrorsNameTheLineAndTheKey) {
  EXPECT_EQ(first(parse("seconds = 2\n[camera]\nball_dropout = 1.5\n")),
            "s.toml:3: camera.ball_dropout: expected a number in [0, 1] (probability)");
  EXPECT_EQ(first(parse("[camera]\nline_columns = 7\n")).rfind("s.toml:2: camera.line_columns:", 0),
            0u);
  EXPECT_EQ(first(parse("[camera]\nline_false_rate = -0.1\n")),
            "s.toml:2: camera.line_false_rate: expected a number in [0, 1] (probability)");
  EXPECT_EQ(first(parse("[physics]\nstep_s = \"fast\"\n")),
            "s.toml:2: physics.step_s: expected a number in [1e-05, 0.02] s");
  EXPECT_EQ(first(parse("[robot]\nx_mm = 1\nheadin_deg = 3\n")),
            "s.toml:3: robot.headin_deg: unknown key (expected one of x_mm, y_mm, heading_deg)");
  EXPECT_EQ(first(parse("[field]\npreset = \"legged1999\"\n")),
            "s.toml:2: field.preset: expected \"legged2004\" or \"legged2005\"");
  EXPECT_EQ(first(parse("[physics]\nsolver = \"pgs\"\n")),
            "s.toml:2: physics.solver: expected \"quickstep\" or \"dantzig\"");
  EXPECT_EQ(first(parse("[physics]\nquickstep_iterations = 2.5\n")),
            "s.toml:2: physics.quickstep_iterations: expected an integer in [1, 1000]");
  EXPECT_EQ(first(parse("[payoff]\nw1 = 0.5\nw4 = -1\n")),
            "s.toml:3: payoff.w4: expected a number in [0, 1e+06]");
  EXPECT_EQ(first(parse("[payoff]\nC = 180\n")),
            "s.toml:2: payoff.C: unknown key (expected one of form, w1, w2, w3, w4, w5, A_steps, "
            "B_deg, C_deg, bonus, w_early, w_dist, w_theta, w_alpha, dist_margin_mm, "
            "theta_margin_deg, alpha_margin_deg)");
  EXPECT_EQ(first(parse("[payoff]\nform = \"eq5\"\n")),
            "s.toml:2: payoff.form: expected \"paper\" or \"success\"");
  EXPECT_EQ(first(parse("[payoff]\nform = \"success\"\nw_alpha = -2\n")),
            "s.toml:3: payoff.w_alpha: expected a number in [0, 1e+06]");
  EXPECT_EQ(first(parse("[payoff]\ntheta_margin_deg = 91\n")),
            "s.toml:2: payoff.theta_margin_deg: expected a number in [0, 90] deg");
  EXPECT_EQ(first(parse("[task]\nunknown_goal_alpha_deg = 270\n")),
            "s.toml:2: task.unknown_goal_alpha_deg: expected a number in [-180, 180] deg");
  const auto syntax = parse("seconds = 2\n[ball\nx_mm = 1\n");
  ASSERT_FALSE(syntax.scenario);
  EXPECT_EQ(first(syntax).rfind("s.toml:2: ", 0), 0u) << first(syntax);
  EXPECT_EQ(first(load_scenario("/nonexistent.toml", "")),
            "/nonexistent.toml: cannot open for reading");
}

TEST(Scenario, EveryBadKeyIsReportedNotOnlyTheFirst) {
  const auto r = parse("[camera]\nrate_hz = 0\nfocal = 3\n[task]\nkind = \"juggle\"\n");
  ASSERT_FALSE(r.scenario);
  ASSERT_EQ(r.errors.size(), 3u);
  EXPECT_EQ(r.errors[0].rfind("s.toml:3: camera.focal: unknown key", 0), 0u) << r.errors[0];
  EXPECT_EQ(r.errors[1], "s.toml:2: camera.rate_hz: expected a number in [1, 1000] Hz");
  EXPECT_EQ(r.errors[2],
            "s.toml:5: task.kind: expected \"walk\", \"attack\", \"approach\", \"dribble\", "
            "\"block\", \"intercept\" or \"pass\"");
  EXPECT_EQ(parse("camera = 3\n").errors.at(0), "s.toml:1: camera: expected a table ([camera])");
}

TEST(Scenario, ADribbleNamesItsTargetAndItsFlc) {
  EXPECT_EQ(first(parse("[task]\nkind = \"dribble\"\n")),
            "s.toml: task.dribble_flc: expected the Dribble FLC's FLL file (task kind "
            "\"dribble\"; config/dribble.fll is the hand-crafted one)");
  EXPECT_EQ(
      first(parse("[task]\nkind = \"dribble\"\ndribble_flc = \"d.fll\"\ntarget_radius_mm = 0\n")),
      "s.toml:4: task.target_radius_mm: expected a number in [1, 10000] mm");
  const auto r = parse(
      "[task]\nkind = \"dribble\"\ndribble_flc = \"d.fll\"\ntarget_x_mm = 1500\n"
      "target_y_mm = -400\ntarget_radius_mm = 250\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  EXPECT_EQ(r.scenario->task.kind, TaskSpec::Kind::kDribble);
  EXPECT_DOUBLE_EQ(r.scenario->task.target_x_m, 1.5);
  EXPECT_DOUBLE_EQ(r.scenario->task.target_y_m, -0.4);
  EXPECT_DOUBLE_EQ(r.scenario->task.target_radius_m, 0.25);
  EXPECT_EQ(std::filesystem::path(r.scenario->task.dribble_flc_path).filename(), "d.fll");
  const runtime::RobotConfig c = controller_config(*r.scenario, {});
  EXPECT_EQ(c.behavior.task, behaviors::Task::kDribble);
  EXPECT_DOUBLE_EQ(c.behavior.target_x_m, 1.5);
  EXPECT_DOUBLE_EQ(c.behavior.target_y_m, -0.4);
}

TEST(Scenario, APassNamesItsMateAndTheReleaseDistance) {
  EXPECT_EQ(first(parse("[task]\nkind = \"pass\"\nrelease_mm = -1\n")),
            "s.toml:3: task.release_mm: expected a number in [0, 10000] mm");
  const auto r =
      parse("[task]\nkind = \"pass\"\ntarget_x_mm = 200\ntarget_y_mm = 900\nrelease_mm = 600\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  EXPECT_EQ(r.scenario->task.kind, TaskSpec::Kind::kPass);
  EXPECT_DOUBLE_EQ(r.scenario->task.release_m, 0.6);
  const runtime::RobotConfig c = controller_config(*r.scenario, {});
  EXPECT_EQ(c.behavior.task, behaviors::Task::kPass);
  EXPECT_DOUBLE_EQ(c.behavior.target_x_m, 0.2);
  EXPECT_DOUBLE_EQ(c.behavior.target_y_m, 0.9);
}

// The Shoot FLC sets up the paw kick of the attack and the pass; another task has no kick.
TEST(Scenario, TheAttackAndThePassTakeAShootFlcNoOtherTask) {
  EXPECT_EQ(first(parse("[task]\nkind = \"approach\"\nshoot_flc = \"s.fll\"\n")),
            "s.toml: task.shoot_flc: expected only with task kind \"attack\" or \"pass\" (the "
            "paw kick's set-up), not \"approach\"");
  for (const char* kind : {"attack", "pass"}) {
    const auto r = parse(std::string("[task]\nkind = \"") + kind + "\"\nshoot_flc = \"s.fll\"\n");
    ASSERT_TRUE(r.scenario) << r.errors[0];
    EXPECT_EQ(std::filesystem::path(r.scenario->task.shoot_flc_path).filename(), "s.fll");
  }
  const auto none = parse("[task]\nkind = \"attack\"\n");
  ASSERT_TRUE(none.scenario);
  EXPECT_TRUE(none.scenario->task.shoot_flc_path.empty());
}

TEST(Scenario, ABlockIsAShotRollingAtTheGoalieWithItsEndAndItsHead) {
  EXPECT_EQ(first(parse("[ball]\nvx_mm_s = 2e4\n")),
            "s.toml:2: ball.vx_mm_s: expected a number in [-10000, 10000] mm/s");
  EXPECT_EQ(first(parse("[task]\nkind = \"block\"\nrest_s = -1\n")),
            "s.toml:3: task.rest_s: expected a number in [0, 60] s");
  EXPECT_EQ(first(parse("[task]\nkind = \"block\"\n")),
            "s.toml: task.flc: expected the Block FLC's FLL file (task kind \"block\"; "
            "config/block.fll is the hand-crafted one)");
  const auto r = parse(
      "[ball]\nx_mm = 300\nvx_mm_s = -1452\nvy_mm_s = -169\n[task]\nkind = \"block\"\n"
      "flc = \"b.fll\"\nrest_speed_mm_s = 20\nrest_s = 1\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  EXPECT_EQ(r.scenario->task.kind, TaskSpec::Kind::kBlock);
  EXPECT_STREQ(to_string(r.scenario->task.kind), "block");
  EXPECT_DOUBLE_EQ(r.scenario->ball_velocity.x(), -1.452);
  EXPECT_DOUBLE_EQ(r.scenario->ball_velocity.y(), -0.169);
  EXPECT_DOUBLE_EQ(r.scenario->task.rest_speed_m_s, 0.02);
  EXPECT_DOUBLE_EQ(r.scenario->task.rest_s, 1);
  const runtime::RobotConfig c = controller_config(*r.scenario, {});
  EXPECT_EQ(c.behavior.task, behaviors::Task::kBlock);
  EXPECT_TRUE(c.behavior.head.scan_far_first);  // a goalie looks out for the shot first
  EXPECT_FALSE(controller_config(*parse("").scenario, {}).behavior.head.scan_far_first);
  const auto i = parse("[task]\nkind = \"intercept\"\nmeet_radius_mm = 300\n");
  ASSERT_TRUE(i.scenario) << i.errors[0];
  EXPECT_DOUBLE_EQ(i.scenario->task.meet_radius_m, 0.3);
  EXPECT_EQ(controller_config(*i.scenario, {}).behavior.task, behaviors::Task::kIntercept);
  EXPECT_EQ(first(parse("[task]\nkind = \"intercept\"\nmeet_radius_mm = 0\n")),
            "s.toml:3: task.meet_radius_mm: expected a number in [1, 10000] mm");
}

TEST(Scenario, FileUnitsBecomeTheCodesUnits) {
  const auto r = parse(
      "[robot]\nx_mm = -1500\nheading_deg = 90\n[ball]\ny_mm = 250\n[camera]\nhfov_deg = 60\n"
      "[task]\nsuccess_dist_mm = 450\nsuccess_theta_deg = 30\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const Scenario& s = *r.scenario;
  EXPECT_DOUBLE_EQ(s.robot.x_m, -1.5);
  EXPECT_DOUBLE_EQ(s.robot.heading_rad, M_PI / 2);
  EXPECT_DOUBLE_EQ(s.ball.y(), 0.25);
  EXPECT_DOUBLE_EQ(s.ball.x(), 1.0);  // not given: the default
  EXPECT_DOUBLE_EQ(s.camera.hfov_rad, M_PI / 3);
  EXPECT_DOUBLE_EQ(s.task.success_dist_m, 0.45);
  EXPECT_DOUBLE_EQ(s.task.success_theta_rad, M_PI / 6);
  EXPECT_FALSE(s.task.unknown_goal_alpha_rad);  // not given: the robot configuration's
}

TEST(Scenario, ThePayoffsWeightsAreRead) {
  const auto r = parse("[payoff]\nw1 = 0.02\nw5 = 3\nA_steps = 120\nC_deg = 170\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const PayoffSpec& p = r.scenario->task.payoff;
  EXPECT_EQ(p.w1, 0.02);
  EXPECT_EQ(p.w2, PayoffSpec{}.w2);  // not given: the default
  EXPECT_EQ(p.w5, 3);
  EXPECT_EQ(p.A, 120);
  EXPECT_EQ(p.C, 170);
  EXPECT_EQ(p.form, PayoffSpec::Form::kPaper);  // not given: eq. (5)
  EXPECT_TRUE(p.validate().empty());
}

TEST(Scenario, TheSuccessPayoffAndTheUnknownGoalsAlphaAreRead) {
  const auto r = parse(
      "[task]\nunknown_goal_alpha_deg = 180\n[payoff]\nform = \"success\"\nbonus = 50\n"
      "w_early = 1\nw_dist = 2\nw_theta = 3\nw_alpha = 4\ntheta_margin_deg = 6\n"
      "alpha_margin_deg = 2.5\ndist_margin_mm = 50\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const PayoffSpec& p = r.scenario->task.payoff;
  EXPECT_EQ(p.form, PayoffSpec::Form::kSuccess);
  EXPECT_STREQ(to_string(p.form), "success");
  EXPECT_EQ(p.bonus, 50);
  EXPECT_EQ(p.w_early, 1);
  EXPECT_EQ(p.w_dist, 2);
  EXPECT_EQ(p.w_theta, 3);
  EXPECT_EQ(p.w_alpha, 4);
  EXPECT_EQ(p.theta_margin_deg, 6);
  EXPECT_EQ(p.alpha_margin_deg, 2.5);
  EXPECT_EQ(p.dist_margin_mm, 50);
  ASSERT_TRUE(r.scenario->task.unknown_goal_alpha_rad);
  EXPECT_DOUBLE_EQ(*r.scenario->task.unknown_goal_alpha_rad, M_PI);
  EXPECT_EQ(PayoffSpec{}.fields().size(), 17u);  // every number a checkpoint compares
}

TEST(Scenario, TheFaultsAreReadAndAServoFaultNamesItsJoint) {
  const ScenarioLoad r = parse(
      "[faults]\nseed = 4\nvision_drop = 0.2\nvision_burst_every_s = 5\nvision_burst_s = 1\n"
      "false_ball = 0.01\nservo_joint = \"lf_j3\"\nservo = \"stuck\"\nservo_from_s = 2\n"
      "controller_silent_from_s = 5\ncontroller_silent_s = 3\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const FaultSpec& f = r.scenario->faults;
  EXPECT_EQ(f.seed, 4u);
  EXPECT_DOUBLE_EQ(f.vision_drop, 0.2);
  EXPECT_DOUBLE_EQ(f.vision_burst_s, 1);
  EXPECT_EQ(f.servo, FaultSpec::Servo::kStuck);
  EXPECT_EQ(f.servo_joint, "lf_j3");
  EXPECT_TRUE(f.any());
  EXPECT_FALSE(parse("").scenario->faults.any());
  auto first = [&](const std::string& text) {
    const ScenarioLoad b = parse(text);
    return b.errors.empty() ? std::string() : b.errors.front();
  };
  EXPECT_EQ(first("[faults]\nservo_joint = \"lf_knee\"\nservo = \"dead\"\n"),
            "s.toml:2: faults.servo_joint: expected a joint of the URDF (lf_j1 .. head_nod)");
  EXPECT_EQ(first("[faults]\nservo = \"dead\"\n"),
            "s.toml: faults.servo_joint and faults.servo: give both or neither");
  EXPECT_EQ(first("[faults]\nvision_drop = 1.5\n"),
            "s.toml:2: faults.vision_drop: expected a number in [0, 1] (probability)");
}

TEST(Scenario, TheControllerTakesTheWorldsFactsAndKeepsTheRest) {
  const auto r = parse(
      "[ball]\nradius_m = 0.05\n[camera]\nfocal_px = 200\n[task]\nkind = \"approach\"\n"
      "delay_steps = 2\n");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  runtime::RobotConfig base;
  base.behavior.near_m = 0.3;                 // a robot configuration's
  base.behavior.map.focal_px = 100;           // overruled by the simulated camera
  base.behavior.unknown_goal_alpha_deg = 90;  // the scenario gives none: kept
  const runtime::RobotConfig c = controller_config(*r.scenario, base);
  EXPECT_EQ(c.behavior.task, behaviors::Task::kApproach);
  EXPECT_EQ(c.delay_steps, 2);
  EXPECT_DOUBLE_EQ(c.behavior.map.focal_px, 200);
  EXPECT_DOUBLE_EQ(c.behavior.map.ball_diameter_m, 0.1);
  EXPECT_DOUBLE_EQ(c.behavior.map.goal_width_m, r.scenario->world.field.goal_width_m);
  EXPECT_DOUBLE_EQ(c.behavior.near_m, 0.3);
  EXPECT_DOUBLE_EQ(c.behavior.unknown_goal_alpha_deg, 90);
  const auto given = parse("[task]\nunknown_goal_alpha_deg = 180\n");
  ASSERT_TRUE(given.scenario);
  EXPECT_DOUBLE_EQ(controller_config(*given.scenario, base).behavior.unknown_goal_alpha_deg, 180);
}

}  // namespace
}  // namespace quadfuzz::scenario

namespace quadfuzz::scenario {
namespace {

std::vector<std::string> table_errors(const std::string& text) {
  std::vector<std::string> e;
  EXPECT_FALSE(parse_landmark_table(text, "lm.toml", sim::FieldSpec{}, e)) << text;
  return e;
}

// The landmark table: the shipped one is the preset's; a scenario's [field] landmarks
// replaces the preset's beacons; every bad entry is named by file, line and field.
TEST(LandmarkTable, TheShippedTableIsThePresetsAndAScenarioTakesIt) {
  const std::string dir = std::string(QF_SOURCE_DIR) + "/config";
  const auto r = parse_scenario(
      "[field]\npreset = \"legged2005\"\nlandmarks = \"landmarks_legged2005.toml\"\n", "s.toml",
      dir, "/default.urdf");
  ASSERT_TRUE(r.scenario) << r.errors[0];
  const sim::FieldSpec preset = *sim::FieldSpec::preset_named("legged2005");
  const auto& got = r.scenario->world.field.beacons;
  ASSERT_EQ(got.size(), preset.beacons.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].top, preset.beacons[i].top) << i;
    EXPECT_EQ(got[i].bottom, preset.beacons[i].bottom) << i;
    EXPECT_DOUBLE_EQ(got[i].x_m, preset.beacons[i].x_m) << i;
    EXPECT_DOUBLE_EQ(got[i].y_m, preset.beacons[i].y_m) << i;
  }
  // Two beacons of its own: the robot's map (field_map) follows the world's.
  const auto two = parse_scenario("[field]\nlandmarks = \"two.toml\"\n", "s.toml", "/nonexistent",
                                  "/default.urdf");
  ASSERT_FALSE(two.scenario);
  EXPECT_EQ(two.errors[0].rfind("s.toml:2: field.landmarks: /nonexistent/two.toml: cannot open", 0),
            0u)
      << two.errors[0];
  std::vector<std::string> e;
  const auto b = parse_landmark_table(
      "[[beacon]]\ntop = \"yellow\"\nbottom = \"skyblue\"\nx_mm = 0\ny_mm = 2000\n"
      "[[beacon]]\ntop = \"skyblue\"\nbottom = \"yellow\"\nx_mm = 0\ny_mm = -2000\n",
      "lm.toml", sim::FieldSpec{}, e);
  ASSERT_TRUE(b) << e[0];
  sim::FieldSpec f;
  f.beacons = *b;
  const localisation::FieldMap m = field_map(f);
  EXPECT_EQ(m.count, 8);  // two beacons, the goals and their posts
  EXPECT_EQ(m.find(localisation::LandmarkKind::kBeacon, localisation::Colour::kYellow,
                   localisation::Colour::kSkyBlue),
            0);
  // The lines too: the preset's are the robot's own legged2005 map's, and the robot's map
  // follows a world whose lines differ.
  const localisation::FieldMap own = localisation::FieldMap::legged2005();
  const localisation::FieldMap from_preset = field_map(preset);
  EXPECT_EQ(from_preset.lines, own.lines);
  EXPECT_EQ(from_preset.count, own.count);  // the landmarks too, posts and all
  EXPECT_EQ(from_preset.landmarks, own.landmarks);
  EXPECT_EQ(from_preset.num_lines, own.num_lines);
  EXPECT_EQ(from_preset.circle_radius_m, own.circle_radius_m);
  sim::FieldSpec wide = preset;
  wide.penalty_width_m = 2.0;
  EXPECT_NEAR(field_map(wide).distance_to_line(2.3, 0.9), 0.1, 1e-12);  // its side at y = 1.0
  EXPECT_NEAR(own.distance_to_line(2.3, 0.9), 0.25, 1e-12);             // legged2005's at 0.65
}

TEST(LandmarkTable, AnUnknownColourAPositionOffTheFieldAndTheRestAreNamed) {
  const std::string ok = "[[beacon]]\ntop = \"pink\"\nbottom = \"yellow\"\nx_mm = 0\ny_mm = 1950\n";
  EXPECT_EQ(
      table_errors(ok + "[[beacon]]\ntop = \"green\"\nbottom = \"pink\"\nx_mm = 1\ny_mm = 2\n")[0],
      "lm.toml:7: beacon[2].top: expected \"pink\", \"yellow\" or \"skyblue\"");
  EXPECT_EQ(
      table_errors("[[beacon]]\ntop = \"pink\"\nbottom = \"skyblue\"\nx_mm = 3300\ny_mm = 0\n")[0],
      "lm.toml:1: beacon[1]: (3300, 0) mm is off the field (within 500 mm of the lines: "
      "|x| <= 3200, |y| <= 2300 mm)");
  EXPECT_NE(
      table_errors("[[beacon]]\ntop = \"pink\"\nbottom = \"pink\"\nx_mm = 0\ny_mm = 0\n")[0].find(
          "two different colours"),
      std::string::npos);
  EXPECT_NE(table_errors(ok + ok)[0].find("beacon[2]: the same colours"), std::string::npos);
  EXPECT_NE(table_errors("[[beacon]]\ntop = \"pink\"\nbottom = \"yellow\"\nx_mm = 0\n")[0].find(
                "expected top, bottom, x_mm and y_mm"),
            std::string::npos);
  EXPECT_NE(table_errors(ok + "colour = 1\n")[0].find("unknown key"), std::string::npos);
  EXPECT_NE(table_errors("beacon = 3\n")[0].find("expected [[beacon]] tables"), std::string::npos);
  EXPECT_NE(
      table_errors("[[beacon]]\ntop = \"pink\"\nbottom = \"yellow\"\nx_mm = nan\ny_mm = 0\n")[0]
          .find("beacon[1].x_mm"),
      std::string::npos);
}

}  // namespace
}  // namespace quadfuzz::scenario
