// Plain value types shared by the walking controller's parts: feet, footsteps, wrenches.
// World frame: x forward, y left, z up (docs/robot_model.md); metres, radians, seconds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>

namespace footfall::control {

/// Which foot. The numeric values match footfall/msg/Footstep.idl (0 left, 1 right).
enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };

inline constexpr Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
inline constexpr int Index(Side s) { return static_cast<int>(s); }
inline constexpr const char* Name(Side s) { return s == Side::kLeft ? "left" : "right"; }

/// A foot on the ground: the sole centre and its yaw (feet are kept level; terrain tilt is
/// left to the ankle compliance of the stabiliser).
struct FootPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< sole centre, m
  double yaw = 0.0;                                    ///< rad, about world z
};

/// One entry of the Step Data Buffer (paper Sec. VI-A), as footfall/msg/Footstep.idl.
/// The step is a swing of `side` onto `pose` lasting `single_support_s`, followed by
/// `double_support_s` with both feet down.
struct Footstep {
  Side side = Side::kLeft;       ///< the foot that swings onto this step
  FootPose pose;                 ///< landing sole pose, controller world frame
  double single_support_s = 0.5; ///< swing duration, s
  double double_support_s = 0.2; ///< double support after landing, s
  double swing_height = 0.05;    ///< clearance above the higher foothold, m
  /// Highest terrain between the two footholds (from the map), m; NaN = unknown, then the
  /// higher of the two footholds is used.
  double terrain_max_z = std::numeric_limits<double>::quiet_NaN();
};

/// A force/torque reading: the ground's wrench on the foot, at the ankle sensor site, in
/// the foot's axes (docs/robot_model.md, Sensors).
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< N m
};

constexpr int kNumJoints = 12;  ///< left leg 0..5 then right leg 6..11 (robot_model.md)
constexpr int kJointsPerLeg = 6;

/// Joint angles in robot_model.md order: hip yaw, hip roll, hip pitch, knee, ankle pitch,
/// ankle roll; left leg first.
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using LegJoints = Eigen::Matrix<double, kJointsPerLeg, 1>;

/// Rotation about z by yaw.
inline Eigen::Matrix3d YawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace footfall::control
