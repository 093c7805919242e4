// Stage 5, before the connected components: the cells beside a small height step.
//
// One RANSAC plane of Sec. IV holds every voxel within plane_distance_m (1.5 cm) of it, so
// two surfaces that touch with tops 1 to 2 cm apart (the `touching` tiles, stepping stones
// touching at a corner) are one plane, and its connected components one region across the
// joint; greedy extraction also deals one surface's voxels to two planes, whose pieces the
// splitter merges again. The planner then puts a sole across the joint. Footfall's
// addition (not in the paper): find those steps on a raster of measured heights that does
// not depend on which plane took which voxel, and take the cells beside them out of every
// plane's mask, so each surface becomes its own piece.
//
// Per cell, h = the mean z of the labelled voxels within plane_distance_m of the highest
// one (the top surface), in cells whose voxels span at most 2 plane_distance_m in z (the
// segmenter's "flat" cells: a column holding a stone's side, which faces the camera on the
// near edges, has no height). For each pair of 4-neighbour cells a | b, the contrast is
// |mean(A) - mean(B)| over two blocks of kBlockDepthM x (2 kBlockHalfWidthM + one cell)
// that start at a and at b and extend away from the joint, counting only cells within
// 2 plane_distance_m of the pair (another surface does not blur the contrast), and only
// blocks whose surface reaches half their depth (a stone's outermost row, which also
// catches the top of its side, reads a few millimetres low and is not a step). A link is a
// step when
//   region_step_m < contrast < 2 plane_distance_m   (larger steps are different planes),
// - the contrast exceeds that of the links a block depth before and after it by
//   kSlopeMargin region_step_m (a slope gives every link about the same contrast: 4 cells
//   of a 5 deg ramp are 3.5 mm, of 10 deg 7 mm; a step only the links at the joint),
// - it is a local maximum across the joint (so one link marks it, not a band),
// - and a parallel link next to it is above region_step_m too (a joint is a line; a lone
//   noisy link is not).
// Both cells of a step link are step cells. A closing of the step cells (5 x 5 at 1 cm)
// fills the gaps up to kStepGapM that noise and sparse far rows leave in a joint's line
// (there the maximum wanders by a cell or two from row to row), and pieces of step cells
// shorter than kMinStepLineM are dropped (noise: a hole in one surface, not a joint).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

class StepEdgeDetector {
 public:
  // Sizes in metres, so 0.5 cm maps (the narrow path) compare the same areas as 1 cm maps
  // with four times the cells: 4 x 7 cells at 1 cm, 8 x 13 at 0.5 cm.
  static constexpr double kBlockDepthM = 0.04;      ///< each block along the link, m
  static constexpr double kBlockHalfWidthM = 0.03;  ///< either side of the link's line, m
  static constexpr double kStepGapM = 0.02;  ///< gaps in a joint's line up to this are closed
  static constexpr double kMinStepLineM = 0.05;  ///< shorter pieces of step cells are noise
  static constexpr int kMinBlockCells = 3;   ///< a block with fewer measured cells: no test
  static constexpr float kSlopeMargin = 0.3f;  ///< of region_step_m, over the links around

  /// Fills *step (cloud.grid.cells() entries, 1 = beside a step) from the voxels with
  /// label >= 0. With o.region_step_m == 0 every entry is 0. Returns the number of step
  /// cells. Buffers are kept between calls.
  int Run(const VoxelCloud& cloud, const std::vector<std::int16_t>& label, const MapperOptions& o,
          std::vector<std::uint8_t>* step);

  /// The measured top height per cell of the last Run (NaN: no labelled voxel), m.
  const std::vector<float>& heights() const { return height_; }
  /// The contrast of the link from each cell to its +x (+y) neighbour in the last Run, m.
  const std::vector<float>& contrast_x() const { return contrast_x_; }
  const std::vector<float>& contrast_y() const { return contrast_y_; }

 private:
  // Contrast of the link from cell (x, y) to (x + dx, y + dy), 0 when it cannot be tested.
  float Contrast(const GridGeometry& g, int x, int y, int dx, int dy, float band) const;

  std::vector<float> height_;
  std::vector<float> contrast_x_, contrast_y_;  // link to the +x / +y neighbour
  std::vector<double> count_, sum_;             // integral images of the measured heights
  std::vector<float> max_x_, min_x_, max_y_, min_y_;  // sliding extremes over the blocks
  std::vector<float> levels_x_, levels_y_;            // lines with a measured cell, per block
  std::vector<std::uint8_t> raw_;
  int depth_ = 4, half_ = 3, min_levels_ = 2, closing_ = 5;  // in cells, set per Run
  cv::Mat kernel_, labels_, comp_stats_, comp_centroids_;
  std::vector<std::uint8_t> keep_;
};

}  // namespace footfall::mapping
