// What a scenario requires of the graph, as launch arguments (ROS 2's `name:=value`).
//
// A scenario is a world (terrain, events, start, goal, speed); the graph is the launch
// config. The one way a scenario reaches the graph is through the launch arguments the
// config declares (launch_configs/default.yaml: `- arg: {name: floor_policy, ...}` used as
// `$(var floor_policy)`), under `footfall scenario` and `footfall run` alike: the runner
// computes them here, prints each with its reason, and `footfall run CONFIG name:=value`
// takes the same ones. Nothing else is set behind the user's back.
#pragma once

#include <string>
#include <vector>

#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

struct GraphArg {
  std::string name;
  std::string value;
  std::string why;  ///< what in the scenario or the run mode asks for it
};

enum class RunMode { kLockStep, kFreeRunning };

/// The launch arguments for trial `trial` of `scenario` (loaded from `scenario_path`):
/// scenario, trial, seed (sensor noise: scenario seed + trial), floor_policy
/// (forbidden_ground), walk_speed (robot.speed), realtime, and in lock step
/// planner_time_budget_us (plans end on their sample budget, so runs are deterministic).
std::vector<GraphArg> ScenarioGraphArgs(const Scenario& scenario, const std::string& scenario_path, int trial, RunMode mode);

/// The `footfall run` command line that gives a free-running graph the same arguments.
std::string FootfallRunCommand(const std::string& graph_path, const std::vector<GraphArg>& args);

}  // namespace footfall::sim
