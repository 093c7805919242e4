#include "footfall/sim/stepping_stone_generator.hpp"

#include <gtest/gtest.h>

#include <map>

#include "footfall/sim/sim_robot.hpp"

namespace footfall::sim {
namespace {

TEST(SteppingStoneGenerator, CourseHasTheRequestedShape) {
  for (std::uint64_t seed : {1u, 2u, 3u, 42u, 1000u}) {
    SCOPED_TRACE(seed);
    SteppingStoneCourseOptions o;
    o.seed = seed;
    const Scenario s = GenerateSteppingStones(o);
    EXPECT_TRUE(s.forbidden_ground);
    ASSERT_GE(s.terrain.size(), 10u);
    EXPECT_EQ(s.terrain.front().name, "start");
    EXPECT_EQ(s.terrain.back().name, "goal");
    double first = 1e9, last = -1e9;
    std::map<int, double> far_edge = {{0, 0.35}, {1, 0.35}};
    for (std::size_t i = 1; i + 1 < s.terrain.size(); ++i) {
      const auto& b = s.terrain[i];
      EXPECT_GE(b.size.x(), o.min_stone_size_m);
      EXPECT_LE(b.size.x(), o.max_stone_size_m);
      EXPECT_NEAR(b.TopZ(), o.top_z_m, o.top_jitter_m + 1e-12);
      EXPECT_LE(std::abs(b.yaw), o.max_yaw_rad);
      const int side = b.center.y() > 0;
      EXPECT_NEAR(std::abs(b.center.y()), o.lateral_offset_m, o.lateral_jitter_m + 1e-12);
      // Edge-to-edge gap to the previous stone on the same side, along x.
      EXPECT_LE(b.center.x() - 0.5 * b.size.x() - far_edge[side], o.max_gap_m + 1e-9);
      far_edge[side] = b.center.x() + 0.5 * b.size.x();
      first = std::min(first, b.center.x() - 0.5 * b.size.x());
      last = std::max(last, b.center.x() + 0.5 * b.size.x());
    }
    EXPECT_GT(last - first, 0.85 * o.length_m);
    EXPECT_LE(last, 0.35 + o.length_m + 1e-9);
    EXPECT_GT(s.goal_x, last);
  }
}

TEST(SteppingStoneGenerator, SameSeedSameCourse) {
  SteppingStoneCourseOptions o;
  o.seed = 5;
  const std::string a = ScenarioToYaml(GenerateSteppingStones(o));
  EXPECT_EQ(a, ScenarioToYaml(GenerateSteppingStones(o)));
  o.seed = 6;
  EXPECT_NE(a, ScenarioToYaml(GenerateSteppingStones(o)));
  // What it writes loads back as a file.
  EXPECT_NO_THROW(ParseScenario(a, "generated.yaml"));
}

TEST(SteppingStoneGenerator, TheRobotStandsOnTheStartPlatform) {
  SimRobot robot(GenerateSteppingStones({}));
  for (int i = 0; i < 500; ++i) robot.Step();
  EXPECT_TRUE(robot.contacts().foot_on_terrain[0] && robot.contacts().foot_on_terrain[1]);
  EXPECT_FALSE(robot.contacts().foot_on_forbidden[0] || robot.contacts().foot_on_forbidden[1]);
}

TEST(SteppingStoneCourseOptions, ValidateNamesTheField) {
  SteppingStoneCourseOptions o;
  o.max_gap_m = 0;
  try {
    GenerateSteppingStones(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SteppingStoneCourseOptions.max_gap_m = 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace footfall::sim
