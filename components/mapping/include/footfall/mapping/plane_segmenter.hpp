// Stage 4 of Sec. IV: "RANSAC is used to segment the major planes in the point cloud."
// The planes are extracted one after another, each a RANSAC fit of a plane whose normal is
// within plane_axis_angle_deg of the levelled z axis (the model of
// pcl::SACMODEL_PERPENDICULAR_PLANE), with two changes that make it about ten times faster
// on a frame's ~30k voxels without changing what it finds:
//  - hypotheses are scored on a fixed random subset of the remaining voxels (the best plane
//    is the one with the most inliers; a subset ranks them the same way), and only the
//    winner is counted on all of them;
//  - the 2nd and 3rd sample points are drawn near the 1st (ransac_sample_radius_m), so a
//    hypothesis usually lies on one surface even when that surface is a small stone;
//  - sample points come only from "flat" grid columns (voxels spanning <= 2 distance
//    thresholds in z), not from walls and stone sides, which fill their columns.
// Each winner is refined by least squares on its inliers (like SACSegmentation's
// optimize_coefficients), its inliers are removed, and the next plane is sought.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

/// One segmented plane: a x + b y + c z + d = 0 with (a, b, c) unit and c > 0.
struct PlaneSegment {
  Eigen::Vector4d plane{0, 0, 1, 0};
  int inliers = 0;  ///< voxels labelled with this plane
};

/// Least-squares plane through points given by their sums (centroid and the covariance's
/// smallest eigenvector). Returns false for fewer than 3 points or a degenerate set.
struct PlaneMoments {
  double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  void Add(double x, double y, double z) {
    n += 1;
    sx += x; sy += y; sz += z;
    sxx += x * x; sxy += x * y; sxz += x * z;
    syy += y * y; syz += y * z; szz += z * z;
  }
  bool Fit(Eigen::Vector4d* plane) const;
};

class HorizontalPlaneSegmenter {
 public:
  /// Labels every voxel of `cloud` with the index of its plane in `planes`, or -1.
  /// Uses o.plane_distance_m, plane_axis_angle_deg, ransac_*, max_planes,
  /// min_plane_area_m2, plane_refinements. Deterministic for a given o.ransac_seed.
  void Run(const VoxelCloud& cloud, const MapperOptions& o, std::vector<PlaneSegment>* planes,
           std::vector<std::int16_t>* label);

 private:
  std::uint64_t NextRandom();
  std::uint32_t Uniform(std::uint32_t n) { return static_cast<std::uint32_t>((NextRandom() >> 32) * n >> 32); }

  std::uint64_t rng_ = 0;
  std::vector<std::int32_t> remaining_;  // voxels not yet in a plane
  std::vector<std::int32_t> seeds_;      // remaining voxels in flat columns
  std::vector<std::uint8_t> flat_;       // per voxel: its column spans <= 2 plane_distance_m
  std::vector<std::int32_t> inliers_;
  std::vector<float> sx_, sy_, sz_;      // scoring subset
};

}  // namespace footfall::mapping
