// TerrainMap (core) <-> footfall::msg::TerrainMap (topic), both ways: the mapper publishes
// with MapToMsg, the planner reads with GeometryFromMsg. (The points: points_to_msg.hpp.)
#pragma once

#include <string>

#include "footfall/mapping/terrain_mapper.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::mapping {

/// Fills `msg` from one frame's map. `base_pose` is the VIO pose of the base at the frame.
void MapToMsg(const TerrainMap& map, const Eigen::Isometry3d& base_pose, footfall::msg::TerrainMap* msg);

/// The steppable geometry in a TerrainMap message; "" or why it is malformed (layer
/// sizes that disagree with width x height, a non-positive resolution, NaN planes, a
/// steppable cell with a non-finite height or a NaN or negative edge distance).
std::string GeometryFromMsg(const footfall::msg::TerrainMap& msg, terrain::SteppableGeometry* out);

}  // namespace footfall::mapping
