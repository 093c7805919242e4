// RasterizeBoxes (components/terrain): the ground truth planner and mapping tests share.
#include "footfall/terrain/box_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace footfall::terrain {
namespace {

TerrainBox MakeBox(double x, double y, double top, double sx, double sy, double yaw = 0.0) {
  TerrainBox b;
  b.center = Eigen::Vector3d(x, y, 0.5 * top);
  b.size = Eigen::Vector3d(sx, sy, top);
  b.yaw = yaw;
  return b;
}

TEST(BoxRasterizer, OneStoneHasExactEdgeDistancesAndItsPlane) {
  const std::vector<TerrainBox> boxes = {MakeBox(0.5, 0.0, 0.12, 0.4, 0.2, 0.3)};
  const SteppableGeometry g = RasterizeBoxes(boxes);
  ASSERT_FALSE(g.empty);
  ASSERT_EQ(g.regions.size(), 1u);
  EXPECT_NEAR(g.regions[0].HeightAt(3.0, -2.0), 0.12, 1e-12);
  EXPECT_NEAR(g.regions[0].area, 0.08, 1e-12);
  ASSERT_EQ(g.regions[0].boundary.size(), 4u);
  int inside = 0;
  for (int iy = 0; iy < g.grid.height; ++iy) {
    for (int ix = 0; ix < g.grid.width; ++ix) {
      const Eigen::Vector2d c = g.grid.CellCenter(ix, iy);
      const TerrainGrid::Sample s = g.grid.At(c.x(), c.y());
      const double d = boxes[0].SignedDistanceXY(c.x(), c.y());
      if (d >= 0) {
        ASSERT_TRUE(s.steppable);
        EXPECT_EQ(s.region, 0);
        EXPECT_FLOAT_EQ(s.z, 0.12f);
        EXPECT_NEAR(s.edge_distance, d, 1e-6);
        ++inside;
      } else {
        EXPECT_FALSE(s.steppable);
        EXPECT_EQ(s.edge_distance, 0.0f);
      }
    }
  }
  EXPECT_NEAR(inside * 1e-4, 0.08, 0.002);  // cell count matches the area
  // The centre is 0.1 m from the long sides.
  EXPECT_NEAR(g.grid.At(0.5, 0.0).edge_distance, 0.1, 0.006);
}

TEST(BoxRasterizer, AHigherBoxCoversALowerOneAndCutsItsEdgeDistance) {
  const std::vector<TerrainBox> boxes = {MakeBox(0.0, 0.0, 0.1, 1.0, 1.0),
                                         MakeBox(0.3, 0.0, 0.2, 0.2, 0.2)};
  const SteppableGeometry g = RasterizeBoxes(boxes);
  EXPECT_EQ(g.grid.At(0.3, 0.0).region, 1);
  EXPECT_FLOAT_EQ(g.grid.At(0.3, 0.0).z, 0.2f);
  // On the big box 0.105 m left of the small box's edge at x = 0.2: the edge is the step.
  const TerrainGrid::Sample s = g.grid.At(0.095, 0.0);
  EXPECT_EQ(s.region, 0);
  EXPECT_NEAR(s.edge_distance, 0.2 - 0.095, 0.008);
}

TEST(BoxRasterizer, FloorWhenAllowedAndBoundsWhenGiven) {
  BoxRasterizerOptions o;
  o.floor_steppable = true;
  o.auto_bounds = false;
  o.min_x = -1.0;
  o.max_x = 1.0;
  o.min_y = -0.5;
  o.max_y = 0.5;
  o.resolution = 0.02;
  o.stamp_s = 4.5;
  const SteppableGeometry g = RasterizeBoxes({MakeBox(0.0, 0.0, 0.1, 0.2, 0.2)}, o);
  EXPECT_EQ(g.grid.width, 100);
  EXPECT_EQ(g.grid.height, 50);
  EXPECT_EQ(g.stamp_s, 4.5);
  ASSERT_EQ(g.regions.size(), 2u);
  const TerrainGrid::Sample f = g.grid.At(0.5, 0.0);
  EXPECT_EQ(f.region, 1);
  EXPECT_FLOAT_EQ(f.z, 0.0f);
  EXPECT_NEAR(f.edge_distance, 0.4, 0.015);  // to the box's side at x = 0.1
}

TEST(BoxRasterizer, BadInputThrowsNamingTheField) {
  BoxRasterizerOptions o;
  o.resolution = 0.0;
  try {
    RasterizeBoxes({}, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::strstr(e.what(), "options.resolution"), nullptr) << e.what();
  }
  TerrainBox bad = MakeBox(0, 0, 0.1, 0.2, 0.2);
  bad.name = "s3";
  bad.size.x() = -1;
  try {
    RasterizeBoxes({bad});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::strstr(e.what(), "box 0 ('s3')"), nullptr) << e.what();
  }
}

}  // namespace
}  // namespace footfall::terrain
