// sensor_msgs/PointCloud2 <-> pcl::PointCloud<pcl::PointXYZ>, what pcl_conversions'
// toROSMsg / fromROSMsg do for ROS 2, without ROS: a user's component can take
// /terrain/points straight into a PCL filter. Library footfall_msg_conversion_pcl; this
// header names the PCL types but includes no PCL header.
#pragma once

#include <string>

#include "footfall_msgs/types.hpp"

namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace footfall::msg_conversion {

/// PointField datatype codes (sensor_msgs/PointField).
enum PointFieldType : std::uint8_t {
  kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7, kFloat64 = 8,
};

/// Fills everything but the header: fields x, y, z FLOAT32 at offsets 0, 4, 8, point_step
/// 12 (PointXYZ's padding is not sent), height and width from the cloud (an organised
/// cloud stays organised), row_step = 12 width, little-endian, is_dense from the cloud.
void ToMsg(const pcl::PointCloud<pcl::PointXYZ>& cloud, sensor_msgs::msg::PointCloud2* msg);

/// Reads x, y and z from any layout that has them as FLOAT32 with count 1 (other fields,
/// padding and their order are fine: a PointXYZI or PointXYZRGB cloud reads as its xyz).
/// "" on success, else what is wrong (and `cloud` is left empty):
/// a missing x, y or z field, one of another datatype or count, a field reaching past
/// point_step, row_step < width x point_step, data shorter than height x row_step (a
/// truncated message), or big-endian data. NaN points are kept (is_dense follows).
std::string FromMsg(const sensor_msgs::msg::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>* cloud);

}  // namespace footfall::msg_conversion
