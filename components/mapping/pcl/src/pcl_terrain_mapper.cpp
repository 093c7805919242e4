// The `pcl` backend (see the header). Every PCL algorithm header of the product is
// included here and in pcl_cloud.cpp only: a translation unit with PCL's templates costs
// seconds and about 1 GiB to compile (DEPENDENCY-NOTES).
#include "footfall/mapping/pcl_terrain_mapper.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "footfall/mapping/depth_to_points.hpp"
#include "footfall/mapping/empty_map.hpp"
#include "footfall/mapping/map_output.hpp"
#include "footfall/mapping/octree_builder.hpp"
#include "footfall/mapping/pcl_cloud.hpp"
#include "footfall/mapping/plane_segmenter.hpp"
#include "footfall/mapping/region_splitter.hpp"
#include "footfall/mapping/terrain_grid_builder.hpp"
#include "footfall/mapping/voxel_downsampler.hpp"

namespace footfall::mapping {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// The levels inside one cluster (SplitAtSteps) are within this of level, deg: a plane
// within plane_axis_angle_deg (3) rises 1.8 cm over the 0.34 m between the centres of two
// stones that touch at a corner, and with half plane_distance_m holds both tops 2 cm apart.
// A surface tilted more is cut into level strips, which MergeTouching joins again (their
// own least-squares planes agree).
constexpr double kLevelAxisAngleDeg = 1.0;

// True when the cluster with moments `m` lies within floor_tolerance_m of the floor plane
// at its own centroid (kForbidLowest: the floor is the lowest large plane).
bool IsFloorPiece(const Eigen::Vector4d& floor, const PlaneMoments& m, const MapperOptions& o) {
  const double x = m.sx / m.n, y = m.sy / m.n, z = m.sz / m.n;
  const double floor_z = -(floor[0] * x + floor[1] * y + floor[3]) / floor[2];
  return std::abs(z - floor_z) < o.floor_tolerance_m;
}

}  // namespace

std::string PclStageOptions::Validate() const {
  std::ostringstream s;
  if (ransac_iterations < 1) s << "PclStageOptions.ransac_iterations = " << ransac_iterations << ": must be >= 1";
  else if (min_cluster_points < 1)
    s << "PclStageOptions.min_cluster_points = " << min_cluster_points << ": must be >= 1";
  return s.str();
}

struct PclTerrainMapper::Impl {
  MapperOptions options;
  PclStageOptions stages;
  std::shared_ptr<PointFilter> crop_override, downsample_override;

  PointSet points;  // stage 1, also last_cloud()
  Cloud::Ptr cloud{new Cloud}, cropped{new Cloud}, down{new Cloud};
  pcl::CropBox<pcl::PointXYZ> crop;
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
  pcl::SACSegmentation<pcl::PointXYZ> segmentation;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> clustering;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
  pcl::SACSegmentation<pcl::PointXYZ> level_segmentation;  // the levels inside one cluster
  std::vector<pcl::PointIndices> pieces;
  std::vector<pcl::Indices> levels_of_cluster;

  std::vector<PlaneSegment> planes;
  std::vector<pcl::PointIndices::Ptr> plane_inliers;  // indices into *down, per plane
  std::vector<pcl::PointIndices> clusters;
  VoxelCloud voxels;  // *down on the roi's raster, for the grid builder
  std::vector<RegionCandidate> candidates;
  RegionSplitter merger;  // only its MergeTouching
  TerrainGridBuilder grid_builder;
  OctreeBuilder octree;
  PointSet traversable;
  bool tree_current = false;
  std::uint32_t frame_seq = 0;
  bool skipped_floor = false;  // the last frame's floor plane was not clustered
  int floor_pieces = 0;        // the last frame's clusters at the floor's height on other planes
  cv::Mat mask, closed, kernel;
  int kernel_size = -1;

  OctreeBuilder& Tree() {
    if (!tree_current) {
      octree.Build(traversable, options.voxel_size_m);
      tree_current = true;
    }
    return octree;
  }

  // Stage 4: near-horizontal planes one after another (as bench_mapping's reference did
  // with ExtractIndices, here with index lists so every plane indexes *down).
  void SegmentPlanes() {
    const MapperOptions& o = options;
    planes.clear();
    plane_inliers.clear();
    segmentation.setOptimizeCoefficients(true);
    segmentation.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setAxis(Eigen::Vector3f::UnitZ());
    segmentation.setEpsAngle(o.plane_axis_angle_deg * M_PI / 180.0);
    segmentation.setDistanceThreshold(o.plane_distance_m);
    segmentation.setMaxIterations(stages.ransac_iterations);
    segmentation.setInputCloud(down);
    const double res = o.voxel_size_m;
    const std::size_t min_inliers =
        static_cast<std::size_t>(std::max(3.0, std::ceil(o.min_plane_area_m2 / (res * res))));
    pcl::IndicesPtr remaining(new pcl::Indices(down->size()));
    for (std::size_t i = 0; i < down->size(); ++i) (*remaining)[i] = static_cast<pcl::index_t>(i);
    std::vector<char> taken(down->size(), 0);
    while (static_cast<int>(planes.size()) < o.max_planes && remaining->size() >= min_inliers) {
      pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
      pcl::ModelCoefficients coeffs;
      segmentation.setIndices(remaining);
      segmentation.segment(*inliers, coeffs);
      if (inliers->indices.size() < min_inliers || coeffs.values.size() != 4) break;
      Eigen::Vector4d pl(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]);
      const double norm = pl.head<3>().norm();
      if (!(norm > 0)) break;
      pl /= pl[2] < 0 ? -norm : norm;  // c > 0, as PlaneSegment wants
      planes.push_back({pl, static_cast<int>(inliers->indices.size())});
      for (pcl::index_t i : inliers->indices) taken[i] = 1;
      plane_inliers.push_back(inliers);
      pcl::IndicesPtr rest(new pcl::Indices);
      rest->reserve(remaining->size() - inliers->indices.size());
      for (pcl::index_t i : *remaining)
        if (!taken[i]) rest->push_back(i);
      remaining = rest;
    }
  }

  // The raster the grid builder reads: *down's points with their cells. Points outside
  // the raster (a user's crop filter may let them through) leave *down here, so every
  // index of the later stages has a cell.
  void IndexVoxels() {
    const MapperOptions& o = options;
    voxels.grid = GridForRegion(o.roi, o.voxel_size_m);
    const GridGeometry& g = voxels.grid;
    voxels.points.Reserve(down->size());
    if (voxels.cell.size() < down->size()) voxels.cell.resize(down->size());
    const double inv = 1.0 / g.resolution;
    std::size_t n = 0;
    for (std::size_t i = 0; i < down->size(); ++i) {
      const pcl::PointXYZ p = (*down)[i];
      // The roi's far edges are open in the native crop and closed in pcl::CropBox: a
      // point exactly on x_max or y_max belongs to the last cell.
      const int ix = std::min(g.width - 1, static_cast<int>(std::floor((p.x - g.origin_x) * inv)));
      const int iy = std::min(g.height - 1, static_cast<int>(std::floor((p.y - g.origin_y) * inv)));
      if (!(ix >= 0 && iy >= 0 && std::isfinite(p.z)) || p.x > o.roi.x_max || p.y > o.roi.y_max) continue;
      (*down)[n] = p;
      voxels.points.x[n] = p.x;
      voxels.points.y[n] = p.y;
      voxels.points.z[n] = p.z;
      voxels.cell[n] = iy * g.width + ix;
      ++n;
    }
    down->resize(n);
    down->width = static_cast<std::uint32_t>(n);
    down->height = 1;
    voxels.points.size = n;
  }

  // Stage 5a: one cluster holding surfaces at two heights becomes one piece per height.
  // A plane's band of +-plane_distance_m holds two touching stones whose tops are 1.5 to
  // 3 cm apart (a level plane between them, or one tilted across them within
  // plane_axis_angle_deg), and the side faces' voxels join them into one Euclidean
  // cluster, whose least-squares plane is then 1 to 1.5 cm off both tops. Inside the
  // cluster, pcl::SACSegmentation with half plane_distance_m finds its levels one after
  // another (voxel centroids on one top scatter 3 to 5 mm, so one top is one level); levels
  // nearer than plane_distance_m to a kept one at the cluster's centroid are its noise, not
  // a step (MergeTouching would join such pieces again). With two or more levels each voxel
  // goes to the nearest, and each level's voxels are clustered again (a level's voxels on
  // the other stone's side face are a piece of their own, dropped as small or narrow).
  void SplitAtSteps(const pcl::Indices& cluster, std::vector<pcl::PointIndices>* out) {
    const MapperOptions& o = options;
    const double res = o.voxel_size_m;
    const std::size_t min_inliers =
        static_cast<std::size_t>(std::max(3.0, std::ceil(o.min_plane_area_m2 / (res * res))));
    auto keep_whole = [&] {
      out->emplace_back();
      out->back().indices = cluster;
    };
    if (cluster.size() < 2 * min_inliers) return keep_whole();
    double cx = 0, cy = 0;
    for (pcl::index_t i : cluster) {
      cx += voxels.points.x[i];
      cy += voxels.points.y[i];
    }
    cx /= static_cast<double>(cluster.size());
    cy /= static_cast<double>(cluster.size());
    level_segmentation.setOptimizeCoefficients(true);
    level_segmentation.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    level_segmentation.setMethodType(pcl::SAC_RANSAC);
    level_segmentation.setAxis(Eigen::Vector3f::UnitZ());
    level_segmentation.setEpsAngle(std::min(o.plane_axis_angle_deg, kLevelAxisAngleDeg) * M_PI / 180.0);
    level_segmentation.setDistanceThreshold(0.5 * o.plane_distance_m);
    level_segmentation.setMaxIterations(stages.ransac_iterations);
    level_segmentation.setInputCloud(down);
    std::vector<Eigen::Vector4d> levels;
    pcl::IndicesPtr rest(new pcl::Indices(cluster));
    constexpr std::size_t kMaxLevels = 4;
    while (levels.size() < kMaxLevels && rest->size() >= min_inliers) {
      pcl::PointIndices inl;
      pcl::ModelCoefficients coeffs;
      level_segmentation.setIndices(rest);
      level_segmentation.segment(inl, coeffs);
      if (inl.indices.size() < min_inliers || coeffs.values.size() != 4) break;
      Eigen::Vector4d pl(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]);
      const double norm = pl.head<3>().norm();
      if (!(norm > 0)) break;
      pl /= pl[2] < 0 ? -norm : norm;
      const double h = -(pl[0] * cx + pl[1] * cy + pl[3]) / pl[2];
      bool distinct = true;
      for (const Eigen::Vector4d& l : levels)
        distinct = distinct && std::abs(h + (l[0] * cx + l[1] * cy + l[3]) / l[2]) > o.plane_distance_m;
      if (distinct) levels.push_back(pl);
      std::sort(inl.indices.begin(), inl.indices.end());
      pcl::IndicesPtr next(new pcl::Indices);
      for (pcl::index_t i : *rest)
        if (!std::binary_search(inl.indices.begin(), inl.indices.end(), i)) next->push_back(i);
      rest = next;
    }
    if (levels.size() < 2) return keep_whole();
    levels_of_cluster.assign(levels.size(), pcl::Indices{});
    for (pcl::index_t i : cluster) {
      const double x = voxels.points.x[i], y = voxels.points.y[i], z = voxels.points.z[i];
      std::size_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t l = 0; l < levels.size(); ++l) {
        const double d = std::abs(levels[l][0] * x + levels[l][1] * y + levels[l][2] * z + levels[l][3]);
        if (d < best_d) {
          best_d = d;
          best = l;
        }
      }
      levels_of_cluster[best].push_back(i);
    }
    std::vector<pcl::PointIndices> sub;
    for (const pcl::Indices& level : levels_of_cluster) {
      if (level.empty()) continue;
      pcl::IndicesPtr idx(new pcl::Indices(level));
      clustering.setIndices(idx);
      clustering.extract(sub);
      for (pcl::PointIndices& piece : sub) out->push_back(std::move(piece));
    }
  }

  // Stage 5: each plane's clusters, each refitted and rasterised into a candidate.
  void ClusterPlanes(const SampleFootprint& footprint, RegionSplitStats* stats) {
    const MapperOptions& o = options;
    const GridGeometry& g = voxels.grid;
    const int k = GapClosingKernelSize(o);
    if (k != kernel_size) {
      kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
      kernel_size = k;
    }
    const int pad = k / 2 + 2;
    const double min_cells = o.min_region_area_m2 / (g.resolution * g.resolution);
    const double cos_tilt = std::cos(o.max_region_tilt_deg * M_PI / 180.0);
    candidates.clear();
    // What native's closing joins: cells up to region_gap_close_m apart, i.e. voxel centres
    // up to one cell more. Far rows are 2 to 3 cm apart on the ground at 1 cm voxels; a
    // tolerance of region_gap_close_m alone cuts a far stone into strips.
    clustering.setClusterTolerance(o.region_gap_close_m + o.voxel_size_m);
    clustering.setMinClusterSize(stages.min_cluster_points);
    clustering.setMaxClusterSize(std::numeric_limits<int>::max());
    clustering.setSearchMethod(tree);
    clustering.setInputCloud(down);
    // Under kForbidLowest every piece of the floor plane is dropped as forbidden floor
    // (TerrainGridBuilder), so it is not clustered: the floor is most of the voxels and
    // clustering costs about 3 us a voxel. Counted as one forbidden piece.
    const int floor = o.floor_policy == FloorPolicy::kForbidLowest ? LowestFloorPlane(planes, o) : -1;
    skipped_floor = floor >= 0;
    floor_pieces = 0;
    for (std::size_t p = 0; p < planes.size(); ++p) {
      if (static_cast<int>(p) == floor) continue;
      clusters.clear();
      clustering.setIndices(plane_inliers[p]);
      clustering.extract(clusters);
      pieces.clear();
      for (const pcl::PointIndices& c : clusters) SplitAtSteps(c.indices, &pieces);
      stats->components += static_cast<int>(pieces.size());
      for (const pcl::PointIndices& c : pieces) {
        PlaneMoments m;
        int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
        for (pcl::index_t i : c.indices) {
          m.Add(voxels.points.x[i], voxels.points.y[i], voxels.points.z[i]);
          const int cell = voxels.cell[i];
          x0 = std::min(x0, cell % g.width);
          x1 = std::max(x1, cell % g.width);
          y0 = std::min(y0, cell / g.width);
          y1 = std::max(y1, cell / g.width);
        }
        Eigen::Vector4d pl;
        if (!m.Fit(&pl) || pl[2] < cos_tilt) {
          ++stats->too_tilted;
          continue;
        }
        // A piece at the floor's height on another plane is floor too: PCL's planes go on
        // down to min_plane_area_m2, so the floor's noise beyond plane_distance_m becomes
        // layers of its own 1 to 2.5 cm above and below it, whose pieces are steppable
        // "stones" on the forbidden floor.
        if (floor >= 0 && IsFloorPiece(planes[floor].plane, m, o)) {
          ++floor_pieces;
          continue;
        }
        // The cluster's cells: its voxels' own (and their footprints), gaps closed as native.
        const int rx = std::max(0, x0 - pad), ry = std::max(0, y0 - pad);
        const int rw = std::min(g.width, x1 + pad + 1) - rx, rh = std::min(g.height, y1 + pad + 1) - ry;
        mask.create(rh, rw, CV_8U);
        mask.setTo(0);
        for (pcl::index_t i : c.indices) {
          const int cell = voxels.cell[i];
          mask.at<std::uint8_t>(cell / g.width - ry, cell % g.width - rx) = 1;
          MarkSampleFootprint(g, voxels.points.x[i], voxels.points.y[i], voxels.points.z[i], footprint, rx, ry, &mask);
        }
        const cv::Mat* bin = &mask;
        if (k > 1) {
          cv::morphologyEx(mask, closed, cv::MORPH_CLOSE, kernel);
          bin = &closed;
        }
        RegionCandidate rc;
        rc.plane = static_cast<int>(p);
        rc.plane_coeffs = pl;
        rc.moments = m;
        rc.voxels = static_cast<int>(m.n);
        for (int r = 0; r < rh; ++r) {
          const std::uint8_t* row = bin->ptr<std::uint8_t>(r);
          for (int col = 0; col < rw; ++col)
            if (row[col]) rc.cells.push_back((ry + r) * g.width + rx + col);
        }
        if (static_cast<double>(rc.cells.size()) < min_cells) {
          ++stats->too_small;
          continue;
        }
        candidates.push_back(std::move(rc));
      }
    }
    merger.MergeTouching(g, o, &candidates, stats);
  }
};

PclTerrainMapper::PclTerrainMapper(const MapperOptions& options, const PclStageOptions& stages)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string why = stages.Validate(); !why.empty())
    throw std::invalid_argument("PclTerrainMapper: " + why);
  impl_->stages = stages;
  SetOptions(options);
}
PclTerrainMapper::~PclTerrainMapper() = default;

void PclTerrainMapper::SetOptions(const MapperOptions& options) {
  const std::string why = options.Validate();
  if (!why.empty()) throw std::invalid_argument("PclTerrainMapper: " + why);
  impl_->options = options;
}

const MapperOptions& PclTerrainMapper::options() const { return impl_->options; }
const PclStageOptions& PclTerrainMapper::stage_options() const { return impl_->stages; }
const PointSet& PclTerrainMapper::last_cloud() const { return impl_->points; }
const octomap::OcTree& PclTerrainMapper::octree() const { return impl_->Tree().tree(); }
bool PclTerrainMapper::WriteOctreeFile(const std::string& path) const { return impl_->Tree().WriteFile(path); }

void PclTerrainMapper::SetStageFilter(PclStage stage, std::shared_ptr<PointFilter> filter) {
  (stage == PclStage::kCrop ? impl_->crop_override : impl_->downsample_override) = std::move(filter);
}

void PclTerrainMapper::Process(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical,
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
  auto finish_empty = [&](MapStatus status, const std::string& why) {
    MakeEmpty(status, why, o, out);
    m.traversable.size = 0;
    out->times.total_us = MapperNowUs() - t_start;
  };

  if (const std::string why = frame.Check(); !why.empty()) return finish_empty(MapStatus::kBadFrame, why);
  if (const std::string why = CheckCameraPose(base_T_optical); !why.empty())
    return finish_empty(MapStatus::kBadPose, why);

  // 1. Depth to points (PCL has no depth-image back-projection for this camera model).
  double t = MapperNowUs();
  out->counts.depth = DepthToPoints(frame, base_T_optical, o.min_depth_m, o.max_depth_m, &m.points);
  ToPclCloud(m.points, m.cloud.get());
  out->times.depth_to_points_us = MapperNowUs() - t;
  const DepthConversionStats& ds = out->counts.depth;
  if (ds.valid == 0) return finish_empty(MapStatus::kNoValidDepth, NoValidDepthReason(ds, o));

  // 2. Crop: pcl::CropBox on the region of interest.
  t = MapperNowUs();
  PointFilter* crop = m.crop_override.get();
  if (!crop) {
    m.crop.setMin(Eigen::Vector4f(o.roi.x_min, o.roi.y_min, o.roi.z_min, 1.0f));
    m.crop.setMax(Eigen::Vector4f(o.roi.x_max, o.roi.y_max, o.roi.z_max, 1.0f));
    crop = &m.crop;
  }
  crop->setInputCloud(m.cloud);
  crop->filter(*m.cropped);
  out->times.crop_us = MapperNowUs() - t;
  out->counts.cropped_points = m.cropped->size();
  if (m.cropped->empty()) return finish_empty(MapStatus::kNoPointsInRegion, NoPointsInRegionReason(o, ds.valid));

  // 3. Downsample: pcl::VoxelGrid, one centroid per occupied voxel.
  t = MapperNowUs();
  PointFilter* down = m.downsample_override.get();
  if (!down) {
    const float leaf = static_cast<float>(o.voxel_size_m);
    m.voxel_grid.setLeafSize(leaf, leaf, leaf);
    down = &m.voxel_grid;
  }
  down->setInputCloud(m.cropped);
  down->filter(*m.down);
  m.IndexVoxels();
  out->times.downsample_us = MapperNowUs() - t;
  out->counts.voxels = m.down->size();

  // 4. RANSAC planes: pcl::SACSegmentation, SACMODEL_PERPENDICULAR_PLANE.
  t = MapperNowUs();
  m.SegmentPlanes();
  out->times.segmentation_us = MapperNowUs() - t;
  out->counts.planes = static_cast<int>(m.planes.size());
  if (m.planes.empty()) return finish_empty(MapStatus::kNoPlanes, NoPlanesReason(o, m.down->size()));

  // 5. One region per stone: pcl::EuclideanClusterExtraction per plane, the angle filter.
  t = MapperNowUs();
  RegionSplitStats split;
  SampleFootprint footprint;
  footprint.camera = base_T_optical.translation().cast<float>();
  footprint.inv_focal_px = o.splat_sample_footprint ? static_cast<float>(1.0 / frame.intrinsics.fx) : 0.0f;
  m.ClusterPlanes(footprint, &split);
  out->times.region_split_us = MapperNowUs() - t;
  out->counts.region_candidates = static_cast<int>(m.candidates.size());
  out->counts.rejected_small = split.too_small;
  out->counts.rejected_tilted = split.too_tilted;

  // 6. and 7. as native: the grid, the regions, the octree bytes.
  t = MapperNowUs();
  GridBuildStats gs;
  m.grid_builder.Build(m.voxels, m.planes, m.candidates, o, &geo, &m.traversable, &gs);
  out->times.grid_build_us = MapperNowUs() - t;
  out->counts.rejected_small += gs.too_small;
  out->counts.rejected_narrow = gs.too_narrow;
  out->counts.forbidden = gs.forbidden + (m.skipped_floor ? 1 : 0) + m.floor_pieces;
  out->counts.traversable_points = m.traversable.size;
  if (geo.regions.empty())
    return finish_empty(MapStatus::kNoSteppableRegion, NoSteppableRegionReason(out->counts, split.components));

  FinishSteppableMap(m.traversable, o, t_start, &m.octree, out);
}

std::unique_ptr<MapperBackend> MakeMapperBackend(MapperBackendKind kind, const MapperOptions& options) {
  if (kind == MapperBackendKind::kPcl) return std::make_unique<PclTerrainMapper>(options);
  return std::make_unique<TerrainMapper>(options);
}

}  // namespace footfall::mapping
