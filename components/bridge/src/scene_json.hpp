// The JSON shapes of Foxglove's SceneUpdate pieces that scene_update.cpp (maps, plans) and
// robot_scene.cpp (the robot's links) both write: times as {sec, nsec}, vectors, colours,
// an empty SceneEntity with every field the schema requires. Private to the bridge.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall_msgs/types.hpp"

namespace footfall::bridge::scene_json {

using nlohmann::json;

inline json Time(const builtin_interfaces::msg::Time& t) {
  return {{"sec", t.sec() < 0 ? 0 : t.sec()}, {"nsec", t.nanosec()}};  // the schema's time has sec >= 0
}
inline json Color(double r, double g, double b, double a) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
inline json Vec(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }
inline json Vec(const Eigen::Vector3d& v) { return Vec(v.x(), v.y(), v.z()); }
inline json Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return {{"position", Vec(p)}, {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}

/// An entity of `id` in `frame` at `stamp` with no primitives, never expiring.
inline json Entity(const std::string& id, const std::string& frame, const builtin_interfaces::msg::Time& stamp,
                   bool frame_locked = false) {
  return {{"timestamp", Time(stamp)}, {"frame_id", frame},    {"id", id},       {"lifetime", {{"sec", 0}, {"nsec", 0}}},
          {"frame_locked", frame_locked}, {"metadata", json::array()}, {"arrows", json::array()}, {"cubes", json::array()},
          {"spheres", json::array()}, {"cylinders", json::array()}, {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},   {"models", json::array()}};
}

inline json KeyValue(const std::string& k, const std::string& v) { return {{"key", k}, {"value", v}}; }

}  // namespace footfall::bridge::scene_json
