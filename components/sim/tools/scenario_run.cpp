#include "scenario_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall/sim/scenario.hpp"
#include "robot_component.hpp"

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

// The runner's own eyes on the graph: records statuses, plans and maps as they pass.
class Observer : public fr::Component {
 public:
  Observer(const fr::ComponentOptions& o, ScenarioRunResult* r, const SimRobot* robot)
      : Component(o), r_(r), robot_(robot) {
    using namespace footfall::msg;
    status_ = create_subscription<ControllerStatus>("/controller/status", fr::QosProfile::Reliable(1),
                                                    [this](const std::shared_ptr<const ControllerStatus>& s) {
                                                      r_->series.t.push_back(mc::FromTimeMsg(s->header().stamp()));
                                                      r_->series.com.emplace_back(s->com().x(), s->com().y());
                                                      r_->series.com_ref.emplace_back(s->com_ref().x(), s->com_ref().y());
                                                      r_->series.zmp.emplace_back(s->zmp().x(), s->zmp().y());
                                                      r_->series.zmp_ref.emplace_back(s->zmp_ref().x(), s->zmp_ref().y());
                                                    },
                                                    {fr::Delivery::kInline});
    request_ = create_subscription<FootstepRequest>("/planning/request", fr::QosProfile::Reliable(4),
                                                    [this](const std::shared_ptr<const FootstepRequest>& q) {
                                                      requests_[q->seq()] = {StanceSoleNow(q->stance().side()), Wall()};
                                                    },
                                                    {fr::Delivery::kInline});
    plan_ = create_subscription<FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(4),
                                              [this](const std::shared_ptr<const FootstepPlan>& p) { OnPlan(*p); },
                                              {fr::Delivery::kInline});
    map_ = create_subscription<TerrainMap>("/terrain/map", fr::QosProfile::Reliable(1),
                                           [this](const std::shared_ptr<const TerrainMap>& m) {
                                             if (!m->empty()) r_->mapping_us.push_back(m->processing_time_us());
                                           },
                                           {fr::Delivery::kInline});
  }

  void OnEvent(double t) { event_time_ = t; }

 private:
  static double Wall() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  void OnPlan(const footfall::msg::FootstepPlan& p) {
    if (p.status() != 0) {
      ++r_->plans_failed;
      return;
    }
    ++r_->plans;
    r_->planning_us.push_back(p.planning_time_us());
    if (p.unsolicited()) {
      ++r_->replans;
      if (event_time_ >= 0) {
        r_->terrain_change_to_swing_ms.push_back((robot_->time() - event_time_) * 1e3);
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
      r_->planned.push_back({robot_->time(), T.translation(), std::atan2(T.linear()(1, 0), T.linear()(0, 0)), s.side(), k++,
                             p.unsolicited()});
    }
  }

  // The true stance sole, levelled (yaw only), as the request was made.
  Eigen::Isometry3d StanceSoleNow(int side) const {
    const Eigen::Isometry3d stance = side == 0 ? robot_->truth().left_sole : robot_->truth().right_sole;
    Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
    flat.linear() = Eigen::AngleAxisd(std::atan2(stance.linear()(1, 0), stance.linear()(0, 0)), Eigen::Vector3d::UnitZ())
                        .toRotationMatrix();
    flat.translation() = stance.translation();
    return flat;
  }

  ScenarioRunResult* r_;
  const SimRobot* robot_;
  double event_time_ = -1;
  std::map<std::uint32_t, std::pair<Eigen::Isometry3d, double>> requests_;  // stance sole, wall time
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> status_;
  std::shared_ptr<fr::Subscription<footfall::msg::FootstepRequest>> request_;
  std::shared_ptr<fr::Subscription<footfall::msg::FootstepPlan>> plan_;
  std::shared_ptr<fr::Subscription<footfall::msg::TerrainMap>> map_;
};

}  // namespace

ScenarioRunResult RunScenario(const ScenarioRunOptions& options) {
  const Scenario scenario = LoadScenario(options.scenario_path);  // throws ScenarioError
  fr::LaunchConfig cfg = fr::LoadLaunchConfig(options.graph_path);
  // Lock step: one thread runs every callback, time is the simulator's.
  cfg.clock = fr::ClockType::kSimulated;
  cfg.dds_enabled = options.dds;
  cfg.dds.domain_id = options.domain_id;
  for (auto& c : cfg.containers) c.threads = 0;
  fr::NodeConfig* robot_node = FindNode(cfg, "robot");
  if (!robot_node) throw fr::LaunchConfigError(options.graph_path + ": the graph has no component named 'robot'");
  robot_node->parameters.Set("scenario", options.scenario_path, "footfall scenario");
  robot_node->parameters.Set("trial", static_cast<std::int64_t>(options.trial), "footfall scenario --trial");
  robot_node->parameters.Set("realtime", false, "footfall scenario");
  // Trial i: every noise source of the graph draws from seed S + i.
  const auto trial_seed = static_cast<std::int64_t>(scenario.seed) + options.trial;
  for (const char* noisy : {"depth_camera", "vio"})
    if (auto* n = FindNode(cfg, noisy); n && !n->parameters.Has("seed")) n->parameters.Set("seed", trial_seed, "footfall scenario --trial");
  if (auto* ctrl = FindNode(cfg, "walking_controller")) ctrl->parameters.Set("walk_speed", scenario.robot.speed, "scenario robot.speed");
  if (auto* mapper = FindNode(cfg, "terrain_mapper"); mapper && scenario.forbidden_ground && !mapper->parameters.Has("floor_policy"))
    mapper->parameters.Set("floor_policy", std::string("forbid_lowest"), "scenario forbidden_ground");
  // Lock step is deterministic only if no stage stops on wall time: the planner then ends
  // on its sample budget alone (its time budget would make plans depend on machine load).
  if (auto* planner = FindNode(cfg, "footstep_planner"); planner && !options.realtime && !planner->parameters.Has("time_budget_us"))
    planner->parameters.Set("time_budget_us", 1e7, "footfall scenario (lock step: sample budget only)");
  for (const auto& [key, text] : options.params) {
    const auto dot = key.find('.');
    fr::NodeConfig* node = dot == std::string::npos ? nullptr : FindNode(cfg, key.substr(0, dot));
    if (!node) throw fr::LaunchConfigError(fmt::format("--param {}: no component '{}' in {}", key, key.substr(0, dot), options.graph_path));
    node->parameters.Set(key.substr(dot + 1), fr::ParseParameterText(text), "--param " + key);
  }

  ScenarioRunResult r;
  r.scenario = scenario.name;
  r.seed = scenario.seed + static_cast<std::uint64_t>(options.trial);
  fr::Graph graph(cfg);
  auto* robot = dynamic_cast<RobotComponent*>(graph.Find("robot"));
  if (!robot) throw fr::LaunchConfigError(options.graph_path + ": component 'robot' is not a footfall::sim::RobotComponent");
  fr::ComponentOptions oo;
  oo.context = &graph.context();
  oo.name = "scenario_observer";
  Observer observer(oo, &r, &robot->robot());
  TouchdownRecorder touchdowns;
  r.boxes_start = robot->robot().boxes();

  graph.Start();
  const auto wall0 = std::chrono::steady_clock::now();
  const double start_x = robot->robot().truth().pelvis.translation().x();
  int events_seen = 0;
  double next_progress = 0.0;
  try {
    for (;;) {
      robot->StepOnce();
      graph.context().executor().RunUntilIdle();
      const SimRobot& sim = robot->robot();
      const double t = sim.time();
      if (sim.events_fired() > events_seen) {
        events_seen = sim.events_fired();
        observer.OnEvent(t);
      }
      touchdowns.Update(t, sim.truth(), sim.contacts());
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
      if (options.progress && t >= next_progress) {
        fmt::print(stderr, "\r[{} seed {}] t {:5.1f} s  x {:5.2f} m  steps {:3d}  plans {:3d}  replans {:2d}   ", scenario.name,
                   r.seed, t, sim.truth().pelvis.translation().x() - start_x, touchdowns.steps(), r.plans, r.replans);
        next_progress = t + 0.5;
      }
      if (options.realtime) {
        std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(t));
      }
    }
  } catch (const std::exception& e) {
    r.outcome = "error";
    r.reason = e.what();
  }
  if (options.progress) fmt::print(stderr, "\n");
  graph.Stop();
  const SimRobot& sim = robot->robot();
  r.sim_time_s = sim.time();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.distance_m = sim.truth().pelvis.translation().x() - start_x;
  r.mean_speed_mps = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  r.boxes = sim.boxes();  // where the terrain ended up (a moved stone is drawn moved)
  r.touchdowns = touchdowns.touchdowns();
  r.steps = touchdowns.steps();
  return r;
}

}  // namespace footfall::sim
