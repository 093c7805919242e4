// One trial of a scenario with the whole graph in this process: the launch config's
// components are built, the robot is stepped in lock step (every callback of the graph
// runs between two control periods, on this thread, in FIFO order: deterministic), the
// judge decides, and everything a report needs is recorded.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "footfall/sim/judge.hpp"
#include "footfall/sim/touchdown_recorder.hpp"

namespace footfall::sim {

struct ScenarioRunOptions {
  std::string scenario_path;
  std::string graph_path;       ///< launch config with the components (default.yaml)
  int trial = 0;                ///< sensor noise seed = scenario seed + trial
  bool realtime = false;        ///< pace the lock step at wall-clock speed
  bool dds = false;             ///< keep the DDS participant (to inspect a run with `footfall topic`)
  int domain_id = 0;
  /// Extra parameters, "component.param" -> YAML scalar text, applied over the config's.
  std::map<std::string, std::string> params;
  bool progress = true;         ///< a progress line on stderr
};

struct TimeSeries {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> com, com_ref, zmp, zmp_ref;
};

struct PlannedStep {
  double time_s = 0;
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
  double yaw = 0;
  int side = 0;
  int index = 0;        ///< 0 = the landing step of its plan
  bool unsolicited = false;
};

struct ScenarioRunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string outcome;          ///< success, fall, misstep, timeout, error
  std::string reason;
  double sim_time_s = 0;
  double wall_time_s = 0;
  double distance_m = 0;        ///< pelvis x travelled
  double mean_speed_mps = 0;
  int steps = 0;
  int replans = 0;              ///< unsolicited plan revisions received
  int plans = 0, plans_failed = 0;
  std::vector<double> mapping_us, planning_us, footstep_update_ms, terrain_change_to_swing_ms;
  std::vector<Touchdown> touchdowns;
  std::vector<PlannedStep> planned;
  TimeSeries series;
  std::vector<Box> boxes;        ///< terrain at the end of the run
  std::vector<Box> boxes_start;  ///< terrain at the start (differs where an event moved a stone)
};

/// Runs one trial. Throws only for a bad scenario or graph (with the file's message);
/// a failure during the run is an outcome ("error") with its reason.
ScenarioRunResult RunScenario(const ScenarioRunOptions& options);

}  // namespace footfall::sim
