// sensor_msgs/PointCloud2 <-> pcl::PointCloud<pcl::PointXYZ> (msg_conversion/point_cloud.hpp),
// both ways, and every kind of message FromMsg must refuse, with the reason it gives.
#include "footfall/msg_conversion/point_cloud.hpp"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace footfall::msg_conversion {
namespace {

pcl::PointCloud<pcl::PointXYZ> Cloud(std::uint32_t width, std::uint32_t height) {
  pcl::PointCloud<pcl::PointXYZ> c;
  c.resize(width, height);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = pcl::PointXYZ(0.1f * i, -0.2f * i, 0.3f + i);
  c.is_dense = true;
  return c;
}

sensor_msgs::msg::PointField Field(const std::string& name, std::uint32_t offset, std::uint8_t type = kFloat32,
                                   std::uint32_t count = 1) {
  sensor_msgs::msg::PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(count);
  return f;
}

// Expects FromMsg to refuse `m` with a reason containing `part`, leaving the cloud empty.
void ExpectRefused(const sensor_msgs::msg::PointCloud2& m, const std::string& part) {
  pcl::PointCloud<pcl::PointXYZ> out = Cloud(2, 1);
  const std::string why = FromMsg(m, &out);
  EXPECT_NE(why.find(part), std::string::npos) << "reason: '" << why << "', expected '" << part << "'";
  EXPECT_TRUE(out.empty());
}

TEST(PointCloudMsg, RoundTripsOneRow) {
  const auto c = Cloud(5, 1);
  sensor_msgs::msg::PointCloud2 m;
  ToMsg(c, &m);
  EXPECT_EQ(m.width(), 5u);
  EXPECT_EQ(m.height(), 1u);
  EXPECT_EQ(m.point_step(), 12u);
  EXPECT_EQ(m.row_step(), 60u);
  ASSERT_EQ(m.fields().size(), 3u);
  EXPECT_EQ(m.fields()[2].name(), "z");
  EXPECT_EQ(m.fields()[2].offset(), 8u);
  EXPECT_EQ(m.fields()[2].datatype(), kFloat32);
  EXPECT_FALSE(m.is_bigendian());
  ASSERT_EQ(m.data().size(), 60u);
  float raw[3];
  std::memcpy(raw, m.data().data() + 12 * 4, sizeof raw);
  EXPECT_EQ(raw[0], c[4].x);
  EXPECT_EQ(raw[2], c[4].z);
  pcl::PointCloud<pcl::PointXYZ> back;
  ASSERT_EQ(FromMsg(m, &back), "");
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back.width, 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(back[i].x, c[i].x);
    EXPECT_EQ(back[i].y, c[i].y);
    EXPECT_EQ(back[i].z, c[i].z);
  }
  EXPECT_TRUE(back.is_dense);
}

TEST(PointCloudMsg, OrganisedCloudStaysOrganisedAndNanClearsIsDense) {
  auto c = Cloud(3, 2);
  c[4].y = std::numeric_limits<float>::quiet_NaN();
  c.is_dense = false;
  sensor_msgs::msg::PointCloud2 m;
  ToMsg(c, &m);
  EXPECT_EQ(m.width(), 3u);
  EXPECT_EQ(m.height(), 2u);
  EXPECT_FALSE(m.is_dense());
  pcl::PointCloud<pcl::PointXYZ> back;
  ASSERT_EQ(FromMsg(m, &back), "");
  EXPECT_EQ(back.width, 3u);
  EXPECT_EQ(back.height, 2u);
  EXPECT_TRUE(std::isnan(back[4].y));
  EXPECT_FALSE(back.is_dense);
  // An empty cloud is a valid message with no data.
  ToMsg(pcl::PointCloud<pcl::PointXYZ>{}, &m);
  EXPECT_EQ(m.width(), 0u);
  EXPECT_TRUE(m.data().empty());
  EXPECT_EQ(FromMsg(m, &back), "");
  EXPECT_TRUE(back.empty());
}

// A PointXYZI-like layout (intensity first, 4 bytes of padding, point_step 20, rows with
// padding at their end) reads as its x, y, z.
TEST(PointCloudMsg, OtherLayoutsWithFloat32XyzAreRead) {
  sensor_msgs::msg::PointCloud2 m;
  m.fields({Field("intensity", 0), Field("x", 8), Field("y", 12), Field("z", 16)});
  m.point_step(20);
  m.width(2);
  m.height(2);
  m.row_step(48);  // 40 + 8 bytes of row padding
  m.data().assign(96, 0);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      const float xyz[3] = {1.0f + r, 2.0f + c, 3.0f};
      std::memcpy(m.data().data() + r * 48 + c * 20 + 8, xyz, sizeof xyz);
    }
  pcl::PointCloud<pcl::PointXYZ> out;
  ASSERT_EQ(FromMsg(m, &out), "");
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[3].x, 2.0f);
  EXPECT_EQ(out[3].y, 3.0f);
  EXPECT_EQ(out[1].z, 3.0f);
}

TEST(PointCloudMsg, WrongFieldLayoutIsRefused) {
  sensor_msgs::msg::PointCloud2 good;
  ToMsg(Cloud(4, 1), &good);
  {
    auto m = good;
    m.fields().pop_back();  // no z
    ExpectRefused(m, "no field 'z' (fields: x, y)");
  }
  {
    auto m = good;
    m.fields()[1].datatype(kFloat64);
    ExpectRefused(m, "field 'y' has datatype 8");
  }
  {
    auto m = good;
    m.fields()[0].count(3);
    ExpectRefused(m, "field 'x' has datatype 7 count 3");
  }
  {
    auto m = good;
    m.fields()[2].offset(10);  // z would reach byte 14 of a 12-byte point
    ExpectRefused(m, "field 'z' at offset 10 does not fit in point_step 12");
  }
  {
    auto m = good;
    m.fields().clear();
    ExpectRefused(m, "no field 'x' (fields: none)");
  }
}

TEST(PointCloudMsg, WrongPointStepIsRefused) {
  sensor_msgs::msg::PointCloud2 good;
  ToMsg(Cloud(4, 1), &good);
  {
    auto m = good;
    m.point_step(8);
    ExpectRefused(m, "field 'z' at offset 8 does not fit in point_step 8");
  }
  {
    auto m = good;
    m.point_step(16);  // row_step still 48: 4 points of 16 bytes do not fit a row
    ExpectRefused(m, "row_step 48 < width 4 x point_step 16");
  }
  {
    auto m = good;
    m.point_step(0);
    ExpectRefused(m, "does not fit in point_step 0");
  }
}

TEST(PointCloudMsg, TruncatedDataIsRefused) {
  sensor_msgs::msg::PointCloud2 m;
  ToMsg(Cloud(4, 1), &m);
  m.data().resize(47);
  ExpectRefused(m, "47 bytes of data, height 1 x row_step 48 = 48 expected (truncated)");
  ToMsg(Cloud(4, 1), &m);
  m.height(1000000);  // a header that claims far more than it carries
  ExpectRefused(m, "truncated");
}

TEST(PointCloudMsg, BigEndianIsRefused) {
  sensor_msgs::msg::PointCloud2 m;
  ToMsg(Cloud(2, 1), &m);
  m.is_bigendian(true);
  ExpectRefused(m, "big-endian");
}

}  // namespace
}  // namespace footfall::msg_conversion
