#include "scenario_run.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <mutex>
#include <thread>

#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall/runtime/log_output.hpp"
#include "footfall/sim/scenario.hpp"
#include "netns_pair.hpp"
#include "robot_component.hpp"
#include "scenario_video.hpp"
#include "vision_host_process.hpp"

namespace footfall::sim {

namespace fr = footfall::runtime;
namespace mc = footfall::msg_conversion;

namespace {

fr::NodeConfig* FindNode(fr::LaunchConfig& cfg, const std::string& name) {
  for (auto& c : cfg.containers)
    for (auto& n : c.nodes)
      if (n.name == name) return &n;
  return nullptr;
}

// The runner's own eyes on the graph: records statuses, plans and maps as they pass. In
// lock step it runs inline on the runner's thread and reads the robot's truth directly; in
// free-running mode it runs queued on its own strand and learns the truth from /sim/world
// (the robot's state belongs to the robot's real-time thread).
class Observer : public fr::Component {
 public:
  Observer(const fr::ComponentOptions& o, ScenarioRunResult* r, const SimRobot* robot, bool lockstep)
      : Component(o), r_(r), robot_(robot), lockstep_(lockstep) {
    using namespace footfall::msg;
    const fr::SubscriptionOptions how{lockstep ? fr::Delivery::kInline : fr::Delivery::kQueued};
    status_ = create_subscription<ControllerStatus>("/controller/status", fr::QosProfile::Reliable(8),
                                                    [this](const std::shared_ptr<const ControllerStatus>& s) { OnStatus(*s); }, how);
    request_ = create_subscription<FootstepRequest>("/planning/request", fr::QosProfile::Reliable(8),
                                                    [this](const std::shared_ptr<const FootstepRequest>& q) {
                                                      std::lock_guard<std::mutex> lock(mutex_);
                                                      requests_[q->seq()] = {StanceSoleNow(q->stance().side()), Wall()};
                                                    },
                                                    how);
    plan_ = create_subscription<FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(8),
                                              [this](const std::shared_ptr<const FootstepPlan>& p) { OnPlan(*p); }, how);
    map_ = create_subscription<TerrainMap>("/terrain/map", fr::QosProfile::Reliable(2),
                                           [this](const std::shared_ptr<const TerrainMap>& m) {
                                             std::lock_guard<std::mutex> lock(mutex_);
                                             if (!m->empty()) r_->mapping_us.push_back(m->processing_time_us());
                                           },
                                           how);
    if (!lockstep_)
      world_ = create_subscription<WorldState>("/sim/world", fr::QosProfile::Reliable(4),
                                               [this](const std::shared_ptr<const WorldState>& w) { OnWorld(w); }, how);
  }

  /// A scripted terrain change at simulated time t (lock step: the runner sees it fire).
  void OnEvent(double t) {
    std::lock_guard<std::mutex> lock(mutex_);
    event_time_ = t;
    retarget_event_time_ = t;
    r_->terrain_change_s.push_back(t);
  }

  /// Free-running: the newest WorldState (verdict, truth), or null before the first.
  std::shared_ptr<const footfall::msg::WorldState> world() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return world_msg_;
  }

 private:
  static double Wall() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  void OnWorld(const std::shared_ptr<const footfall::msg::WorldState>& w) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (world_msg_ && w->step_events() > world_msg_->step_events()) {
      event_time_ = mc::FromTimeMsg(w->header().stamp());
      retarget_event_time_ = event_time_;
      r_->terrain_change_s.push_back(event_time_);
    }
    world_msg_ = w;
  }

  void OnStatus(const footfall::msg::ControllerStatus& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    r_->series.t.push_back(mc::FromTimeMsg(s.header().stamp()));
    r_->series.com.emplace_back(s.com().x(), s.com().y());
    r_->series.com_ref.emplace_back(s.com_ref().x(), s.com_ref().y());
    r_->series.zmp.emplace_back(s.zmp().x(), s.zmp().y());
    r_->series.zmp_ref.emplace_back(s.zmp_ref().x(), s.zmp_ref().y());
    r_->plans_refused = static_cast<int>(s.plans_rejected());
    r_->plans_ignored = static_cast<int>(s.plans_ignored());
    r_->swing_retargets = static_cast<int>(s.swing_retargets());
    r_->planner_lost = s.planner_lost();
    // The controller stamps its newest swing regeneration: exact, whatever the status rate.
    if (retarget_event_time_ >= 0 && s.last_swing_retarget_s() >= retarget_event_time_) {
      r_->terrain_change_to_retarget_ms.push_back((s.last_swing_retarget_s() - retarget_event_time_) * 1e3);
      retarget_event_time_ = -1;
    }
  }

  void OnPlan(const footfall::msg::FootstepPlan& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (p.status() != 0) {
      ++r_->plans_failed;
      return;
    }
    ++r_->plans;
    r_->planning_us.push_back(p.planning_time_us());
    const double t = now().seconds();
    if (p.unsolicited()) {
      ++r_->replans;
      if (event_time_ >= 0) {
        r_->terrain_change_to_swing_ms.push_back((t - event_time_) * 1e3);
        event_time_ = -1;
      }
    }
    auto it = requests_.find(p.request_seq());
    if (it == requests_.end()) return;
    if (!p.unsolicited()) r_->footstep_update_ms.push_back((Wall() - it->second.second) * 1e3);
    // Draw the plan in the world from the stance sole's true pose at the request (plans are
    // relative to it; an unsolicited revision may come after that foot has lifted).
    const Eigen::Isometry3d& flat = it->second.first;
    int k = 0;
    for (const auto& s : p.steps()) {
      const Eigen::Isometry3d T = flat * mc::FromMsg(s.pose());
      r_->planned.push_back({t, T.translation(), std::atan2(T.linear()(1, 0), T.linear()(0, 0)), s.side(), k++, p.unsolicited()});
    }
  }

  // The true stance sole, levelled (yaw only), as the request was made (free-running: as
  // the newest WorldState has it, at most one world period old).
  Eigen::Isometry3d StanceSoleNow(int side) const {
    Eigen::Isometry3d stance = Eigen::Isometry3d::Identity();
    if (lockstep_)
      stance = side == 0 ? robot_->truth().left_sole : robot_->truth().right_sole;
    else if (world_msg_)
      stance = mc::FromMsg(side == 0 ? world_msg_->left_foot() : world_msg_->right_foot());
    Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
    flat.linear() = Eigen::AngleAxisd(std::atan2(stance.linear()(1, 0), stance.linear()(0, 0)), Eigen::Vector3d::UnitZ())
                        .toRotationMatrix();
    flat.translation() = stance.translation();
    return flat;
  }

  ScenarioRunResult* r_;
  const SimRobot* robot_;
  bool lockstep_;
  mutable std::mutex mutex_;
  double event_time_ = -1, retarget_event_time_ = -1;
  std::shared_ptr<const footfall::msg::WorldState> world_msg_;
  std::map<std::uint32_t, std::pair<Eigen::Isometry3d, double>> requests_;  // stance sole, wall time
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> status_;
  std::shared_ptr<fr::Subscription<footfall::msg::FootstepRequest>> request_;
  std::shared_ptr<fr::Subscription<footfall::msg::FootstepPlan>> plan_;
  std::shared_ptr<fr::Subscription<footfall::msg::TerrainMap>> map_;
  std::shared_ptr<fr::Subscription<footfall::msg::WorldState>> world_;
};

}  // namespace

namespace {

std::string SelfDir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path().string();
}

// What two-host mode runs beside this process, torn down in reverse order.
struct TwoHostSetup {
  std::unique_ptr<NetnsPair> net;
  std::unique_ptr<ChildHost> discovery_server;
  std::unique_ptr<ChildHost> vision;
  ~TwoHostSetup() {
    vision.reset();
    discovery_server.reset();
    net.reset();  // leaves namespace b and deletes both
  }
};

}  // namespace

ScenarioRunResult RunScenario(const ScenarioRunOptions& in_options) {
  ScenarioRunOptions options = in_options;
  if (options.two_host) options.realtime = true;
  if (options.two_host && options.discovery != "multicast" && options.discovery != "server")
    throw fr::LaunchConfigError("--discovery must be multicast or server, got '" + options.discovery + "'");
  const Scenario scenario = LoadScenario(options.scenario_path);  // throws ScenarioError
  const RunMode mode = options.realtime ? RunMode::kFreeRunning : RunMode::kLockStep;
  ScenarioRunResult r;
  r.scenario = scenario.name;
  r.seed = scenario.seed + static_cast<std::uint64_t>(options.trial);
  r.mode = options.realtime ? "free-running" : "lock step";
  // Everything the scenario asks of the graph goes in as the config's launch arguments.
  r.graph_args = ScenarioGraphArgs(scenario, options.scenario_path, options.trial, mode);
  std::map<std::string, std::string> args;
  for (const auto& a : r.graph_args) args[a.name] = a.value;
  fr::LaunchConfig cfg = fr::LoadLaunchConfig(options.graph_path, args);
  if (!options.realtime) {
    // Lock step is an execution model, not a parameter: one thread runs every callback
    // between two control periods, on simulated time.
    cfg.clock = fr::ClockType::kSimulated;
    for (auto& c : cfg.containers) c.threads = 0;
  }
  cfg.dds_enabled = options.dds;
  cfg.dds.domain_id = options.domain_id;
  TwoHostSetup two;
  if (!options.video_path.empty() && options.realtime)
    throw fr::LaunchConfigError("--video renders in lock step only (free-running, the robot's state belongs to its real-time "
                                "thread); drop --realtime/--two-host");
  if (options.two_host && options.dry_run) throw fr::LaunchConfigError("--dry-run builds one process's graph; drop --two-host");
  if (options.dry_run) cfg.dds_enabled = false;  // nothing runs: nobody needs to see it
  if (options.two_host) {
    static std::atomic<int> run_counter{0};
    const int k = run_counter++;
    const std::string dir = options.work_dir.empty() ? std::filesystem::temp_directory_path().string() : options.work_dir;
    std::filesystem::create_directories(dir);
    // Two real hosts share no memory: UDP only, on a domain of this run's own.
    fr::DdsOptions dds;
    dds.domain_id = options.domain_id != 0 ? options.domain_id : 100 + (static_cast<int>(getpid()) + k) % 120;
    dds.shared_memory = false;
    dds.udpv4 = true;
    if (options.use_netns) {
      two.net = std::make_unique<NetnsPair>(std::to_string(getpid() % 10000) + "x" + std::to_string(k), 200 + k % 50);
      if (!two.net->Available()) {
        fmt::print(stderr, "footfall scenario --two-host: {}; the two hosts share this machine's loopback instead\n", two.net->why());
        two.net.reset();
      }
    }
    const std::string motion_ip = two.net ? "10." + std::to_string(200 + k % 50) + ".0.2" : "127.0.0.1";
    if (options.discovery == "server") {
      dds.discovery = fr::DdsOptions::Discovery::kServer;
      dds.server = motion_ip + ":11811";
      std::vector<std::string> cmd;
      if (two.net) cmd = {"ip", "netns", "exec", two.net->b()};
      cmd.insert(cmd.end(), {"fastdds", "discovery", "-i", "0", "-l", motion_ip, "-p", "11811"});
      two.discovery_server = std::make_unique<ChildHost>(cmd, fmt::format("{}/discovery_server_{}.log", dir, r.seed));
    }
    const std::string vision_graph = fmt::format("{}/vision_host_graph_{}.yaml", dir, r.seed);
    WriteGraphWithDds(options.graph_path, dds, vision_graph, options.params);
    cfg.dds = dds;
    cfg.dds_enabled = true;
    r.mode = fmt::format("two-host ({}, {} discovery)", two.net ? "two network namespaces" : "loopback", options.discovery);
    if (two.net && !two.net->EnterB()) throw std::runtime_error("cannot enter network namespace " + two.net->b());
    const std::string footfall = options.footfall_binary.empty() ? SelfDir() + "/footfall" : options.footfall_binary;
    const auto argv = VisionHostCommand(footfall, vision_graph, r.graph_args, two.net ? two.net->a() : "");
    r.vision_host_log = fmt::format("{}/vision_host_{}.log", dir, r.seed);
    two.vision = std::make_unique<ChildHost>(argv, r.vision_host_log);
    r.vision_host_command = two.vision->command();
  }
  if (!FindNode(cfg, "robot")) throw fr::LaunchConfigError(options.graph_path + ": the graph has no component named 'robot'");
  for (const auto& [key, text] : options.params) {
    const auto dot = key.find('.');
    fr::NodeConfig* node = dot == std::string::npos ? nullptr : FindNode(cfg, key.substr(0, dot));
    if (!node) throw fr::LaunchConfigError(fmt::format("--param {}: no component '{}' in {}", key, key.substr(0, dot), options.graph_path));
    node->parameters.Set(key.substr(dot + 1), fr::ParseParameterText(text), "--param " + key);
  }

  fr::Graph graph(cfg, options.two_host ? "motion_host" : "");
  auto* robot = dynamic_cast<RobotComponent*>(graph.Find("robot"));
  if (!robot) throw fr::LaunchConfigError(options.graph_path + ": component 'robot' is not a footfall::sim::RobotComponent");
  if (!options.dump_params_path.empty()) {
    std::ofstream out(options.dump_params_path);
    out << fr::EffectiveParametersJson(graph);
    if (!out) throw std::runtime_error("cannot write " + options.dump_params_path);
  }
  if (options.dry_run) {
    r.outcome = "not run";
    if (options.on_setup) options.on_setup(r);
    return r;
  }
  fr::ComponentOptions oo;
  oo.context = &graph.context();
  oo.name = "scenario_observer";
  Observer observer(oo, &r, &robot->robot(), !options.realtime);
  r.boxes_start = robot->robot().boxes();

  if (options.two_host) {
    // Start the robot only once the vision host's camera and planner have matched this
    // host's WorldState and requests: a run should not begin with a lost planner.
    auto matched = [&] {
      int n = 0;
      for (const auto& t : graph.context().Topics())
        if ((t.name == "/sim/world" || t.name == "/planning/request") && t.remote_readers > 0) ++n;
      return n == 2;
    };
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!matched() && std::chrono::steady_clock::now() < until && two.vision->running())
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!matched())
      throw std::runtime_error(fmt::format("the vision host did not join within 30 s ({}); its log: {}",
                                           two.vision->running() ? "still running" : "it exited", r.vision_host_log));
  }
  // The video's GL context is made on this thread, which runs the lock-step loop.
  std::unique_ptr<viz::TrialVideo> video;
  if (!options.video_path.empty()) {
    video = std::make_unique<viz::TrialVideo>(options.video_path, robot->robot().model(), options.video);
    r.video_path = options.video_path;
    r.video_codec = video->codec();
    // Where stepping is forbidden the floor is drawn dark, so the stones stand out.
    if (scenario.forbidden_ground) video->SetGeomRgba("floor", {0.22f, 0.2f, 0.2f, 1.0f});
  }
  auto frame = [&](const std::string& outcome) {
    const SimRobot& sim = robot->robot();
    const auto marks = VideoFootMarks(r.planned, robot->touchdowns().touchdowns());
    const auto caption = VideoCaption(scenario.name, r.seed, sim.time(), robot->touchdowns().steps(), outcome);
    if (outcome == "running")
      video->AddFrame(sim.data(), sim.truth().pelvis.translation(), marks, caption);
    else
      video->Hold(sim.data(), marks, caption, 1.0);  // the verdict, for a second
  };
  if (options.attach && options.realtime)
    throw fr::LaunchConfigError("an in-process recorder attaches in lock step only (drop --realtime/--two-host)");
  const std::shared_ptr<void> attached = options.attach ? options.attach(graph.context()) : nullptr;
  if (options.on_setup) options.on_setup(r);
  const auto wall0 = std::chrono::steady_clock::now();
  const double start_x = robot->robot().truth().pelvis.translation().x();
  double next_progress = 0.0;
  auto progress = [&](double t, double x, int steps) {
    if (!options.progress || t < next_progress) return;
    fr::ShowProgress(fmt::format("[{} seed {}] t {:5.1f} s  x {:5.2f} m  steps {:3d}  plans {:3d}  replans {:2d}", scenario.name,
                                 r.seed, t, x - start_x, steps, r.plans, r.replans));
    next_progress = t + 0.5;
  };
  graph.Start();
  try {
    if (!options.realtime) {
      std::size_t events_seen = 0;
      for (;;) {
        robot->StepOnce();
        graph.context().executor().RunUntilIdle();
        const SimRobot& sim = robot->robot();
        if (robot->event_times().size() > events_seen) observer.OnEvent(robot->event_times()[events_seen++]);
        if (video && video->Due(sim.time())) frame("running");
        const Verdict& v = robot->verdict();  // the robot judges its own run each period
        if (const char* w = sim.physics_warning()) {
          r.outcome = "error";
          r.reason = std::string("MuJoCo warning: ") + w;
          break;
        }
        if (v.outcome != Outcome::kRunning) {
          r.outcome = OutcomeName(v.outcome);
          r.reason = v.reason;
          break;
        }
        progress(sim.time(), sim.truth().pelvis.translation().x(), robot->touchdowns().steps());
      }
    } else {
      // The graph runs itself; the runner only watches the robot's verdict on /sim/world.
      const double wall_limit = scenario.time_limit_s * 2.0 + 10.0;
      for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto w = observer.world();
        if (w && w->outcome() != "running") {
          r.outcome = w->outcome();
          r.reason = w->outcome_reason();
          break;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        if (wall > wall_limit) {
          r.outcome = "error";
          r.reason = fmt::format("no verdict after {:.0f} s of wall time (is the robot's loop running?)", wall);
          break;
        }
        if (w) progress(mc::FromTimeMsg(w->header().stamp()), w->pelvis().position().x(), -1);
      }
    }
  } catch (const std::exception& e) {
    r.outcome = "error";
    r.reason = e.what();
  }
  if (video) {
    try {
      frame(r.outcome + (r.reason.empty() ? "" : ": " + r.reason));
      video->Close();
    } catch (const std::exception& e) {
      if (r.outcome != "error") r.reason = std::string("the video failed: ") + e.what();
      r.outcome = "error";
    }
    r.video_frames = video->frames();
    r.video_s = video->seconds();
  }
  if (options.progress) fr::EndProgress();
  graph.Stop();
  // The robot's loop has stopped: its records may be read from this thread now.
  const SimRobot& sim = robot->robot();
  r.sim_time_s = sim.time();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.distance_m = sim.truth().pelvis.translation().x() - start_x;
  r.mean_speed_mps = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  r.boxes = sim.boxes();  // where the terrain ended up (a moved stone is drawn moved)
  r.touchdowns = robot->touchdowns().touchdowns();
  r.steps = robot->touchdowns().steps();
  // From the first touchdown (the first stone) to the end: the walking speed, without the
  // standing start (1.5 s) and the first step's acceleration.
  if (!r.touchdowns.empty() && r.sim_time_s > r.touchdowns.front().time_s) {
    const Touchdown& first = r.touchdowns.front();
    r.speed_from_first_step_mps = (sim.truth().pelvis.translation().x() - first.sole.x()) / (r.sim_time_s - first.time_s);
  }
  return r;
}

}  // namespace footfall::sim
