// Plain structs the simulated robot takes and gives, one-to-one with the JointCommand,
// RobotState and WorldState topics, so the `robot` component only copies fields.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "footfall/sim/robot_model.hpp"

namespace footfall::sim {

/// JointCommand.mode: 0 hold the positions measured when the mode began, 1 track the
/// targets, 2 servos off (damping -kd dq only).
enum class CommandMode : std::uint8_t { kHold = 0, kPosition = 1, kDamp = 2 };

/// Joint targets for the PD servos (robot_model.md "Servos"), joint order of JointNames().
struct JointTargets {
  CommandMode mode = CommandMode::kHold;
  std::array<double, kNumJoints> position{};  ///< rad
  std::array<double, kNumJoints> velocity{};  ///< rad/s, feed-forward
  std::array<double, kNumJoints> torque{};    ///< N m, feed-forward
};

/// A force and a torque, N and N m.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// What the robot's sensors report (RobotState). All fields are sampled at `stamp_s`.
struct RobotSensors {
  double stamp_s = 0.0;    ///< simulated time of the sample, s
  std::uint64_t tick = 0;  ///< control periods completed
  std::array<double, kNumJoints> joint_position{};  ///< rad (encoders)
  std::array<double, kNumJoints> joint_velocity{};  ///< rad/s
  std::array<double, kNumJoints> joint_effort{};    ///< N m, the servo torque applied (clamped)
  /// Pelvis orientation in a gravity-aligned frame (the world), as an IMU filter gives it.
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();     ///< rad/s, pelvis frame
  Eigen::Vector3d imu_linear_acceleration = Eigen::Vector3d::Zero();  ///< m/s^2, specific force
  /// The ground's wrench on each foot at the ankle F/T site, in the foot's axes.
  Wrench left_ankle_wrench, right_ankle_wrench;
};

/// Simulator truth (WorldState), for the camera, VIO, the judge and the report.
struct GroundTruth {
  double stamp_s = 0.0;
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_optical = Eigen::Isometry3d::Identity();  ///< z fwd, x right, y down
  Eigen::Isometry3d left_sole = Eigen::Isometry3d::Identity();       ///< sole centre
  Eigen::Isometry3d right_sole = Eigen::Isometry3d::Identity();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             ///< whole-body CoM, world
  Eigen::Vector3d pelvis_velocity = Eigen::Vector3d::Zero(); ///< world frame, m/s
};

/// Who touches what, for the judge. Index 0 = left foot, 1 = right foot.
struct ContactState {
  std::array<bool, 2> foot_on_terrain{};    ///< touching a box that is not forbidden
  std::array<bool, 2> foot_on_forbidden{};  ///< touching forbidden ground (a misstep)
  std::array<int, 2> foot_box{{-1, -1}};    ///< a box the foot touches (world box index), -1
  bool non_foot_on_terrain = false;         ///< a link other than a foot touches terrain
  const char* non_foot_link = "";           ///< that link's body name (static storage)
  int non_foot_box = -1;
  int num_contacts = 0;
};

/// Gait information the caller supplies for gait-triggered events (ControllerStatus).
enum class GaitPhase : std::uint8_t { kDoubleSupport = 0, kSwing = 1 };
struct GaitInfo {
  int step = -1;  ///< the controller's step counter; -1 = not walking
  GaitPhase phase = GaitPhase::kDoubleSupport;
  double fraction = 0.0;  ///< of the phase, [0, 1]
};

}  // namespace footfall::sim
