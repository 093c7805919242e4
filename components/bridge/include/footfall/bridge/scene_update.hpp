// What Foxglove's 3D panel draws of the maps and plans: `foxglove.SceneUpdate` messages,
// JSON-encoded, on the bridge's own channel /footfall/scene (schema encoding jsonschema, as
// the foxglove.websocket.v1 spec allows for message encoding json). The field names and
// shapes are Foxglove's published SceneUpdate schema (SceneEntity, LinePrimitive,
// CubePrimitive, SceneEntityDeletion; times as {sec, nsec}); the JSON Schema text sent
// with the channel is written here from that documentation and covers what is sent.
//
// Entities, each replacing the previous one of its id:
// - "terrain_regions": every planar region of the newest TerrainMap as a closed outline
//   (LinePrimitive LINE_LOOP, green), in frame "vio_odom": the map is the levelled base at
//   the frame's stamp, placed by the map's base_pose (the VIO's pose, as the planner
//   places it), which is each line's pose; the boundary points are the map's own.
// - "plan": the newest answer to a request (FootstepPlan, not unsolicited, status OK): one
//   flat box per step (the planner's default sole, 0.22 x 0.12 m, 1 cm thick, blue), in
//   the stance foot's frame ("left_foot" or "right_foot", which the bridge's /tf serves),
//   the steps' poses as the message has them (relative to the stance sole);
// - "revision": the newest unsolicited revision of that plan (orange), the same way.
// A plan's entities carry the stamp of the first answer to its request, when the stance
// foot was down (a revision may come after it lifted): Foxglove places a frame_locked =
// false entity with the transform at its stamp, then keeps it fixed in the world. A new
// answer deletes the old revision; a failed answer deletes both.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "footfall_msgs/types.hpp"

namespace footfall::bridge {

inline constexpr const char* kSceneTopic = "/footfall/scene";
inline constexpr const char* kSceneSchemaName = "foxglove.SceneUpdate";

/// The JSON Schema (draft 2020-12) of the SceneUpdate messages the bridge sends.
std::string SceneUpdateJsonSchema();

/// Turns maps and plans into SceneUpdate JSON. Not thread-safe (the bridge locks).
class SceneBuilder {
 public:
  /// The update for a map: "terrain_regions" replaced (no lines for an empty map).
  std::string OnMap(const footfall::msg::TerrainMap& map);
  /// The update for a plan: "plan" or "revision" replaced (or deleted, see above).
  std::string OnPlan(const footfall::msg::FootstepPlan& plan);

 private:
  std::map<std::uint32_t, builtin_interfaces::msg::Time> answered_at_;  // request_seq -> first answer's stamp
};

}  // namespace footfall::bridge
