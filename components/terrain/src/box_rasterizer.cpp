#include "footfall/terrain/box_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace footfall::terrain {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RasterizeBoxes: " + what);
}

void ValidateInputs(const std::vector<TerrainBox>& boxes, const BoxRasterizerOptions& o) {
  Require(std::isfinite(o.resolution) && o.resolution > 0.0,
          "options.resolution must be > 0, got " + std::to_string(o.resolution));
  Require(std::isfinite(o.margin) && o.margin >= 0.0,
          "options.margin must be >= 0, got " + std::to_string(o.margin));
  Require(std::isfinite(o.max_edge_distance) && o.max_edge_distance > 0.0,
          "options.max_edge_distance must be > 0, got " + std::to_string(o.max_edge_distance));
  Require(std::isfinite(o.floor_z), "options.floor_z must be finite");
  if (!o.auto_bounds) {
    Require(std::isfinite(o.min_x) && std::isfinite(o.max_x) && o.max_x > o.min_x,
            "options.min_x/max_x must be finite with max_x > min_x");
    Require(std::isfinite(o.min_y) && std::isfinite(o.max_y) && o.max_y > o.min_y,
            "options.min_y/max_y must be finite with max_y > min_y");
  }
  Require(boxes.size() < 30000, "at most 30000 boxes (int16 region ids), got " +
                                    std::to_string(boxes.size()));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TerrainBox& b = boxes[i];
    const std::string who = "box " + std::to_string(i) + " ('" + b.name + "')";
    Require(b.center.allFinite() && std::isfinite(b.yaw), who + " has a non-finite pose");
    Require(b.size.allFinite() && b.size.minCoeff() > 0.0, who + " needs size > 0");
  }
}

PlanarRegion MakeBoxRegion(const TerrainBox& b, int id) {
  PlanarRegion r;
  r.id = id;
  r.plane = Eigen::Vector4d(0.0, 0.0, 1.0, -b.TopZ());
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double hx = 0.5 * b.size.x(), hy = 0.5 * b.size.y();
  const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};  // CCW
  for (const auto& k : corners) {
    r.boundary.emplace_back(b.center.x() + c * k[0] - s * k[1],
                            b.center.y() + s * k[0] + c * k[1]);
  }
  r.area = b.size.x() * b.size.y();
  r.centroid = Eigen::Vector3d(b.center.x(), b.center.y(), b.TopZ());
  return r;
}

// Box i covers box j's top (from above) where they overlap when i is higher, or equally
// high and earlier in the list (the tie rule the top-most search below also uses).
// A box's top face with its trig precomputed (the raster loops query it per cell).
struct Face {
  double cx, cy, c, s, hx, hy;
  explicit Face(const TerrainBox& b)
      : cx(b.center.x()), cy(b.center.y()), c(std::cos(b.yaw)), s(std::sin(b.yaw)),
        hx(0.5 * b.size.x()), hy(0.5 * b.size.y()) {}
  // Same as TerrainBox::SignedDistanceXY.
  double SignedDistance(double x, double y) const {
    const double dx = x - cx, dy = y - cy;
    const double ex = std::abs(c * dx + s * dy) - hx, ey = std::abs(-s * dx + c * dy) - hy;
    if (ex <= 0.0 && ey <= 0.0) return std::min(-ex, -ey);
    const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
    return -std::sqrt(ox * ox + oy * oy);
  }
};

bool Covers(const std::vector<TerrainBox>& boxes, std::size_t i, std::size_t j) {
  const double ti = boxes[i].TopZ(), tj = boxes[j].TopZ();
  return ti > tj || (ti == tj && i < j);
}

}  // namespace

SteppableGeometry RasterizeBoxes(const std::vector<TerrainBox>& boxes,
                                 const BoxRasterizerOptions& o) {
  ValidateInputs(boxes, o);
  SteppableGeometry g;
  g.stamp_s = o.stamp_s;

  double min_x = o.min_x, min_y = o.min_y, max_x = o.max_x, max_y = o.max_y;
  if (o.auto_bounds) {
    min_x = min_y = 1e300;
    max_x = max_y = -1e300;
    for (const TerrainBox& b : boxes) {
      for (const Eigen::Vector2d& p : MakeBoxRegion(b, 0).boundary) {
        min_x = std::min(min_x, p.x());
        max_x = std::max(max_x, p.x());
        min_y = std::min(min_y, p.y());
        max_y = std::max(max_y, p.y());
      }
    }
    if (boxes.empty()) min_x = min_y = max_x = max_y = 0.0;
    min_x -= o.margin;
    min_y -= o.margin;
    max_x += o.margin;
    max_y += o.margin;
  }
  const double wd = std::ceil((max_x - min_x) / o.resolution - 1e-9);
  const double hd = std::ceil((max_y - min_y) / o.resolution - 1e-9);
  Require(wd * hd <= 5e7, "raster of " + std::to_string(wd) + " x " + std::to_string(hd) +
                              " cells is too large");
  const int w = std::max(1, static_cast<int>(wd)), h = std::max(1, static_cast<int>(hd));
  g.grid.Reset(min_x, min_y, o.resolution, w, h);

  for (std::size_t i = 0; i < boxes.size(); ++i) {
    g.regions.push_back(MakeBoxRegion(boxes[i], static_cast<int>(i)));
  }
  const int floor_id = static_cast<int>(boxes.size());
  if (o.floor_steppable) {
    PlanarRegion f;
    f.id = floor_id;
    f.plane = Eigen::Vector4d(0.0, 0.0, 1.0, -o.floor_z);
    f.boundary = {{min_x, min_y}, {max_x, min_y}, {max_x, max_y}, {min_x, max_y}};
    f.area = (max_x - min_x) * (max_y - min_y);
    f.centroid = Eigen::Vector3d(0.5 * (min_x + max_x), 0.5 * (min_y + max_y), o.floor_z);
    g.regions.push_back(f);
  }

  std::vector<Face> faces;
  faces.reserve(boxes.size());
  for (const TerrainBox& b : boxes) faces.emplace_back(b);

  // Pass 1, per box over its bounding cells: the top-most box over each cell centre.
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TerrainBox& b = boxes[i];
    double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
    for (const Eigen::Vector2d& p : g.regions[i].boundary) {
      bx0 = std::min(bx0, p.x());
      bx1 = std::max(bx1, p.x());
      by0 = std::min(by0, p.y());
      by1 = std::max(by1, p.y());
    }
    const int ix0 = std::max(0, static_cast<int>(std::floor((bx0 - min_x) / o.resolution)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((by0 - min_y) / o.resolution)));
    const int ix1 = std::min(w - 1, static_cast<int>(std::floor((bx1 - min_x) / o.resolution)));
    const int iy1 = std::min(h - 1, static_cast<int>(std::floor((by1 - min_y) / o.resolution)));
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const Eigen::Vector2d c = g.grid.CellCenter(ix, iy);
        if (faces[i].SignedDistance(c.x(), c.y()) < 0.0) continue;
        const std::size_t k = static_cast<std::size_t>(iy) * w + ix;
        const int cur = g.grid.region[k];
        if (cur == TerrainGrid::kNoRegion || Covers(boxes, i, static_cast<std::size_t>(cur))) {
          g.grid.region[k] = static_cast<std::int16_t>(i);
          g.grid.surface_z[k] = static_cast<float>(b.TopZ());
        }
      }
    }
  }

  // Pass 2: exact edge distances (distance to the complement of the visible region =
  // the minimum of the distance to the own face's boundary and to every covering box).
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * w + ix;
      const Eigen::Vector2d c = g.grid.CellCenter(ix, iy);
      const int r = g.grid.region[k];
      double d = o.max_edge_distance;
      if (r != TerrainGrid::kNoRegion) {
        d = std::min(d, faces[static_cast<std::size_t>(r)].SignedDistance(c.x(), c.y()));
        for (std::size_t j = 0; j < boxes.size(); ++j) {
          if (static_cast<int>(j) == r || !Covers(boxes, j, static_cast<std::size_t>(r))) continue;
          d = std::min(d, std::max(0.0, -faces[j].SignedDistance(c.x(), c.y())));
        }
      } else if (o.floor_steppable) {
        g.grid.region[k] = static_cast<std::int16_t>(floor_id);
        g.grid.surface_z[k] = static_cast<float>(o.floor_z);
        for (const Face& f : faces) {
          d = std::min(d, std::max(0.0, -f.SignedDistance(c.x(), c.y())));
        }
      } else {
        d = 0.0;
      }
      g.grid.edge_distance[k] = static_cast<float>(std::max(0.0, d));
    }
  }
  g.empty = boxes.empty() && !o.floor_steppable;
  return g;
}

}  // namespace footfall::terrain
