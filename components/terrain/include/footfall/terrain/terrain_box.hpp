// A terrain box as scenario files describe it (DESIGN.md, "Scenario files"): a stone, a
// beam or a platform, with its top face as the steppable surface.
//
// Frame: whatever frame the caller works in (the scenario's world frame, or the levelled
// base frame for a planner test). Units: metres, radians.
#pragma once

#include <Eigen/Core>
#include <string>

namespace footfall::terrain {

struct TerrainBox {
  std::string name;                                   ///< e.g. "s1"; informational
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   ///< box centre, m (top = z + size.z/2)
  Eigen::Vector3d size{0.3, 0.3, 0.1};                ///< full extents along the box axes, m, > 0
  double yaw = 0.0;                                   ///< rotation about +z, rad

  /// Height of the top face, m.
  double TopZ() const { return center.z() + 0.5 * size.z(); }

  /// (x, y) expressed in the box's own axes, relative to its centre.
  Eigen::Vector2d ToLocal(double x, double y) const;

  /// True when (x, y) lies inside the top face's rectangle (boundary included).
  bool ContainsXY(double x, double y) const;

  /// Euclidean distance from (x, y) to the top face's boundary: positive inside the
  /// rectangle (distance to the nearest side), 0 on it, and for a point outside, minus the
  /// distance to the rectangle. Exact for any point.
  double SignedDistanceXY(double x, double y) const;
};

}  // namespace footfall::terrain
