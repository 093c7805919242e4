// Small scenario builders shared by the sim tests.
#pragma once

#include <string>

#include "footfall/sim/scenario.hpp"

namespace footfall::sim::testing {

inline std::string ScenarioPath(const std::string& name) {
  return std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/" + name + ".yaml";
}

/// Flat floor (allowed), robot at the origin.
inline Scenario FlatScenario() {
  Scenario s;
  s.name = "flat_test";
  s.goal_x = 3.0;
  return s;
}

/// The robot on a platform (top 0.1 m) with one stone ahead; the floor is forbidden.
inline Scenario PlatformScenario() {
  Scenario s;
  s.name = "platform_test";
  s.forbidden_ground = true;
  TerrainBoxSpec start;
  start.name = "start";
  start.center = {0, 0, 0.05};
  start.size = {0.8, 0.8, 0.1};
  TerrainBoxSpec stone;
  stone.name = "s1";
  stone.center = {0.8, 0.1, 0.05};
  stone.size = {0.3, 0.3, 0.1};
  s.terrain = {start, stone};
  s.goal_x = 2.0;
  return s;
}

}  // namespace footfall::sim::testing
