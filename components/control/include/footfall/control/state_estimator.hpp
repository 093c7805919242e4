// Robot state from the sensors a real robot has: joint encoders, pelvis IMU, ankle F/T.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "footfall/control/com_model.hpp"
#include "footfall/control/leg_ik.hpp"
#include "footfall/control/types.hpp"

namespace footfall::control {

/// One tick of sensor readings (the content of footfall/msg/RobotState.idl).
struct SensorInput {
  JointVector q = JointVector::Zero();   ///< joint positions, robot_model.md order, rad
  JointVector dq = JointVector::Zero();  ///< joint velocities, rad/s
  /// Pelvis orientation in a gravity-aligned frame (an IMU filter's output).
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, pelvis frame
  Eigen::Vector3d imu_linear_acceleration = Eigen::Vector3d(0, 0, 9.81);  ///< specific force, m/s^2
  Wrench wrench[2];  ///< ground on foot at the ankle site, foot axes (left, right)
  /// Empty when every value is finite and the quaternion is unit length, else what is not.
  /// Returns a static string: no allocation.
  const char* Check() const;
};

struct StateEstimatorOptions {
  double contact_force_n = 30.0;          ///< fz above which a foot bears weight, N
  double com_velocity_cutoff_hz = 20.0;   ///< low-pass on the CoM velocity (SIM-NOTES), Hz
  double dt = 0.002;                      ///< s
};

/// Estimated state, controller world frame.
struct EstimatedState {
  Eigen::Matrix3d pelvis_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();   ///< m
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  ///< low-passed, m/s
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();      ///< from the F/T sensors, m
  bool zmp_valid = false;                             ///< some foot bears weight
  Eigen::Vector2d tilt = Eigen::Vector2d::Zero();     ///< roll, pitch, rad
  Eigen::Vector2d tilt_rate = Eigen::Vector2d::Zero();///< roll, pitch rates, rad/s
  double pelvis_height = 0.0;  ///< pelvis above the lowest loaded sole, along gravity, m
  double fz[2] = {0, 0};       ///< vertical ground force per foot, N
  bool contact[2] = {false, false};
  LegPoints legs[2];           ///< leg points in the world frame
};

/// Kinematic state estimation.
///  - Orientation: the IMU's (gravity aligned); tilt = (roll, pitch) of R = Rz Ry Rx.
///  - Pelvis position: leg FK from the encoders, rotated by the IMU orientation, gives each
///    sole relative to the pelvis; the loaded soles are taken to be where the Step Data
///    Buffer put them, p = sum_i w_i (s_i* - R FK_i(q)) / sum_i w_i, w_i = max(f_z,i, 0)
///    over the planned support feet (a weight-blended stance-foot anchor, so the estimate is
///    continuous across support changes).
///  - CoM: the mass model (com_model.hpp) at that pelvis pose; its velocity a finite
///    difference low-passed at com_velocity_cutoff_hz (SIM-NOTES: unfiltered fell).
///  - ZMP from the ankle F/T (SIM-NOTES): per foot, with the sole d below the site and the
///    ground wrench (f, tau) in foot axes, local p_x = -(tau_y + d f_x) / f_z,
///    p_y = (tau_x - d f_y) / f_z, mapped to the world through the foot's FK pose; the feet
///    combine weighted by f_z (Kajita's book Eq. 3.26).
/// No allocation, no throw.
class StateEstimator {
 public:
  StateEstimator(const RobotModel& model, const StateEstimatorOptions& options);

  void Reset();
  /// `support` and `planned_soles` come from the Step Data Buffer (left, right).
  const EstimatedState& Update(const SensorInput& in, const bool support[2],
                               const FootPose planned_soles[2]);
  const EstimatedState& state() const { return state_; }
  /// Sole poses relative to the pelvis position (world orientation) for joint angles q.
  void SolesRelative(const SensorInput& in, FootPose out[2]) const;

 private:
  RobotModel model_;
  StateEstimatorOptions options_;
  CenterOfMassModel com_model_;
  EstimatedState state_;
  Eigen::Vector3d last_com_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
};

}  // namespace footfall::control
