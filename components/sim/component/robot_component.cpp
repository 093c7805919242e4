#include "robot_component.hpp"

#include <cmath>
#include <filesystem>

#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/diagnostics.hpp"
#include "footfall/runtime/install_layout.hpp"

namespace footfall::sim {

namespace mc = footfall::msg_conversion;
using footfall::msg::ControllerStatus;
using footfall::msg::JointCommand;
using footfall::msg::RobotState;
using footfall::msg::WorldState;
using runtime::QosProfile;

namespace {

/// A relative scenario path is looked up from the working directory, then from Footfall's
/// launch_configs/scenarios and data folder (the source tree, or an installed prefix's
/// share/footfall), so `scenario: stepping_stones.yaml` works from anywhere.
std::string ResolveScenario(const std::string& path) { return runtime::ResolveDataFile(path, "scenarios"); }

/// The biped's MJCF: an installed prefix's share/footfall/models, else the source tree's.
std::string BipedModelPath() {
  return runtime::RunningInstalled() ? runtime::DataDir() + "/models/biped.xml" : DefaultBipedModelPath();
}

void ToWrenchMsg(const Wrench& w, geometry_msgs::msg::Wrench* m) {
  m->force(mc::ToVector3Msg(w.force));
  m->torque(mc::ToVector3Msg(w.torque));
}

}  // namespace

RobotComponent::RobotComponent(const runtime::ComponentOptions& options) : Component(options) {
  const std::string scenario_path = declare_parameter<std::string>(
      "scenario", "flat.yaml", {"scenario file (relative: cwd, then launch_configs/scenarios)"});
  const int trial = declare_parameter<int>("trial", 0, {"trial index: sensor noise seed = scenario seed + trial", 0, 1e6});
  realtime_ = declare_parameter<bool>("realtime", false);
  const double world_rate = declare_parameter<double>("world_rate_hz", 100.0, {"WorldState rate", 1.0, 500.0});
  max_command_age_ = declare_parameter<int>("max_command_age_ticks", 5,
                                            {"commands answering an older RobotState are stale", 1, 1000});
  SimRobotOptions sim;
  sim.kp = declare_parameter<double>("servo_kp", kServoKp, {"PD stiffness, N m/rad", 0.0, 1e6});
  sim.kd = declare_parameter<double>("servo_kd", kServoKd, {"PD damping, N m s/rad", 0.0, 1e4});
  sim.noise.joint_position_rad = declare_parameter<double>("noise_joint_position_rad", 0.0, {"encoder noise sd", 0.0, 0.1});
  sim.noise.gyro_rad_s = declare_parameter<double>("noise_gyro_rad_s", 0.0, {"gyro noise sd", 0.0, 1.0});
  sim.noise.accel_m_s2 = declare_parameter<double>("noise_accel_m_s2", 0.0, {"accelerometer noise sd", 0.0, 10.0});
  sim.noise.ft_force_n = declare_parameter<double>("noise_ft_force_n", 0.0, {"F/T force noise sd", 0.0, 100.0});
  sim.noise.ft_torque_nm = declare_parameter<double>("noise_ft_torque_nm", 0.0, {"F/T torque noise sd", 0.0, 10.0});

  sim.model_path = BipedModelPath();
  Scenario scenario = LoadScenario(ResolveScenario(scenario_path));
  sim.noise.seed = scenario.seed + static_cast<std::uint64_t>(trial);
  robot_ = std::make_unique<SimRobot>(scenario, sim);
  judge_ = std::make_unique<Judge>(scenario);
  event_times_.reserve(16);
  diagnostics();  // on /diagnostics from the start
  world_every_ = std::max(1, static_cast<int>(std::lround(1.0 / (world_rate * kControlPeriod))));

  if (realtime_ == false && context().sim_clock() == nullptr)
    throw std::invalid_argument("lock-step robot (realtime: false) needs `clock: {type: sim}` in the launch config");

  // The control loop's path: in-process, inline, pooled. DDS only if someone outside asks.
  // Other processes get these from the topics' sender threads: the physics tick (SCHED_FIFO
  // when free-running) never serialises or waits on a network send (DdsSendQueue).
  state_pub_ = create_publisher<RobotState>("/robot/state", QosProfile::BestEffort(1), 8, DdsSend::kOffThread);
  world_pub_ = create_publisher<WorldState>("/sim/world", QosProfile::Reliable(1), 8, DdsSend::kOffThread);
  clock_pub_ = create_publisher<rosgraph_msgs::msg::Clock>("/clock", QosProfile::BestEffort(1), 8, DdsSend::kOffThread);
  command_sub_ = create_subscription<JointCommand>(
      "/robot/command", QosProfile::BestEffort(1),
      [this](const std::shared_ptr<const JointCommand>& c) { OnCommand(c); }, {runtime::Delivery::kInline});
  status_sub_ = create_subscription<ControllerStatus>(
      "/controller/status", QosProfile::Reliable(1),
      [this](const std::shared_ptr<const ControllerStatus>& s) { OnStatus(s); }, {runtime::Delivery::kInline});
  // The scenario's task for the walking controller. A point goal goes out as a goal pose
  // (latched, as Nav2's /goal_pose) in the robot's start frame: x forward, y left of the
  // start, on the ground; a line goal ("walk past x") needs none: the controller walks on.
  if (scenario.goal_y) {
    goal_pub_ = create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", QosProfile::Latched());
    const double dx = scenario.goal_x - scenario.robot.x, dy = *scenario.goal_y - scenario.robot.y;
    const double c = std::cos(scenario.robot.yaw), sn = std::sin(scenario.robot.yaw);
    auto goal = std::make_shared<geometry_msgs::msg::PoseStamped>();
    goal->header().frame_id("start");
    goal->header().stamp(mc::ToTimeMsg(0.0));
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.translation() = Eigen::Vector3d(c * dx + sn * dy, -sn * dx + c * dy, 0.0);
    goal->pose(mc::ToPoseMsg(g));
    goal_pub_->Publish(std::shared_ptr<const geometry_msgs::msg::PoseStamped>(std::move(goal)));
  }
  // In real time the robot drives simulated time, so its loop runs on the wall clock.
  runtime::RealtimeOptions rt;
  rt.sched_fifo = declare_parameter<bool>("sched_fifo", true);  // a warning, not an error, where refused
  rt.priority = declare_parameter<int>("sched_priority", 80, {"SCHED_FIFO priority", 1, 99});
  rt.lock_memory = declare_parameter<bool>("lock_memory", false);
  if (realtime_) {
    // The physics tick (SCHED_FIFO) offers each new time; a thread of the driver's runs
    // the clock's observers (timers), which take normal threads' locks.
    if (context().sim_clock() != nullptr)
      clock_driver_ = std::make_unique<runtime::SimClockDriver>(context().sim_clock(), name());
    create_wall_loop("physics", kControlPeriod, [this](const runtime::TickInfo&) { StepOnce(); }, rt);
  }
  logger()->info("scenario '{}' ({}), {} terrain boxes, {}", scenario.name, scenario.source, scenario.terrain.size(),
                 realtime_ ? "real time" : "lock-step");
}

RobotComponent::~RobotComponent() { OnStop(); }

void RobotComponent::OnCommand(const std::shared_ptr<const JointCommand>& cmd) {
  // Validate before the robot acts: a command must answer a recent state and be finite.
  if (cmd->tick() > robot_->tick()) {
    // Answers no state this robot published (another run's controller, a corrupt tick);
    // checked first so a huge tick cannot wrap the age test below into "recent".
    ++rejected_;
    diagnostics().Reject("joint_command", "answers a tick not yet published");
    if (rejected_ == 1 || rejected_ % 1000 == 0)
      logger()->warn("JointCommand for future tick {} at tick {} refused ({} so far)", cmd->tick(), robot_->tick(), rejected_);
    return;
  }
  if (cmd->tick() + static_cast<std::uint64_t>(max_command_age_) < robot_->tick()) {
    ++stale_;
    diagnostics().Reject("joint_command", "stale: answers an old tick");
    if (stale_ == 1 || stale_ % 1000 == 0)
      logger()->warn("stale JointCommand for tick {} at tick {} ({} so far): ignored", cmd->tick(), robot_->tick(), stale_);
    return;
  }
  if (cmd->mode() > 2) {
    ++rejected_;
    diagnostics().Reject("joint_command", "mode is not 0, 1 or 2");
    logger()->warn("JointCommand mode {} is not 0, 1 or 2: refused", cmd->mode());
    return;
  }
  JointTargets t;
  t.mode = static_cast<CommandMode>(cmd->mode());
  for (int i = 0; i < kNumJoints; ++i) {
    t.position[i] = cmd->position()[i];
    t.velocity[i] = cmd->velocity()[i];
    t.torque[i] = cmd->torque()[i];
  }
  if (!robot_->SetCommand(t)) {
    ++rejected_;
    diagnostics().Reject("joint_command", "non-finite");
    if (rejected_ == 1 || rejected_ % 1000 == 0)
      logger()->warn("non-finite JointCommand refused ({} so far); the previous command stays", rejected_);
    return;
  }
  ++applied_;
}

void RobotComponent::OnStatus(const std::shared_ptr<const ControllerStatus>& s) {
  if (!std::isfinite(s->phase_elapsed_s()) || !std::isfinite(s->phase_duration_s()) || s->phase() > 1) {
    diagnostics().Reject("controller_status", "NaN or unknown phase");
    if (++bad_status_ % 50 == 1) logger()->warn("ControllerStatus with a NaN or unknown phase refused ({} so far)", bad_status_);
    return;
  }
  // The status drives gait-triggered events: one from the future or older than the one
  // held (another run's controller, a replay) must not move them.
  const double stamp = mc::FromTimeMsg(s->header().stamp());
  if (!std::isfinite(stamp) || stamp > robot_->time() + 0.05 || (has_status_ && stamp < status_stamp_)) {
    diagnostics().Reject("controller_status", "stamp in the future or older than the last");
    if (++bad_status_ % 50 == 1)
      logger()->warn("ControllerStatus stamped {:.3f} s at robot time {:.3f} s refused (future, or older than the last; {} so far)",
                     stamp, robot_->time(), bad_status_);
    return;
  }
  status_ = *s;
  status_stamp_ = stamp;
  has_status_ = true;
}

void RobotComponent::StepOnce() {
  if (has_status_) {
    // Gait-triggered events need the swing fraction now, from the last status.
    GaitInfo g;
    // Steps are counted from 1, the one in progress: a swing of step k happens after k - 1
    // completed steps (the scenarios' `when: {step: k}` and the controller agree on this).
    g.step = static_cast<int>(status_.step_index()) + 1;
    g.phase = status_.phase() == 1 ? GaitPhase::kSwing : GaitPhase::kDoubleSupport;
    const double elapsed = status_.phase_elapsed_s() + (robot_->time() - status_stamp_);
    g.fraction = status_.phase_duration_s() > 0 ? std::clamp(elapsed / status_.phase_duration_s(), 0.0, 1.0) : 0.0;
    robot_->SetGaitInfo(g);
  }
  robot_->Step();
  if (auto* sim = context().sim_clock()) {
    const runtime::Time now = runtime::Time::FromSeconds(robot_->time());
    if (clock_driver_)
      clock_driver_->Offer(now);
    else
      sim->Advance(now);
    auto c = clock_pub_->Borrow();
    c->clock(mc::ToTimeMsg(robot_->time()));
    clock_pub_->Publish(std::move(c));
  }
  touchdowns_.Update(robot_->time(), robot_->truth(), robot_->contacts());
  if (static_cast<std::size_t>(robot_->events_fired()) > event_times_.size())
    event_times_.push_back(robot_->time());  // reserved: no allocation for the first 16
  const Outcome before = judge_->verdict().outcome;
  const Verdict& v = judge_->Update(robot_->time(), robot_->truth(), robot_->contacts(), &robot_->boxes());
  if (v.outcome != before) {  // the verdict is sticky: this logs once
    if (v.outcome == Outcome::kSuccess)
      logger()->info("verdict: success at {:.2f} s: {}", v.time_s, v.reason);
    else
      logger()->warn("verdict: {} at {:.2f} s: {}", OutcomeName(v.outcome), v.time_s, v.reason);
  }
  PublishState();
  if (robot_->tick() % static_cast<std::uint64_t>(world_every_) == 0) PublishWorld();
}

void RobotComponent::PublishState() {
  const RobotSensors& s = robot_->sensors();
  auto m = state_pub_->Borrow();
  m->header().stamp(mc::ToTimeMsg(s.stamp_s));
  if (m->header().frame_id().empty()) m->header().frame_id("pelvis");
  m->tick(s.tick);
  for (int i = 0; i < kNumJoints; ++i) {
    m->joint_position()[i] = s.joint_position[i];
    m->joint_velocity()[i] = s.joint_velocity[i];
    m->joint_effort()[i] = s.joint_effort[i];
  }
  m->imu_orientation(mc::ToQuaternionMsg(s.imu_orientation));
  m->imu_angular_velocity(mc::ToVector3Msg(s.imu_angular_velocity));
  m->imu_linear_acceleration(mc::ToVector3Msg(s.imu_linear_acceleration));
  ToWrenchMsg(s.left_ankle_wrench, &m->left_ankle_wrench());
  ToWrenchMsg(s.right_ankle_wrench, &m->right_ankle_wrench());
  state_pub_->Publish(std::move(m));
}

void RobotComponent::PublishWorld() {
  const GroundTruth& t = robot_->truth();
  // Pooled and refilled in place: after the first few periods this allocates nothing on
  // the robot's loop (the box list and its names keep their storage).
  auto w = world_pub_->Borrow();
  w->header().stamp(mc::ToTimeMsg(t.stamp_s));
  if (w->header().frame_id().empty()) w->header().frame_id("world");
  const auto& boxes = robot_->boxes();
  w->boxes().resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    auto& tb = w->boxes()[i];
    tb.name() = boxes[i].name;
    tb.pose(mc::ToPoseMsg(boxes[i].pose));
    tb.size(mc::ToVector3Msg(boxes[i].size));
    tb.forbidden(boxes[i].forbidden);
  }
  w->pelvis(mc::ToPoseMsg(t.pelvis));
  w->camera(mc::ToPoseMsg(t.camera_optical));
  w->left_foot(mc::ToPoseMsg(t.left_sole));
  w->right_foot(mc::ToPoseMsg(t.right_sole));
  w->com(mc::ToPointMsg(t.com));
  w->step_events(static_cast<std::uint32_t>(robot_->events_fired()));
  const Verdict& v = judge_->verdict();
  w->outcome() = OutcomeName(v.outcome);  // assigned in place: no allocation once sized
  w->outcome_reason() = v.reason;
  world_pub_->Publish(std::move(w));
}

}  // namespace footfall::sim

FOOTFALL_REGISTER_COMPONENT(footfall::sim::RobotComponent)
