#include "footfall/control/state_estimator.hpp"

#include <cmath>

namespace footfall::control {

const char* SensorInput::Check() const {
  if (!q.allFinite()) return "joint positions are not finite";
  if (!dq.allFinite()) return "joint velocities are not finite";
  if (!imu_orientation.coeffs().allFinite() || std::abs(imu_orientation.norm() - 1.0) > 1e-3)
    return "IMU orientation is not a unit quaternion";
  if (!imu_angular_velocity.allFinite() || !imu_linear_acceleration.allFinite())
    return "IMU rates are not finite";
  for (const Wrench& w : wrench)
    if (!w.force.allFinite() || !w.torque.allFinite()) return "ankle wrench is not finite";
  return "";
}

StateEstimator::StateEstimator(const RobotModel& model, const StateEstimatorOptions& options)
    : model_(model), options_(options), com_model_(model) {}

void StateEstimator::Reset() {
  has_last_ = false;
  state_ = EstimatedState();
}

void StateEstimator::SolesRelative(const SensorInput& in, FootPose out[2]) const {
  const Eigen::Matrix3d R = in.imu_orientation.normalized().toRotationMatrix();
  for (int i = 0; i < 2; ++i) {
    const Side s = static_cast<Side>(i);
    const LegPoints p = com_model_.ik().Forward(s, in.q.segment<6>(6 * i), Eigen::Vector3d::Zero(), R);
    out[i].position = p.sole;
    out[i].yaw = std::atan2(p.foot_rotation(1, 0), p.foot_rotation(0, 0));
  }
}

const EstimatedState& StateEstimator::Update(const SensorInput& in, const bool support[2],
                                             const FootPose planned_soles[2]) {
  EstimatedState& st = state_;
  const Eigen::Matrix3d R = in.imu_orientation.normalized().toRotationMatrix();
  st.pelvis_rotation = R;
  st.tilt << std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  st.tilt_rate = in.imu_angular_velocity.head<2>();

  LegPoints rel[2];
  for (int i = 0; i < 2; ++i) {
    rel[i] = com_model_.ik().Forward(static_cast<Side>(i), in.q.segment<6>(6 * i),
                                     Eigen::Vector3d::Zero(), R);
    // Ground force along world z: the foot's axes rotated into the world.
    const Eigen::Vector3d f_world = rel[i].foot_rotation * in.wrench[i].force;
    st.fz[i] = f_world.z();
    st.contact[i] = st.fz[i] > options_.contact_force_n;
  }

  // Stance anchor: loaded planned-support feet weighted by their vertical force.
  double wsum = 0.0;
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    if (!support[i]) continue;
    const double w = std::max(st.fz[i], 0.0);
    acc += w * (planned_soles[i].position - rel[i].sole);
    wsum += w;
  }
  if (wsum < 1e-6) {  // airborne or unloaded: planned supports equally
    int n = 0;
    acc.setZero();
    for (int i = 0; i < 2; ++i) {
      if (!support[i]) continue;
      acc += planned_soles[i].position - rel[i].sole;
      ++n;
    }
    if (n == 0) {
      acc = planned_soles[0].position - rel[0].sole;
      n = 1;
    }
    wsum = n;
  }
  st.pelvis = acc / wsum;
  for (int i = 0; i < 2; ++i) {
    st.legs[i] = rel[i];
    st.legs[i].hip += st.pelvis;
    st.legs[i].knee += st.pelvis;
    st.legs[i].ankle += st.pelvis;
    st.legs[i].sole += st.pelvis;
  }
  st.com = com_model_.Com(st.pelvis, R, in.q.segment<6>(0), in.q.segment<6>(6));

  // CoM velocity: finite difference through a first-order low-pass.
  if (has_last_) {
    const Eigen::Vector3d raw = (st.com - last_com_) / options_.dt;
    const double a = 1.0 - std::exp(-2.0 * M_PI * options_.com_velocity_cutoff_hz * options_.dt);
    st.com_velocity += a * (raw - st.com_velocity);
  } else {
    st.com_velocity.setZero();
  }
  last_com_ = st.com;
  has_last_ = true;

  // ZMP from the ankle F/T sensors.
  double fz_sum = 0.0;
  Eigen::Vector2d zmp_acc = Eigen::Vector2d::Zero();
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    const Wrench& w = in.wrench[i];
    if (!st.contact[i] || w.force.z() <= 1e-3) continue;
    const double d = model_.ankle_height;
    const Eigen::Vector3d local(-(w.torque.y() + d * w.force.x()) / w.force.z(),
                                (w.torque.x() - d * w.force.y()) / w.force.z(), -d);
    const Eigen::Vector3d p = st.legs[i].ankle + st.legs[i].foot_rotation * local;
    zmp_acc += st.fz[i] * p.head<2>();
    fz_sum += st.fz[i];
    lowest = std::min(lowest, st.legs[i].sole.z());
  }
  st.zmp_valid = fz_sum > 1e-6;
  if (st.zmp_valid) st.zmp = zmp_acc / fz_sum;
  if (!std::isfinite(lowest)) lowest = std::min(st.legs[0].sole.z(), st.legs[1].sole.z());
  st.pelvis_height = st.pelvis.z() - lowest;
  return st;
}

}  // namespace footfall::control
