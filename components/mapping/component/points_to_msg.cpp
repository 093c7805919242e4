#include "points_to_msg.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "footfall/mapping/pcl_cloud.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/msg_conversion/point_cloud.hpp"

namespace footfall::mapping {

void PointsToMsg(const TerrainMap& map, sensor_msgs::msg::PointCloud2* msg) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ToPclCloud(map.traversable_points, &cloud);
  msg_conversion::ToMsg(cloud, msg);
  msg->header().stamp(msg_conversion::ToTimeMsg(map.geometry.stamp_s));
  msg->header().frame_id("base_level");
}

}  // namespace footfall::mapping
