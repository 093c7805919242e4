// PointSet <-> pcl::PointCloud<pcl::PointXYZ>, and a frame's cloud as a .pcd that PCL's
// own reader loads back point for point.
#include "footfall/mapping/pcl_cloud.hpp"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace footfall::mapping {
namespace {

PointSet ThreePoints() {
  PointSet p;
  p.Reserve(3);
  p.size = 3;
  for (int i = 0; i < 3; ++i) {
    p.x[i] = 0.5f + 0.1f * i;
    p.y[i] = -0.2f * i;
    p.z[i] = 0.01f * i;
  }
  return p;
}

TEST(PclCloud, PointSetRoundTripsThroughAPclCloud) {
  const PointSet p = ThreePoints();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(10, 10);  // an old organised shape must not survive
  ToPclCloud(p, &cloud);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_FLOAT_EQ(cloud[2].x, 0.7f);
  EXPECT_FLOAT_EQ(cloud[2].y, -0.4f);
  PointSet back;
  FromPclCloud(cloud, &back);
  ASSERT_EQ(back.size, 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.x[i], p.x[i]);
    EXPECT_EQ(back.y[i], p.y[i]);
    EXPECT_EQ(back.z[i], p.z[i]);
  }
  PointSet with_nan = p;
  with_nan.z[1] = std::numeric_limits<float>::quiet_NaN();
  ToPclCloud(with_nan, &cloud);
  EXPECT_FALSE(cloud.is_dense);
}

TEST(PclCloud, SavedPcdLoadsBackWithPclsReader) {
  const std::string path = (std::filesystem::temp_directory_path() / "footfall_pcl_cloud_test.pcd").string();
  std::filesystem::remove(path);
  const PointSet p = ThreePoints();
  ASSERT_EQ(SaveCloudPcd(p, path), "");
  pcl::PointCloud<pcl::PointXYZ> loaded;
  ASSERT_EQ(pcl::io::loadPCDFile(path, loaded), 0);
  ASSERT_EQ(loaded.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(loaded[i].x, p.x[i]);
    EXPECT_EQ(loaded[i].y, p.y[i]);
    EXPECT_EQ(loaded[i].z, p.z[i]);
  }
  std::filesystem::remove(path);
}

TEST(PclCloud, SaveSaysWhyItCannotWrite) {
  const std::string bad = "/nonexistent_dir_footfall/x.pcd";
  const std::string why = SaveCloudPcd(ThreePoints(), bad);
  EXPECT_NE(why.find(bad), std::string::npos) << why;
  PointSet none;
  const std::string empty = SaveCloudPcd(none, "/tmp/footfall_never_written.pcd");
  EXPECT_NE(empty.find("empty"), std::string::npos) << empty;
  EXPECT_FALSE(std::filesystem::exists("/tmp/footfall_never_written.pcd"));
}

}  // namespace
}  // namespace footfall::mapping
