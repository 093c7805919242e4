#include "footfall/bridge/scene_update.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "scene_json.hpp"

namespace footfall::bridge {

using nlohmann::json;
using namespace scene_json;

namespace {

// The planner's default sole (PlannerOptions::foot), drawn 1 cm thick.
constexpr double kSoleLength = 0.22, kSoleWidth = 0.12, kSoleThickness = 0.01;
// Kept per request for its revisions; older requests are forgotten.
constexpr std::uint32_t kRequestsKept = 16;

json Pose(const geometry_msgs::msg::Pose& p) {
  return {{"position", Vec(p.position().x(), p.position().y(), p.position().z())},
          {"orientation",
           {{"x", p.orientation().x()}, {"y", p.orientation().y()}, {"z", p.orientation().z()}, {"w", p.orientation().w()}}}};
}

// The map's frame in the VIO's: the base pose levelled to its yaw (mapping::LevelledFrame:
// the yaw of the base's x axis; its y axis when x points straight up or down).
json LevelledPose(const geometry_msgs::msg::Pose& base) {
  const auto& q = base.orientation();
  const double xx = 1 - 2 * (q.y() * q.y() + q.z() * q.z()), xy = 2 * (q.x() * q.y() + q.w() * q.z());
  double yaw = std::atan2(xy, xx);
  if (std::hypot(xx, xy) < 1e-6) {
    const double yx = 2 * (q.x() * q.y() - q.w() * q.z()), yy = 1 - 2 * (q.x() * q.x() + q.z() * q.z());
    yaw = std::atan2(yy, yx) - M_PI / 2;
  }
  return {{"position", Vec(base.position().x(), base.position().y(), base.position().z())},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

// Deletes entity `id` if it is older than `stamp` (the new answer's; the entity to go
// carries an earlier request's stamp).
json Deletion(const std::string& id, const builtin_interfaces::msg::Time& stamp) {
  return {{"timestamp", Time(stamp)}, {"type", 0}, {"id", id}};  // 0: MATCHING_ID
}

}  // namespace

std::string SceneBuilder::OnMap(const footfall::msg::TerrainMap& map) {
  json e = Entity("terrain_regions", "vio_odom", map.header().stamp());
  const json pose = LevelledPose(map.base_pose());
  if (!map.empty()) {
    for (const auto& r : map.regions()) {
      json points = json::array();
      for (const auto& p : r.boundary()) points.push_back(Vec(p.x(), p.y(), p.z()));
      e["lines"].push_back({{"type", 1},  // LINE_LOOP: the outline closes on its first point
                            {"pose", pose},
                            {"thickness", 0.01},
                            {"scale_invariant", false},
                            {"points", points},
                            {"color", Color(0.1, 0.85, 0.3, 1.0)},
                            {"colors", json::array()},
                            {"indices", json::array()}});
    }
  }
  e["metadata"].push_back(KeyValue("frame_seq", std::to_string(map.frame_seq())));
  e["metadata"].push_back(KeyValue("regions", std::to_string(map.empty() ? 0 : map.regions().size())));
  if (map.empty()) e["metadata"].push_back(KeyValue("empty_reason", map.empty_reason()));
  return json{{"deletions", json::array()}, {"entities", json::array({e})}}.dump();
}

std::string SceneBuilder::OnPlan(const footfall::msg::FootstepPlan& plan) {
  json update{{"deletions", json::array()}, {"entities", json::array()}};
  const bool revision = plan.unsolicited();
  if (!revision) {
    answered_at_.emplace(plan.request_seq(), plan.header().stamp());
    while (!answered_at_.empty() && answered_at_.begin()->first + kRequestsKept < plan.request_seq())
      answered_at_.erase(answered_at_.begin());
    update["deletions"].push_back(Deletion("revision", plan.header().stamp()));  // it revised the previous plan
  }
  if (plan.status() != 0) {
    // No plan to walk from a failed answer; a failed revision leaves the plan walked.
    if (!revision) update["deletions"].push_back(Deletion("plan", plan.header().stamp()));
    return update.dump();
  }
  auto at = answered_at_.find(plan.request_seq());
  const builtin_interfaces::msg::Time stamp = at != answered_at_.end() ? at->second : plan.header().stamp();
  json e = Entity(revision ? "revision" : "plan", plan.stance().side() == 1 ? "right_foot" : "left_foot", stamp);
  const json color = revision ? Color(1.0, 0.55, 0.0, 0.9) : Color(0.15, 0.35, 1.0, 0.9);
  for (const auto& s : plan.steps())
    e["cubes"].push_back({{"pose", Pose(s.pose())}, {"size", Vec(kSoleLength, kSoleWidth, kSoleThickness)}, {"color", color}});
  e["metadata"].push_back(KeyValue("request_seq", std::to_string(plan.request_seq())));
  e["metadata"].push_back(KeyValue("revision", std::to_string(plan.revision())));
  update["entities"].push_back(e);
  return update.dump();
}

std::string SceneUpdateJsonSchema() {
  // Written from Foxglove's schema documentation (foxglove.SceneUpdate and the types it
  // uses); only the primitives the bridge fills are described beyond an array.
  const json time{{"type", "object"},
                  {"title", "time"},
                  {"properties", {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                                  {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
  const json duration{{"type", "object"},
                      {"title", "duration"},
                      {"properties", {{"sec", {{"type", "integer"}}},
                                      {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
  auto object = [](const std::string& title, const std::vector<std::string>& names, const std::string& type) {
    json props = json::object();
    for (const auto& n : names) props[n] = {{"type", type}};
    return json{{"title", title}, {"type", "object"}, {"properties", props}, {"required", names}};
  };
  const json vector3 = object("foxglove.Vector3", {"x", "y", "z"}, "number");
  const json point3 = object("foxglove.Point3", {"x", "y", "z"}, "number");
  const json quaternion = object("foxglove.Quaternion", {"x", "y", "z", "w"}, "number");
  const json color = object("foxglove.Color", {"r", "g", "b", "a"}, "number");
  const json pose{{"title", "foxglove.Pose"},
                  {"type", "object"},
                  {"properties", {{"position", vector3}, {"orientation", quaternion}}},
                  {"required", {"position", "orientation"}}};
  const json cube{{"title", "foxglove.CubePrimitive"},
                  {"type", "object"},
                  {"properties", {{"pose", pose}, {"size", vector3}, {"color", color}}},
                  {"required", {"pose", "size", "color"}}};
  const json cylinder{{"title", "foxglove.CylinderPrimitive"},
                      {"type", "object"},
                      {"properties",
                       {{"pose", pose},
                        {"size", vector3},
                        {"bottom_scale", {{"type", "number"}}},
                        {"top_scale", {{"type", "number"}}},
                        {"color", color}}},
                      {"required", {"pose", "size", "bottom_scale", "top_scale", "color"}}};
  const json line{{"title", "foxglove.LinePrimitive"},
                  {"type", "object"},
                  {"properties",
                   {{"type", {{"title", "foxglove.LineType"}, {"enum", {0, 1, 2}}}},  // LINE_STRIP, LINE_LOOP, LINE_LIST
                    {"pose", pose},
                    {"thickness", {{"type", "number"}}},
                    {"scale_invariant", {{"type", "boolean"}}},
                    {"points", {{"type", "array"}, {"items", point3}}},
                    {"color", color},
                    {"colors", {{"type", "array"}, {"items", color}}},
                    {"indices", {{"type", "array"}, {"items", {{"type", "integer"}, {"minimum", 0}}}}}}},
                  {"required", {"type", "pose", "thickness", "scale_invariant", "points", "color", "colors", "indices"}}};
  const json key_value = object("foxglove.KeyValuePair", {"key", "value"}, "string");
  const json any_array{{"type", "array"}};
  const json entity{
      {"title", "foxglove.SceneEntity"},
      {"type", "object"},
      {"properties",
       {{"timestamp", time},
        {"frame_id", {{"type", "string"}}},
        {"id", {{"type", "string"}}},
        {"lifetime", duration},
        {"frame_locked", {{"type", "boolean"}}},
        {"metadata", {{"type", "array"}, {"items", key_value}}},
        {"arrows", any_array},
        {"cubes", {{"type", "array"}, {"items", cube}}},
        {"spheres", any_array},
        {"cylinders", {{"type", "array"}, {"items", cylinder}}},
        {"lines", {{"type", "array"}, {"items", line}}},
        {"triangles", any_array},
        {"texts", any_array},
        {"models", any_array}}},
      {"required", {"timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata", "arrows", "cubes", "spheres",
                    "cylinders", "lines", "triangles", "texts", "models"}}};
  const json deletion{{"title", "foxglove.SceneEntityDeletion"},
                      {"type", "object"},
                      {"properties", {{"timestamp", time}, {"type", {{"enum", {0, 1}}}}, {"id", {{"type", "string"}}}}},
                      {"required", {"timestamp", "type", "id"}}};
  const json schema{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                    {"title", kSceneSchemaName},
                    {"type", "object"},
                    {"properties",
                     {{"deletions", {{"type", "array"}, {"items", deletion}}}, {"entities", {{"type", "array"}, {"items", entity}}}}},
                    {"required", {"deletions", "entities"}}};
  return schema.dump();
}

}  // namespace footfall::bridge
