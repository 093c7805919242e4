// A visual-inertial odometry stand-in (the paper's Intel T265, Sec. III: 200 Hz): the true
// pose of a frame on the robot (pelvis or camera) as odometry reports it, with white noise
// on every sample and a random-walk drift that grows with time.
//
// Model, per sample k at time t_k (dt = t_k - t_{k-1}):
//   drift translation  b_k = b_{k-1} + sqrt(dt) * position_random_walk * n3
//   drift yaw          y_k = y_{k-1} + sqrt(dt) * yaw_random_walk * n1
//   reported pose      T_k = Drift(b_k, y_k) * T_true * Noise
// where Drift rotates by y_k about the world z (at the start pose's position) and then
// translates by b_k, and Noise is a small rotation (orientation_noise_rad per axis) and a
// translation (position_noise_m per axis), n are standard normals. Roll and pitch do not
// drift: an IMU keeps them against gravity, as on the T265. The odometry frame is the world
// frame at the first sample (the drift starts at zero).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

namespace footfall::sim {

struct VioOptions {
  double rate_hz = 200.0;                ///< sample rate, Hz, > 0 (for the component's timer)
  double position_noise_m = 0.001;       ///< white noise sd per axis, m, >= 0
  double orientation_noise_rad = 0.001;  ///< white noise sd per axis, rad, >= 0
  double position_random_walk = 0.002;   ///< drift, m / sqrt(s) per axis, >= 0
  double yaw_random_walk = 0.001;        ///< drift, rad / sqrt(s), >= 0
  std::uint64_t seed = 1;

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

class VioModel {
 public:
  explicit VioModel(const VioOptions& options = {});

  /// The reported pose for the true pose `world_T_frame` at `time_s` (non-decreasing;
  /// a repeated time adds noise but no drift). Never allocates.
  Eigen::Isometry3d Update(double time_s, const Eigen::Isometry3d& world_T_frame);

  /// Restarts from zero drift with `seed`.
  void Reset(std::uint64_t seed);

  const Eigen::Vector3d& drift_translation() const { return drift_t_; }
  double drift_yaw() const { return drift_yaw_; }
  const VioOptions& options() const { return options_; }

 private:
  double Normal();

  VioOptions options_;
  std::mt19937_64 rng_;
  bool started_ = false;
  double last_t_ = 0;
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d drift_t_ = Eigen::Vector3d::Zero();
  double drift_yaw_ = 0;
};

}  // namespace footfall::sim
