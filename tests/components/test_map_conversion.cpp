// map_conversion: MapToMsg then GeometryFromMsg gives back the mapper's grid and regions
// exactly (the planner plans on what the mapper found), and a malformed message is named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "footfall/msg_conversion/geometry.hpp"
#include "map_conversion.hpp"
#include "points_to_msg.hpp"

namespace footfall::mapping {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// Two regions (a tilted stone on a level floor) over a 37 x 23 grid at 2 cm, seeded.
TerrainMap TwoRegionMap() {
  TerrainMap m;
  auto& g = m.geometry;
  g.stamp_s = 12.345678;
  g.empty = false;
  g.grid.Reset(-0.13, -0.41, 0.02, 37, 23);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 0.3f);
  for (int iy = 0; iy < g.grid.height; ++iy)
    for (int ix = 0; ix < g.grid.width; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy * g.grid.width + ix);
      const int r = ix < 5 ? terrain::TerrainGrid::kNoRegion : (ix < 20 ? 0 : 1);
      g.grid.region[k] = static_cast<std::int16_t>(r);
      g.grid.surface_z[k] = r < 0 ? kNaNf : u(rng);
      g.grid.edge_distance[k] = r < 0 ? 0.0f : u(rng);
    }
  terrain::PlanarRegion floor;
  floor.id = 0;
  floor.plane = Eigen::Vector4d(0, 0, 1, 0.8);
  floor.boundary = {{-0.03, -0.41}, {0.27, -0.41}, {0.27, 0.05}, {-0.03, 0.05}};
  floor.area = 0.138;
  floor.centroid = Eigen::Vector3d(0.12, -0.18, -0.8);
  terrain::PlanarRegion stone;
  stone.id = 1;
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();
  stone.plane = Eigen::Vector4d(n.x(), n.y(), n.z(), 0.65);
  stone.boundary = {{0.27, -0.41}, {0.61, -0.41}, {0.61, 0.05}, {0.40, 0.10}, {0.27, 0.05}};
  stone.area = 0.17;
  stone.centroid = Eigen::Vector3d(0.44, -0.17, stone.HeightAt(0.44, -0.17));
  g.regions = {floor, stone};
  m.status = MapStatus::kOk;
  m.frame_seq = 42;
  m.octomap_data = {1, 2, 3, -4};
  m.times.total_us = 1234.5;
  return m;
}

Eigen::Isometry3d BasePose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.5, -0.2, 0.8);
  return T;
}

bool SameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

TEST(MapConversionTest, RoundTripPreservesGridAndRegions) {
  const TerrainMap in = TwoRegionMap();
  footfall::msg::TerrainMap msg;
  MapToMsg(in, BasePose(), &msg);
  EXPECT_EQ(msg.header().frame_id(), "base_level");
  EXPECT_EQ(msg.frame_seq(), 42u);
  EXPECT_FALSE(msg.empty());
  EXPECT_TRUE(msg.empty_reason().empty());
  EXPECT_TRUE(footfall::msg_conversion::FromMsg(msg.base_pose()).isApprox(BasePose(), 1e-12));
  EXPECT_EQ(msg.octomap().data(), in.octomap_data);

  terrain::SteppableGeometry out;
  ASSERT_EQ(GeometryFromMsg(msg, &out), "");
  const auto& a = in.geometry.grid;
  const auto& b = out.grid;
  EXPECT_EQ(b.origin_x, a.origin_x);
  EXPECT_EQ(b.origin_y, a.origin_y);
  EXPECT_EQ(b.resolution, a.resolution);
  EXPECT_EQ(b.width, a.width);
  EXPECT_EQ(b.height, a.height);
  EXPECT_EQ(b.region, a.region);
  ASSERT_EQ(b.surface_z.size(), a.surface_z.size());
  ASSERT_EQ(b.edge_distance.size(), a.edge_distance.size());
  for (std::size_t k = 0; k < a.surface_z.size(); ++k) {
    ASSERT_TRUE(SameFloat(b.surface_z[k], a.surface_z[k])) << "cell " << k;
    ASSERT_TRUE(SameFloat(b.edge_distance[k], a.edge_distance[k])) << "cell " << k;
  }
  EXPECT_NEAR(out.stamp_s, in.geometry.stamp_s, 1e-9);
  EXPECT_FALSE(out.empty);

  ASSERT_EQ(out.regions.size(), in.geometry.regions.size());
  for (std::size_t i = 0; i < out.regions.size(); ++i) {
    const auto& r = in.geometry.regions[i];
    const auto& q = out.regions[i];
    EXPECT_EQ(q.id, r.id);
    EXPECT_EQ(q.plane, r.plane);
    ASSERT_EQ(q.boundary.size(), r.boundary.size());
    for (std::size_t j = 0; j < r.boundary.size(); ++j) EXPECT_EQ(q.boundary[j], r.boundary[j]) << "region " << i << " vertex " << j;
    EXPECT_EQ(q.area, r.area);
    EXPECT_EQ(q.centroid, r.centroid);
  }
  // The outline is sent in 3D, on the region's plane (what a viewer draws).
  const auto& b1 = msg.regions()[1].boundary()[3];
  EXPECT_NEAR(b1.z(), in.geometry.regions[1].HeightAt(b1.x(), b1.y()), 1e-12);
}

TEST(MapConversionTest, ReusedMessageCarriesNothingOfTheLastMap) {
  footfall::msg::TerrainMap msg;
  MapToMsg(TwoRegionMap(), BasePose(), &msg);
  TerrainMap empty;
  empty.status = MapStatus::kNoValidDepth;
  empty.empty_reason = "every pixel invalid";
  empty.geometry.stamp_s = 13.0;
  MapToMsg(empty, Eigen::Isometry3d::Identity(), &msg);  // the publisher's pool reuses messages
  EXPECT_TRUE(msg.empty());
  EXPECT_EQ(msg.empty_reason(), "every pixel invalid");
  EXPECT_TRUE(msg.regions().empty());
  EXPECT_EQ(msg.grid().width() * msg.grid().height(), 0u);
  EXPECT_TRUE(msg.grid().region().empty());
  EXPECT_TRUE(msg.octomap().data().empty());
  terrain::SteppableGeometry out;
  out.regions.resize(3);  // stale content in the planner's copy
  ASSERT_EQ(GeometryFromMsg(msg, &out), "");
  EXPECT_TRUE(out.empty);
  EXPECT_TRUE(out.regions.empty());
  EXPECT_TRUE(out.grid.empty());
}

TEST(MapConversionTest, MalformedMessagesAreNamed) {
  footfall::msg::TerrainMap good;
  MapToMsg(TwoRegionMap(), BasePose(), &good);
  terrain::SteppableGeometry out;
  {
    auto m = good;
    m.grid().region().pop_back();
    EXPECT_EQ(GeometryFromMsg(m, &out), "grid layers do not match width x height");
  }
  {
    auto m = good;
    m.grid().edge_distance().push_back(0.0f);
    EXPECT_EQ(GeometryFromMsg(m, &out), "grid layers do not match width x height");
  }
  {
    auto m = good;
    m.grid().height(m.grid().height() + 1);
    EXPECT_EQ(GeometryFromMsg(m, &out), "grid layers do not match width x height");
  }
  for (double res : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    auto m = good;
    m.grid().resolution(res);
    EXPECT_NE(GeometryFromMsg(m, &out).find("non-positive resolution"), std::string::npos) << res;
  }
  {
    auto m = good;
    m.grid().origin_y(std::numeric_limits<double>::infinity());
    EXPECT_NE(GeometryFromMsg(m, &out).find("non-finite origin"), std::string::npos);
  }
  {
    auto m = good;
    m.regions()[1].plane()[2] = -0.5;  // normal pointing down
    EXPECT_EQ(GeometryFromMsg(m, &out), "region 1 has a bad plane");
  }
  {
    auto m = good;
    m.regions()[0].plane()[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(GeometryFromMsg(m, &out), "region 0 has a bad plane");
  }
}

// A cell that says "steppable" must say where: a NaN height or a NaN or negative edge
// distance there is garbage the planner would score a foothold on.
TEST(MapConversionTest, SteppableCellWithoutHeightOrEdgeDistanceIsNamed) {
  footfall::msg::TerrainMap good;
  MapToMsg(TwoRegionMap(), BasePose(), &good);
  terrain::SteppableGeometry out;
  const std::size_t cell = 3 * 37 + 25;  // region 1
  ASSERT_EQ(good.grid().region()[cell], 1);
  {
    auto m = good;
    m.grid().surface_z()[cell] = kNaNf;
    EXPECT_EQ(GeometryFromMsg(m, &out), "cell (25, 3) of region 1 has surface_z nan");
  }
  {
    auto m = good;
    m.grid().surface_z()[cell] = std::numeric_limits<float>::infinity();
    EXPECT_NE(GeometryFromMsg(m, &out).find("surface_z inf"), std::string::npos);
  }
  {
    auto m = good;
    m.grid().edge_distance()[cell] = kNaNf;
    EXPECT_EQ(GeometryFromMsg(m, &out), "cell (25, 3) of region 1 has edge_distance nan");
  }
  {
    auto m = good;
    m.grid().edge_distance()[cell] = -0.01f;
    EXPECT_NE(GeometryFromMsg(m, &out).find("edge_distance -0.01"), std::string::npos);
  }
  {
    auto m = good;
    m.grid().region()[cell] = -7;  // only -1 means "not steppable"
    EXPECT_NE(GeometryFromMsg(m, &out).find("region -7"), std::string::npos);
  }
  {
    // NaN where nothing is steppable is the convention, not an error.
    auto m = good;
    ASSERT_EQ(m.grid().region()[0], terrain::TerrainGrid::kNoRegion);
    m.grid().edge_distance()[0] = kNaNf;
    EXPECT_EQ(GeometryFromMsg(m, &out), "");
  }
}

TEST(MapConversionTest, PointsAreFloat32XyzInTheMapFrame) {
  TerrainMap m = TwoRegionMap();
  m.traversable_points.Reserve(3);
  m.traversable_points.size = 3;
  for (int i = 0; i < 3; ++i) {
    m.traversable_points.x[i] = 0.1f * i;
    m.traversable_points.y[i] = -0.2f * i;
    m.traversable_points.z[i] = 0.05f;
  }
  sensor_msgs::msg::PointCloud2 pc;
  PointsToMsg(m, &pc);
  EXPECT_EQ(pc.header().frame_id(), "base_level");
  EXPECT_EQ(pc.width(), 3u);
  EXPECT_EQ(pc.height(), 1u);
  ASSERT_EQ(pc.fields().size(), 3u);
  EXPECT_EQ(pc.point_step(), 12u);
  ASSERT_EQ(pc.data().size(), 36u);
  float p[9];
  std::memcpy(p, pc.data().data(), sizeof p);
  EXPECT_FLOAT_EQ(p[3], 0.1f);
  EXPECT_FLOAT_EQ(p[4], -0.2f);
  EXPECT_FLOAT_EQ(p[8], 0.05f);
}

}  // namespace
}  // namespace footfall::mapping
