// Stage 5 of Sec. IV: split each segmented plane into its connected pieces (one per stone)
// and drop pieces outside an angular range of the floor ("to ignore non-terrain planes such
// as walls"). Connected components on the x-y grid replace pcl::EuclideanClusterExtraction,
// which costs ~114 ms a frame as Debian builds it (DEPENDENCY-NOTES), for ~1 ms.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/plane_segmenter.hpp"
#include "footfall/mapping/point_set.hpp"
#include "footfall/mapping/step_edges.hpp"

namespace footfall::mapping {

/// One connected piece of one plane.
struct RegionCandidate {
  int plane = -1;                            ///< index of its RANSAC plane
  Eigen::Vector4d plane_coeffs{0, 0, 1, 0};  ///< its own least-squares plane, c > 0
  std::vector<std::int32_t> cells;           ///< grid cells it covers (gaps closed)
  int voxels = 0;                            ///< inlier voxels it was fitted on
  PlaneMoments moments;                      ///< of those voxels
};

struct RegionSplitStats {
  int components = 0;   ///< connected pieces over all planes
  int too_small = 0;    ///< dropped: area < min_region_area_m2
  int too_tilted = 0;   ///< dropped: own plane tilted > max_region_tilt_deg (walls, sides)
  int merged = 0;       ///< pieces joined to a touching piece of another plane
  int step_cells = 0;   ///< cells beside a small height step, taken out of every plane's mask
};

/// Where the samples came from: a voxel at range r from the camera stands for a patch about
/// r / f wide (f = focal length in pixels), which matters once that exceeds a cell.
struct SampleFootprint {
  Eigen::Vector3f camera = Eigen::Vector3f::Zero();  ///< camera centre, levelled base frame, m
  float inv_focal_px = 0.0f;                         ///< 1 / fx; 0 = points mark their own cell only
};

/// Marks on `mask` (a window of g whose cell (0, 0) is grid cell (rx, ry)) the cells whose
/// centres lie within half the sample footprint of the voxel at (px, py, pz) in x and y
/// (nothing when footprint.inv_focal_px is 0). The voxel's own cell is the caller's.
void MarkSampleFootprint(const GridGeometry& g, float px, float py, float pz,
                         const SampleFootprint& footprint, int rx, int ry, cv::Mat* mask);

/// The side k of the k x k closing that fills gaps up to region_gap_close_m (k odd, 1 = none).
int GapClosingKernelSize(const MapperOptions& o);

class RegionSplitter {
 public:
  /// Finally, pieces of different planes that touch or overlap and agree (normals within
  /// plane_axis_angle_deg, heights within plane_distance_m at both centroids) are merged:
  /// a RANSAC plane tilted within the cone can take part of a stone and leave the rest to
  /// the next plane.
  /// For each plane: its inlier cells on cloud.grid (each voxel marks the cells whose centres
  /// lie within half its footprint r / f, so sparse far rows keep their true extent rather
  /// than shrinking to the last sample's cell), gaps up to region_gap_close_m closed
  /// (morphological closing), the cells beside a small height step removed
  /// (StepEdgeDetector, region_step_m: one plane holds surfaces up to 2 plane_distance_m
  /// apart), 8-connected components, each component refitted by least squares on its
  /// voxels and kept if large and level enough.
  void Run(const VoxelCloud& cloud, const std::vector<PlaneSegment>& planes,
           const std::vector<std::int16_t>& label, const SampleFootprint& footprint,
           const MapperOptions& o, std::vector<RegionCandidate>* out, RegionSplitStats* stats);

  /// The final step of Run alone, for a pipeline that found its pieces another way (the
  /// PCL backend's clusters): pieces that touch (share or 4-neighbour a cell) and agree
  /// (normals within plane_axis_angle_deg, heights within plane_distance_m at both
  /// centroids) become one; counts the joins in stats->merged.
  void MergeTouching(const GridGeometry& g, const MapperOptions& o,
                     std::vector<RegionCandidate>* cands, RegionSplitStats* stats);

 private:
  std::vector<std::vector<std::int32_t>> plane_voxels_;
  std::vector<cv::Rect> bbox_;
  std::vector<int> comp_to_cand_;
  std::vector<PlaneMoments> moments_;
  std::vector<std::int32_t> owner_;   // per cell, a candidate covering it
  std::vector<std::int32_t> parent_;  // union-find over candidates
  std::vector<std::int32_t> stamp_;   // per cell, dedupes merged cells
  std::vector<RegionCandidate> merged_;
  cv::Mat mask_, closed_, labels_, comp_stats_, comp_centroids_, kernel_;
  std::vector<std::uint64_t> mask_mem_, closed_mem_, labels_mem_;  // behind the three Mats
  std::vector<int> x0_, y0_, x1_, y1_;                              // plane bounding boxes
  std::vector<std::int32_t> slot_;
  StepEdgeDetector steps_;
  std::vector<std::uint8_t> step_cells_;  // per grid cell, 1 = beside a small step
  int kernel_size_ = -1;
};

}  // namespace footfall::mapping
