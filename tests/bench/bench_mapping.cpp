// bench_mapping: per-stage latency of the terrain mapper (paper Sec. IV) on generated
// 512 x 512 frames of seeded stepping-stone scenes, and of the straightforward PCL pipeline
// on the same frames (pcl::CropBox, pcl::VoxelGrid, pcl::SACSegmentation planes one after
// another, pcl::EuclideanClusterExtraction per plane, OcTree::updateNode per traversable
// point), in the same run, one thread.
#include <octomap/OcTree.h>
#include <opencv2/core.hpp>
#include <pcl/ModelCoefficients.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <ctime>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "footfall/mapping/depth_to_points.hpp"
#include "footfall/mapping/terrain_mapper.hpp"
#include "mapping_scenes.hpp"

using namespace footfall;
using namespace footfall::mapping;
using footfall::bench::NowUs;

namespace {

// CPU time of this thread, ms: unlike wall time it does not count the time the shared
// machine gave to other processes.
double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Frame {
  std::vector<float> depth;
  Eigen::Isometry3d base_T_optical;
  std::vector<sim::Box> boxes;
};

// Frames of seeded scenes seen from a camera 1.2 to 1.5 m high, pitched 45 to 55 deg.
std::vector<Frame> MakeFrames(int n, bool narrow, sim::DepthCameraModel* model_out) {
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  *model_out = camera.model();
  std::vector<Frame> frames(n);
  for (int i = 0; i < n; ++i) {
    const double u = (i % 7) / 6.0, w = (i % 5) / 4.0;
    frames[i].base_T_optical = scenes::CameraPose(1.2 + 0.3 * u, 0.1, 45.0 + 10.0 * w);
    frames[i].boxes = narrow ? scenes::NarrowBeam(0.08 + 0.02 * w, 0.3, -0.05 + 0.1 * u)
                             : scenes::RandomSteppingStones(1000 + i, 8);
    camera.Reseed(77 + i);
    camera.Render(frames[i].boxes, frames[i].base_T_optical, &frames[i].depth);
  }
  return frames;
}

struct StageSamples {
  std::vector<double> d2p, crop, down, seg, split, grid, octree, total;
  std::vector<double> regions;
  std::vector<double> cpu_total;  // thread CPU time per frame
  int stones = 0, stones_found = 0;  // stones wholly inside the roi; found within 2 cm
};

// A stone (box after the floor) counts as found when a region's centroid is within 2 cm of
// its top's centre in x, y and z. Only stones whose top lies wholly in the roi count.
void ScoreStones(const std::vector<sim::Box>& boxes, const TerrainMap& map,
                 const RegionOfInterest& roi, StageSamples* s) {
  for (std::size_t i = 1; i < boxes.size(); ++i) {
    const sim::Box& b = boxes[i];
    bool inside = true;
    for (int cx : {-1, 1})
      for (int cy : {-1, 1}) {
        const Eigen::Vector3d c = b.pose * Eigen::Vector3d(0.5 * cx * b.size.x(), 0.5 * cy * b.size.y(), 0);
        inside = inside && c.x() > roi.x_min && c.x() < roi.x_max && c.y() > roi.y_min && c.y() < roi.y_max;
      }
    if (!inside) continue;
    ++s->stones;
    const Eigen::Vector3d top = b.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * b.size.z());
    for (const auto& r : map.geometry.regions)
      if ((r.centroid - top).cwiseAbs().maxCoeff() < 0.02) {
        ++s->stones_found;
        break;
      }
  }
}

StageSamples RunMapper(const std::vector<Frame>& frames, const sim::DepthCameraModel& model,
                       const MapperOptions& o) {
  TerrainMapper mapper(o);
  TerrainMap map;
  StageSamples s;
  for (int warm = 0; warm < 3; ++warm)
    mapper.Process(scenes::FrameOf(frames[warm % frames.size()].depth, model), frames[warm % frames.size()].base_T_optical, &map);
  for (const Frame& f : frames) {
    const double c0 = ThreadCpuMs();
    mapper.Process(scenes::FrameOf(f.depth, model), f.base_T_optical, &map);
    s.cpu_total.push_back(ThreadCpuMs() - c0);
    const StageTimes& t = map.times;
    s.d2p.push_back(t.depth_to_points_us / 1000.0);
    s.crop.push_back(t.crop_us / 1000.0);
    s.down.push_back(t.downsample_us / 1000.0);
    s.seg.push_back(t.segmentation_us / 1000.0);
    s.split.push_back(t.region_split_us / 1000.0);
    s.grid.push_back(t.grid_build_us / 1000.0);
    s.octree.push_back(t.octree_us / 1000.0);
    s.total.push_back(t.total_us / 1000.0);
    s.regions.push_back(static_cast<double>(map.geometry.regions.size()));
    ScoreStones(f.boxes, map, o.roi, &s);
  }
  return s;
}

void AddStages(bench::BenchReport* r, const std::string& prefix, const StageSamples& s,
               const std::string& setting) {
  r->Add(prefix + ".depth_to_points", s.d2p, "ms", "512x512 depth to levelled points");
  r->Add(prefix + ".crop", s.crop, "ms", "region of interest");
  r->Add(prefix + ".downsample", s.down, "ms", "voxel grid");
  r->Add(prefix + ".segmentation", s.seg, "ms", "RANSAC planes one after another");
  r->Add(prefix + ".region_split", s.split, "ms", "one region per stone (+ tilt filter)");
  if (!s.grid.empty()) r->Add(prefix + ".map_build", s.grid, "ms", "TerrainGrid + PlanarRegions");
  r->Add(prefix + ".octree", s.octree, "ms", "octomap: ours OctreeBuilder::Encode bytes; reference updateNode tree");
  r->Add(prefix + ".total", s.total, "ms", setting);
  r->Add(prefix + ".total_cpu", s.cpu_total, "ms", "thread CPU time of the whole frame");
  r->Add(prefix + ".regions", s.regions, "count", "regions per frame");
  if (s.stones > 0)
    r->AddValue(prefix + ".stones_found", 100.0 * s.stones_found / s.stones, "%",
                static_cast<std::size_t>(s.stones),
                "stones wholly in the roi with a region centroid within 2 cm (x, y, z)");
}

// The straightforward PCL pipeline, stage by stage, as a reader would first write it.
StageSamples RunPclReference(const std::vector<Frame>& frames, const sim::DepthCameraModel& model,
                             const MapperOptions& o) {
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  StageSamples s;
  PointSet pts;
  for (const Frame& f : frames) {
    const double c0 = ThreadCpuMs();
    const double t0 = NowUs();
    DepthToPoints(scenes::FrameOf(f.depth, model), f.base_T_optical, o.min_depth_m, o.max_depth_m, &pts);
    Cloud::Ptr cloud(new Cloud);
    cloud->resize(pts.size);
    for (std::size_t i = 0; i < pts.size; ++i) (*cloud)[i] = pcl::PointXYZ(pts.x[i], pts.y[i], pts.z[i]);
    const double t1 = NowUs();

    Cloud::Ptr cropped(new Cloud);
    pcl::CropBox<pcl::PointXYZ> crop;
    crop.setMin(Eigen::Vector4f(o.roi.x_min, o.roi.y_min, o.roi.z_min, 1));
    crop.setMax(Eigen::Vector4f(o.roi.x_max, o.roi.y_max, o.roi.z_max, 1));
    crop.setInputCloud(cloud);
    crop.filter(*cropped);
    const double t2 = NowUs();

    Cloud::Ptr down(new Cloud);
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setLeafSize(o.voxel_size_m, o.voxel_size_m, o.voxel_size_m);
    vg.setInputCloud(cropped);
    vg.filter(*down);
    const double t3 = NowUs();

    // Planes one after another, each removed before the next is sought.
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f::UnitZ());
    seg.setEpsAngle(o.plane_axis_angle_deg * M_PI / 180.0);
    seg.setDistanceThreshold(o.plane_distance_m);
    seg.setMaxIterations(1000);
    const int min_pts = static_cast<int>(o.min_plane_area_m2 / (o.voxel_size_m * o.voxel_size_m));
    std::vector<Cloud::Ptr> planes;
    Cloud::Ptr rest = down;
    for (int p = 0; p < o.max_planes && static_cast<int>(rest->size()) >= min_pts; ++p) {
      pcl::PointIndices::Ptr inl(new pcl::PointIndices);
      pcl::ModelCoefficients coef;
      seg.setInputCloud(rest);
      seg.segment(*inl, coef);
      if (static_cast<int>(inl->indices.size()) < min_pts) break;
      pcl::ExtractIndices<pcl::PointXYZ> ex;
      ex.setInputCloud(rest);
      ex.setIndices(inl);
      Cloud::Ptr plane(new Cloud), others(new Cloud);
      ex.setNegative(false);
      ex.filter(*plane);
      ex.setNegative(true);
      ex.filter(*others);
      planes.push_back(plane);
      rest = others;
    }
    const double t4 = NowUs();

    // One cluster per stone.
    std::vector<Cloud::Ptr> clusters;
    const int min_cluster = static_cast<int>(o.min_region_area_m2 / (o.voxel_size_m * o.voxel_size_m));
    for (const auto& plane : planes) {
      pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
      tree->setInputCloud(plane);
      std::vector<pcl::PointIndices> found;
      pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
      ec.setClusterTolerance(o.region_gap_close_m);
      ec.setMinClusterSize(std::max(1, min_cluster / 2));
      ec.setMaxClusterSize(10000000);
      ec.setSearchMethod(tree);
      ec.setInputCloud(plane);
      ec.extract(found);
      for (const auto& c : found) {
        Cloud::Ptr cc(new Cloud);
        for (int i : c.indices) cc->push_back((*plane)[i]);
        clusters.push_back(cc);
      }
    }
    const double t5 = NowUs();

    octomap::OcTree tree(o.voxel_size_m);
    for (const auto& c : clusters)
      for (const auto& p : *c) tree.updateNode(octomap::point3d(p.x, p.y, p.z), true);
    const double t6 = NowUs();
    s.cpu_total.push_back(ThreadCpuMs() - c0);

    s.d2p.push_back((t1 - t0) / 1000.0);
    s.crop.push_back((t2 - t1) / 1000.0);
    s.down.push_back((t3 - t2) / 1000.0);
    s.seg.push_back((t4 - t3) / 1000.0);
    s.split.push_back((t5 - t4) / 1000.0);
    s.grid.push_back(0.0);
    s.octree.push_back((t6 - t5) / 1000.0);
    s.total.push_back((t6 - t0) / 1000.0);
    s.regions.push_back(static_cast<double>(clusters.size()));
  }
  s.grid.clear();  // the reference builds no grid
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::BenchArgs args = bench::ParseBenchArgs(
      argc, argv,
      "bench_mapping: terrain mapper stages on 512x512 sim-camera frames, 1 cm and 0.5 cm "
      "narrow path, against the straightforward PCL pipeline");
  // One core: OpenCV's parallel_for (morphology, connected components) would otherwise use
  // both vCPUs and hide time from the thread-CPU rows. PCL's OpenMP: run with
  // OMP_NUM_THREADS=1 (read when the library loads, too late to set here).
  cv::setNumThreads(1);
  const int n = args.quick ? 6 : 100;
  const int n_ref = args.quick ? 2 : 30;
  bench::BenchReport report("bench_mapping (one thread, ms per frame)");

  sim::DepthCameraModel model;
  const std::vector<Frame> stones = MakeFrames(n, false, &model);
  const std::vector<Frame> beams = MakeFrames(n, true, &model);

  MapperOptions o1;
  o1.floor_policy = FloorPolicy::kForbidAtHeight;
  const std::string set1 = fmt::format(
      "512x512, {} frames of 8 seeded stones, 1 cm voxels, roi 2 x 1 m, forbidden floor", n);
  AddStages(&report, "footfall_1cm", RunMapper(stones, model, o1), set1);

  MapperOptions o2 = MapperOptions::NarrowPath();
  o2.floor_policy = FloorPolicy::kForbidAtHeight;
  const std::string set2 = fmt::format(
      "512x512, {} narrow-beam frames, 0.5 cm voxels, roi {:.1f} x {:.1f} m", n,
      o2.roi.x_max - o2.roi.x_min, o2.roi.y_max - o2.roi.y_min);
  AddStages(&report, "footfall_0.5cm_narrow", RunMapper(beams, model, o2), set2);

  std::vector<Frame> ref_frames(stones.begin(), stones.begin() + n_ref);
  const std::string set3 = fmt::format(
      "same first {} frames as footfall_1cm; CropBox, VoxelGrid, SACSegmentation "
      "(PERPENDICULAR_PLANE, 3 deg, 1.5 cm, 1000 it) per plane, EuclideanClusterExtraction "
      "(2 cm) per plane, updateNode per point", n_ref);
  AddStages(&report, "pcl_reference_1cm", RunPclReference(ref_frames, model, o1), set3);
  report.AddRatio("pcl_reference_over_footfall_1cm", "pcl_reference_1cm.total", "footfall_1cm.total");
  report.AddRatio("pcl_reference_over_footfall_1cm_cpu", "pcl_reference_1cm.total_cpu",
                  "footfall_1cm.total_cpu");
  return report.Finish(args);
}
