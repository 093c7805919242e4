#include "footfall/mapping/terrain_mapper.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "footfall/mapping/crop.hpp"
#include "footfall/mapping/depth_to_points.hpp"
#include "footfall/mapping/empty_map.hpp"
#include "footfall/mapping/map_output.hpp"
#include "footfall/mapping/octree_builder.hpp"
#include "footfall/mapping/plane_segmenter.hpp"
#include "footfall/mapping/region_splitter.hpp"
#include "footfall/mapping/terrain_grid_builder.hpp"
#include "footfall/mapping/voxel_downsampler.hpp"

namespace footfall::mapping {

const char* ToString(MapStatus s) {
  switch (s) {
    case MapStatus::kOk: return "ok";
    case MapStatus::kBadFrame: return "bad_frame";
    case MapStatus::kBadPose: return "bad_pose";
    case MapStatus::kNoValidDepth: return "no_valid_depth";
    case MapStatus::kNoPointsInRegion: return "no_points_in_region";
    case MapStatus::kNoPlanes: return "no_planes";
    case MapStatus::kNoSteppableRegion: return "no_steppable_region";
  }
  return "unknown";
}

const char* ToString(MapperBackendKind kind) {
  switch (kind) {
    case MapperBackendKind::kNative: return "native";
    case MapperBackendKind::kPcl: return "pcl";
  }
  return "unknown";
}

bool ParseMapperBackend(const std::string& name, MapperBackendKind* kind) {
  for (MapperBackendKind k : {MapperBackendKind::kNative, MapperBackendKind::kPcl})
    if (name == ToString(k)) {
      *kind = k;
      return true;
    }
  return false;
}

std::string CheckCameraPose(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return "base_T_optical is not finite";
  const Eigen::Matrix3d R = T.linear();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-3 || R.determinant() < 0.0) {
    std::ostringstream s;
    s << "base_T_optical rotation is not a rotation (|R^T R - I| = " << err
      << ", det = " << R.determinant() << ")";
    return s.str();
  }
  return "";
}

struct TerrainMapper::Impl {
  MapperOptions options;
  PointSet points, cropped;
  VoxelCloud voxels;
  VoxelDownsampler downsampler;
  HorizontalPlaneSegmenter segmenter;
  std::vector<PlaneSegment> planes;
  std::vector<std::int16_t> labels;
  RegionSplitter splitter;
  std::vector<RegionCandidate> candidates;
  TerrainGridBuilder grid_builder;
  OctreeBuilder octree;
  PointSet traversable;      // the last frame's, for the tree built on demand
  bool tree_current = false;  // octree's tree holds `traversable`
  std::uint32_t frame_seq = 0;

  // The last frame's OcTree, built from `traversable` when first asked for.
  OctreeBuilder& Tree() {
    if (!tree_current) {
      octree.Build(traversable, options.voxel_size_m);
      tree_current = true;
    }
    return octree;
  }
};

TerrainMapper::TerrainMapper(const MapperOptions& options) : impl_(std::make_unique<Impl>()) {
  SetOptions(options);
}
TerrainMapper::~TerrainMapper() = default;

void TerrainMapper::SetOptions(const MapperOptions& options) {
  const std::string why = options.Validate();
  if (!why.empty()) throw std::invalid_argument("TerrainMapper: " + why);
  impl_->options = options;
}

const MapperOptions& TerrainMapper::options() const { return impl_->options; }
const PointSet& TerrainMapper::last_cloud() const { return impl_->points; }
const octomap::OcTree& TerrainMapper::octree() const { return impl_->Tree().tree(); }
bool TerrainMapper::WriteOctreeFile(const std::string& path) const {
  return impl_->Tree().WriteFile(path);
}

void TerrainMapper::Process(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical,
                            TerrainMap* out) {
  Impl& m = *impl_;
  const MapperOptions& o = m.options;
  const double t_start = MapperNowUs();
  out->frame_seq = ++m.frame_seq;
  out->times = StageTimes{};
  out->counts = MapCounts{};
  out->octomap_resolution = o.voxel_size_m;
  out->octomap_id = "OcTree";
  terrain::SteppableGeometry& geo = out->geometry;
  geo.stamp_s = frame.stamp_s;
  out->traversable_points.size = 0;
  m.traversable.size = 0;
  m.tree_current = false;
  m.points.size = 0;

  // Every early exit leaves an empty geometry, an empty tree and the reason.
  auto finish_empty = [&](MapStatus status, const std::string& why) {
    MakeEmpty(status, why, o, out);
    m.traversable.size = 0;
    out->times.total_us = MapperNowUs() - t_start;
  };

  const std::string frame_problem = frame.Check();
  if (!frame_problem.empty()) return finish_empty(MapStatus::kBadFrame, frame_problem);
  const std::string pose_problem = CheckCameraPose(base_T_optical);
  if (!pose_problem.empty()) return finish_empty(MapStatus::kBadPose, pose_problem);

  double t = MapperNowUs();
  out->counts.depth = DepthToPoints(frame, base_T_optical, o.min_depth_m, o.max_depth_m, &m.points);
  out->times.depth_to_points_us = MapperNowUs() - t;
  const DepthConversionStats& ds = out->counts.depth;
  if (ds.valid == 0) return finish_empty(MapStatus::kNoValidDepth, NoValidDepthReason(ds, o));

  t = MapperNowUs();
  out->counts.cropped_points = CropToRegionOfInterest(m.points, o.roi, &m.cropped);
  out->times.crop_us = MapperNowUs() - t;
  if (m.cropped.size == 0)
    return finish_empty(MapStatus::kNoPointsInRegion, NoPointsInRegionReason(o, ds.valid));

  t = MapperNowUs();
  m.downsampler.Run(m.cropped, o.roi, o.voxel_size_m, &m.voxels);
  out->times.downsample_us = MapperNowUs() - t;
  out->counts.voxels = m.voxels.points.size;

  t = MapperNowUs();
  m.segmenter.Run(m.voxels, o, &m.planes, &m.labels);
  out->times.segmentation_us = MapperNowUs() - t;
  out->counts.planes = static_cast<int>(m.planes.size());
  if (m.planes.empty()) return finish_empty(MapStatus::kNoPlanes, NoPlanesReason(o, m.voxels.points.size));

  t = MapperNowUs();
  RegionSplitStats split;
  SampleFootprint footprint;
  footprint.camera = base_T_optical.translation().cast<float>();
  footprint.inv_focal_px =
      o.splat_sample_footprint ? static_cast<float>(1.0 / frame.intrinsics.fx) : 0.0f;
  m.splitter.Run(m.voxels, m.planes, m.labels, footprint, o, &m.candidates, &split);
  out->times.region_split_us = MapperNowUs() - t;
  out->counts.region_candidates = static_cast<int>(m.candidates.size());
  out->counts.rejected_small = split.too_small;
  out->counts.rejected_tilted = split.too_tilted;

  t = MapperNowUs();
  GridBuildStats gs;
  m.grid_builder.Build(m.voxels, m.planes, m.candidates, o, &geo, &m.traversable, &gs);
  out->times.grid_build_us = MapperNowUs() - t;
  out->counts.rejected_small += gs.too_small;
  out->counts.rejected_narrow = gs.too_narrow;
  out->counts.forbidden = gs.forbidden;
  out->counts.traversable_points = m.traversable.size;
  if (geo.regions.empty())
    return finish_empty(MapStatus::kNoSteppableRegion, NoSteppableRegionReason(out->counts, split.components));

  FinishSteppableMap(m.traversable, o, t_start, &m.octree, out);
}

}  // namespace footfall::mapping
