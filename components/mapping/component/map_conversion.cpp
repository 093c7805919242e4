#include "map_conversion.hpp"

#include <cmath>
#include <cstring>

#include "footfall/msg_conversion/geometry.hpp"

namespace footfall::mapping {

namespace mc = footfall::msg_conversion;

void MapToMsg(const TerrainMap& map, const Eigen::Isometry3d& base_pose, footfall::msg::TerrainMap* msg) {
  const auto& g = map.geometry;
  msg->header().stamp(mc::ToTimeMsg(g.stamp_s));
  msg->header().frame_id("base_level");
  msg->frame_seq(map.frame_seq);
  msg->empty(map.status != MapStatus::kOk);
  msg->empty_reason(map.empty_reason);
  msg->base_pose(mc::ToPoseMsg(base_pose));
  auto& o = msg->octomap();
  o.header(msg->header());
  o.binary(true);
  o.id(map.octomap_id);
  o.resolution(map.octomap_resolution);
  o.data(map.octomap_data);
  msg->regions().clear();
  for (const auto& r : g.regions) {
    footfall::msg::PlanarRegion pr;
    pr.id(r.id);
    pr.plane({r.plane[0], r.plane[1], r.plane[2], r.plane[3]});
    for (const auto& b : r.boundary) pr.boundary().push_back(mc::ToPointMsg({b.x(), b.y(), r.HeightAt(b.x(), b.y())}));
    pr.area(r.area);
    pr.centroid(mc::ToPointMsg(r.centroid));
    msg->regions().push_back(std::move(pr));
  }
  auto& grid = msg->grid();
  grid.origin_x(g.grid.origin_x);
  grid.origin_y(g.grid.origin_y);
  grid.resolution(g.grid.resolution);
  grid.width(static_cast<std::uint32_t>(std::max(0, g.grid.width)));
  grid.height(static_cast<std::uint32_t>(std::max(0, g.grid.height)));
  grid.region(g.grid.region);
  grid.surface_z(g.grid.surface_z);
  grid.edge_distance(g.grid.edge_distance);
  msg->processing_time_us(map.times.total_us);
}

std::string GeometryFromMsg(const footfall::msg::TerrainMap& msg, terrain::SteppableGeometry* out) {
  const auto& grid = msg.grid();
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  if (!(grid.resolution() > 0.0) || !std::isfinite(grid.origin_x()) || !std::isfinite(grid.origin_y()))
    return "grid has a non-positive resolution or a non-finite origin";
  if (grid.region().size() != n || grid.surface_z().size() != n || grid.edge_distance().size() != n)
    return "grid layers do not match width x height";
  // A steppable cell must say where the surface is and how far its edge is: a NaN there
  // would be scored as a foothold. (NaN where nothing is steppable is the convention.)
  for (std::size_t k = 0; k < n; ++k) {
    const int r = grid.region()[k];
    if (r == terrain::TerrainGrid::kNoRegion) continue;
    const float z = grid.surface_z()[k], e = grid.edge_distance()[k];
    if (r >= 0 && std::isfinite(z) && e >= 0.0f) continue;
    const std::string cell = "cell (" + std::to_string(k % grid.width()) + ", " + std::to_string(k / grid.width()) + ")";
    if (r < 0) return cell + " has region " + std::to_string(r) + " (-1 or a region id expected)";
    if (!std::isfinite(z)) return cell + " of region " + std::to_string(r) + " has surface_z " + std::to_string(z);
    return cell + " of region " + std::to_string(r) + " has edge_distance " + std::to_string(e);
  }
  out->grid.origin_x = grid.origin_x();
  out->grid.origin_y = grid.origin_y();
  out->grid.resolution = grid.resolution();
  out->grid.width = static_cast<int>(grid.width());
  out->grid.height = static_cast<int>(grid.height());
  out->grid.region = grid.region();
  out->grid.surface_z = grid.surface_z();
  out->grid.edge_distance = grid.edge_distance();
  out->regions.resize(msg.regions().size());
  for (std::size_t i = 0; i < msg.regions().size(); ++i) {
    const auto& r = msg.regions()[i];
    auto& dst = out->regions[i];
    dst.id = r.id();
    dst.plane = Eigen::Vector4d(r.plane()[0], r.plane()[1], r.plane()[2], r.plane()[3]);
    if (!dst.plane.allFinite() || !(dst.plane[2] > 0.0)) return "region " + std::to_string(r.id()) + " has a bad plane";
    dst.boundary.clear();
    for (const auto& b : r.boundary()) dst.boundary.emplace_back(b.x(), b.y());
    dst.area = r.area();
    dst.centroid = mc::FromMsg(r.centroid());
  }
  out->stamp_s = mc::FromTimeMsg(msg.header().stamp());
  out->empty = msg.empty();
  return "";
}

}  // namespace footfall::mapping
