// The steppable geometry G of the paper (Sec. IV output, Sec. V input): planar regions
// found in one depth frame, and a 2D raster over them that the planner queries thousands
// of times per millisecond.
//
// Frame: the robot's base frame levelled with gravity at the source frame's stamp
// (x forward, y left, z up, origin under the base). Units: metres, radians.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace footfall::terrain {

/// One steppable surface: a plane segment found by RANSAC and split into one connected
/// piece (one stone, the beam, the floor).
struct PlanarRegion {
  int id = -1;                        ///< index in SteppableGeometry::regions, >= 0
  Eigen::Vector4d plane{0, 0, 1, 0};  ///< a x + b y + c z + d = 0, (a,b,c) unit, c > 0
  std::vector<Eigen::Vector2d> boundary;  ///< outline in x-y, counter-clockwise, m
  double area = 0.0;                  ///< m^2
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m

  /// Surface height of the plane at (x, y), m.
  double HeightAt(double x, double y) const {
    return -(plane[0] * x + plane[1] * y + plane[3]) / plane[2];
  }
  /// Angle between the plane's normal and +z, rad.
  double SlopeRad() const { return std::acos(std::min(1.0, std::abs(plane[2]))); }
};

/// A row-major raster over x-y. Cell (ix, iy) covers
/// [origin_x + ix res, origin_x + (ix+1) res) x [origin_y + iy res, origin_y + (iy+1) res).
/// Per cell: the region it belongs to (kNoRegion where nothing is steppable), the surface
/// height, and the distance from the cell centre to the nearest cell not in the same
/// region (the edge of the stone), which the safety score and validity test use.
struct TerrainGrid {
  static constexpr std::int16_t kNoRegion = -1;

  double origin_x = 0.0;    ///< m, corner of cell (0, 0)
  double origin_y = 0.0;    ///< m
  double resolution = 0.01; ///< m per cell, > 0
  int width = 0;            ///< cells along x
  int height = 0;           ///< cells along y
  std::vector<std::int16_t> region;  ///< width*height, kNoRegion = not steppable
  std::vector<float> surface_z;      ///< width*height, m, NaN where not steppable
  std::vector<float> edge_distance;  ///< width*height, m, 0 where not steppable

  /// Sizes the layers and marks every cell not steppable.
  void Reset(double ox, double oy, double res, int w, int h) {
    origin_x = ox;
    origin_y = oy;
    resolution = res;
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    region.assign(n, kNoRegion);
    surface_z.assign(n, std::numeric_limits<float>::quiet_NaN());
    edge_distance.assign(n, 0.0f);
  }

  bool empty() const { return width <= 0 || height <= 0; }

  /// Cell index of (x, y), or -1 outside the raster.
  int IndexOf(double x, double y) const {
    const double fx = (x - origin_x) / resolution;
    const double fy = (y - origin_y) / resolution;
    if (!(fx >= 0.0) || !(fy >= 0.0)) return -1;  // also rejects NaN
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    if (ix >= width || iy >= height) return -1;
    return iy * width + ix;
  }

  /// What the planner asks of one test point.
  struct Sample {
    bool steppable = false;
    int region = kNoRegion;
    float z = std::numeric_limits<float>::quiet_NaN();  ///< m
    float edge_distance = 0.0f;                         ///< m
  };

  /// The cell under (x, y); outside the raster or off every region gives steppable = false.
  Sample At(double x, double y) const {
    Sample s;
    const int i = IndexOf(x, y);
    if (i < 0) return s;
    const std::size_t k = static_cast<std::size_t>(i);
    s.region = region[k];
    s.steppable = s.region != kNoRegion;
    s.z = surface_z[k];
    s.edge_distance = edge_distance[k];
    return s;
  }

  /// Centre of cell (ix, iy), m.
  Eigen::Vector2d CellCenter(int ix, int iy) const {
    return {origin_x + (ix + 0.5) * resolution, origin_y + (iy + 0.5) * resolution};
  }
};

/// Everything the planner needs from one frame.
struct SteppableGeometry {
  std::vector<PlanarRegion> regions;
  TerrainGrid grid;
  double stamp_s = 0.0;  ///< time of the source depth frame, s
  bool empty = true;     ///< true: no steppable terrain was found (or the frame was bad)
};

}  // namespace footfall::terrain
