// bench_mapping: per-stage latency of the terrain mapper (paper Sec. IV) on generated
// 512 x 512 frames of seeded stepping-stone scenes, with both backends on the same frames:
// `native` (TerrainMapper) and `pcl` (PclTerrainMapper: pcl::CropBox, pcl::VoxelGrid,
// pcl::SACSegmentation planes one after another, pcl::EuclideanClusterExtraction per
// plane, the same grid and octree bytes), in the same run, one thread.
#include <opencv2/core.hpp>

#include <ctime>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "footfall/mapping/pcl_terrain_mapper.hpp"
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

using Frame = scenes::BenchmarkFrame;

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
    if (!scenes::TopInside(boxes[i], roi)) continue;
    ++s->stones;
    s->stones_found += scenes::RegionOfStone(boxes[i], map.geometry.regions) >= 0;
  }
}

StageSamples RunMapper(const std::vector<Frame>& frames, const sim::DepthCameraModel& model,
                       MapperBackend& mapper) {
  const MapperOptions& o = mapper.options();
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
  r->Add(prefix + ".map_build", s.grid, "ms", "TerrainGrid + PlanarRegions");
  r->Add(prefix + ".octree", s.octree, "ms", "octomap bytes (OctreeBuilder::Encode)");
  r->Add(prefix + ".total", s.total, "ms", setting);
  r->Add(prefix + ".total_cpu", s.cpu_total, "ms", "thread CPU time of the whole frame");
  r->Add(prefix + ".regions", s.regions, "count", "regions per frame");
  if (s.stones > 0)
    r->AddValue(prefix + ".stones_found", 100.0 * s.stones_found / s.stones, "%",
                static_cast<std::size_t>(s.stones),
                "stones wholly in the roi with a region centroid within 2 cm (x, y, z)");
}

}  // namespace

int main(int argc, char** argv) {
  const bench::BenchArgs args = bench::ParseBenchArgs(
      argc, argv,
      "bench_mapping: terrain mapper stages on 512x512 sim-camera frames, 1 cm and 0.5 cm "
      "narrow path; the native and the pcl backend on the same frames");
  // One core: OpenCV's parallel_for (morphology, connected components) would otherwise use
  // both vCPUs and hide time from the thread-CPU rows. PCL's OpenMP: run with
  // OMP_NUM_THREADS=1 (read when the library loads, too late to set here).
  cv::setNumThreads(1);
  const int n = args.quick ? 6 : 100;
  const int n_ref = args.quick ? 2 : 30;
  bench::BenchReport report("bench_mapping (one thread, ms per frame)");

  sim::DepthCameraModel model;
  const std::vector<Frame> stones = scenes::BenchmarkFrames(n, false, &model);
  const std::vector<Frame> beams = scenes::BenchmarkFrames(n, true, &model);

  MapperOptions o1;
  o1.floor_policy = FloorPolicy::kForbidAtHeight;
  const std::string set1 = fmt::format(
      "512x512, {} frames of 8 seeded stones, 1 cm voxels, roi 2 x 1 m, forbidden floor", n);
  TerrainMapper native1(o1);
  AddStages(&report, "footfall_1cm", RunMapper(stones, model, native1), set1);

  MapperOptions o2 = MapperOptions::NarrowPath();
  o2.floor_policy = FloorPolicy::kForbidAtHeight;
  const std::string set2 = fmt::format(
      "512x512, {} narrow-beam frames, 0.5 cm voxels, roi {:.1f} x {:.1f} m", n,
      o2.roi.x_max - o2.roi.x_min, o2.roi.y_max - o2.roi.y_min);
  TerrainMapper native2(o2);
  AddStages(&report, "footfall_0.5cm_narrow", RunMapper(beams, model, native2), set2);

  // The pcl backend on the first n_ref of the same frames, and native on exactly those
  // frames again, so the ratio compares like with like.
  std::vector<Frame> ref_frames(stones.begin(), stones.begin() + n_ref);
  PclTerrainMapper pcl1(o1);
  const PclStageOptions& po = pcl1.stage_options();
  const std::string set3 = fmt::format(
      "backend pcl, same first {} frames as footfall_1cm: CropBox, VoxelGrid, SACSegmentation "
      "(PERPENDICULAR_PLANE, {} deg, {} m, {} it) per plane, EuclideanClusterExtraction ({} m) per plane",
      n_ref, o1.plane_axis_angle_deg, o1.plane_distance_m, po.ransac_iterations, o1.region_gap_close_m + o1.voxel_size_m);
  AddStages(&report, "pcl_backend_1cm", RunMapper(ref_frames, model, pcl1), set3);
  TerrainMapper native3(o1);
  AddStages(&report, "native_backend_1cm", RunMapper(ref_frames, model, native3),
            fmt::format("backend native, the same {} frames as pcl_backend_1cm", n_ref));
  // The scenarios' floor policy: the pcl backend does not cluster the forbidden lowest plane.
  MapperOptions o4 = o1;
  o4.floor_policy = FloorPolicy::kForbidLowest;
  PclTerrainMapper pcl4(o4);
  AddStages(&report, "pcl_backend_1cm_forbid_lowest", RunMapper(ref_frames, model, pcl4),
            fmt::format("as pcl_backend_1cm, floor_policy forbid_lowest (the scenarios'): the floor plane is not clustered"));
  report.AddRatio("pcl_over_native_1cm", "pcl_backend_1cm.total", "native_backend_1cm.total");
  report.AddRatio("pcl_over_native_1cm_cpu", "pcl_backend_1cm.total_cpu", "native_backend_1cm.total_cpu");
  return report.Finish(args);
}
