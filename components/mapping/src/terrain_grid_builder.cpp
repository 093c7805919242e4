#include "footfall/mapping/terrain_grid_builder.hpp"

#include "mat_over.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace footfall::mapping {
namespace {

double HeightAt(const Eigen::Vector4d& pl, double x, double y) {
  return -(pl[0] * x + pl[1] * y + pl[3]) / pl[2];
}

// Outline from a contour of cell centres (pixel units of the mask): simplified, oriented
// counter-clockwise, each vertex pushed half a cell outward along the miter of its edges.
void OutlineFromContour(const std::vector<cv::Point>& poly, std::vector<Eigen::Vector2d>* out) {
  const std::size_t n = poly.size();
  out->clear();
  if (n == 0) return;
  std::vector<Eigen::Vector2d>& v = *out;
  v.reserve(n);
  for (const cv::Point& p : poly) v.emplace_back(p.x, p.y);
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 < 0) std::reverse(v.begin(), v.end());
  if (n < 3) return;
  std::vector<Eigen::Vector2d> moved(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = v[(i + n - 1) % n];
    const Eigen::Vector2d& cur = v[i];
    const Eigen::Vector2d& next = v[(i + 1) % n];
    Eigen::Vector2d e1 = cur - prev, e2 = next - cur;
    if (e1.norm() < 1e-9 || e2.norm() < 1e-9) {
      moved[i] = cur;
      continue;
    }
    e1.normalize();
    e2.normalize();
    const Eigen::Vector2d n1(e1.y(), -e1.x()), n2(e2.y(), -e2.x());  // outward for CCW
    const double denom = std::max(0.25, 1.0 + n1.dot(n2));             // caps spikes at 2x
    moved[i] = cur + 0.5 * (n1 + n2) / denom;
  }
  v.swap(moved);
}

}  // namespace

int LowestFloorPlane(const std::vector<PlaneSegment>& planes, const MapperOptions& o) {
  const double xc = 0.5 * (o.roi.x_min + o.roi.x_max), yc = 0.5 * (o.roi.y_min + o.roi.y_max);
  const double res = o.voxel_size_m;
  double lowest = std::numeric_limits<double>::infinity();
  int floor = -1;
  for (std::size_t p = 0; p < planes.size(); ++p) {
    if (planes[p].inliers * res * res < o.floor_min_area_m2) continue;
    const double h = HeightAt(planes[p].plane, xc, yc);
    if (h < lowest) {
      lowest = h;
      floor = static_cast<int>(p);
    }
  }
  return floor;
}

void TerrainGridBuilder::Build(const VoxelCloud& cloud, const std::vector<PlaneSegment>& planes,
                               const std::vector<RegionCandidate>& candidates,
                               const MapperOptions& o, terrain::SteppableGeometry* geometry,
                               PointSet* traversable, GridBuildStats* stats) {
  *stats = GridBuildStats{};
  const GridGeometry& g = cloud.grid;
  const double res = g.resolution;
  terrain::TerrainGrid& grid = geometry->grid;
  grid.Reset(g.origin_x, g.origin_y, res, g.width, g.height);
  const std::size_t nc = std::min<std::size_t>(candidates.size(), 32000);

  // The forbidden floor (scenario: touching the floor is a failure).
  forbidden_.assign(nc, 0);
  if (o.floor_policy == FloorPolicy::kForbidLowest) {
    stats->floor_plane = LowestFloorPlane(planes, o);
    for (std::size_t k = 0; k < nc; ++k)
      if (candidates[k].plane == stats->floor_plane) forbidden_[k] = 1;
  } else if (o.floor_policy == FloorPolicy::kForbidAtHeight) {
    for (std::size_t k = 0; k < nc; ++k) {
      double sx = 0, sy = 0;
      for (std::int32_t c : candidates[k].cells) {
        const Eigen::Vector2d cc = grid.CellCenter(c % g.width, c / g.width);
        sx += cc.x();
        sy += cc.y();
      }
      const double m = std::max<std::size_t>(1, candidates[k].cells.size());
      const double h = HeightAt(candidates[k].plane_coeffs, sx / m, sy / m);
      if (std::abs(h - o.floor_z_m) < o.floor_tolerance_m) forbidden_[k] = 1;
    }
  }

  // Overlaps: the higher surface wins the cell.
  for (std::size_t k = 0; k < nc; ++k) {
    if (forbidden_[k]) {
      ++stats->forbidden;
      continue;
    }
    const Eigen::Vector4d& pl = candidates[k].plane_coeffs;
    for (std::int32_t c : candidates[k].cells) {
      const Eigen::Vector2d cc = grid.CellCenter(c % g.width, c / g.width);
      const float z = static_cast<float>(HeightAt(pl, cc.x(), cc.y()));
      if (grid.region[c] < 0 || z > grid.surface_z[c]) {
        grid.region[c] = static_cast<std::int16_t>(k);
        grid.surface_z[c] = z;
      }
    }
  }

  // Per region: its final cells, distance to its edge, outline; drop the small and narrow.
  remap_.assign(nc, terrain::TerrainGrid::kNoRegion);
  geometry->regions.clear();
  const double min_cells = o.min_region_area_m2 / (res * res);
  for (std::size_t k = 0; k < nc; ++k) {
    if (forbidden_[k]) continue;
    const RegionCandidate& rc = candidates[k];
    int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1, count = 0;
    double sx = 0, sy = 0;
    for (std::int32_t c : rc.cells) {
      if (grid.region[c] != static_cast<std::int16_t>(k)) continue;
      const int cx = c % g.width, cy = c / g.width;
      x0 = std::min(x0, cx);
      x1 = std::max(x1, cx);
      y0 = std::min(y0, cy);
      y1 = std::max(y1, cy);
      ++count;
      const Eigen::Vector2d cc = grid.CellCenter(cx, cy);
      sx += cc.x();
      sy += cc.y();
    }
    auto drop = [&]() {
      for (std::int32_t c : rc.cells) {
        if (grid.region[c] != static_cast<std::int16_t>(k)) continue;
        grid.region[c] = terrain::TerrainGrid::kNoRegion;
        grid.surface_z[c] = std::numeric_limits<float>::quiet_NaN();
        grid.edge_distance[c] = 0.0f;
      }
    };
    if (count == 0) continue;
    if (count < min_cells) {
      ++stats->too_small;
      drop();
      continue;
    }
    // Mask with a one-cell empty border: the grid's outside counts as an edge.
    const int mw = x1 - x0 + 3, mh = y1 - y0 + 3;
    mask_ = MatOver(&mask_mem_, mh, mw, CV_8U);
    dist_ = MatOver(&dist_mem_, mh, mw, CV_32F);
    mask_.setTo(0);
    for (std::int32_t c : rc.cells) {
      if (grid.region[c] != static_cast<std::int16_t>(k)) continue;
      mask_.at<std::uint8_t>(c / g.width - y0 + 1, c % g.width - x0 + 1) = 1;
    }
    cv::distanceTransform(mask_, dist_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    double max_dist = 0.0;
    cv::minMaxLoc(dist_, nullptr, &max_dist);
    if ((max_dist - 0.5) * res < o.min_region_inradius_m) {
      ++stats->too_narrow;
      drop();
      continue;
    }
    for (std::int32_t c : rc.cells) {
      if (grid.region[c] != static_cast<std::int16_t>(k)) continue;
      const float d = dist_.at<float>(c / g.width - y0 + 1, c % g.width - x0 + 1);
      grid.edge_distance[c] = static_cast<float>(std::max(0.0, (d - 0.5) * res));
    }

    terrain::PlanarRegion region;
    region.id = static_cast<int>(geometry->regions.size());
    remap_[k] = static_cast<std::int16_t>(region.id);
    region.plane = rc.plane_coeffs;
    region.area = count * res * res;
    const double cxm = sx / count, cym = sy / count;
    region.centroid = Eigen::Vector3d(cxm, cym, HeightAt(rc.plane_coeffs, cxm, cym));
    cv::findContours(mask_, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    std::size_t best = 0;
    double best_area = -1.0;
    for (std::size_t j = 0; j < contours_.size(); ++j) {
      const double a = std::abs(cv::contourArea(contours_[j]));
      if (a > best_area) {
        best_area = a;
        best = j;
      }
    }
    if (!contours_.empty()) {
      cv::approxPolyDP(contours_[best], approx_, 0.7, true);
      OutlineFromContour(approx_, &region.boundary);
      // Mask pixel (px, py) is cell (x0 + px - 1, y0 + py - 1), whose centre is at
      // origin + (index + 0.5) res.
      for (Eigen::Vector2d& b : region.boundary) {
        b.x() = g.origin_x + (x0 + b.x() - 1 + 0.5) * res;
        b.y() = g.origin_y + (y0 + b.y() - 1 + 0.5) * res;
      }
    }
    geometry->regions.push_back(std::move(region));
  }
  for (std::size_t c = 0; c < grid.region.size(); ++c)
    if (grid.region[c] >= 0) grid.region[c] = remap_[grid.region[c]];

  if (traversable != nullptr) {
    traversable->Reserve(cloud.points.size);
    std::size_t n = 0;
    const float thr = static_cast<float>(o.plane_distance_m);
    for (std::size_t i = 0; i < cloud.points.size; ++i) {
      const int c = cloud.cell[i];
      if (grid.region[c] < 0 || !(std::fabs(cloud.points.z[i] - grid.surface_z[c]) <= thr)) continue;
      traversable->x[n] = cloud.points.x[i];
      traversable->y[n] = cloud.points.y[i];
      traversable->z[n] = cloud.points.z[i];
      ++n;
    }
    traversable->size = n;
  }
  geometry->empty = geometry->regions.empty();
}

}  // namespace footfall::mapping
