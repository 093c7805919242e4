// A float point cloud as three arrays (x, y, z), sized once and reused across frames: the
// stages stream through it, which is what makes them fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace footfall::mapping {

struct PointSet {
  std::vector<float> x, y, z;  ///< m, levelled base frame; capacity >= size
  std::size_t size = 0;        ///< valid points

  /// Makes room for n points; never shrinks, so steady-state frames do not allocate.
  void Reserve(std::size_t n) {
    if (x.size() < n) {
      x.resize(n);
      y.resize(n);
      z.resize(n);
    }
  }
};

/// The 2D raster shared by the downsampled cloud, the plane masks and the TerrainGrid:
/// cell (ix, iy) covers [origin_x + ix res, +res) x [origin_y + iy res, +res).
struct GridGeometry {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.01;
  int width = 0;   ///< cells along x
  int height = 0;  ///< cells along y
  std::size_t cells() const { return static_cast<std::size_t>(width) * height; }
};

/// Voxel centroids sorted by grid column: the voxels of cell c are
/// [column_start[c], column_start[c + 1]). cell[i] is voxel i's column.
struct VoxelCloud {
  PointSet points;
  std::vector<std::int32_t> cell;          ///< per voxel
  std::vector<std::int32_t> column_start;  ///< cells() + 1 entries
  GridGeometry grid;
};

}  // namespace footfall::mapping
