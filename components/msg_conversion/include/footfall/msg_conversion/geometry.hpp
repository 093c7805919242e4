// Conversions between the IDL types and Eigen / seconds, for the component adapters.
// Cores never see message types; adapters convert with these and nothing else.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

#include "footfall_msgs/types.hpp"

namespace footfall::msg_conversion {

inline builtin_interfaces::msg::Time ToTimeMsg(double seconds) {
  builtin_interfaces::msg::Time t;
  const double s = std::floor(seconds);
  t.sec(static_cast<std::int32_t>(s));
  t.nanosec(static_cast<std::uint32_t>(std::llround((seconds - s) * 1e9) % 1000000000LL));
  return t;
}
inline double FromTimeMsg(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + static_cast<double>(t.nanosec()) * 1e-9;
}

inline geometry_msgs::msg::Vector3 ToVector3Msg(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}
inline Eigen::Vector3d FromMsg(const geometry_msgs::msg::Vector3& m) { return {m.x(), m.y(), m.z()}; }

inline geometry_msgs::msg::Point ToPointMsg(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Point m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}
inline Eigen::Vector3d FromMsg(const geometry_msgs::msg::Point& m) { return {m.x(), m.y(), m.z()}; }

inline geometry_msgs::msg::Quaternion ToQuaternionMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::msg::Quaternion m;
  m.x(q.x());
  m.y(q.y());
  m.z(q.z());
  m.w(q.w());
  return m;
}
inline Eigen::Quaterniond FromMsg(const geometry_msgs::msg::Quaternion& m) {
  return Eigen::Quaterniond(m.w(), m.x(), m.y(), m.z());
}

inline geometry_msgs::msg::Pose ToPoseMsg(const Eigen::Isometry3d& T) {
  geometry_msgs::msg::Pose m;
  m.position(ToPointMsg(T.translation()));
  m.orientation(ToQuaternionMsg(Eigen::Quaterniond(T.rotation())));
  return m;
}
inline Eigen::Isometry3d FromMsg(const geometry_msgs::msg::Pose& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = FromMsg(m.orientation()).normalized().toRotationMatrix();
  T.translation() = FromMsg(m.position());
  return T;
}

inline bool IsFinite(const geometry_msgs::msg::Point& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}
/// Finite, and the quaternion within 1e-3 of unit length.
inline bool IsValid(const geometry_msgs::msg::Pose& m) {
  const auto& q = m.orientation();
  const double n = q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w();
  return IsFinite(m.position()) && std::isfinite(n) && std::abs(n - 1.0) < 2e-3;
}

}  // namespace footfall::msg_conversion
