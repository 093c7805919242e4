// The camera pose at a depth frame's stamp, from the 200 Hz VIO stream (issue 4: "the VIO
// pose nearest its stamp (interpolated; frames without a pose inside a tolerance are
// dropped and counted)"), and the levelled base frame the map lives in (DESIGN.md, Frames).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace footfall::mapping {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// Translation linear, rotation slerp, at alpha = (t - a.stamp) / (b.stamp - a.stamp)
/// clamped to [0, 1] (no extrapolation). Equal stamps give a.
Eigen::Isometry3d InterpolatePose(const StampedPose& a, const StampedPose& b, double t);
/// The same without the clamp: t past b carries the motion from a to b on (constant
/// velocity). Equal stamps give b.
Eigen::Isometry3d ExtrapolatePose(const StampedPose& a, const StampedPose& b, double t);

struct PoseLookup {
  bool ok = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double gap_s = 0.0;   ///< distance from t to the nearest sample used, s
  std::string reason;   ///< why not ok
};

/// The pose at t from two samples with a.stamp <= b.stamp. ok when t lies in [a, b] and
/// b - a <= 2 tolerance_s (every point of the bracket is within tolerance of a sample), or
/// when t lies outside [a, b] by at most tolerance_s (then the nearer sample is held).
PoseLookup LookupPose(const StampedPose& a, const StampedPose& b, double t, double tolerance_s);

/// A ring of the latest poses (VIO at 200 Hz: the default 400 hold 2 s).
class PoseBuffer {
 public:
  /// @throws std::invalid_argument if capacity < 2.
  explicit PoseBuffer(std::size_t capacity = 400);
  /// Appends; a stamp not after the newest is ignored and returns false.
  bool Push(const StampedPose& p);
  /// LookupPose over the bracketing pair; not ok (with a reason) when empty or t is outside
  /// the buffered span by more than tolerance_s.
  PoseLookup Lookup(double t, double tolerance_s) const;
  /// As Lookup, except for a t after the newest sample by at most max_ahead_s: the pose is
  /// then carried forward at constant velocity (translation and rotation), not held. The
  /// velocity is that from the newest sample at least velocity_baseline_s older than the
  /// newest (or the oldest held) to the newest: from two adjacent 200 Hz samples the VIO's
  /// white noise is multiplied by about 4 when carried 12 ms ahead, which cost 4 of 20
  /// lock-step stepping-stone trials (missteps and a fall; docs/planning.md). Needs the two
  /// samples no more than 2 tolerance_s + velocity_baseline_s apart.
  PoseLookup LookupAhead(double t, double tolerance_s, double max_ahead_s, double velocity_baseline_s = 0.05) const;
  /// The newest stamp (-inf when empty).
  double newest_stamp() const;
  std::size_t size() const { return size_; }
  void Clear() { size_ = 0; head_ = 0; }

 private:
  const StampedPose& At(std::size_t i) const;  // 0 = oldest
  std::vector<StampedPose> ring_;
  std::size_t head_ = 0;  // next write
  std::size_t size_ = 0;
};

/// The levelled base frame of a base pose: same origin, yaw only (gravity-aligned z).
Eigen::Isometry3d LevelledFrame(const Eigen::Isometry3d& world_T_base);

/// The optical frame in the levelled base frame, the input TerrainMapper::Process wants:
/// LevelledFrame(world_T_base)^-1 * world_T_base * base_T_optical.
Eigen::Isometry3d OpticalInLevelledBase(const Eigen::Isometry3d& world_T_base,
                                        const Eigen::Isometry3d& base_T_optical);

}  // namespace footfall::mapping
