// A fake robot for the controller tests: perfect joint servos on the controller's own mass
// model, feet fixed where the Step Data Buffer put them, and F/T readings synthesised from
// the cart-table ZMP p = c - (z_c / g) c'' of the CoM the joints produce. No MuJoCo.
#pragma once

#include <algorithm>

#include "footfall/control/com_model.hpp"
#include "footfall/control/state_estimator.hpp"
#include "footfall/control/walking_controller.hpp"

namespace footfall::control::testing {

class FakeLipmRobot {
 public:
  explicit FakeLipmRobot(const RobotModel& model = RobotModel(), double dt = 0.002,
                         double com_height = 0.70)
      : model_(model), com_model_(model), dt_(dt), zc_(com_height) {
    for (int i = 0; i < kNumJoints; ++i) q_[i] = model.q_stand[i % 6];
    for (Wrench& w : wrench_) w.force.z() = 0.5 * model.TotalMass() * 9.81;
  }

  /// Sensor readings for the current joint angles. `support` and `soles` say which feet are
  /// down and where (from the controller's buffer, or the standing pose at start).
  SensorInput Read() const {
    SensorInput in;
    in.q = q_;
    in.dq = dq_;
    for (int i = 0; i < 2; ++i) in.wrench[i] = wrench_[i];
    return in;
  }

  /// Applies the targets (perfect servos) and recomputes the contact wrenches for the new
  /// state, given where the support feet are.
  void Apply(const JointTargets& t, const bool support[2], const FootPose soles[2]) {
    JointVector q;
    for (int i = 0; i < kNumJoints; ++i) q[i] = t.position[i];
    dq_ = (q - q_) / dt_;
    q_ = q;
    // Pelvis from the support feet (flat, on their soles), then the CoM.
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
    int n = 0;
    for (int i = 0; i < 2; ++i) {
      if (!support[i]) continue;
      const LegPoints p = com_model_.ik().Forward(static_cast<Side>(i), q_.segment<6>(6 * i),
                                                  Eigen::Vector3d::Zero(), R);
      pelvis += soles[i].position - p.sole;
      ++n;
    }
    pelvis /= std::max(n, 1);
    const Eigen::Vector3d c = com_model_.Com(pelvis, R, q_.segment<6>(0), q_.segment<6>(6));
    if (count_ >= 2) {
      acc_ = (c - 2.0 * c1_ + c2_) / (dt_ * dt_);
    }
    c2_ = c1_;
    c1_ = c;
    ++count_;
    com_ = c;
    const double fz_total = model_.TotalMass() * (9.81 + acc_.z());
    zmp_ = c.head<2>() - (zc_ / 9.81) * acc_.head<2>();
    // Split the force so the feet's CoPs combine to the ZMP.
    double alpha = support[0] ? 1.0 : 0.0;
    if (support[0] && support[1]) {
      const Eigen::Vector2d l = soles[0].position.head<2>(), r = soles[1].position.head<2>();
      alpha = std::clamp((zmp_ - r).dot(l - r) / (l - r).squaredNorm(), 0.0, 1.0);
    }
    const Eigen::Vector2d base = alpha * soles[0].position.head<2>() + (1 - alpha) * soles[1].position.head<2>();
    const Eigen::Vector2d offset = zmp_ - base;
    for (int i = 0; i < 2; ++i) {
      const double share = i == 0 ? alpha : 1.0 - alpha;
      wrench_[i] = Wrench();
      if (!support[i] || share <= 0.0) continue;
      const double fz = share * fz_total;
      // CoP relative to the sole centre in foot axes (yaw).
      const Eigen::Vector2d local = Eigen::Rotation2Dd(soles[i].yaw).inverse() * offset;
      wrench_[i].force = Eigen::Vector3d(0, 0, fz);
      wrench_[i].torque = Eigen::Vector3d(local.y() * fz, -local.x() * fz, 0);
    }
  }

  const Eigen::Vector3d& com() const { return com_; }
  const Eigen::Vector2d& zmp() const { return zmp_; }

 private:
  RobotModel model_;
  CenterOfMassModel com_model_;
  double dt_, zc_;
  JointVector q_ = JointVector::Zero(), dq_ = JointVector::Zero();
  Wrench wrench_[2];
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero(), c1_ = Eigen::Vector3d::Zero(),
                  c2_ = Eigen::Vector3d::Zero(), acc_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d zmp_ = Eigen::Vector2d::Zero();
  int count_ = 0;
};

}  // namespace footfall::control::testing
