#include "footfall/control/com_model.hpp"

namespace footfall::control {

CenterOfMassModel::CenterOfMassModel(const RobotModel& model)
    : model_(model), ik_(model), total_mass_(model.TotalMass()) {}

Eigen::Vector3d CenterOfMassModel::LegMoment(const LegPoints& p) const {
  const RobotModel& m = model_;
  Eigen::Vector3d s = (m.hip_yaw_link_mass + m.hip_roll_link_mass) * p.hip;
  s += m.thigh_mass * 0.5 * (p.hip + p.knee);
  s += m.shank_mass * 0.5 * (p.knee + p.ankle);
  s += m.ankle_link_mass * p.ankle;
  s += m.foot_mass * (p.ankle + p.foot_rotation * Eigen::Vector3d(0, 0, -m.foot_com_below_ankle));
  return s;
}

Eigen::Vector3d CenterOfMassModel::Com(const Eigen::Vector3d& pelvis,
                                       const Eigen::Matrix3d& pelvis_rotation,
                                       const LegJoints& q_left, const LegJoints& q_right) const {
  Eigen::Vector3d s =
      model_.pelvis_mass * (pelvis + pelvis_rotation * Eigen::Vector3d(0, 0, model_.pelvis_com_z));
  s += LegMoment(ik_.Forward(Side::kLeft, q_left, pelvis, pelvis_rotation));
  s += LegMoment(ik_.Forward(Side::kRight, q_right, pelvis, pelvis_rotation));
  return s / total_mass_;
}

PelvisSolution CenterOfMassModel::SolvePelvis(
    const Eigen::Vector3d& com_target, const Eigen::Matrix3d& pelvis_rotation,
    const Eigen::Vector3d& left_sole, const Eigen::Matrix3d& left_rot,
    const Eigen::Vector3d& right_sole, const Eigen::Matrix3d& right_rot,
    const Eigen::Vector3d& pelvis_guess, int iterations) const {
  PelvisSolution s;
  s.pelvis = pelvis_guess;
  for (int it = 0; it <= iterations; ++it) {
    s.ik_left = ik_.Solve(Side::kLeft, s.pelvis, pelvis_rotation, left_sole, left_rot);
    s.ik_right = ik_.Solve(Side::kRight, s.pelvis, pelvis_rotation, right_sole, right_rot);
    s.com = Com(s.pelvis, pelvis_rotation, s.ik_left.q, s.ik_right.q);
    const Eigen::Vector3d err = com_target - s.com;
    s.residual = err.norm();
    if (it == iterations) break;
    s.pelvis += err;
  }
  s.q_left = s.ik_left.q;
  s.q_right = s.ik_right.q;
  return s;
}

}  // namespace footfall::control
