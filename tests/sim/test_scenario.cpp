#include "footfall/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim_test_util.hpp"

namespace footfall::sim {
namespace {

const char* kValid = R"(name: stepping_stones
seed: 1
time_limit_s: 30
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [0.0, 0.0, 0.05], size: [0.8, 0.8, 0.1]}
  - {name: s1, center: [0.55, 0.08, 0.06], size: [0.3, 0.3, 0.12], yaw: 0.2}
  - {name: s3, center: [1.1, -0.1, 0.06], size: [0.3, 0.3, 0.12]}
events:
  - {when: {step: 4, phase: swing, fraction: 0.3}, move: s3, by: [0.08, 0.0, 0.0], over_s: 0.1}
goal: {x: 3.2}
)";

// Replaces the first occurrence of `from` in the valid text by `to`.
std::string Edit(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, TheDesignExampleParses) {
  const Scenario s = ParseScenario(kValid, "design.yaml");
  EXPECT_EQ(s.name, "stepping_stones");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 30);
  EXPECT_TRUE(s.forbidden_ground);
  EXPECT_DOUBLE_EQ(s.robot.speed, 0.3);
  ASSERT_EQ(s.terrain.size(), 3u);
  EXPECT_EQ(s.terrain[1].name, "s1");
  EXPECT_DOUBLE_EQ(s.terrain[1].yaw, 0.2);
  EXPECT_DOUBLE_EQ(s.terrain[1].size.z(), 0.12);
  EXPECT_EQ(s.terrain[1].line, 8);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].stone, "s3");
  ASSERT_TRUE(s.events[0].at_gait.has_value());
  EXPECT_EQ(s.events[0].at_gait->step, 4);
  EXPECT_EQ(s.events[0].at_gait->phase, "swing");
  EXPECT_DOUBLE_EQ(s.events[0].at_gait->fraction, 0.3);
  EXPECT_DOUBLE_EQ(s.events[0].by.x(), 0.08);
  EXPECT_DOUBLE_EQ(s.goal_x, 3.2);
  EXPECT_DOUBLE_EQ(s.StartSupportZ(), 0.1);
}

TEST(Scenario, EveryShippedScenarioLoads) {
  const std::filesystem::path dir = std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = LoadScenario(entry.path().string());
    EXPECT_EQ(s.name, entry.path().stem().string());
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(Scenario, ShippedCoursesHaveTheRequestedShape) {
  const Scenario stones = LoadScenario(testing::ScenarioPath("stepping_stones"));
  EXPECT_TRUE(stones.forbidden_ground);
  double first = 1e9, last = -1e9;
  for (const auto& b : stones.terrain) {
    if (b.name == "start" || b.name == "goal") continue;
    first = std::min(first, b.center.x() - 0.5 * b.size.x());
    last = std::max(last, b.center.x() + 0.5 * b.size.x());
    EXPECT_GE(b.size.x(), 0.25) << b.name;
    EXPECT_LE(b.size.x(), 0.35) << b.name;
    EXPECT_GE(b.size.y(), 0.25) << b.name;
    EXPECT_NEAR(b.TopZ(), 0.1, 0.035) << b.name;
  }
  EXPECT_GT(last - first, 2.9);  // three metres of stones
  // Walkable by the 0.22 x 0.12 m foot at ~0.25-0.3 m steps: stone k to k+1 alternates
  // sides, advances 0.25-0.31 m, changes height by at most 5 cm, and each stone is at
  // least as long and wide as the foot with margin.
  for (int k = 1; k < 11; ++k) {
    const auto& a = stones.terrain[stones.FindBox("s" + std::to_string(k))];
    const auto& b = stones.terrain[stones.FindBox("s" + std::to_string(k + 1))];
    EXPECT_GT(a.center.y() * b.center.y(), -1.0) << k;
    EXPECT_LT(a.center.y() * b.center.y(), 0.0) << k;
    EXPECT_GE(b.center.x() - a.center.x(), 0.25) << k;
    EXPECT_LE(b.center.x() - a.center.x(), 0.31) << k;
    EXPECT_LE(std::abs(b.TopZ() - a.TopZ()), 0.05) << k;
    EXPECT_GT(a.size.x(), 0.22 + 0.03) << k;
    EXPECT_GT(a.size.y(), 0.12 + 0.10) << k;
  }
  EXPECT_GT(stones.terrain[stones.FindBox("s1")].center.y(), 0);  // left foot first

  const Scenario beam = LoadScenario(testing::ScenarioPath("narrow_path"));
  const auto& b = beam.terrain[beam.FindBox("beam")];
  EXPECT_DOUBLE_EQ(b.size.x(), 3.0);
  EXPECT_DOUBLE_EQ(b.size.y(), 0.3);

  const Scenario moving = LoadScenario(testing::ScenarioPath("moving_stone"));
  ASSERT_EQ(moving.events.size(), 1u);
  EXPECT_NEAR(moving.events[0].by.norm(), 0.08, 1e-12);
  EXPECT_EQ(moving.events[0].at_gait->phase, "swing");
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(ErrorOf(Edit("time_limit_s: 30", "time_limit: 30")).rfind(
                "bad.yaml:3:1: key 'time_limit': unknown key (allowed: ", 0),
            0u)
      << ErrorOf(Edit("time_limit_s: 30", "time_limit: 30"));
  const std::string e = ErrorOf(Edit("yaw: 0.2}", "yaw: 0.2, colour: red}"));
  EXPECT_NE(e.find("bad.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'terrain[1].colour': unknown key"), std::string::npos) << e;
  const std::string r = ErrorOf(Edit("speed: 0.3}", "speed: 0.3, sped: 1}"));
  EXPECT_NE(r.find("bad.yaml:5:"), std::string::npos) << r;
  EXPECT_NE(r.find("key 'robot.sped'"), std::string::npos) << r;
}

TEST(Scenario, NegativeSizeNamesLineAndKey) {
  const std::string e = ErrorOf(Edit("size: [0.3, 0.3, 0.12]", "size: [0.3, -0.3, 0.12]"));
  EXPECT_NE(e.find("bad.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'terrain[1].size': sizes must be > 0 m, got -0.3 at index 1"),
            std::string::npos)
      << e;
}

TEST(Scenario, UnknownStoneInAnEventNamesLineAndKey) {
  const std::string e = ErrorOf(Edit("move: s3", "move: s9"));
  EXPECT_EQ(e, "bad.yaml:11: key 'events[0].move': unknown stone 's9'");
}

TEST(Scenario, OverlappingStartIsRejected) {
  // A box reaching into the robot where it stands.
  std::string e = ErrorOf(Edit("center: [0.55, 0.08, 0.06]", "center: [0.1, 0.08, 0.2]"));
  EXPECT_NE(e.find("bad.yaml:5: key 'robot.start': box 's1' (line 8) interpenetrates the robot"),
            std::string::npos)
      << e;
  // The feet over forbidden ground.
  e = ErrorOf(Edit("robot: {start: [0.0, 0.0, 0.0]", "robot: {start: [-0.5, 0.0, 0.0]"));
  EXPECT_NE(e.find("bad.yaml:5: key 'robot.start': the feet at the start are not over a box"),
            std::string::npos)
      << e;
  // One foot on the platform, one on a higher stone.
  e = ErrorOf(Edit("robot: {start: [0.0, 0.0, 0.0]", "robot: {start: [0.35, 0.0, 0.0]"));
  EXPECT_NE(e.find("key 'robot.start'"), std::string::npos) << e;
}

// Found by fuzz_scenario: an integer-valued seed beyond uint64 was converted anyway
// (undefined behaviour; UBSan stopped it). Now refused with its range, like a step index
// beyond int.
TEST(Scenario, SeedAndStepIndexOutOfRangeAreRefused) {
  std::string e = ErrorOf(Edit("seed: 1", "seed: 5.55556e+24"));
  EXPECT_NE(e.find("key 'seed': must be a non-negative integer no larger than 2^53"), std::string::npos) << e;
  e = ErrorOf(Edit("seed: 1", "seed: .inf"));
  EXPECT_NE(e.find("key 'seed': expected a finite number"), std::string::npos) << e;
  EXPECT_NO_THROW(ParseScenario(Edit("seed: 1", "seed: 9007199254740992"), "ok.yaml"));
  e = ErrorOf(Edit("when: {step: 4,", "when: {step: 1e30,"));
  EXPECT_NE(e.find("must be an integer in [0, 1000000]"), std::string::npos) << e;
}

// Found by fuzz_scenario: a list where a key belongs (a lost "center:") escaped as
// yaml-cpp's "bad conversion", without the file's key; now a ScenarioError naming both.
TEST(Scenario, AListAsAKeyIsRefusedWithTheKeyPath) {
  const std::string e = ErrorOf(Edit("center: [0.55, 0.08, 0.06]", "[0.55, 0.08, 0.06]"));
  EXPECT_NE(e.find("key 'terrain[1]': a key must be a name, got a list"), std::string::npos) << e;
}

TEST(Scenario, TypeAndStructureErrors) {
  EXPECT_NE(ErrorOf(Edit("seed: 1", "seed: one")).find("bad.yaml:2:7: key 'seed': expected a number, got 'one'"),
            std::string::npos)
      << ErrorOf(Edit("seed: 1", "seed: one"));
  EXPECT_NE(ErrorOf(Edit("center: [0.55, 0.08, 0.06]", "center: [0.55, 0.08]"))
                .find("key 'terrain[1].center': expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit("goal: {x: 3.2}", "")).find("key 'goal': required key is missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit("name: s3", "name: s1")).find("key 'terrain[2].name': duplicate box name 's1'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit("phase: swing", "phase: flight")).find("key 'events[0].when.phase': must be"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit("time_limit_s: 30", "time_limit_s: -1")).find("bad.yaml:3:15: key 'time_limit_s': must be > 0"),
            std::string::npos)
      << ErrorOf(Edit("time_limit_s: 30", "time_limit_s: -1"));
  const std::string syntax = ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2"));
  EXPECT_NE(syntax.find("bad.yaml:"), std::string::npos);
  EXPECT_NE(syntax.find("YAML syntax"), std::string::npos) << syntax;
  EXPECT_NE(ErrorOf(Edit("when: {step: 4,", "when: {time_s: 1, step: 4,")).find("not both"), std::string::npos);
}

TEST(Scenario, GoalMayBeAPointWithARadius) {
  const Scenario line = ParseScenario(kValid, "line.yaml");
  EXPECT_FALSE(line.GoalIsPoint());
  EXPECT_EQ(line.goal_line, 12);
  const Scenario point = ParseScenario(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: -0.4}"), "point.yaml");
  ASSERT_TRUE(point.GoalIsPoint());
  EXPECT_DOUBLE_EQ(point.goal_x, 3.2);
  EXPECT_DOUBLE_EQ(*point.goal_y, -0.4);
  EXPECT_DOUBLE_EQ(point.goal_radius_m, 0.3);  // the default
  const Scenario r = ParseScenario(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: 0, radius: 0.15}"), "r.yaml");
  EXPECT_DOUBLE_EQ(r.goal_radius_m, 0.15);
  // Block style too, and the point round-trips through ScenarioToYaml.
  const Scenario block = ParseScenario(Edit("goal: {x: 3.2}", "goal:\n  x: 3.2\n  y: 0.1\n  radius: 0.25"), "b.yaml");
  EXPECT_DOUBLE_EQ(*block.goal_y, 0.1);
  const Scenario back = ParseScenario(ScenarioToYaml(block), "rt.yaml");
  ASSERT_TRUE(back.GoalIsPoint());
  EXPECT_DOUBLE_EQ(*back.goal_y, 0.1);
  EXPECT_DOUBLE_EQ(back.goal_radius_m, 0.25);
  EXPECT_FALSE(ParseScenario(ScenarioToYaml(line), "rt.yaml").GoalIsPoint());
}

TEST(Scenario, BadPointGoalsNameLineColumnAndKey) {
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: 0, radius: 0}")),
            "bad.yaml:12:30: key 'goal.radius': must be > 0 m");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: 0, radius: -1}")),
            "bad.yaml:12:30: key 'goal.radius': must be > 0 m");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, radius: 0.3}")),
            "bad.yaml:12:24: key 'goal.radius': a radius needs a point goal: give goal.y too");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: left}")),
            "bad.yaml:12:19: key 'goal.y': expected a number, got 'left'");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, y: .nan}")),
            "bad.yaml:12:19: key 'goal.y': expected a finite number, got '.nan'");
  const std::string unknown = ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 3.2, z: 1}"));
  EXPECT_EQ(unknown, "bad.yaml:12:16: key 'goal.z': unknown key (allowed: radius, x, y)");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {y: 1}")), "bad.yaml:12:7: key 'goal.x': required key is missing");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: [3.2, 0]")), "bad.yaml:12:7: key 'goal': expected a map");
  // A point goal the robot already stands in, or behind the start.
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: 0.2, y: 0.1}")),
            "bad.yaml:12: key 'goal': the start is already within the goal: 0.223607 m from (0.2, 0.1), radius 0.3 m");
  EXPECT_EQ(ErrorOf(Edit("goal: {x: 3.2}", "goal: {x: -1, y: 0}")), "bad.yaml:12: key 'goal.x': must be ahead of robot.start x");
}

TEST(Scenario, MissingFileIsReported) {
  try {
    LoadScenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml:0: cannot open the scenario file");
  }
}

TEST(Scenario, TimeTriggeredEventAndYamlRoundTrip) {
  const Scenario a = ParseScenario(Edit("{step: 4, phase: swing, fraction: 0.3}", "{time_s: 2.5}"), "t.yaml");
  ASSERT_TRUE(a.events[0].at_time_s.has_value());
  EXPECT_DOUBLE_EQ(*a.events[0].at_time_s, 2.5);
  const Scenario b = ParseScenario(ScenarioToYaml(a), "roundtrip.yaml");
  EXPECT_EQ(b.name, a.name);
  ASSERT_EQ(b.terrain.size(), a.terrain.size());
  for (std::size_t i = 0; i < a.terrain.size(); ++i) {
    EXPECT_EQ(b.terrain[i].name, a.terrain[i].name);
    EXPECT_TRUE(b.terrain[i].center.isApprox(a.terrain[i].center));
    EXPECT_DOUBLE_EQ(b.terrain[i].yaw, a.terrain[i].yaw);
  }
  EXPECT_DOUBLE_EQ(*b.events[0].at_time_s, 2.5);
  EXPECT_DOUBLE_EQ(b.goal_x, a.goal_x);
}

}  // namespace
}  // namespace footfall::sim
