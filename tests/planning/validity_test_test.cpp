// ValidityTest of Algorithm 1: one failing map per reason, and a valid landing.
#include "footfall/planning/validity_test.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stepping_stone_maps.hpp"

namespace footfall::planning {
namespace {

class ValidityTestTest : public ::testing::Test {
 protected:
  ValidityTestTest() : points_(options_.foot, options_.test_points), test_(options_, points_) {
    scene_.boxes.push_back(testing::Box("a", 0.0, 0.0, 0.10, 0.40, 0.30));
    scene_.boxes.push_back(testing::Box("b", 0.35, 0.0, 0.14, 0.30, 0.30));  // touches a
    scene_.boxes.push_back(testing::Box("high", 0.0, 0.6, 0.40, 0.40, 0.30));
    testing::Rasterize(&scene_);
    support_.side = Side::kRight;
    support_.x = -0.05;
    support_.y = -0.6;
    support_.z = 0.10;
  }
  Footstep Left(double x, double y, double yaw = 0.0) {
    Footstep q;
    q.side = Side::kLeft;
    q.x = x;
    q.y = y;
    q.yaw = yaw;
    return q;
  }
  Validity Test(Footstep q) { return test_.Test(&q, support_, scene_.map); }

  PlannerOptions options_;
  TestPoints points_;
  ValidityTest test_;
  testing::TestScene scene_;
  Footstep support_;
};

TEST_F(ValidityTestTest, ASoleWellInsideIsValidAndGetsTheSurface) {
  Footstep q = Left(-0.05, 0.0);
  ASSERT_EQ(test_.Test(&q, support_, scene_.map), Validity::kValid);
  EXPECT_NEAR(q.z, 0.10, 1e-9);
  EXPECT_EQ(q.region, 0);
}

TEST_F(ValidityTestTest, WithoutPlanesTheRasterHeightsServe) {
  // A mapper may send the grid without a PlanarRegion for every id: the raster decides.
  terrain::SteppableGeometry bare = scene_.map;
  bare.regions.clear();
  Footstep q = Left(-0.05, 0.0);
  ASSERT_EQ(test_.Test(&q, support_, bare), Validity::kValid);
  EXPECT_NEAR(q.z, 0.10, 1e-6);
  EXPECT_EQ(q.region, 0);
  const int i = bare.grid.IndexOf(-0.05 + 0.11, 0.06);
  bare.grid.surface_z[static_cast<std::size_t>(i)] += 0.06f;  // heights no longer one plane
  q = Left(-0.05, 0.0);
  EXPECT_EQ(test_.Test(&q, support_, bare), Validity::kNotPlanar);
}

TEST_F(ValidityTestTest, EachReason) {
  EXPECT_EQ(Test(Left(-0.05, 0.3)), Validity::kOffTerrain);       // half off stone a
  EXPECT_EQ(Test(Left(5.0, 5.0)), Validity::kOffTerrain);         // off the grid
  EXPECT_EQ(Test(Left(0.18, 0.0)), Validity::kMixedRegions);      // across a and b
  EXPECT_EQ(Test(Left(-0.05, 0.085)), Validity::kNearEdge);       // corner 5 mm from the side
  EXPECT_EQ(Test(Left(0.0, 0.6)), Validity::kStepTooHigh);        // 0.30 m up
  support_.z = 0.30;
  EXPECT_EQ(Test(Left(-0.05, 0.0)), Validity::kStepTooLow);       // 0.20 m down
  support_.z = 0.10;
  support_.y = 0.0;
  support_.x = -0.05;
  EXPECT_EQ(Test(Left(0.05, 0.10)), Validity::kSolesOverlap);     // legs cross / soles touch
  // Not planar: one cell under a corner 5 cm off the plane.
  terrain::SteppableGeometry bent = scene_.map;
  support_.y = -0.6;
  const int i = bent.grid.IndexOf(-0.05 - 0.11, -0.06);
  bent.grid.surface_z[static_cast<std::size_t>(i)] += 0.05f;
  Footstep q = Left(-0.05, 0.0);
  EXPECT_EQ(test_.Test(&q, support_, bent), Validity::kNotPlanar);
  // Too steep: tilt region a's plane by 20 deg (and its raster heights with it).
  terrain::SteppableGeometry steep = scene_.map;
  const double a = 20.0 * M_PI / 180.0;
  steep.regions[0].plane = Eigen::Vector4d(std::sin(a), 0.0, std::cos(a), -0.10 * std::cos(a));
  for (int iy = 0; iy < steep.grid.height; ++iy) {
    for (int ix = 0; ix < steep.grid.width; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * steep.grid.width + ix;
      if (steep.grid.region[k] != 0) continue;
      const Eigen::Vector2d c = steep.grid.CellCenter(ix, iy);
      steep.grid.surface_z[k] = static_cast<float>(steep.regions[0].HeightAt(c.x(), c.y()));
    }
  }
  q = Left(-0.05, 0.0);
  EXPECT_EQ(test_.Test(&q, support_, steep), Validity::kTooSteep);
}

}  // namespace
}  // namespace footfall::planning
