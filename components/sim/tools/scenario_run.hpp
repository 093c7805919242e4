// One trial of a scenario with the whole graph in this process: the launch config's
// components are built, the robot is stepped in lock step (every callback of the graph
// runs between two control periods, on this thread, in FIFO order: deterministic), the
// judge decides, and everything a report needs is recorded.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "footfall/sim/judge.hpp"
#include "footfall/viz/trial_video.hpp"
#include "scenario_graph_args.hpp"
#include "footfall/sim/touchdown_recorder.hpp"

namespace footfall::runtime {
class Context;
}

namespace footfall::sim {

struct ScenarioRunResult;

struct ScenarioRunOptions {
  std::string scenario_path;
  std::string graph_path;       ///< launch config with the components (default.yaml)
  int trial = 0;                ///< sensor noise seed = scenario seed + trial
  /// Free-running, as deployed: the config's executor threads, the robot's wall-clock
  /// 500 Hz loop driving simulated time, the planner's wall-clock budget in force. Off:
  /// lock step (one thread, every callback between two control periods: deterministic).
  bool realtime = false;
  /// Write every component's effective parameters here (JSON) once the graph is built.
  std::string dump_params_path;
  /// Build the graph (and dump its parameters), run nothing: RunScenario returns the setup.
  bool dry_run = false;
  /// Two hosts, as deployed: the motion host's container in this process, the vision
  /// host's as a `footfall run` child, over DDS/UDP only; in two network namespaces joined
  /// by a veth pair when this process may make them (root), on loopback otherwise.
  /// Implies realtime.
  bool two_host = false;
  bool use_netns = true;        ///< two_host: namespaces when possible (false: loopback)
  std::string discovery = "multicast";  ///< two_host: "multicast" or "server" (fastdds discovery)
  std::string footfall_binary;  ///< two_host: the `footfall` tool (default: beside this program)
  std::string work_dir;         ///< two_host: the vision host's graph and log go here
  bool dds = false;             ///< keep the DDS participant (to inspect a run with `footfall topic`)
  int domain_id = 0;
  /// Extra parameters, "component.param" -> YAML scalar text, applied over the config's.
  std::map<std::string, std::string> params;
  bool progress = true;         ///< a progress line on stderr
  /// Lock step only: render the trial into this .mp4 (docs/watching.md); "" = no video.
  std::string video_path;
  viz::VideoOptions video;      ///< size, rate, camera and encoder of the video
  /// Called once the graph is built, before it starts, with the result's setup fields
  /// (scenario, seed, mode, graph_args, vision_host_command) filled in.
  std::function<void(const ScenarioRunResult&)> on_setup;
  /// Lock step only: called once the graph is built, before it starts, with its context;
  /// what it returns lives until the run is over (destroyed before the graph). `footfall
  /// scenario --record` attaches its in-process recorder (bag::LockstepRecorder) here.
  std::function<std::shared_ptr<void>(runtime::Context&)> attach;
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
  double speed_from_first_step_mps = 0;  ///< pelvis x advance / time from the first touchdown to the end
  int steps = 0;
  int replans = 0;              ///< unsolicited plan revisions received
  int plans = 0, plans_failed = 0;
  /// From the controller's last status: plans it refused (any reason) and ignored (late,
  /// duplicate, superseded); swing regenerations after a landing change.
  int plans_refused = 0, plans_ignored = 0, swing_retargets = 0;
  bool planner_lost = false;    ///< the controller had lost its planner at the end
  std::vector<GraphArg> graph_args;  ///< the launch arguments this trial ran with
  std::string mode;             ///< "lock step", "free-running" or "two-host (...)"
  std::string vision_host_command;  ///< two-host: how the vision host was started
  std::string vision_host_log;
  /// Scripted terrain change to the controller's regenerated swing, simulated ms.
  std::vector<double> terrain_change_to_retarget_ms;
  std::vector<double> mapping_us, planning_us, footstep_update_ms, terrain_change_to_swing_ms;
  std::vector<double> terrain_change_s;  ///< simulated time of each scripted terrain change
  std::vector<Touchdown> touchdowns;
  std::vector<PlannedStep> planned;
  TimeSeries series;
  std::vector<Box> boxes;        ///< terrain at the end of the run
  std::vector<Box> boxes_start;  ///< terrain at the start (differs where an event moved a stone)
  /// --video: the file, its frames, the encoder, and the wall time spent on it (s; part of
  /// wall_time_s).
  std::string video_path, video_codec;
  int video_frames = 0;
  double video_s = 0;
};

/// Runs one trial. Throws only for a bad scenario or graph (with the file's message);
/// a failure during the run is an outcome ("error") with its reason.
ScenarioRunResult RunScenario(const ScenarioRunOptions& options);

}  // namespace footfall::sim
