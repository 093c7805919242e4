// TerrainMapper on frames from the simulated depth camera (issue 4, "What must show").
#include "footfall/mapping/terrain_mapper.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "footfall/mapping/octree_builder.hpp"
#include "mapping_scenes.hpp"

namespace footfall::mapping {
namespace {

using scenes::CameraPose;
using scenes::Floor;
using scenes::FrameOf;
using scenes::MakeBox;
using scenes::Stone;

// The camera, the frame and the map of one scene.
struct Shot {
  std::vector<float> depth;
  TerrainMap map;
};

void Map(const std::vector<sim::Box>& boxes, TerrainMapper* mapper, Shot* shot,
         std::uint64_t seed = 1, const Eigen::Isometry3d& cam = CameraPose()) {
  sim::DepthCameraModel model;
  model.seed = seed;
  sim::DepthCamera camera(model);
  camera.Render(boxes, cam, &shot->depth);
  mapper->Process(FrameOf(shot->depth, camera.model(), 1.5), cam, &shot->map);
}

// The region whose centroid is nearest (x, y), or nullptr.
const terrain::PlanarRegion* Nearest(const TerrainMap& map, double x, double y) {
  const terrain::PlanarRegion* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& r : map.geometry.regions) {
    const double d = std::hypot(r.centroid.x() - x, r.centroid.y() - y);
    if (d < best_d) {
      best_d = d;
      best = &r;
    }
  }
  return best;
}

std::string Describe(const TerrainMap& m) {
  std::string s = std::string("status ") + ToString(m.status) + " " + m.empty_reason + "\n";
  char buf[256];
  for (const auto& r : m.geometry.regions) {
    std::snprintf(buf, sizeof buf, "  region %d centroid (%.3f %.3f %.3f) area %.4f tilt %.2f deg\n",
                  r.id, r.centroid.x(), r.centroid.y(), r.centroid.z(), r.area,
                  r.SlopeRad() * 180 / M_PI);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "  voxels %zu planes %d candidates %d small %d tilted %d narrow %d forbidden %d\n",
                m.counts.voxels, m.counts.planes, m.counts.region_candidates, m.counts.rejected_small,
                m.counts.rejected_tilted, m.counts.rejected_narrow, m.counts.forbidden);
  return s + buf;
}

const std::vector<sim::Box> kStones = {
    Floor(0.0, true),
    Stone("near_left", 0.55, 0.22, 0.10),
    Stone("near_right", 0.65, -0.25, 0.15),
    Stone("mid", 1.05, 0.05, 0.12, 0.3, 0.25, 0.3),
    Stone("mid_right", 1.35, -0.25, 0.08),
    Stone("far_left", 1.70, 0.25, 0.20, 0.25, 0.25),
};

TEST(TerrainMapper, StonesAreSeparateRegionsAtTheirTruePlaces) {
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper mapper(o);
  Shot shot;
  Map(kStones, &mapper, &shot);
  ASSERT_EQ(shot.map.status, MapStatus::kOk) << Describe(shot.map);
  EXPECT_EQ(shot.map.geometry.regions.size(), kStones.size() - 1) << Describe(shot.map);
  std::vector<int> used;
  for (std::size_t i = 1; i < kStones.size(); ++i) {
    const Eigen::Vector3d c = kStones[i].pose.translation();
    const double top = 2.0 * c.z();
    const double tol = c.x() > 1.5 ? 0.02 : 0.01;  // grazing range beyond 1.5 m
    const terrain::PlanarRegion* r = Nearest(shot.map, c.x(), c.y());
    ASSERT_NE(r, nullptr);
    EXPECT_NEAR(r->centroid.x(), c.x(), tol) << kStones[i].name << "\n" << Describe(shot.map);
    EXPECT_NEAR(r->centroid.y(), c.y(), tol) << kStones[i].name;
    EXPECT_NEAR(r->centroid.z(), top, tol) << kStones[i].name;
    EXPECT_NEAR(r->area, kStones[i].size.x() * kStones[i].size.y(), 0.25 * r->area) << kStones[i].name;
    for (int u : used) EXPECT_NE(u, r->id) << kStones[i].name << " shares a region";
    used.push_back(r->id);
    // The grid agrees: the stone's centre is steppable on this region at its height.
    const auto s = shot.map.geometry.grid.At(c.x(), c.y());
    EXPECT_TRUE(s.steppable) << kStones[i].name;
    EXPECT_EQ(s.region, r->id) << kStones[i].name;
    EXPECT_NEAR(s.z, top, tol) << kStones[i].name;
    // Distance to the edge at the centre: half the smaller side (the cells' centres sit
    // half a cell inside, the outline within a cell of the truth).
    EXPECT_NEAR(s.edge_distance, 0.5 * std::min(kStones[i].size.x(), kStones[i].size.y()), 0.015)
        << kStones[i].name;
  }
}


// Distance from (x, y) to the footprint of box b in x-y: < 0 inside.
double SignedDistanceToFootprint(const sim::Box& b, double x, double y) {
  const Eigen::Vector3d local = b.pose.inverse() * Eigen::Vector3d(x, y, b.pose.translation().z());
  const double dx = std::abs(local.x()) - 0.5 * b.size.x();
  const double dy = std::abs(local.y()) - 0.5 * b.size.y();
  if (dx > 0 && dy > 0) return std::hypot(dx, dy);
  return std::max(dx, dy);
}

void ExpectOnlyStoneTopsSteppable(const std::vector<sim::Box>& boxes, const TerrainMap& map,
                                  double margin) {
  int wrong_on = 0, wrong_off = 0, samples = 0;
  for (double x = 0.02; x < 1.98; x += 0.02) {
    for (double y = -0.48; y < 0.48; y += 0.02) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t i = 1; i < boxes.size(); ++i)
        d = std::min(d, SignedDistanceToFootprint(boxes[i], x, y));
      const auto s = map.geometry.grid.At(x, y);
      ++samples;
      if (d > margin && s.steppable) ++wrong_on;
      // Inside a stone by a margin: steppable unless hidden behind a taller stone.
      if (d < -margin && x < 1.6 && !s.steppable) {
        ++wrong_off;
        if (std::getenv("MAPPING_DEBUG")) std::printf("off at %.2f %.2f\n", x, y);
      }
    }
  }
  EXPECT_EQ(wrong_on, 0) << "cells off every stone are steppable (floor or sides), of " << samples;
  EXPECT_EQ(wrong_off, 0) << "cells on stones are not steppable, of " << samples;
}

TEST(TerrainMapper, ForbiddenFloorAndStoneSidesAreNotSteppable) {
  for (FloorPolicy policy : {FloorPolicy::kForbidAtHeight, FloorPolicy::kForbidLowest}) {
    MapperOptions o;
    o.floor_policy = policy;
    TerrainMapper mapper(o);
    Shot shot;
    Map(kStones, &mapper, &shot);
    ASSERT_EQ(shot.map.status, MapStatus::kOk) << Describe(shot.map);
    EXPECT_GE(shot.map.counts.forbidden, 1) << Describe(shot.map);
    for (const auto& r : shot.map.geometry.regions) EXPECT_GT(r.centroid.z(), 0.05);
    ExpectOnlyStoneTopsSteppable(kStones, shot.map, 0.02);
  }
}

TEST(TerrainMapper, SteppableFloorIsARegionAroundTheStones) {
  TerrainMapper mapper;  // FloorPolicy::kSteppable
  Shot shot;
  Map(kStones, &mapper, &shot);
  ASSERT_EQ(shot.map.status, MapStatus::kOk);
  const auto s = shot.map.geometry.grid.At(0.3, 0.0);  // floor between the stones
  ASSERT_TRUE(s.steppable) << Describe(shot.map);
  EXPECT_NEAR(s.z, 0.0, 0.01);
  const auto& floor = shot.map.geometry.regions[s.region];
  EXPECT_NEAR(floor.centroid.z(), 0.0, 0.01);
  EXPECT_GT(floor.area, 0.5);
  // The floor under a stone's edge belongs to the stone: the higher surface wins.
  const auto on = shot.map.geometry.grid.At(0.55, 0.22);
  EXPECT_NEAR(on.z, 0.10, 0.01);
}

TEST(TerrainMapper, WallsAndStoneSidesAreRejected) {
  std::vector<sim::Box> boxes = kStones;
  boxes.push_back(MakeBox("wall_ahead", {1.95, 0.0, 0.6}, {0.1, 2.0, 1.2}));
  boxes.push_back(MakeBox("wall_left", {1.0, 0.52, 0.6}, {2.0, 0.06, 1.2}));
  boxes.push_back(Stone("tall_block", 0.35, -0.05, 0.45, 0.12, 0.12));  // mostly sides
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  o.roi.z_max = 1.0;  // the walls' tops (1.2 m) are outside the region
  TerrainMapper mapper(o);
  Shot shot;
  Map(boxes, &mapper, &shot);
  ASSERT_EQ(shot.map.status, MapStatus::kOk) << Describe(shot.map);
  if (std::getenv("MAPPING_DEBUG")) std::printf("%s", Describe(shot.map).c_str());
  for (const auto& r : shot.map.geometry.regions) {
    EXPECT_LT(r.SlopeRad(), 3.0 * M_PI / 180.0) << Describe(shot.map);
    EXPECT_LT(r.centroid.x(), 1.88) << "a region on the wall ahead\n" << Describe(shot.map);
    EXPECT_LT(r.centroid.y(), 0.46) << "a region on the left wall\n" << Describe(shot.map);
  }
  // Only the stones' tops (and the small block's top) may be steppable.
  std::vector<sim::Box> stones(boxes.begin(), boxes.end());
  stones.erase(stones.begin() + 6, stones.begin() + 8);  // the walls are not stones
  ExpectOnlyStoneTopsSteppable(stones, shot.map, 0.02);
  for (double t = -0.45; t < 0.45; t += 0.05) {  // along both walls
    EXPECT_FALSE(shot.map.geometry.grid.At(1.91, t).steppable) << t;
    EXPECT_FALSE(shot.map.geometry.grid.At(1.0 + t, 0.495).steppable) << t;
  }
}

TEST(TerrainMapper, AStoneMoved8cmMoves8cmInTheMap) {
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper mapper(o);
  for (const Eigen::Vector2d& by : {Eigen::Vector2d(0.08, 0.0), Eigen::Vector2d(0.0, -0.08),
                                   Eigen::Vector2d(-0.0566, 0.0566)}) {
    std::vector<sim::Box> before = kStones, after = kStones;
    after[3].pose.translation().head<2>() += by;  // "mid"
    Shot a, b;
    Map(before, &mapper, &a, 1);
    Map(after, &mapper, &b, 2);
    ASSERT_EQ(a.map.status, MapStatus::kOk);
    ASSERT_EQ(b.map.status, MapStatus::kOk);
    const Eigen::Vector3d c0 = before[3].pose.translation(), c1 = after[3].pose.translation();
    const auto* r0 = Nearest(a.map, c0.x(), c0.y());
    const auto* r1 = Nearest(b.map, c1.x(), c1.y());
    const Eigen::Vector2d moved = (r1->centroid - r0->centroid).head<2>();
    EXPECT_NEAR(moved.norm(), 0.08, 0.01) << Describe(a.map) << Describe(b.map);
    EXPECT_NEAR((moved - by).norm(), 0.0, 0.01) << Describe(a.map) << Describe(b.map);
    // The grid follows: the old centre is off the stone's new place when moved by 8 cm.
    const auto s = b.map.geometry.grid.At(c1.x(), c1.y());
    EXPECT_TRUE(s.steppable);
    // Nothing else moved.
    for (int i : {1, 2, 4, 5}) {
      const Eigen::Vector3d c = before[i].pose.translation();
      const auto* q0 = Nearest(a.map, c.x(), c.y());
      const auto* q1 = Nearest(b.map, c.x(), c.y());
      EXPECT_LT((q1->centroid - q0->centroid).norm(), 0.01) << before[i].name << Describe(a.map) << Describe(b.map);
    }
  }
}

TEST(TerrainMapper, NarrowBeamEdgesWithinHalfACentimetreAtHalfACentimetre) {
  const double y_center = 0.013, width = 0.3;  // edges off the cell lattice
  const auto boxes = scenes::NarrowBeam(0.1, width, y_center);
  MapperOptions o = MapperOptions::NarrowPath();
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper mapper(o);
  Shot shot;
  Map(boxes, &mapper, &shot);
  ASSERT_EQ(shot.map.status, MapStatus::kOk) << Describe(shot.map);
  ASSERT_EQ(shot.map.geometry.regions.size(), 1u) << Describe(shot.map);
  const terrain::TerrainGrid& g = shot.map.geometry.grid;
  EXPECT_DOUBLE_EQ(g.resolution, 0.005);
  const double left = y_center + 0.5 * width, right = y_center - 0.5 * width;
  // Per grid row across the beam: the outer edges of its outermost beam cells. A row can be
  // off by one more cell where the camera's samples (6 to 8 mm apart at the far end) miss
  // it, so the edge is judged per 10 cm stretch (the median of its rows), and every row
  // within 1 cm.
  std::vector<double> err_left, err_right;
  std::vector<std::pair<double, double>> stretch;  // (x, error) of both edges
  int rows = 0, rows_within = 0;
  double worst = 0.0;
  for (int ix = 0; ix < g.width; ++ix) {
    const double x = g.CellCenter(ix, 0).x();
    if (x < 0.2 || x > o.roi.x_max - 0.02) continue;
    int lo = -1, hi = -1;
    for (int iy = 0; iy < g.height; ++iy) {
      if (g.region[iy * g.width + ix] < 0) continue;
      if (lo < 0) lo = iy;
      hi = iy;
    }
    ASSERT_GE(lo, 0) << "no beam at x = " << x;
    const double er = g.origin_y + lo * g.resolution - right;
    const double el = g.origin_y + (hi + 1) * g.resolution - left;
    if (std::getenv("MAPPING_DEBUG")) std::printf("x %.3f right %+.4f left %+.4f\n", x, er, el);
    err_right.push_back(er);
    err_left.push_back(el);
    worst = std::max({worst, std::abs(er), std::abs(el)});
    rows_within += (std::abs(er) <= 0.005) + (std::abs(el) <= 0.005);
    ++rows;
  }
  ASSERT_GT(rows, 200);
  EXPECT_LE(worst, 0.010) << "a row's edge is off by more than 1 cm";
  EXPECT_GE(rows_within, static_cast<int>(0.95 * 2 * rows)) << "of " << 2 * rows << " row edges";
  const int per_stretch = static_cast<int>(std::round(0.10 / g.resolution));
  for (std::size_t s0 = 0; s0 + per_stretch <= err_left.size(); s0 += per_stretch) {
    for (std::vector<double>* e : {&err_left, &err_right}) {
      std::vector<double> part(e->begin() + s0, e->begin() + s0 + per_stretch);
      std::nth_element(part.begin(), part.begin() + part.size() / 2, part.end());
      EXPECT_LE(std::abs(part[part.size() / 2]), 0.005) << "stretch from row " << s0;
    }
  }
  // The outline agrees with the grid.
  double ymin = 1e9, ymax = -1e9;
  for (const auto& p : shot.map.geometry.regions[0].boundary) {
    if (p.x() < 0.3 || p.x() > 1.3) continue;
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  EXPECT_NEAR(ymin, right, 0.01);
  EXPECT_NEAR(ymax, left, 0.01);
  EXPECT_NEAR(shot.map.geometry.regions[0].centroid.z(), 0.1, 0.005);
  std::printf("narrow beam: %d of %d row edges within 5 mm, worst %.4f m\n", rows_within,
              2 * rows, worst);
}

TEST(TerrainMapper, OctomapSerialisationRoundTrips) {
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper mapper(o);
  Shot shot;
  Map(kStones, &mapper, &shot);
  ASSERT_EQ(shot.map.status, MapStatus::kOk);
  ASSERT_FALSE(shot.map.octomap_data.empty());
  EXPECT_EQ(shot.map.octomap_id, "OcTree");
  EXPECT_DOUBLE_EQ(shot.map.octomap_resolution, 0.01);
  const octomap::OcTree& tree = mapper.octree();
  EXPECT_GT(tree.getNumLeafNodes(), 1000u);
  {  // The bytes are OctoMap's own stream of the traversable points.
    OctreeBuilder ref;
    std::vector<std::int8_t> bytes;
    ref.Build(shot.map.traversable_points, shot.map.octomap_resolution);
    ref.Serialize(&bytes);
    EXPECT_EQ(bytes, shot.map.octomap_data);
  }
  auto back = OctreeBuilder::Deserialize(shot.map.octomap_data, shot.map.octomap_resolution);
  EXPECT_EQ(back->getNumLeafNodes(), tree.getNumLeafNodes());
  EXPECT_EQ(back->size(), tree.size());
  // Every occupied leaf of the original is occupied in the copy.
  std::size_t checked = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const octomap::OcTreeNode* n = back->search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(back->isNodeOccupied(n), tree.isNodeOccupied(*it));
    ++checked;
  }
  EXPECT_EQ(checked, tree.getNumLeafNodes());
  // A stone's top is occupied; the forbidden floor is not in the tree.
  const octomap::OcTreeNode* top = back->search(0.55, 0.22, 0.10);
  ASSERT_NE(top, nullptr);
  EXPECT_TRUE(back->isNodeOccupied(top));
  EXPECT_EQ(back->search(0.3, 0.0, 0.0), nullptr);
  // The same points as the traversable cloud, one leaf each at most.
  EXPECT_LE(tree.getNumLeafNodes(), shot.map.traversable_points.size);

  const std::string path = std::string(FOOTFALL_BINARY_DIR) + "/terrain_mapper_test.bt";
  ASSERT_TRUE(mapper.WriteOctreeFile(path));
  octomap::OcTree from_file(path);
  EXPECT_EQ(from_file.getNumLeafNodes(), tree.getNumLeafNodes());
  std::remove(path.c_str());
}

// A frame with the given depth in every pixel.
void MapUniform(float value, TerrainMapper* mapper, TerrainMap* map) {
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  std::vector<float> depth(static_cast<std::size_t>(model.width) * model.height, value);
  mapper->Process(FrameOf(depth, camera.model()), CameraPose(), map);
}

void ExpectEmpty(const TerrainMap& map, MapStatus status, const std::string& words) {
  EXPECT_EQ(map.status, status) << map.empty_reason;
  EXPECT_TRUE(map.geometry.empty);
  EXPECT_TRUE(map.geometry.regions.empty());
  EXPECT_TRUE(map.geometry.grid.empty());
  EXPECT_FALSE(map.geometry.grid.At(0.55, 0.22).steppable);
  EXPECT_EQ(map.traversable_points.size, 0u);
  EXPECT_NE(map.empty_reason.find(words), std::string::npos) << map.empty_reason;
  EXPECT_TRUE(map.octomap_data.empty());  // an empty tree's stream
  auto tree = OctreeBuilder::Deserialize(map.octomap_data, map.octomap_resolution);
  EXPECT_EQ(tree->size(), 0u);
}

TEST(TerrainMapper, BadFramesGiveEmptyMapsWithReasonsNeverStaleOnes) {
  TerrainMapper mapper;
  Shot good;
  TerrainMap map;
  // Each bad frame follows a good one in the same output, which must not keep its regions.
  auto good_then = [&](auto bad) {
    Map(kStones, &mapper, &good);
    sim::DepthCameraModel model;
    sim::DepthCamera camera(model);
    camera.Render(kStones, CameraPose(), &good.depth);
    mapper.Process(FrameOf(good.depth, camera.model()), CameraPose(), &map);
    ASSERT_EQ(map.status, MapStatus::kOk);
    bad();
  };
  good_then([&] {
    MapUniform(std::numeric_limits<float>::quiet_NaN(), &mapper, &map);
    ExpectEmpty(map, MapStatus::kNoValidDepth, "without a return");
  });
  good_then([&] {
    MapUniform(0.0f, &mapper, &map);
    ExpectEmpty(map, MapStatus::kNoValidDepth, "262144 without a return");
  });
  good_then([&] {
    MapUniform(25.0f, &mapper, &map);
    ExpectEmpty(map, MapStatus::kNoValidDepth, "262144 outside [0.25, 3]");
  });
  good_then([&] {
    DepthFrame empty;
    mapper.Process(empty, CameraPose(), &map);
    ExpectEmpty(map, MapStatus::kBadFrame, "empty frame");
  });
  good_then([&] {
    sim::DepthCameraModel model;
    sim::DepthCamera camera(model);
    DepthFrame f = FrameOf(good.depth, camera.model());
    f.size = 1000;
    mapper.Process(f, CameraPose(), &map);
    ExpectEmpty(map, MapStatus::kBadFrame, "size = 1000");
    f = FrameOf(good.depth, camera.model());
    f.intrinsics.fx = 0.0;
    mapper.Process(f, CameraPose(), &map);
    ExpectEmpty(map, MapStatus::kBadFrame, "fx = 0");
  });
  good_then([&] {
    Eigen::Isometry3d bad_pose = CameraPose();
    bad_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
    sim::DepthCameraModel model;
    sim::DepthCamera camera(model);
    mapper.Process(FrameOf(good.depth, camera.model()), bad_pose, &map);
    ExpectEmpty(map, MapStatus::kBadPose, "not finite");
  });
  good_then([&] {
    // The camera looking at the sky: points, none in the region of interest.
    sim::DepthCameraModel model;
    sim::DepthCamera camera(model);
    mapper.Process(FrameOf(good.depth, camera.model()), CameraPose(1.3, 0.1, -50.0), &map);
    ExpectEmpty(map, MapStatus::kNoPointsInRegion, "region of interest");
  });
  good_then([&] {
    // Only a wall in view: points, no horizontal plane.
    std::vector<sim::Box> wall{MakeBox("wall", {0.9, 0.0, 0.6}, {0.1, 3.0, 1.2})};
    Shot s;
    Map(wall, &mapper, &s, 1, CameraPose(0.6, 0.1, 0.0));
    ExpectEmpty(s.map, MapStatus::kNoPlanes, "no plane");
  });
  good_then([&] {
    // Only the forbidden floor in view.
    MapperOptions o;
    o.floor_policy = FloorPolicy::kForbidAtHeight;
    TerrainMapper m2(o);
    Shot s;
    Map({Floor(0.0, true)}, &m2, &s);
    ExpectEmpty(s.map, MapStatus::kNoSteppableRegion, "1 forbidden floor");
  });
  EXPECT_GT(map.frame_seq, 10u);
}

TEST(TerrainMapper, OptionsAreValidatedNamingTheField) {
  MapperOptions o;
  o.voxel_size_m = 0.0;
  try {
    TerrainMapper m(o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("MapperOptions.voxel_size_m = 0"), std::string::npos) << e.what();
  }
  TerrainMapper mapper;
  o = MapperOptions{};
  o.roi.x_max = -1.0;
  EXPECT_THROW(mapper.SetOptions(o), std::invalid_argument);
  EXPECT_DOUBLE_EQ(mapper.options().roi.x_max, 2.0);  // unchanged
}

TEST(TerrainMapper, SeededStoneFieldsAreFound) {
  // Ten seeded fields of eight stones seen from 1.2 to 1.5 m: every stone whose top lies
  // wholly in the region of interest has a region within 2 cm of it (x, y and z), and no
  // region is off every stone.
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidAtHeight;
  TerrainMapper mapper(o);
  int stones = 0, found = 0, regions = 0, stray = 0;
  for (int seed = 0; seed < 10; ++seed) {
    const auto boxes = scenes::RandomSteppingStones(2000 + seed, 8);
    Shot shot;
    Map(boxes, &mapper, &shot, seed, CameraPose(1.2 + 0.03 * seed, 0.1, 45.0 + seed));
    ASSERT_EQ(shot.map.status, MapStatus::kOk);
    for (std::size_t i = 1; i < boxes.size(); ++i) {
      const sim::Box& b = boxes[i];
      bool inside = true;
      for (int cx : {-1, 1})
        for (int cy : {-1, 1}) {
          const Eigen::Vector3d c = b.pose * Eigen::Vector3d(0.5 * cx * b.size.x(), 0.5 * cy * b.size.y(), 0);
          inside = inside && c.x() > 0.0 && c.x() < 2.0 && std::abs(c.y()) < 0.5;
        }
      if (!inside) continue;
      ++stones;
      const Eigen::Vector3d top = b.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * b.size.z());
      for (const auto& r : shot.map.geometry.regions)
        if ((r.centroid - top).cwiseAbs().maxCoeff() < 0.02) {
          ++found;
          break;
        }
    }
    for (const auto& r : shot.map.geometry.regions) {
      ++regions;
      double d = 1e9;
      for (std::size_t i = 1; i < boxes.size(); ++i)
        d = std::min(d, SignedDistanceToFootprint(boxes[i], r.centroid.x(), r.centroid.y()));
      stray += d > 0.0;
    }
  }
  EXPECT_GT(stones, 40);
  EXPECT_GE(found, static_cast<int>(0.95 * stones)) << found << " of " << stones;
  EXPECT_EQ(stray, 0) << "regions off every stone, of " << regions;
}

TEST(TerrainMapper, AOneDegreeAttitudeErrorStillGivesOneLevelRegionPerStone) {
  // The VIO's roll and pitch are off by 1 deg each: the scene tilts by 1.4 deg in the
  // levelled frame, within the 3 deg cone; the stones stay separate regions.
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidLowest;
  TerrainMapper mapper(o);
  sim::DepthCameraModel model;
  sim::DepthCamera camera(model);
  Shot shot;
  camera.Render(kStones, CameraPose(), &shot.depth);
  Eigen::Isometry3d wrong = CameraPose();
  wrong.linear() = (Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitY())).toRotationMatrix() *
                   wrong.linear();
  mapper.Process(FrameOf(shot.depth, camera.model()), wrong, &shot.map);
  ASSERT_EQ(shot.map.status, MapStatus::kOk) << Describe(shot.map);
  EXPECT_EQ(shot.map.geometry.regions.size(), kStones.size() - 1) << Describe(shot.map);
  for (std::size_t i = 1; i < kStones.size(); ++i) {
    const Eigen::Vector3d c = kStones[i].pose.translation();
    const auto* r = Nearest(shot.map, c.x(), c.y());
    ASSERT_NE(r, nullptr);
    EXPECT_LT(std::hypot(r->centroid.x() - c.x(), r->centroid.y() - c.y()), 0.04) << kStones[i].name;
    EXPECT_LT(r->SlopeRad(), 3.0 * M_PI / 180) << kStones[i].name;
  }
}

TEST(TerrainMapper, SameSeedSameMap) {
  TerrainMapper m1, m2;
  Shot a, b;
  Map(kStones, &m1, &a, 7);
  Map(kStones, &m2, &b, 7);
  ASSERT_EQ(a.map.geometry.regions.size(), b.map.geometry.regions.size());
  EXPECT_EQ(a.map.geometry.grid.region, b.map.geometry.grid.region);
  EXPECT_EQ(a.map.octomap_data, b.map.octomap_data);
}

// The `touching` course family (docs/scenarios.md): two columns of tiles laid edge to edge,
// joints staggered, every touching pair 1 to 2 cm apart in height; these are the first
// tiles of course_touching_1 (world = levelled base frame, the robot at the origin).
std::vector<sim::Box> TouchingTiles() {
  auto tile = [](const std::string& name, double x, double y, double length, double top) {
    return MakeBox(name, {x, y, 0.5 * top}, {length, 0.26, top});
  };
  return {Floor(0.0, true),
          MakeBox("start", {-0.15, 0.0, 0.05}, {0.6, 0.7, 0.1}),
          tile("l1", 0.328, 0.13, 0.356, 0.12), tile("r1", 0.3615, -0.13, 0.423, 0.11),
          tile("l2", 0.664, 0.13, 0.316, 0.13), tile("r2", 0.788, -0.13, 0.43, 0.12),
          tile("l3", 1.0305, 0.13, 0.417, 0.11), tile("r3", 1.225, -0.13, 0.444, 0.13),
          tile("l4", 1.459, 0.13, 0.44, 0.12), tile("r4", 1.6645, -0.13, 0.435, 0.11)};
}

struct TouchingCheck {
  int frames = 0;
  int spanning = 0;     // regions with >= 20 cells on the interiors of two tiles
  int tiles = 0;        // tile centres checked
  int wrong_height = 0; // tile centres with no region or a surface more than 5 mm off the top
};

// Frames from the standing pose and 0.3 m on, four noise seeds each; only what lies within
// 1.3 m ahead of the camera (the planner's next steps) is checked: no region on the
// interiors of two tiles, and the surface at each tile's centre within 5 mm of its top.
TouchingCheck CheckTouchingTiles(const MapperOptions& o) {
  const std::vector<sim::Box> boxes = TouchingTiles();
  TerrainMapper mapper(o);
  TouchingCheck out;
  for (double cam_x : {0.1, 0.4}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      Shot shot;
      Map(boxes, &mapper, &shot, seed, CameraPose(1.32, cam_x, 45.0));
      ++out.frames;
      const terrain::TerrainGrid& g = shot.map.geometry.grid;
      std::map<int, std::map<std::size_t, int>> cover;  // region -> tile -> interior cells
      for (int cy = 0; cy < g.height; ++cy)
        for (int cx = 0; cx < g.width; ++cx) {
          const int r = g.region[static_cast<std::size_t>(cy) * g.width + cx];
          const Eigen::Vector2d c = g.CellCenter(cx, cy);
          if (r < 0 || c.x() > cam_x + 1.3) continue;
          for (std::size_t k = 1; k < boxes.size(); ++k) {
            const Eigen::Vector3d bc = boxes[k].pose.translation();
            if (std::abs(c.x() - bc.x()) < 0.5 * boxes[k].size.x() - 0.02 &&
                std::abs(c.y() - bc.y()) < 0.5 * boxes[k].size.y() - 0.02)
              ++cover[r][k];
          }
        }
      for (const auto& [r, tiles] : cover) {
        int n = 0;
        for (const auto& [k, cells] : tiles) n += cells >= 20;
        out.spanning += n >= 2;
      }
      for (std::size_t k = 2; k < boxes.size(); ++k) {
        const Eigen::Vector3d bc = boxes[k].pose.translation();
        // Tiles whose centre is ahead of the camera (one behind it is under the robot,
        // at the image's edge) and whose far end is within 1.3 m.
        if (bc.x() < cam_x || bc.x() + 0.5 * boxes[k].size.x() > cam_x + 1.3) continue;
        ++out.tiles;
        const terrain::TerrainGrid::Sample at = g.At(bc.x(), bc.y());
        const double top = bc.z() + 0.5 * boxes[k].size.z();
        if (!at.steppable || std::abs(at.z - top) > 0.005) ++out.wrong_height;
      }
    }
  }
  return out;
}

TEST(TerrainMapper, TouchingTilesAFewCentimetresApartAreSeparateRegions) {
  // Before region_step_m, one 1.5 cm RANSAC plane held tiles 1 to 2 cm apart and its
  // connected components (and the merge of agreeing pieces) made one region across the
  // joints: every frame here had such a region, and the planner put soles across joints
  // (75 of 138 touchdowns over the ten courses of seeds 1-10, docs/scenarios.md).
  MapperOptions o;
  o.floor_policy = FloorPolicy::kForbidLowest;
  const TouchingCheck fixed = CheckTouchingTiles(o);
  EXPECT_EQ(fixed.frames, 8);
  EXPECT_EQ(fixed.spanning, 0) << "regions across a joint";
  EXPECT_GT(fixed.tiles, 20);
  EXPECT_EQ(fixed.wrong_height, 0) << "of " << fixed.tiles << " tile centres";
  MapperOptions before = o;
  before.region_step_m = 0.0;
  const TouchingCheck old = CheckTouchingTiles(before);
  EXPECT_GE(old.spanning, old.frames) << "the step cut no longer matters here: the test lost its point";
}

}  // namespace
}  // namespace footfall::mapping
