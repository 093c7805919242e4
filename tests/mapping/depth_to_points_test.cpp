// DepthToPoints and CropToRegionOfInterest: the first two stages of Sec. IV.
#include "footfall/mapping/depth_to_points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "footfall/mapping/crop.hpp"
#include "footfall/mapping/point_cloud_packing.hpp"

namespace footfall::mapping {
namespace {

DepthFrame Frame(const std::vector<float>& d, int w, int h) {
  DepthFrame f;
  f.depth_m = d.data();
  f.size = d.size();
  f.intrinsics = {w, h, 100.0, 120.0, 1.5, 1.0};
  return f;
}

TEST(DepthToPoints, BackProjectsAndTransforms) {
  std::vector<float> d = {1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f,
                          10.0f, 1.5f};
  const DepthFrame f = Frame(d, 3, 2);
  EXPECT_EQ(f.Check(), "");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 1.3);
  PointSet out;
  const DepthConversionStats st = DepthToPoints(f, T, 0.25, 3.0, &out);
  EXPECT_EQ(st.pixels, 6u);
  EXPECT_EQ(st.no_return, 2u);
  EXPECT_EQ(st.out_of_range, 1u);
  ASSERT_EQ(st.valid, 3u);
  ASSERT_EQ(out.size, 3u);
  // Pixel (u=1, v=0), z = 2: optical ((1 - 1.5) / 100 * 2, (0 - 1) / 120 * 2, 2).
  const Eigen::Vector3d p = T * Eigen::Vector3d(-0.5 / 100 * 2, -1.0 / 120 * 2, 2.0);
  EXPECT_NEAR(out.x[1], p.x(), 1e-5);
  EXPECT_NEAR(out.y[1], p.y(), 1e-5);
  EXPECT_NEAR(out.z[1], p.z(), 1e-5);
}

TEST(DepthToPoints, HonoursTheRowStride) {
  // Two rows of three pixels, each row padded to four floats (the padding is not read).
  std::vector<float> d = {1.0f, 1.0f, 1.0f, -7.0f, 2.0f, 2.0f, 2.0f};
  DepthFrame f = Frame(d, 3, 2);
  f.row_stride = 4;
  ASSERT_EQ(f.Check(), "");
  PointSet out;
  const DepthConversionStats st = DepthToPoints(f, Eigen::Isometry3d::Identity(), 0.25, 3.0, &out);
  EXPECT_EQ(st.valid, 6u);
  EXPECT_EQ(st.no_return, 0u);
  EXPECT_FLOAT_EQ(out.z[3], 2.0f);
  EXPECT_NEAR(out.y[3], (1.0 - 1.0) / 120 * 2, 1e-6);
}

TEST(DepthToPoints, FrameCheckNamesTheProblem) {
  std::vector<float> d(6, 1.0f);
  DepthFrame f = Frame(d, 3, 2);
  f.row_stride = 2;
  EXPECT_NE(f.Check().find("row_stride = 2"), std::string::npos);
  f = Frame(d, 3, 2);
  f.row_stride = 4;  // needs 4 + 3 = 7 floats
  EXPECT_NE(f.Check().find("needs 7"), std::string::npos) << f.Check();
  f = Frame(d, 3, 2);
  f.intrinsics.fy = -1;
  EXPECT_NE(f.Check().find("fy = -1"), std::string::npos);
  f = Frame(d, 0, 2);
  EXPECT_NE(f.Check().find("empty frame"), std::string::npos);
}

TEST(CropToRegionOfInterest, KeepsExactlyThePointsInside) {
  PointSet in;
  in.Reserve(5);
  const float xs[] = {0.0f, 1.99f, 2.0f, 1.0f, 1.0f};
  const float ys[] = {0.0f, 0.49f, 0.0f, -0.6f, 0.0f};
  const float zs[] = {0.0f, 0.0f, 0.0f, 0.0f, 1.5f};
  for (int i = 0; i < 5; ++i) {
    in.x[i] = xs[i];
    in.y[i] = ys[i];
    in.z[i] = zs[i];
  }
  in.size = 5;
  PointSet out;
  EXPECT_EQ(CropToRegionOfInterest(in, RegionOfInterest{}, &out), 2u);
  EXPECT_FLOAT_EQ(out.x[1], 1.99f);
}

TEST(PackPointsXyz32, InterleavesFloat32) {
  PointSet p;
  p.Reserve(2);
  p.x[0] = 1.f; p.y[0] = 2.f; p.z[0] = 3.f;
  p.x[1] = -1.f; p.y[1] = 0.5f; p.z[1] = 0.25f;
  p.size = 2;
  std::vector<std::uint8_t> data;
  PackPointsXyz32(p, &data);
  ASSERT_EQ(data.size(), 24u);
  float f[6];
  std::memcpy(f, data.data(), 24);
  EXPECT_EQ(f[1], 2.f);
  EXPECT_EQ(f[3], -1.f);
  EXPECT_EQ(f[5], 0.25f);
}

}  // namespace
}  // namespace footfall::mapping
