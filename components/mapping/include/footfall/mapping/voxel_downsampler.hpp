// Stage 3 of Sec. IV: voxel-grid downsampling (the job of pcl::VoxelGrid), done as a
// counting sort of the points by x-y cell followed by a z bucket sort inside each cell.
// The result is also indexed by cell, which the plane segmenter and region splitter use.
#pragma once

#include <cstdint>
#include <vector>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

/// The x-y raster of the region of interest at `resolution` (cells cover the box; the last
/// row and column may reach past x_max / y_max by less than one cell).
GridGeometry GridForRegion(const RegionOfInterest& roi, double resolution);

class VoxelDownsampler {
 public:
  /// Replaces the points of every occupied voxel (edge `voxel_m`, aligned with the grid in
  /// x-y and with roi.z_min in z) by their centroid, as pcl::VoxelGrid does. `in` must
  /// already be cropped to `roi`. Buffers are kept between calls.
  void Run(const PointSet& in, const RegionOfInterest& roi, double voxel_m, VoxelCloud* out);

 private:
  std::vector<std::int32_t> point_cell_;  // per input point
  std::vector<std::int32_t> in_start_;    // input points of cell c: [in_start_[c], in_start_[c+1])
  std::vector<std::int32_t> order_;       // input indices sorted by cell
  std::vector<std::int32_t> fill_;        // scatter cursor per cell
  std::vector<std::int32_t> zbin_;        // scratch for one cell
  std::vector<std::int32_t> zorder_;      // scratch for one cell
};

}  // namespace footfall::mapping
