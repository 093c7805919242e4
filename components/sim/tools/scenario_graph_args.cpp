#include "scenario_graph_args.hpp"

#include <fmt/format.h>

namespace footfall::sim {

std::vector<GraphArg> ScenarioGraphArgs(const Scenario& s, const std::string& scenario_path, int trial, RunMode mode) {
  const bool lockstep = mode == RunMode::kLockStep;
  std::vector<GraphArg> a;
  a.push_back({"scenario", scenario_path, "the scenario file"});
  a.push_back({"trial", std::to_string(trial), "trial index (robot sensor noise: scenario seed + trial)"});
  a.push_back({"seed", std::to_string(s.seed + static_cast<std::uint64_t>(trial)),
               fmt::format("camera and VIO noise: scenario seed {} + trial {}", s.seed, trial)});
  a.push_back({"floor_policy", s.forbidden_ground ? "forbid_lowest" : "steppable",
               fmt::format("scenario forbidden_ground: {}", s.forbidden_ground ? "true" : "false")});
  a.push_back({"walk_speed", fmt::format("{}", s.robot.speed), "scenario robot.speed"});
  a.push_back({"realtime", lockstep ? "false" : "true",
               lockstep ? "lock step: the runner steps the robot" : "free-running: the robot's own 500 Hz loop drives time"});
  if (lockstep)
    a.push_back({"planner_time_budget_us", "10000000",
                 "lock step: plans end on their sample budget alone, so runs do not depend on machine load"});
  return a;
}

std::string FootfallRunCommand(const std::string& graph_path, const std::vector<GraphArg>& args) {
  std::string cmd = "footfall run " + graph_path;
  for (const auto& a : args) cmd += " " + a.name + ":=" + a.value;
  return cmd;
}

}  // namespace footfall::sim
