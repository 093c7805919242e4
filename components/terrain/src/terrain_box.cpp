#include "footfall/terrain/terrain_box.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::terrain {

Eigen::Vector2d TerrainBox::ToLocal(double x, double y) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = x - center.x(), dy = y - center.y();
  return {c * dx + s * dy, -s * dx + c * dy};
}

bool TerrainBox::ContainsXY(double x, double y) const {
  return SignedDistanceXY(x, y) >= 0.0;
}

double TerrainBox::SignedDistanceXY(double x, double y) const {
  const Eigen::Vector2d l = ToLocal(x, y);
  const double ex = std::abs(l.x()) - 0.5 * size.x();
  const double ey = std::abs(l.y()) - 0.5 * size.y();
  if (ex <= 0.0 && ey <= 0.0) return std::min(-ex, -ey);
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
  return -std::sqrt(ox * ox + oy * oy);
}

}  // namespace footfall::terrain
