#include "footfall/control/leg_ik.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::control {
namespace {

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

LegIk::LegIk(const RobotModel& model) : model_(model) {}

IkResult LegIk::Solve(Side side, const Eigen::Vector3d& pelvis,
                      const Eigen::Matrix3d& pelvis_rotation, const Eigen::Vector3d& sole,
                      const Eigen::Matrix3d& foot_rotation) const {
  IkResult out;
  const double A = model_.thigh_length;
  const double B = model_.shank_length;
  const Eigen::Vector3d p1 = pelvis + pelvis_rotation * model_.HipOffset(side);
  const Eigen::Vector3d p7 = sole + foot_rotation * Eigen::Vector3d(0.0, 0.0, model_.ankle_height);
  const Eigen::Vector3d r = foot_rotation.transpose() * (p1 - p7);
  const double C = std::max(r.norm(), 1e-9);

  // Knee from the law of cosines. Beyond the stretched leg (c > 1) the target is
  // unreachable: give the straight leg aimed at it so the command stays continuous.
  const double c = (C * C - A * A - B * B) / (2.0 * A * B);
  double knee;
  if (c >= 1.0) {
    knee = 0.0;
    out.overreach = C - (A + B);
    if (out.overreach > 1e-9) out.status = IkStatus::kUnreachable;
  } else if (c <= -1.0) {
    knee = M_PI;
    out.status = IkStatus::kUnreachable;
  } else {
    knee = std::acos(c);
  }
  const double pitch_offset = std::asin(std::clamp(A * std::sin(M_PI - knee) / C, -1.0, 1.0));
  double ankle_roll = std::atan2(r.y(), r.z());
  if (ankle_roll > M_PI / 2) ankle_roll -= M_PI;
  if (ankle_roll < -M_PI / 2) ankle_roll += M_PI;
  const double sign_z = r.z() >= 0.0 ? 1.0 : -1.0;
  const double ankle_pitch =
      -std::atan2(r.x(), sign_z * std::sqrt(r.y() * r.y() + r.z() * r.z())) - pitch_offset;

  const Eigen::Matrix3d R =
      pelvis_rotation.transpose() * foot_rotation * Rx(-ankle_roll) * Ry(-ankle_pitch - knee);
  const double hip_yaw = std::atan2(-R(0, 1), R(1, 1));
  const double cz = std::cos(hip_yaw), sz = std::sin(hip_yaw);
  const double hip_roll = std::atan2(R(2, 1), -R(0, 1) * sz + R(1, 1) * cz);
  const double hip_pitch = std::atan2(-R(2, 0), R(2, 2));

  out.q << hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll;
  for (int i = 0; i < kJointsPerLeg; ++i) {
    const double clamped = std::clamp(out.q[i], model_.q_min[i], model_.q_max[i]);
    if (clamped != out.q[i]) {
      // A stretched knee at exactly 0 is on the limit, not beyond it.
      if (std::abs(clamped - out.q[i]) > 1e-9 && out.limited_joint < 0) {
        out.limited_joint = i;
        if (out.status == IkStatus::kOk) out.status = IkStatus::kJointLimit;
      }
      out.q[i] = clamped;
    }
  }
  return out;
}

LegPoints LegIk::Forward(Side side, const LegJoints& q, const Eigen::Vector3d& pelvis,
                         const Eigen::Matrix3d& pelvis_rotation) const {
  LegPoints p;
  p.hip = pelvis + pelvis_rotation * model_.HipOffset(side);
  const Eigen::Matrix3d R_thigh = pelvis_rotation * Rz(q[0]) * Rx(q[1]) * Ry(q[2]);
  p.knee = p.hip + R_thigh * Eigen::Vector3d(0.0, 0.0, -model_.thigh_length);
  const Eigen::Matrix3d R_shank = R_thigh * Ry(q[3]);
  p.ankle = p.knee + R_shank * Eigen::Vector3d(0.0, 0.0, -model_.shank_length);
  p.foot_rotation = R_shank * Ry(q[4]) * Rx(q[5]);
  p.sole = p.ankle + p.foot_rotation * Eigen::Vector3d(0.0, 0.0, -model_.ankle_height);
  return p;
}

}  // namespace footfall::control
