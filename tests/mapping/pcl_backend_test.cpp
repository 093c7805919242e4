// The `pcl` backend (PclTerrainMapper: PCL's own stages) against the `native` one
// (TerrainMapper) on bench_mapping's frames: the PCL path is the oracle of the fast one.
// Both must find the same stones, one region each, with outlines and heights that agree
// within the tolerances below; bad input must give the same status and reason; a stage
// can be replaced by any PCL filter.
#include "footfall/mapping/pcl_terrain_mapper.hpp"

#include <gtest/gtest.h>
#include <pcl/filters/passthrough.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mapping_scenes.hpp"

namespace footfall::mapping {
namespace {

// How far the outline `a` strays from the outline `b`: the largest distance from a vertex
// of a to the nearest edge of b, m.
double OneSidedOutlineDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0.0;
  for (const Eigen::Vector2d& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const Eigen::Vector2d& u = b[i];
      const Eigen::Vector2d& v = b[(i + 1) % b.size()];
      const Eigen::Vector2d e = v - u;
      const double t = e.squaredNorm() > 0 ? std::clamp((p - u).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (u + t * e - p).norm());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// Symmetric: the Hausdorff distance of the two outlines, taken at their vertices.
double OutlineDistance(const terrain::PlanarRegion& a, const terrain::PlanarRegion& b) {
  return std::max(OneSidedOutlineDistance(a.boundary, b.boundary), OneSidedOutlineDistance(b.boundary, a.boundary));
}

// The stated tolerances of the cross-check (docs/mapping.md). Outlines: every region
// within 4 cm, at least 95 % within 2 cm (two cells at 1 cm: the backends' voxel grids are
// aligned differently in z and their planes differ, so a voxel at a stone's edge can fall
// on either side). Areas: every region within 25 %, at least 95 % within 10 %. Heights at
// the centroid within 5 mm. Measured on these 12 frames (73 regions): one region outside
// 2 cm and 10 %, bench frame 4's stone s4 (0.051 m^2), where native's region is 0.043 m^2
// and pcl's 0.053: native's plane on s4, one of 120 hypotheses, is tilted enough to leave
// a strip of the stone out, and the strip never makes a plane of its own. With 1000
// hypotheses, or another seed, native gives pcl's 0.053 m^2.
constexpr double kOutlineTolM = 0.02;
constexpr double kOutlineMaxM = 0.04;
constexpr double kAreaTolRel = 0.10;
constexpr double kAreaMaxRel = 0.25;
constexpr double kWithinTolShare = 0.95;
constexpr double kHeightTolM = 0.005;

MapperOptions BenchOptions() {
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;  // as bench_mapping's 1 cm rows
  // The oracle compares the stages both backends have: native's cut at small steps
  // (region_step_m, StepEdgeDetector) has no pcl counterpart (pcl's own step split, 5a,
  // works at plane_distance_m), so it is off here. With it on (2026-12-22), 13 of the 73
  // regions are more than 2 cm from pcl's outline and 5 more than the 4 cm bound (worst
  // 7.3 cm), one area 29 % smaller: isolated stones 1.2 to 1.8 m out lose cells to false
  // steps along their near edges (docs/mapping.md, What is weak).
  o.region_step_m = 0.0;
  return o;
}

TEST(PclBackend, FindsTheSameStonesAsNativeWithOutlinesWithinTolerance) {
  sim::DepthCameraModel model;
  const std::vector<scenes::BenchmarkFrame> frames = scenes::BenchmarkFrames(12, false, &model);
  const MapperOptions o = BenchOptions();
  TerrainMapper native(o);
  PclTerrainMapper pcl(o);
  TerrainMap a, b;
  int stones = 0, found = 0, regions = 0, outline_beyond_tol = 0, area_beyond_tol = 0;
  double worst_outline = 0.0, worst_area = 0.0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    native.Process(scenes::FrameOf(frames[f].depth, model), frames[f].base_T_optical, &a);
    pcl.Process(scenes::FrameOf(frames[f].depth, model), frames[f].base_T_optical, &b);
    ASSERT_EQ(a.status, MapStatus::kOk) << a.empty_reason;
    ASSERT_EQ(b.status, MapStatus::kOk) << b.empty_reason;
    // Same stones found: a stone has a region in one map iff it has one in the other.
    for (std::size_t s = 1; s < frames[f].boxes.size(); ++s) {
      const sim::Box& box = frames[f].boxes[s];
      if (!scenes::TopInside(box, o.roi)) continue;
      ++stones;
      const int ra = scenes::RegionOfStone(box, a.geometry.regions);
      const int rb = scenes::RegionOfStone(box, b.geometry.regions);
      EXPECT_EQ(ra >= 0, rb >= 0) << "stone " << box.name << ": native " << ra << ", pcl " << rb;
      found += ra >= 0 && rb >= 0;
    }
    // Same regions: each region of one map has one of the other at its centroid, with the
    // same outline, height and area within the tolerances.
    EXPECT_EQ(a.geometry.regions.size(), b.geometry.regions.size());
    for (const terrain::PlanarRegion& ra : a.geometry.regions) {
      const terrain::PlanarRegion* match = nullptr;
      for (const terrain::PlanarRegion& rb : b.geometry.regions)
        if ((rb.centroid - ra.centroid).head<2>().norm() < 0.02) match = &rb;
      ASSERT_NE(match, nullptr) << "native region at (" << ra.centroid.transpose() << ") has no pcl region";
      ++regions;
      // The truth beside a disagreement: the stone (if any) under the region.
      std::string truth = "no stone under it";
      for (const sim::Box& box : frames[f].boxes)
        if (box.name != "floor" && scenes::RegionOfStone(box, {ra}) == 0)
          truth = box.name + " of " + std::to_string(box.size.x() * box.size.y()) + " m^2";
      SCOPED_TRACE("native region " + std::to_string(ra.area) + " m^2, pcl " + std::to_string(match->area) +
                   " m^2; " + truth);
      const double d = OutlineDistance(ra, *match);
      worst_outline = std::max(worst_outline, d);
      const double area_err = std::abs(match->area - ra.area) / ra.area;
      worst_area = std::max(worst_area, area_err);
      EXPECT_LE(d, kOutlineMaxM) << "region at (" << ra.centroid.transpose() << ")";
      EXPECT_LE(area_err, kAreaMaxRel) << "region at (" << ra.centroid.transpose() << ")";
      // Tolerance + 0.1 mm: a one-cell-diagonal difference lands on 2 cm to rounding.
      if (d > kOutlineTolM + 1e-4) {
        ++outline_beyond_tol;
        std::printf("frame %zu: outlines %.1f mm apart at (%.3f, %.3f), native %.4f m^2, pcl %.4f m^2, %s\n", f,
                    d * 1000, ra.centroid.x(), ra.centroid.y(), ra.area, match->area, truth.c_str());
      }
      if (area_err > kAreaTolRel) ++area_beyond_tol;
      EXPECT_NEAR(match->HeightAt(ra.centroid.x(), ra.centroid.y()), ra.HeightAt(ra.centroid.x(), ra.centroid.y()),
                  kHeightTolM);
    }
  }
  // The check compared something: most stones of these fields are wholly in view.
  EXPECT_GE(stones, 60);
  EXPECT_GE(found, stones * 95 / 100);
  EXPECT_GE(regions, found);
  EXPECT_LE(outline_beyond_tol, (1.0 - kWithinTolShare) * regions) << outline_beyond_tol << " of " << regions;
  EXPECT_LE(area_beyond_tol, (1.0 - kWithinTolShare) * regions) << area_beyond_tol << " of " << regions;
  RecordProperty("stones", stones);
  RecordProperty("worst_outline_mm", static_cast<int>(std::lround(worst_outline * 1000)));
  std::printf("cross-check: %d stones, %d found by both, %d regions compared; outlines beyond %.0f mm: %d, worst "
              "%.1f mm; areas beyond %.0f %%: %d, worst %.0f %%\n",
              stones, found, regions, kOutlineTolM * 1000, outline_beyond_tol, worst_outline * 1000, kAreaTolRel * 100,
              area_beyond_tol, worst_area * 100);
}

// Two stones that touch at a corner, their tops 2 or 3 cm apart (the course's s6 and s7 at
// 0.10 and 0.08 m, s2 and s3 at 0.12 and 0.09 m): one plane's band of +-plane_distance_m
// (1.5 cm) holds both tops, a level plane between them or one tilted across them within
// plane_axis_angle_deg, and Euclidean clustering joins them through the side faces' voxels
// into one region whose least-squares plane is 1 to 1.5 cm off each top. Each stone must
// have a region of its own at its own height. (Native merges these pairs too, its weakness:
// printed, not asserted.)
TEST(PclBackend, TouchingStonesAtTwoHeightsAreTwoRegions) {
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidLowest;  // as the scenarios
  TerrainMapper native(o);
  PclTerrainMapper pcl(o);
  TerrainMap a, b;
  std::vector<float> depth;
  int native_merged = 0, pairs = 0;
  for (const double step : {0.02, 0.03}) {
    for (const double dx : {0.26, 0.28}) {
      for (int seed = 0; seed < 3; ++seed) {
        const std::vector<sim::Box> boxes = {scenes::Floor(), scenes::Stone("high", 0.95, -0.12, 0.08 + step),
                                             scenes::Stone("low", 0.95 + dx, 0.10, 0.08)};
        camera.Reseed(500 + seed);
        camera.Render(boxes, scenes::CameraPose(), &depth);
        SCOPED_TRACE("step " + std::to_string(step) + " m, stones " + std::to_string(dx) + " m apart, noise seed " +
                     std::to_string(seed));
        pcl.Process(scenes::FrameOf(depth, camera.model()), scenes::CameraPose(), &b);
        ASSERT_EQ(b.status, MapStatus::kOk) << b.empty_reason;
        for (std::size_t s = 1; s < boxes.size(); ++s) {
          const int r = scenes::RegionOfStone(boxes[s], b.geometry.regions);
          ASSERT_GE(r, 0) << "stone " << boxes[s].name << " has no region of its own";
          const Eigen::Vector3d c = boxes[s].pose.translation();
          EXPECT_NEAR(b.geometry.regions[r].HeightAt(c.x(), c.y()), 2.0 * c.z(), 0.005) << "stone " << boxes[s].name;
        }
        native.Process(scenes::FrameOf(depth, camera.model()), scenes::CameraPose(), &a);
        native_merged += scenes::RegionOfStone(boxes[1], a.geometry.regions) < 0;
        ++pairs;
      }
    }
  }
  std::printf("touching stones at two heights: native merged %d of %d pairs\n", native_merged, pairs);
}

// Under forbid_lowest the floor is the lowest large plane; PCL's planes go on down to
// min_plane_area_m2, so the floor's noise beyond plane_distance_m becomes planes of its own
// 1.5 cm above or below it. Their pieces are floor too, not steppable. (Bench frames 0 and
// 35 of 40 gave such a piece before; the 40 frames take about 20 s.)
TEST(PclBackend, NoSteppablePieceAtTheFloorsHeightWhenTheFloorIsForbidden) {
  sim::DepthCameraModel model;
  const std::vector<scenes::BenchmarkFrame> frames = scenes::BenchmarkFrames(40, false, &model);
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidLowest;
  PclTerrainMapper pcl(o);
  TerrainMap m;
  int stones_found = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    pcl.Process(scenes::FrameOf(frames[f].depth, model), frames[f].base_T_optical, &m);
    ASSERT_EQ(m.status, MapStatus::kOk) << m.empty_reason;
    for (const terrain::PlanarRegion& r : m.geometry.regions)
      EXPECT_GE(std::abs(r.centroid.z()), o.floor_tolerance_m)
          << "a steppable region on the floor at (" << r.centroid.transpose() << "), " << r.area << " m^2";
    for (std::size_t s = 1; s < frames[f].boxes.size(); ++s)
      stones_found += scenes::RegionOfStone(frames[f].boxes[s], m.geometry.regions) >= 0;
  }
  EXPECT_GE(stones_found, 200);  // the stones themselves are still found (8 a frame, most in view)
  std::printf("forbid_lowest, 40 frames: %d stones found, no region at the floor's height\n", stones_found);
}

TEST(PclBackend, NarrowBeamAtHalfACentimetreAgreesWithNative) {
  sim::DepthCameraModel model;
  const std::vector<scenes::BenchmarkFrame> frames = scenes::BenchmarkFrames(3, true, &model);
  MapperOptions o = MapperOptions::NarrowPath();
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper native(o);
  PclTerrainMapper pcl(o);
  TerrainMap a, b;
  for (const auto& f : frames) {
    native.Process(scenes::FrameOf(f.depth, model), f.base_T_optical, &a);
    pcl.Process(scenes::FrameOf(f.depth, model), f.base_T_optical, &b);
    ASSERT_EQ(a.geometry.regions.size(), 1u) << a.empty_reason;
    ASSERT_EQ(b.geometry.regions.size(), 1u) << b.empty_reason;
    EXPECT_LE(OutlineDistance(a.geometry.regions[0], b.geometry.regions[0]), kOutlineTolM);
  }
}

TEST(PclBackend, BadInputGivesTheSameStatusAndReasonAsNative) {
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  std::vector<float> depth;
  const Eigen::Isometry3d cam = scenes::CameraPose();
  camera.Render(scenes::RandomSteppingStones(5, 4), cam, &depth);
  std::vector<float> nan(depth.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<float> far(depth.size(), 2.9f);  // valid depth, all beyond the roi
  Eigen::Isometry3d bad_pose = cam;
  bad_pose.linear() *= 2.0;
  Eigen::Isometry3d looking_up = cam;
  looking_up.linear() = -looking_up.linear();
  looking_up.linear().col(0) *= -1;  // stays a rotation
  DepthFrame empty;
  struct Case {
    const char* name;
    DepthFrame frame;
    Eigen::Isometry3d pose;
  } cases[] = {
      {"empty frame", empty, cam},
      {"all NaN", scenes::FrameOf(nan, camera.model()), cam},
      {"not a rotation", scenes::FrameOf(depth, camera.model()), bad_pose},
      {"nothing in the roi", scenes::FrameOf(far, camera.model()), looking_up},
  };
  TerrainMapper native;
  PclTerrainMapper pcl;
  TerrainMap a, b, good;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    pcl.Process(scenes::FrameOf(depth, camera.model()), cam, &good);  // a good map first
    ASSERT_EQ(good.status, MapStatus::kOk) << good.empty_reason;
    native.Process(c.frame, c.pose, &a);
    pcl.Process(c.frame, c.pose, &b);
    EXPECT_NE(a.status, MapStatus::kOk);
    EXPECT_EQ(ToString(b.status), std::string(ToString(a.status)));
    EXPECT_EQ(b.empty_reason, a.empty_reason);
    EXPECT_TRUE(b.geometry.empty);
    EXPECT_TRUE(b.geometry.regions.empty());
    EXPECT_TRUE(b.octomap_data.empty());
    EXPECT_EQ(b.traversable_points.size, 0u);
  }
}

TEST(PclBackend, AStageCanBeReplacedByAnyPclFilter) {
  sim::DepthCameraModel model;
  const std::vector<scenes::BenchmarkFrame> frames = scenes::BenchmarkFrames(1, false, &model);
  PclTerrainMapper pcl(BenchOptions());
  TerrainMap m;
  auto farthest = [&] {
    double x = -1;
    for (const auto& r : m.geometry.regions) x = std::max(x, r.centroid.x());
    return x;
  };
  pcl.Process(scenes::FrameOf(frames[0].depth, model), frames[0].base_T_optical, &m);
  ASSERT_EQ(m.status, MapStatus::kOk) << m.empty_reason;
  ASSERT_GT(farthest(), 1.0) << "the scene needs a stone beyond x = 1 m for this test";
  // The crop replaced by a pcl::PassThrough that keeps x < 1 m only.
  auto pass = std::make_shared<pcl::PassThrough<pcl::PointXYZ>>();
  pass->setFilterFieldName("x");
  pass->setFilterLimits(0.0f, 1.0f);
  pcl.SetStageFilter(PclStage::kCrop, pass);
  pcl.Process(scenes::FrameOf(frames[0].depth, model), frames[0].base_T_optical, &m);
  ASSERT_EQ(m.status, MapStatus::kOk) << m.empty_reason;
  EXPECT_LT(farthest(), 1.0);
  for (std::size_t i = 0; i < m.traversable_points.size; ++i) ASSERT_LE(m.traversable_points.x[i], 1.0f);
  // nullptr restores pcl::CropBox.
  pcl.SetStageFilter(PclStage::kCrop, nullptr);
  pcl.Process(scenes::FrameOf(frames[0].depth, model), frames[0].base_T_optical, &m);
  EXPECT_GT(farthest(), 1.0);
}

TEST(PclBackend, SameFrameSameMap) {
  sim::DepthCameraModel model;
  const std::vector<scenes::BenchmarkFrame> frames = scenes::BenchmarkFrames(1, false, &model);
  PclTerrainMapper p1(BenchOptions()), p2(BenchOptions());
  TerrainMap a, b;
  p1.Process(scenes::FrameOf(frames[0].depth, model), frames[0].base_T_optical, &a);
  p2.Process(scenes::FrameOf(frames[0].depth, model), frames[0].base_T_optical, &b);
  ASSERT_EQ(a.geometry.regions.size(), b.geometry.regions.size());
  for (std::size_t k = 0; k < a.geometry.regions.size(); ++k)
    EXPECT_EQ(a.geometry.regions[k].centroid, b.geometry.regions[k].centroid);
  EXPECT_EQ(a.octomap_data, b.octomap_data);
}

TEST(PclBackend, OptionsAreValidatedNamingTheField) {
  PclStageOptions s;
  s.ransac_iterations = 0;
  try {
    PclTerrainMapper m(MapperOptions{}, s);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("PclStageOptions.ransac_iterations = 0"), std::string::npos) << e.what();
  }
  MapperOptions o;
  o.voxel_size_m = 0.5;
  EXPECT_THROW(PclTerrainMapper{o}, std::invalid_argument);
  PclTerrainMapper m;
  EXPECT_THROW(m.SetOptions(o), std::invalid_argument);
  EXPECT_DOUBLE_EQ(m.options().voxel_size_m, 0.01);  // the old options stay
}

TEST(MapperBackendKind, NamesParseBackAndOthersAreRefused) {
  MapperBackendKind k = MapperBackendKind::kNative;
  EXPECT_TRUE(ParseMapperBackend("pcl", &k));
  EXPECT_EQ(k, MapperBackendKind::kPcl);
  EXPECT_TRUE(ParseMapperBackend(ToString(MapperBackendKind::kNative), &k));
  EXPECT_EQ(k, MapperBackendKind::kNative);
  EXPECT_FALSE(ParseMapperBackend("PCL", &k));
  EXPECT_EQ(k, MapperBackendKind::kNative);
  EXPECT_EQ(MakeMapperBackend(MapperBackendKind::kPcl, MapperOptions{})->kind(), MapperBackendKind::kPcl);
  EXPECT_EQ(MakeMapperBackend(MapperBackendKind::kNative, MapperOptions{})->kind(), MapperBackendKind::kNative);
}

}  // namespace
}  // namespace footfall::mapping
