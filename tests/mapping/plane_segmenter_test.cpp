// HorizontalPlaneSegmenter on synthetic voxel clouds: level planes are found, walls not.
#include "footfall/mapping/plane_segmenter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "footfall/mapping/voxel_downsampler.hpp"

#include "point_set_push.hpp"

namespace footfall::mapping {
namespace {

TEST(HorizontalPlaneSegmenter, FindsLevelPlanesAndLeavesWalls) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.003);
  PointSet pts;
  for (double x = 0.0; x < 2.0; x += 0.005)
    for (double y = -0.5; y < 0.5; y += 0.005) {
      const bool stone = std::abs(x - 1.0) < 0.15 && std::abs(y) < 0.15;
      const bool small = std::abs(x - 0.4) < 0.06 && std::abs(y - 0.3) < 0.06;
      Push(&pts, x, y, (stone ? 0.12 : small ? 0.30 : 0.0) + noise(rng));
    }
  for (double y = -0.5; y < 0.5; y += 0.005)  // a wall at x = 1.9
    for (double z = 0.0; z < 0.9; z += 0.005) Push(&pts, 1.9 + noise(rng), y, z);
  VoxelDownsampler ds;
  VoxelCloud cloud;
  MapperOptions o;
  ds.Run(pts, o.roi, o.voxel_size_m, &cloud);
  HorizontalPlaneSegmenter seg;
  std::vector<PlaneSegment> planes;
  std::vector<std::int16_t> label;
  seg.Run(cloud, o, &planes, &label);
  ASSERT_GE(planes.size(), 3u);
  // Heights where the surfaces are: a plane may also hold a level band of the wall (the
  // region splitter separates them), which tilts it slightly.
  auto height = [](const PlaneSegment& p, double x, double y) {
    return -(p.plane[0] * x + p.plane[1] * y + p.plane[3]) / p.plane[2];
  };
  EXPECT_NEAR(height(planes[0], 1.0, 0.0), 0.0, 0.003);  // the floor first: most inliers
  bool stone = false, small = false;
  for (const auto& p : planes) {
    EXPECT_GT(p.plane[2], std::cos(3.0 * M_PI / 180.0));
    stone = stone || std::abs(height(p, 1.0, 0.0) - 0.12) < 0.005;
    small = small || std::abs(height(p, 0.4, 0.3) - 0.30) < 0.01;
  }
  EXPECT_TRUE(stone);
  EXPECT_TRUE(small) << "a 12 x 12 cm top is found too";
  // Most wall voxels are in no plane.
  int wall = 0, wall_labelled = 0;
  for (std::size_t i = 0; i < cloud.points.size; ++i) {
    if (cloud.points.x[i] < 1.88) continue;
    ++wall;
    wall_labelled += label[i] >= 0;
  }
  EXPECT_LT(wall_labelled, wall / 5);
}

TEST(PlaneMoments, FitsAPlane) {
  PlaneMoments m;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) m.Add(i * 0.1, j * 0.1, 0.5 + 0.1 * i * 0.1);
  Eigen::Vector4d pl;
  ASSERT_TRUE(m.Fit(&pl));
  EXPECT_NEAR(pl[2], 1.0 / std::sqrt(1.01), 1e-9);
  EXPECT_NEAR(-(pl[0] * 0.5 + pl[1] * 0.5 + pl[3]) / pl[2], 0.55, 1e-9);
  PlaneMoments two;
  two.Add(0, 0, 0);
  two.Add(1, 0, 0);
  EXPECT_FALSE(two.Fit(&pl));
}

}  // namespace
}  // namespace footfall::mapping
