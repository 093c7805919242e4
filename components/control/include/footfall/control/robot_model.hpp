// The biped's kinematic and mass parameters as docs/robot_model.md fixes them. The
// controller needs no MuJoCo: leg IK, FK and the whole-body CoM come from these numbers.
#pragma once

#include <Eigen/Core>
#include <string>

#include "footfall/control/types.hpp"

namespace footfall::control {

/// Lengths (m), masses (kg) and joint limits (rad) of docs/robot_model.md. Every default is
/// the document's value; a real robot overrides them from its own model.
struct RobotModel {
  double hip_offset_y = 0.10;      ///< hip centre at (0, +-hip_offset_y, 0) in the pelvis frame, m
  double thigh_length = 0.40;      ///< hip centre to knee, m
  double shank_length = 0.40;      ///< knee to ankle centre, m
  double ankle_height = 0.05;      ///< ankle centre above the sole, m

  double pelvis_mass = 26.0;       ///< pelvis and torso, kg
  double pelvis_com_z = 0.10;      ///< torso CoM above the pelvis origin, m
  double hip_yaw_link_mass = 0.3;  ///< kg, CoM taken at the hip centre
  double hip_roll_link_mass = 0.3; ///< kg, CoM taken at the hip centre
  double thigh_mass = 2.0;         ///< kg, CoM taken mid-thigh
  double shank_mass = 1.2;         ///< kg, CoM taken mid-shank
  double ankle_link_mass = 0.2;    ///< kg, CoM taken at the ankle centre
  double foot_mass = 0.6;          ///< kg, CoM taken at the foot box centre
  double foot_com_below_ankle = 0.035;  ///< box 0.03 m thick, sole 0.05 m below the ankle, m
  double foot_length = 0.22;       ///< sole x extent, m
  double foot_width = 0.12;        ///< sole y extent, m

  /// Joint limits, one leg, robot_model.md order (hip yaw, roll, pitch, knee, ankle pitch,
  /// roll), rad.
  LegJoints q_min = (LegJoints() << -0.8, -0.6, -1.8, 0.0, -1.2, -0.6).finished();
  LegJoints q_max = (LegJoints() << 0.8, 0.6, 1.0, 2.4, 1.0, 0.6).finished();

  /// Standing pose of one leg: knee 0.915 rad, hip and ankle pitch -0.4575 rad.
  LegJoints q_stand = (LegJoints() << 0.0, 0.0, -0.4575, 0.915, -0.4575, 0.0).finished();

  double TotalMass() const {
    return pelvis_mass + 2.0 * (hip_yaw_link_mass + hip_roll_link_mass + thigh_mass +
                                shank_mass + ankle_link_mass + foot_mass);
  }
  /// Hip centre in the pelvis frame.
  Eigen::Vector3d HipOffset(Side side) const {
    return {0.0, side == Side::kLeft ? hip_offset_y : -hip_offset_y, 0.0};
  }
  /// Empty when valid, else a reason naming the field and value.
  std::string Validate() const;
};

}  // namespace footfall::control
