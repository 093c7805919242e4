// The `pcl` backend of the terrain mapper: the pipeline of paper Sec. IV written with PCL's
// own stages, the straightforward reference the fast `native` backend (TerrainMapper) is
// checked against:
//   DepthToPoints (as native) -> pcl::CropBox -> pcl::VoxelGrid
//   -> pcl::SACSegmentation (SACMODEL_PERPENDICULAR_PLANE about the levelled z axis, RANSAC),
//      planes one after another, each plane's inliers removed before the next is sought
//   -> pcl::EuclideanClusterExtraction per plane (one cluster per stone); a cluster with
//      tops at two heights (touching stones 1.5 cm or more apart in height, which share a
//      plane's band) is split at the step by pcl::SACSegmentation at half the distance,
//      within 1 deg of level; each piece refitted by least squares and dropped when tilted
//      beyond max_region_tilt_deg; under forbid_lowest a piece at the floor's height on
//      another plane is floor too
//   -> the same TerrainGrid, PlanarRegions and OcTree bytes as native (TerrainGridBuilder,
//      OctreeBuilder), so both fill the same TerrainMap.
// The crop and downsample stages can be replaced by any pcl::Filter<pcl::PointXYZ>
// (SetStageFilter). This header names PCL types but includes no PCL header: only the code
// that swaps a stage needs PCL's.
#pragma once

#include <memory>
#include <string>

#include "footfall/mapping/mapper_backend.hpp"
#include "footfall/mapping/terrain_mapper.hpp"

namespace pcl {
struct PointXYZ;
template <typename PointT>
class Filter;
}  // namespace pcl

namespace footfall::mapping {

/// What the PCL stages need beyond MapperOptions (whose RANSAC sampling tricks are the
/// native backend's own). MapperOptions fields the PCL stages read: roi, voxel_size_m,
/// plane_distance_m, plane_axis_angle_deg, max_planes, min_plane_area_m2,
/// region_gap_close_m (the clusters' distance tolerance), min_region_area_m2,
/// max_region_tilt_deg, splat_sample_footprint, the floor and output fields.
struct PclStageOptions {
  /// pcl::SACSegmentation::setMaxIterations per plane (PCL's RANSAC may stop earlier, at
  /// its 0.99 probability of having drawn an outlier-free sample). >= 1.
  int ransac_iterations = 1000;
  /// pcl::EuclideanClusterExtraction::setMinClusterSize: smaller clusters are noise. >= 1.
  int min_cluster_points = 3;

  /// "" when valid, else "PclStageOptions.<field> = <value>: <rule>".
  std::string Validate() const;
};

/// The stages SetStageFilter can replace.
enum class PclStage {
  kCrop,        ///< default pcl::CropBox on MapperOptions::roi
  kDownsample,  ///< default pcl::VoxelGrid with voxel_size_m leaves
};

class PclTerrainMapper : public MapperBackend {
 public:
  using PointFilter = pcl::Filter<pcl::PointXYZ>;

  /// @throws std::invalid_argument naming the field when either Validate() fails.
  explicit PclTerrainMapper(const MapperOptions& options = MapperOptions{},
                            const PclStageOptions& stages = PclStageOptions{});
  ~PclTerrainMapper() override;
  PclTerrainMapper(const PclTerrainMapper&) = delete;
  PclTerrainMapper& operator=(const PclTerrainMapper&) = delete;

  void SetOptions(const MapperOptions& options) override;
  const MapperOptions& options() const override;
  const PclStageOptions& stage_options() const;
  MapperBackendKind kind() const override { return MapperBackendKind::kPcl; }

  /// Replaces `stage` by `filter` (any PCL filter: pcl::PassThrough,
  /// pcl::StatisticalOutlierRemoval, pcl::ApproximateVoxelGrid, ...); nullptr restores the
  /// default. The mapper sets the filter's input cloud every frame and takes its output as
  /// the stage's. Points the crop lets through outside the roi are left out of the grid
  /// (counted in MapCounts::cropped_points all the same).
  void SetStageFilter(PclStage stage, std::shared_ptr<PointFilter> filter);

  /// See MapperBackend::Process. Stage times go to the same StageTimes fields as native
  /// (depth_to_points_us includes filling the pcl::PointCloud; region_split_us is the
  /// clustering, the refits and the cells of each cluster).
  void Process(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical, TerrainMap* out) override;

  const PointSet& last_cloud() const override;
  const octomap::OcTree& octree() const override;
  bool WriteOctreeFile(const std::string& path) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A mapper of the given kind (the adapter's `backend` parameter).
/// @throws std::invalid_argument as the constructors.
std::unique_ptr<MapperBackend> MakeMapperBackend(MapperBackendKind kind, const MapperOptions& options);

}  // namespace footfall::mapping
