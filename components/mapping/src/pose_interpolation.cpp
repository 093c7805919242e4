#include "footfall/mapping/pose_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace footfall::mapping {

Eigen::Isometry3d InterpolatePose(const StampedPose& a, const StampedPose& b, double t) {
  const double span = b.stamp_s - a.stamp_s;
  if (!(span > 0.0)) return a.pose;
  const double alpha = std::clamp((t - a.stamp_s) / span, 0.0, 1.0);
  const Eigen::Quaterniond qa(a.pose.linear()), qb(b.pose.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(alpha, qb).toRotationMatrix();
  out.translation() = (1.0 - alpha) * a.pose.translation() + alpha * b.pose.translation();
  return out;
}

Eigen::Isometry3d ExtrapolatePose(const StampedPose& a, const StampedPose& b, double t) {
  const double span = b.stamp_s - a.stamp_s;
  if (!(span > 0.0)) return b.pose;
  const double alpha = (t - a.stamp_s) / span;
  const Eigen::Quaterniond qa(a.pose.linear()), qb(b.pose.linear());
  // The rotation from a to b, scaled by alpha about its own axis (slerp's formula past 1).
  const Eigen::AngleAxisd d(qa.inverse() * qb);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = (qa * Eigen::Quaterniond(Eigen::AngleAxisd(alpha * d.angle(), d.axis()))).toRotationMatrix();
  out.translation() = a.pose.translation() + alpha * (b.pose.translation() - a.pose.translation());
  return out;
}

PoseLookup LookupPose(const StampedPose& a, const StampedPose& b, double t, double tolerance_s) {
  PoseLookup r;
  std::ostringstream why;
  if (!(b.stamp_s >= a.stamp_s)) {
    why << "pose samples out of order: " << a.stamp_s << " s after " << b.stamp_s << " s";
  } else if (t < a.stamp_s) {
    r.gap_s = a.stamp_s - t;
    if (r.gap_s <= tolerance_s) {
      r.ok = true;
      r.pose = a.pose;
    } else {
      why << "no pose within " << tolerance_s << " s of " << t << " s (oldest " << a.stamp_s << " s)";
    }
  } else if (t > b.stamp_s) {
    r.gap_s = t - b.stamp_s;
    if (r.gap_s <= tolerance_s) {
      r.ok = true;
      r.pose = b.pose;
    } else {
      why << "no pose within " << tolerance_s << " s of " << t << " s (newest " << b.stamp_s << " s)";
    }
  } else {
    r.gap_s = std::min(t - a.stamp_s, b.stamp_s - t);
    if (b.stamp_s - a.stamp_s <= 2.0 * tolerance_s) {
      r.ok = true;
      r.pose = InterpolatePose(a, b, t);
    } else {
      why << "pose gap " << (b.stamp_s - a.stamp_s) << " s around " << t << " s exceeds 2 x "
          << tolerance_s << " s";
    }
  }
  r.reason = why.str();
  return r;
}

PoseBuffer::PoseBuffer(std::size_t capacity) {
  if (capacity < 2) throw std::invalid_argument("PoseBuffer: capacity = " + std::to_string(capacity) + " must be >= 2");
  ring_.resize(capacity);
}

const StampedPose& PoseBuffer::At(std::size_t i) const {
  return ring_[(head_ + ring_.size() - size_ + i) % ring_.size()];
}

bool PoseBuffer::Push(const StampedPose& p) {
  if (!std::isfinite(p.stamp_s)) return false;
  if (size_ > 0 && !(p.stamp_s > At(size_ - 1).stamp_s)) return false;
  ring_[head_] = p;
  head_ = (head_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
  return true;
}

PoseLookup PoseBuffer::Lookup(double t, double tolerance_s) const {
  if (size_ == 0) {
    PoseLookup r;
    r.reason = "no pose received yet";
    return r;
  }
  if (size_ == 1) return LookupPose(At(0), At(0), t, tolerance_s);
  // Binary search for the first sample after t.
  std::size_t lo = 0, hi = size_;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (At(mid).stamp_s <= t)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == 0) return LookupPose(At(0), At(1), t, tolerance_s);
  if (lo == size_) return LookupPose(At(size_ - 2), At(size_ - 1), t, tolerance_s);
  return LookupPose(At(lo - 1), At(lo), t, tolerance_s);
}

double PoseBuffer::newest_stamp() const { return size_ == 0 ? -std::numeric_limits<double>::infinity() : At(size_ - 1).stamp_s; }

PoseLookup PoseBuffer::LookupAhead(double t, double tolerance_s, double max_ahead_s, double velocity_baseline_s) const {
  if (size_ < 2 || !(t > At(size_ - 1).stamp_s) || t - At(size_ - 1).stamp_s > max_ahead_s) return Lookup(t, tolerance_s);
  const StampedPose& b = At(size_ - 1);
  std::size_t ia = size_ - 2;  // walk back to the baseline: the noise is divided by the span
  while (ia > 0 && b.stamp_s - At(ia).stamp_s < velocity_baseline_s) --ia;
  const StampedPose& a = At(ia);
  if (b.stamp_s - a.stamp_s > 2.0 * tolerance_s + velocity_baseline_s) return Lookup(t, tolerance_s);  // too sparse to know the velocity
  PoseLookup r;
  r.ok = true;
  r.gap_s = t - b.stamp_s;
  r.pose = ExtrapolatePose(a, b, t);
  return r;
}

Eigen::Isometry3d LevelledFrame(const Eigen::Isometry3d& world_T_base) {
  const Eigen::Vector3d x = world_T_base.linear().col(0);
  // Yaw of the base's x axis; if it points straight up or down, use its y axis instead.
  double yaw = std::atan2(x.y(), x.x());
  if (std::hypot(x.x(), x.y()) < 1e-6) {
    const Eigen::Vector3d y = world_T_base.linear().col(1);
    yaw = std::atan2(y.y(), y.x()) - M_PI / 2;
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = world_T_base.translation();
  return out;
}

Eigen::Isometry3d OpticalInLevelledBase(const Eigen::Isometry3d& world_T_base,
                                        const Eigen::Isometry3d& base_T_optical) {
  return LevelledFrame(world_T_base).inverse() * world_T_base * base_T_optical;
}

}  // namespace footfall::mapping
