// The terrain mapper of paper Sec. IV: one depth frame in, the steppable geometry of the
// ground ahead out, fresh every frame (no SLAM, no global map), so the map follows a stone
// that moves. Stages, each a named and separately timed function:
//   DepthToPoints -> CropToRegionOfInterest -> VoxelDownsampler -> HorizontalPlaneSegmenter
//   -> RegionSplitter -> TerrainGridBuilder -> OctreeBuilder
// A TerrainMapper keeps every buffer between frames; after the first frames of a given
// size it does not grow them (small allocations remain: OpenCV scratch, region outlines).
// One mapper per thread: Process is not thread-safe. This is the `native` backend;
// PclTerrainMapper (footfall_mapping_pcl) runs the same pipeline with PCL's stages.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/mapping/depth_conversion_stats.hpp"
#include "footfall/mapping/depth_frame.hpp"
#include "footfall/mapping/mapper_backend.hpp"
#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"
#include "footfall/terrain/steppable_geometry.hpp"

namespace footfall::mapping {

/// Why a map is what it is. Anything but kOk comes with an empty geometry and a reason.
enum class MapStatus {
  kOk,                 ///< at least one steppable region
  kBadFrame,           ///< empty frame, wrong size or bad intrinsics
  kBadPose,            ///< base_T_optical not finite or not a rotation
  kNoValidDepth,       ///< every pixel NaN, 0, inf or out of [min_depth_m, max_depth_m]
  kNoPointsInRegion,   ///< valid points, none inside the region of interest
  kNoPlanes,           ///< no near-horizontal plane large enough
  kNoSteppableRegion,  ///< planes found, every region rejected (or forbidden)
};
const char* ToString(MapStatus s);

/// Wall time of each stage of the last frame, us.
struct StageTimes {
  double depth_to_points_us = 0;
  double crop_us = 0;
  double downsample_us = 0;
  double segmentation_us = 0;  ///< RANSAC planes
  double region_split_us = 0;  ///< connected pieces, tilt filter
  double grid_build_us = 0;    ///< TerrainGrid, PlanarRegions, traversable points
  double octree_us = 0;        ///< the OcTree's binary stream (OctreeBuilder::Encode)
  double total_us = 0;
};

/// What each stage kept, for logs and for the reason of an empty map.
struct MapCounts {
  DepthConversionStats depth;
  std::size_t cropped_points = 0;
  std::size_t voxels = 0;
  int planes = 0;
  int region_candidates = 0;
  int rejected_small = 0;     ///< pieces below min_region_area_m2
  int rejected_tilted = 0;    ///< pieces tilted beyond max_region_tilt_deg (walls, sides)
  int rejected_narrow = 0;    ///< pieces below min_region_inradius_m
  int forbidden = 0;          ///< pieces taken for the forbidden floor
  std::size_t traversable_points = 0;
};

/// One frame's result: the steppable geometry plus what a TerrainMap message carries
/// beside it (SteppableGeometry has no reason field and no octree).
struct TerrainMap {
  terrain::SteppableGeometry geometry;  ///< levelled base frame at geometry.stamp_s
  MapStatus status = MapStatus::kBadFrame;
  std::string empty_reason;             ///< "" iff status == kOk
  std::uint32_t frame_seq = 0;          ///< frames processed by this mapper, from 1
  /// OcTree::writeBinaryData of the traversable voxels (written by OctreeBuilder::Encode,
  /// byte-identical): octomap_msgs/Octomap.data with binary = true, id = octomap_id,
  /// resolution = octomap_resolution. Empty (an empty tree's stream) when the map is empty
  /// or build_octree is off.
  std::vector<std::int8_t> octomap_data;
  std::string octomap_id = "OcTree";
  double octomap_resolution = 0.01;     ///< m
  PointSet traversable_points;          ///< voxels on steppable regions (PointCloud2)
  StageTimes times;
  MapCounts counts;
};

class TerrainMapper : public MapperBackend {
 public:
  /// @throws std::invalid_argument naming the field when options.Validate() fails.
  explicit TerrainMapper(const MapperOptions& options = MapperOptions{});
  ~TerrainMapper() override;
  TerrainMapper(const TerrainMapper&) = delete;
  TerrainMapper& operator=(const TerrainMapper&) = delete;

  /// @throws std::invalid_argument as the constructor; the mapper keeps its old options then.
  void SetOptions(const MapperOptions& options) override;
  const MapperOptions& options() const override;
  MapperBackendKind kind() const override { return MapperBackendKind::kNative; }

  /// See MapperBackend::Process.
  void Process(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical, TerrainMap* out) override;

  const PointSet& last_cloud() const override;
  /// The last frame's OcTree (empty after a bad frame), built from the traversable
  /// voxels on the first call after a frame (octomap_data does not need it).
  const octomap::OcTree& octree() const override;
  /// Writes the last frame's OcTree as a .bt file; false if it cannot be written.
  bool WriteOctreeFile(const std::string& path) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall::mapping
