// Stage 6 of Sec. IV: "the planes classified as traversable are chosen" and turned into the
// steppable geometry G the planner queries (Sec. V): the TerrainGrid (region id, surface
// height and distance to the region's edge per cell) and the PlanarRegion list.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/plane_segmenter.hpp"
#include "footfall/mapping/point_set.hpp"
#include "footfall/mapping/region_splitter.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::mapping {

struct GridBuildStats {
  int forbidden = 0;       ///< regions dropped as forbidden floor
  int too_small = 0;       ///< dropped after overlaps were resolved: area too small
  int too_narrow = 0;      ///< dropped: inradius < min_region_inradius_m
  int floor_plane = -1;    ///< kForbidLowest: the plane taken for the floor, else -1
};

/// kForbidLowest's floor: the plane lowest at the roi's centre among those with at least
/// floor_min_area_m2 of inliers (voxel_size_m cells), or -1.
int LowestFloorPlane(const std::vector<PlaneSegment>& planes, const MapperOptions& o);

class TerrainGridBuilder {
 public:
  /// Fills geometry->grid and geometry->regions from the candidates. Where two regions
  /// cover one cell the higher surface wins (a foot lands on the stone, not the floor under
  /// its edge). Edge distance of a cell = (distance transform of its region's mask - 1/2)
  /// cells: from the cell centre to the region outline, cells beyond the grid count as
  /// outside. Boundaries: the outer contour, simplified (0.7 cell), pushed out half a cell
  /// so it lies on the cells' outer edges, counter-clockwise in x-y.
  /// Also writes the traversable voxels (those within plane_distance_m of their cell's
  /// surface) to `traversable` when it is not null.
  void Build(const VoxelCloud& cloud, const std::vector<PlaneSegment>& planes,
             const std::vector<RegionCandidate>& candidates, const MapperOptions& o,
             terrain::SteppableGeometry* geometry, PointSet* traversable, GridBuildStats* stats);

 private:
  std::vector<std::int16_t> remap_;
  std::vector<char> forbidden_;
  cv::Mat mask_, dist_;
  std::vector<std::uint64_t> mask_mem_, dist_mem_;  // behind the two Mats
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<cv::Point> approx_;
};

}  // namespace footfall::mapping
