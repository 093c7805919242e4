// The walking controller driving the MuJoCo biped (footfall_sim), for the sim tests: the
// controller sees only the robot's sensors, and commands only joint positions.
#pragma once

#include <functional>
#include <string>

#include "footfall/control/walking_controller.hpp"
#include "footfall/sim/scenario.hpp"
#include "footfall/sim/sim_robot.hpp"

namespace footfall::control::testing {

inline SensorInput ToSensorInput(const sim::RobotSensors& s) {
  SensorInput in;
  for (int i = 0; i < kNumJoints; ++i) {
    in.q[i] = s.joint_position[i];
    in.dq[i] = s.joint_velocity[i];
  }
  in.imu_orientation = s.imu_orientation;
  in.imu_angular_velocity = s.imu_angular_velocity;
  in.imu_linear_acceleration = s.imu_linear_acceleration;
  in.wrench[0].force = s.left_ankle_wrench.force;
  in.wrench[0].torque = s.left_ankle_wrench.torque;
  in.wrench[1].force = s.right_ankle_wrench.force;
  in.wrench[1].torque = s.right_ankle_wrench.torque;
  return in;
}

class SimLoop {
 public:
  explicit SimLoop(const std::string& scenario_file, WalkingControllerOptions o = Options())
      : scenario_(sim::LoadScenario(scenario_file)), robot_(scenario_), controller_(o) {}

  static WalkingControllerOptions Options() {
    WalkingControllerOptions o;
    o.planner_timeout_s = 0.0;  // plans are handed over whole
    return o;
  }

  /// Runs control periods until t_end (s) or a fall; `each(t)` runs before each tick.
  void RunUntil(double t_end, const std::function<void(double)>& each = {}) {
    while (t_ < t_end - 1e-9) {
      if (each) each(t_);
      const JointTargets out = controller_.Tick(ToSensorInput(robot_.sensors()), t_);
      if (out.status == TickStatus::kIkUnreachable || out.status == TickStatus::kBadInput) ++bad_ticks_;
      sim::JointTargets cmd;
      cmd.mode = sim::CommandMode::kPosition;
      cmd.position = out.position;
      robot_.SetCommand(cmd);
      robot_.SetGaitInfo(Gait(t_));
      robot_.Step();
      const sim::ContactState& contacts = robot_.contacts();
      if (!misstep_ && (contacts.foot_on_forbidden[0] || contacts.foot_on_forbidden[1] ||
                        contacts.non_foot_on_terrain)) {
        misstep_ = true;
        misstep_what_ = contacts.non_foot_on_terrain ? contacts.non_foot_link : "a foot on forbidden ground";
      }
      t_ += 0.002;
      if (out.state == WalkingState::kFallen || out.state == WalkingState::kFault) {
        fallen_ = true;
        return;
      }
    }
  }

  /// The controller's gait for the scenario's gait-triggered events: step k is the k-th
  /// swing (1 = the first), the phase and its fraction.
  sim::GaitInfo Gait(double t) const {
    sim::GaitInfo g;
    const StepDataBuffer& b = controller_.buffer();
    if (b.empty()) return g;
    g.step = b.completed_steps() + 1;
    if (b.swinging(t)) {
      g.phase = sim::GaitPhase::kSwing;
      g.fraction = (t - b.step_start_time(0)) / b.step(0).single_support_s;
    }
    return g;
  }

  WalkingController& controller() { return controller_; }
  bool misstep() const { return misstep_; }
  const char* misstep_what() const { return misstep_what_; }
  sim::SimRobot& robot() { return robot_; }
  double t() const { return t_; }
  bool fallen() const { return fallen_; }
  int bad_ticks() const { return bad_ticks_; }
  double pelvis_x() const { return robot_.truth().pelvis.translation().x(); }

 private:
  sim::Scenario scenario_;
  sim::SimRobot robot_;
  WalkingController controller_;
  double t_ = 0.0;
  bool fallen_ = false;
  bool misstep_ = false;
  const char* misstep_what_ = "";
  int bad_ticks_ = 0;
};

}  // namespace footfall::control::testing
