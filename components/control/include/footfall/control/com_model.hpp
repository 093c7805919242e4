// Whole-body centre of mass from a lumped mass model, and the pelvis position that puts it
// on its reference.
#pragma once

#include <Eigen/Core>

#include "footfall/control/leg_ik.hpp"
#include "footfall/control/robot_model.hpp"

namespace footfall::control {

/// Result of the pelvis-position fix.
struct PelvisSolution {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  ///< pelvis origin, world, m
  LegJoints q_left = LegJoints::Zero();
  LegJoints q_right = LegJoints::Zero();
  IkResult ik_left, ik_right;                        ///< the last iteration's IK results
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     ///< model CoM at the solution, m
  double residual = 0.0;                             ///< |com - target|, m
};

/// Lumped mass model of docs/robot_model.md: the torso at pelvis_com_z above the pelvis
/// origin, hip links at the hip centre, thigh and shank masses at their midpoints, ankle
/// link at the ankle centre, foot at the box centre:
///   c = (1/M) sum_i m_i p_i(p_pelvis, R_pelvis, q).
/// The pelvis fix: the cart-table model gives a CoM reference c*, but the body is moved by
/// its pelvis and the legs carry a quarter of the mass, so the pelvis is found by the
/// fixed-point iteration  p <- p + (c* - c(p, IK(p)))  (Kajita's book, Sec. 4.4.3 uses the
/// same resolved-momentum idea; SIM-NOTES: 2 to 3 iterations converge to < 0.1 mm).
/// No allocation, no throw.
class CenterOfMassModel {
 public:
  explicit CenterOfMassModel(const RobotModel& model = RobotModel());

  /// Whole-body CoM for a pelvis pose and both legs' angles.
  Eigen::Vector3d Com(const Eigen::Vector3d& pelvis, const Eigen::Matrix3d& pelvis_rotation,
                      const LegJoints& q_left, const LegJoints& q_right) const;

  /// The pelvis position (orientation given) whose IK puts the CoM at `com_target` with
  /// both soles at their targets. `pelvis_guess` seeds the iteration (last tick's value).
  PelvisSolution SolvePelvis(const Eigen::Vector3d& com_target,
                             const Eigen::Matrix3d& pelvis_rotation,
                             const Eigen::Vector3d& left_sole, const Eigen::Matrix3d& left_rot,
                             const Eigen::Vector3d& right_sole, const Eigen::Matrix3d& right_rot,
                             const Eigen::Vector3d& pelvis_guess, int iterations = 3) const;

  const LegIk& ik() const { return ik_; }

 private:
  Eigen::Vector3d LegMoment(const LegPoints& p) const;  // sum m_i p_i over one leg
  RobotModel model_;
  LegIk ik_;
  double leg_mass_ = 0.0;
  double total_mass_ = 0.0;
};

}  // namespace footfall::control
