#include "footfall/mapping/pcl_cloud.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

namespace footfall::mapping {

void ToPclCloud(const PointSet& points, pcl::PointCloud<pcl::PointXYZ>* cloud) {
  cloud->resize(points.size);
  cloud->width = static_cast<std::uint32_t>(points.size);  // resize keeps a width x height that fits
  cloud->height = 1;
  for (std::size_t i = 0; i < points.size; ++i) (*cloud)[i] = pcl::PointXYZ(points.x[i], points.y[i], points.z[i]);
  cloud->is_dense = true;
  for (std::size_t i = 0; i < points.size && cloud->is_dense; ++i)
    cloud->is_dense = std::isfinite(points.x[i]) && std::isfinite(points.y[i]) && std::isfinite(points.z[i]);
}

void FromPclCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud, PointSet* points) {
  points->Reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    points->x[i] = cloud[i].x;
    points->y[i] = cloud[i].y;
    points->z[i] = cloud[i].z;
  }
  points->size = cloud.size();
}

std::string SaveCloudPcd(const PointSet& points, const std::string& path) {
  if (points.size == 0) return "cannot write '" + path + "': the cloud is empty (no frame, or a bad one)";
  pcl::PointCloud<pcl::PointXYZ> cloud;
  ToPclCloud(points, &cloud);
  // pcl::io reports a failure both by its return value and on its own console; the
  // caller gets the reason as text either way.
  try {
    if (pcl::io::savePCDFileBinary(path, cloud) != 0) return "cannot write '" + path + "' (pcl::io::savePCDFileBinary failed)";
  } catch (const std::exception& e) {
    return "cannot write '" + path + "': " + e.what();
  }
  return "";
}

}  // namespace footfall::mapping
