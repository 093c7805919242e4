// Analytic inverse and forward kinematics of one 6-DOF leg.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "footfall/control/robot_model.hpp"
#include "footfall/control/types.hpp"

namespace footfall::control {

/// Positions of one leg's points, for the mass model and the state estimate, in whatever
/// frame the pelvis pose was given in.
struct LegPoints {
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();    ///< hip joint centre
  Eigen::Vector3d knee = Eigen::Vector3d::Zero();
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();  ///< ankle joint centre (F/T site)
  Eigen::Vector3d sole = Eigen::Vector3d::Zero();   ///< sole centre, ankle_height below the ankle
  Eigen::Matrix3d foot_rotation = Eigen::Matrix3d::Identity();
};

enum class IkStatus : std::uint8_t {
  kOk = 0,
  kUnreachable = 1,  ///< the ankle is farther from the hip than the stretched leg
  kJointLimit = 2,   ///< a solution exists but a joint was clamped to its limit
};

struct IkResult {
  IkStatus status = IkStatus::kOk;
  LegJoints q = LegJoints::Zero();  ///< the solution, clamped to the joint limits
  int limited_joint = -1;           ///< first joint (0..5) clamped, -1 if none
  double overreach = 0.0;           ///< how far beyond the stretched leg the target lies, m
  bool ok() const { return status == IkStatus::kOk; }
};

/// Closed-form 6-DOF leg kinematics (Kajita et al., "Introduction to Humanoid Robotics",
/// Sec. 2.5.3, the analytic IK for a z-x-y hip, y knee, y-x ankle leg). The three hip axes
/// intersect at the hip centre and the two ankle axes at the ankle centre
/// (docs/robot_model.md), so with
///   p1 = p_pelvis + R_pelvis h_side            (hip centre)
///   p7 = p_sole + R_foot (0, 0, ankle_height)  (ankle centre)
///   r  = R_foot^T (p1 - p7),  C = |r|,  A = thigh, B = shank
/// the knee is  q3 = acos((C^2 - A^2 - B^2) / (2AB))  (law of cosines; positive bends the
/// knee, foot moving backward), the ankle roll q5 = atan2(r_y, r_z), the ankle pitch
/// q4 = -atan2(r_x, sgn(r_z) sqrt(r_y^2 + r_z^2)) - asin(A sin(pi - q3) / C), and the hip
/// angles come from R = R_pelvis^T R_foot Rx(-q5) Ry(-q4 - q3) = Rz(q0) Rx(q1) Ry(q2):
///   q0 = atan2(-R01, R11), q1 = atan2(R21, -R01 sin q0 + R11 cos q0), q2 = atan2(-R20, R22).
/// Indices are robot_model.md's (0 hip yaw .. 5 ankle roll). No allocation; no throw.
class LegIk {
 public:
  explicit LegIk(const RobotModel& model = RobotModel());

  /// Joint angles that put `side`'s sole centre at `sole` with orientation `foot_rotation`,
  /// the pelvis being at `pelvis` with orientation `pelvis_rotation` (same frame).
  /// Unreachable targets give the stretched leg pointing at the target (kUnreachable);
  /// angles outside the limits are clamped (kJointLimit).
  IkResult Solve(Side side, const Eigen::Vector3d& pelvis, const Eigen::Matrix3d& pelvis_rotation,
                 const Eigen::Vector3d& sole, const Eigen::Matrix3d& foot_rotation) const;

  /// Forward kinematics: the leg's points for joint angles `q`, pelvis pose given.
  LegPoints Forward(Side side, const LegJoints& q, const Eigen::Vector3d& pelvis,
                    const Eigen::Matrix3d& pelvis_rotation) const;

  const RobotModel& model() const { return model_; }

 private:
  RobotModel model_;
};

}  // namespace footfall::control
