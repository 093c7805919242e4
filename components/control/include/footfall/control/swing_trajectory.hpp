// The swing foot's path: lift, clearance over the terrain between the footholds, landing.
#pragma once

#include <Eigen/Core>
#include <string>

#include "footfall/control/quintic.hpp"
#include "footfall/control/types.hpp"

namespace footfall::control {

/// Shape of the swing. Defaults: SIM-NOTES' values that walked.
struct SwingOptions {
  double horizontal_begin = 0.1;  ///< fraction of single support when the foot starts moving
  double horizontal_end = 0.9;    ///< fraction when it is above the landing point
  double apex_fraction = 0.5;     ///< fraction when the foot is at its apex
  double min_retarget_time_s = 0.05;  ///< least time a regenerated horizontal segment gets, s
  std::string Validate() const;
};

/// Sampled state of the swing foot.
struct SwingState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< sole centre, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2
  double yaw = 0.0, yaw_rate = 0.0;                        ///< rad, rad/s
};

/// Swing-foot trajectory over single support [t_s, t_s + T] made of quintic segments
/// (quintic.hpp), each coordinate C^2:
///  - horizontal x, y and yaw: at rest until t_s + b T, one quintic to the landing pose at
///    t_s + e T, at rest after (b, e = horizontal_begin, horizontal_end), so the foot lifts
///    and lands vertically;
///  - vertical z: a quintic up to the apex z_a = max(z_0, z_1, z_terrain) + h at
///    t_s + a T, another down to z_1 at t_s + T, zero velocity and acceleration at lift-off,
///    apex and touchdown (h: the step's swing_height, clearance over the higher foothold or
///    the terrain between them).
/// Retarget (paper Sec. VI-A, landing change mid-swing): every segment not yet finished is
/// regenerated from the commanded position, velocity and acceleration at t_now to the new
/// end points, so the trajectory stays continuous in all three; the horizontal segment ends
/// at max(t_s + e T, t_now + min_retarget_time_s), never after touchdown.
/// No allocation, no throw.
class SwingTrajectory {
 public:
  explicit SwingTrajectory(const SwingOptions& options = SwingOptions());

  /// A new swing from `from` to `to` starting at t_start, lasting duration (single support).
  void Start(const FootPose& from, const FootPose& to, double t_start, double duration,
             double swing_height, double terrain_max_z);
  /// Moves the landing to `to` at t_now, keeping the state continuous.
  void Retarget(const FootPose& to, double swing_height, double terrain_max_z, double t_now);
  SwingState Eval(double t) const;

  const FootPose& target() const { return to_; }
  double start_time() const { return t_start_; }
  double touchdown_time() const { return t_start_ + duration_; }
  double apex_height() const { return apex_; }
  double swing_height() const { return swing_height_; }
  double terrain_max_z() const { return terrain_max_z_; }

 private:
  double Apex(const FootPose& to, double swing_height, double terrain_max_z) const;
  SwingOptions options_;
  FootPose from_, to_;
  double t_start_ = 0.0, duration_ = 0.0, apex_ = 0.0;
  double swing_height_ = 0.0, terrain_max_z_ = 0.0;
  Quintic x_, y_, yaw_, z_up_, z_down_;
};

}  // namespace footfall::control
