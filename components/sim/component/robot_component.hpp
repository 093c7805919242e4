// The `robot` component (motion host): the simulated biped. Each control period it steps
// the physics, publishes RobotState on the control loop's zero-copy path, applies the
// newest JointCommand, drives the simulated clock, and publishes WorldState (terrain box
// poses and truth) at a lower rate for the camera, VIO and the judge.
//
// It judges its own run (fall, misstep, success, timeout: sim/judge.hpp) from the truth it
// holds, logs the verdict once and carries it in WorldState, so a free-running or
// two-host graph says how the walk ended without the scenario runner.
//
// Driven either by a lock-step driver (the scenario runner calls StepOnce(); param
// `realtime: false`, the default), or by its own 500 Hz periodic loop (`realtime: true`).
#pragma once

#include <memory>
#include <string>

#include "footfall/runtime/component.hpp"
#include "footfall/runtime/sim_clock_driver.hpp"
#include "footfall/sim/judge.hpp"
#include "footfall/sim/sim_robot.hpp"
#include "footfall/sim/touchdown_recorder.hpp"

namespace footfall::sim {

class RobotComponent : public runtime::Component {
 public:
  explicit RobotComponent(const runtime::ComponentOptions& options);
  ~RobotComponent() override;

  /// One control period: physics, RobotState (its inline subscribers run now), clock,
  /// WorldState when due.
  void StepOnce();

  const SimRobot& robot() const { return *robot_; }
  /// The judge's verdict so far (sticky once not kRunning).
  const Verdict& verdict() const { return judge_->verdict(); }
  /// Commands refused (non-finite, unknown mode, a tick not yet published) or stale
  /// (answering a tick more than max_command_age_ticks old).
  std::uint64_t commands_rejected() const { return rejected_; }
  std::uint64_t commands_stale() const { return stale_; }
  std::uint64_t commands_applied() const { return applied_; }
  /// Executed footsteps from the truth, recorded every period (the report's steps). Read
  /// it from the thread that steps the robot, or after the robot's loop has stopped.
  const TouchdownRecorder& touchdowns() const { return touchdowns_; }
  /// Simulated time at which each scripted event fired, s (same reading rule).
  const std::vector<double>& event_times() const { return event_times_; }

 private:
  void OnCommand(const std::shared_ptr<const footfall::msg::JointCommand>& cmd);
  void OnStatus(const std::shared_ptr<const footfall::msg::ControllerStatus>& status);
  void PublishState();
  void PublishWorld();

  std::unique_ptr<SimRobot> robot_;
  std::unique_ptr<Judge> judge_;
  TouchdownRecorder touchdowns_;
  std::vector<double> event_times_;
  bool realtime_ = false;
  // Free-running: advances the simulated clock off the physics thread (sim_clock_driver.hpp).
  std::unique_ptr<runtime::SimClockDriver> clock_driver_;
  int world_every_ = 5;      // publish WorldState every N control periods
  int max_command_age_ = 5;  // ticks
  std::uint64_t rejected_ = 0, stale_ = 0, applied_ = 0;
  std::uint64_t bad_status_ = 0;
  double status_stamp_ = 0.0;
  footfall::msg::ControllerStatus status_;
  bool has_status_ = false;
  std::shared_ptr<runtime::Publisher<footfall::msg::RobotState>> state_pub_;
  std::shared_ptr<runtime::Publisher<footfall::msg::WorldState>> world_pub_;
  std::shared_ptr<runtime::Publisher<rosgraph_msgs::msg::Clock>> clock_pub_;
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::PoseStamped>> goal_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::JointCommand>> command_sub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::ControllerStatus>> status_sub_;
};

}  // namespace footfall::sim
