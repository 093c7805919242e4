// The mapper's traversable points as /terrain/points (sensor_msgs/PointCloud2), through
// pcl::PointCloud<pcl::PointXYZ> and msg_conversion's ToMsg: the same conversion a user's
// component runs the other way (msg_conversion::FromMsg) to get a PCL cloud back. Its own
// library (footfall_points_to_msg), so the planner, which shares map_conversion, links no PCL.
#pragma once

#include "footfall/mapping/terrain_mapper.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::mapping {

/// The traversable points as a PointCloud2 (x, y, z float32, point_step 12, one row),
/// frame "base_level", stamped with the map.
void PointsToMsg(const TerrainMap& map, sensor_msgs::msg::PointCloud2* msg);

}  // namespace footfall::mapping
