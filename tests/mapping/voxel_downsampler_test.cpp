// VoxelDownsampler: one centroid per occupied voxel, indexed by grid column.
#include "footfall/mapping/voxel_downsampler.hpp"

#include <gtest/gtest.h>

#include "point_set_push.hpp"

namespace footfall::mapping {
namespace {

TEST(VoxelDownsampler, CentroidPerVoxelSortedByColumn) {
  RegionOfInterest roi;
  roi.x_min = 0; roi.x_max = 0.1; roi.y_min = 0; roi.y_max = 0.05; roi.z_min = 0; roi.z_max = 1;
  PointSet in;
  Push(&in, 0.012f, 0.001f, 0.101f);  // voxel (1, 0, 10)
  Push(&in, 0.018f, 0.009f, 0.109f);  // same voxel
  Push(&in, 0.015f, 0.005f, 0.305f);  // same column, voxel z 30
  Push(&in, 0.095f, 0.045f, 0.0f);    // column (9, 4)
  Push(&in, 0.001f, 0.001f, 0.5f);    // column (0, 0)
  VoxelDownsampler ds;
  VoxelCloud out;
  ds.Run(in, roi, 0.01, &out);
  EXPECT_EQ(out.grid.width, 10);
  EXPECT_EQ(out.grid.height, 5);
  ASSERT_EQ(out.points.size, 4u);
  // Column 0 first, then column 1 with its two voxels by z, then column 49.
  EXPECT_EQ(out.cell[0], 0);
  EXPECT_EQ(out.cell[1], 1);
  EXPECT_EQ(out.cell[2], 1);
  EXPECT_EQ(out.cell[3], 49);
  EXPECT_NEAR(out.points.x[1], 0.015, 1e-6);
  EXPECT_NEAR(out.points.z[1], 0.105, 1e-6);
  EXPECT_NEAR(out.points.z[2], 0.305, 1e-6);
  EXPECT_EQ(out.column_start[1], 1);
  EXPECT_EQ(out.column_start[2], 3);
  EXPECT_EQ(out.column_start[50], 4);
}

TEST(VoxelDownsampler, GridCoversTheRegionWithoutASpuriousCell) {
  const GridGeometry g = GridForRegion(RegionOfInterest{}, 0.01);
  EXPECT_EQ(g.width, 200);
  EXPECT_EQ(g.height, 100);
  const GridGeometry h = GridForRegion(RegionOfInterest{}, 0.03);
  EXPECT_EQ(h.width, 67);  // 2 m / 3 cm = 66.7: the last cell reaches past x_max
}

}  // namespace
}  // namespace footfall::mapping
