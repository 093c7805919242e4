// PointSet (the mapper's three float arrays) <-> pcl::PointCloud<pcl::PointXYZ>, and a
// PointSet written as a .pcd file (pcl::io, binary), for a user who wants a frame's cloud
// in PCL's own tools (pcl_viewer, their own filters).
#pragma once

#include <string>

#include "footfall/mapping/point_set.hpp"

namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace footfall::mapping {

/// `cloud` becomes one row of points.size points (width = size, height 1, is_dense).
void ToPclCloud(const PointSet& points, pcl::PointCloud<pcl::PointXYZ>* cloud);
/// `points` becomes the cloud's points, in order (NaN points are kept).
void FromPclCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud, PointSet* points);

/// Writes the points as a binary .pcd (fields x y z, float32). "" on success, else why not
/// (naming the path).
std::string SaveCloudPcd(const PointSet& points, const std::string& path);

}  // namespace footfall::mapping
