#include "footfall/mapping/empty_map.hpp"

#include <sstream>

namespace footfall::mapping {

void MakeEmpty(MapStatus status, const std::string& why, const MapperOptions& o, TerrainMap* out) {
  out->status = status;
  out->empty_reason = why;
  out->geometry.empty = true;
  out->geometry.regions.clear();
  out->geometry.grid.Reset(o.roi.x_min, o.roi.y_min, o.voxel_size_m, 0, 0);
  out->traversable_points.size = 0;
  out->octomap_data.clear();  // an empty tree's stream has no bytes
}

std::string NoValidDepthReason(const DepthConversionStats& ds, const MapperOptions& o) {
  std::ostringstream s;
  s << "no valid depth: " << ds.pixels << " pixels, " << ds.no_return
    << " without a return (NaN/0/inf), " << ds.out_of_range << " outside [" << o.min_depth_m
    << ", " << o.max_depth_m << "] m";
  return s.str();
}

std::string NoPointsInRegionReason(const MapperOptions& o, std::size_t valid_points) {
  std::ostringstream s;
  s << "no point inside the region of interest x [" << o.roi.x_min << ", " << o.roi.x_max
    << "] y [" << o.roi.y_min << ", " << o.roi.y_max << "] z [" << o.roi.z_min << ", "
    << o.roi.z_max << "] m (" << valid_points << " valid points)";
  return s.str();
}

std::string NoPlanesReason(const MapperOptions& o, std::size_t voxels) {
  std::ostringstream s;
  s << "no plane within " << o.plane_axis_angle_deg << " deg of level with at least "
    << o.min_plane_area_m2 << " m^2 of inliers among " << voxels << " voxels";
  return s.str();
}

std::string NoSteppableRegionReason(const MapCounts& c, int pieces) {
  std::ostringstream s;
  s << "no steppable region: " << c.planes << " planes, " << pieces << " pieces; dropped "
    << c.rejected_small << " small, " << c.rejected_tilted << " tilted, " << c.rejected_narrow
    << " narrow, " << c.forbidden << " forbidden floor";
  return s.str();
}

}  // namespace footfall::mapping
