#include "footfall/sim/depth_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace footfall::sim {
namespace {

Box MakeBox(const std::string& name, Eigen::Vector3d centre, Eigen::Vector3d size, double yaw = 0) {
  Box b;
  b.name = name;
  b.pose.translation() = centre;
  b.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.size = size;
  return b;
}

// A camera 0.9 m up at x = 0, looking forward along +x and tilted 50 deg down: optical z
// forward-down, x right (-y world), y down.
Eigen::Isometry3d HeadCamera(double pitch_down_deg = 50.0) {
  Eigen::Matrix3d forward;  // optical axes in the world when looking straight along +x
  forward.col(0) = -Eigen::Vector3d::UnitY();
  forward.col(1) = -Eigen::Vector3d::UnitZ();
  forward.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pitch_down_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) * forward;
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.9);
  return T;
}

std::vector<Box> SteppingScene() {
  return {MakeBox("floor", {0, 0, -0.05}, {20, 20, 0.1}),
          MakeBox("s1", {0.5, 0.1, 0.05}, {0.3, 0.3, 0.1}, 0.3),
          MakeBox("s2", {0.9, -0.15, 0.08}, {0.3, 0.25, 0.16}, -0.2),
          MakeBox("s3", {1.3, 0.05, 0.04}, {0.35, 0.3, 0.08}, 0.0)};
}

// Signed distance of a world point to the surface of the union of boxes (0 on a surface).
double DistanceToSurfaces(const std::vector<Box>& boxes, const Eigen::Vector3d& p) {
  double best = 1e9;
  for (const Box& b : boxes) {
    const Eigen::Vector3d q = b.pose.inverse() * p;
    const Eigen::Vector3d h = 0.5 * b.size;
    const Eigen::Vector3d d = q.cwiseAbs() - h;
    const double outside = d.cwiseMax(0.0).norm();
    const double inside = std::min(d.maxCoeff(), 0.0);
    best = std::min(best, std::abs(outside + inside));
  }
  return best;
}

TEST(DepthCameraModel, DerivesIntrinsicsFromFov) {
  DepthCamera cam(DepthCameraModel{});
  EXPECT_NEAR(cam.model().fx, 256.0 / std::tan(M_PI / 3.0), 1e-9);
  EXPECT_NEAR(cam.model().fy, cam.model().fx, 1e-12);
  EXPECT_DOUBLE_EQ(cam.model().cx, 255.5);
  EXPECT_DOUBLE_EQ(cam.model().cy, 255.5);
}

TEST(DepthCameraModel, ValidateNamesTheField) {
  DepthCameraModel m;
  m.width = 0;
  try {
    m.Validate();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DepthCameraModel.width = 0"), std::string::npos) << e.what();
  }
  m = DepthCameraModel{};
  m.max_range_m = 0.1;
  EXPECT_THROW(DepthCamera{m}, std::invalid_argument);
  m = DepthCameraModel{};
  m.grazing_dropout_deg = 95;
  try {
    m.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grazing_dropout_deg"), std::string::npos);
  }
}

TEST(DepthCamera, NoiselessPointsLieOnBoxSurfaces) {
  DepthCameraModel m;
  DepthCamera cam(m);
  const auto boxes = SteppingScene();
  const Eigen::Isometry3d T = HeadCamera();
  std::vector<float> depth;
  cam.RenderNoiseless(boxes, T, &depth);
  ASSERT_EQ(depth.size(), 512u * 512u);
  int valid = 0;
  double worst = 0;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      const float z = depth[v * m.width + u];
      if (std::isnan(z)) continue;
      ++valid;
      const Eigen::Vector3d p = T * cam.Unproject(u, v, z);
      worst = std::max(worst, DistanceToSurfaces(boxes, p));
    }
  EXPECT_GT(valid, 100000);
  EXPECT_LT(worst, 1e-4);
}

TEST(DepthCamera, NoisyPointsLieOnSurfacesWithinNoise) {
  DepthCameraModel m;
  m.noise_stddev_m = 0.005;
  DepthCamera cam(m);
  const auto boxes = SteppingScene();
  const Eigen::Isometry3d T = HeadCamera();
  std::vector<float> noisy, clean;
  cam.Render(boxes, T, &noisy);
  cam.RenderNoiseless(boxes, T, &clean);
  double sum2 = 0;
  int n = 0;
  double worst = 0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    ASSERT_EQ(std::isnan(noisy[i]), std::isnan(clean[i]));
    if (std::isnan(noisy[i])) continue;
    const double e = noisy[i] - clean[i];
    sum2 += e * e;
    ++n;
    worst = std::max(worst, std::abs(e));
  }
  const double sd = std::sqrt(sum2 / n);
  EXPECT_NEAR(sd, 0.005, 0.0002);
  EXPECT_LT(worst, 3.5 * 0.005);  // Irwin-Hall tails stop at 3.46 sigma
  // Along the ray a z error e moves the point by at most e |d| / z; it stays near a surface.
  int u = 256, v = 400;
  const float z = noisy[v * 512 + u];
  ASSERT_FALSE(std::isnan(z));
  EXPECT_LT(DistanceToSurfaces(boxes, T * cam.Unproject(u, v, z)), 3.5 * 0.005 * 2.0);
}

TEST(DepthCamera, SameSeedSameFramesDifferentSeedDifferent) {
  DepthCameraModel m;
  DepthCamera a(m), b(m);
  m.seed = 2;
  DepthCamera c(m);
  std::vector<float> da, db, dc;
  const auto boxes = SteppingScene();
  a.Render(boxes, HeadCamera(), &da);
  b.Render(boxes, HeadCamera(), &db);
  c.Render(boxes, HeadCamera(), &dc);
  int same = 0, differ = 0;
  for (std::size_t i = 0; i < da.size(); ++i) {
    if (std::isnan(da[i])) continue;
    same += (da[i] == db[i]);
    differ += (da[i] != dc[i]);
  }
  EXPECT_EQ(same, std::count_if(da.begin(), da.end(), [](float z) { return !std::isnan(z); }));
  EXPECT_GT(differ, same / 2);
}

TEST(DepthCamera, RangeLimitsGiveNoReturn) {
  DepthCameraModel m;
  m.noise_stddev_m = 0;
  DepthCamera cam(m);
  // Looking straight down from 0.2 m: everything is nearer than 0.25 m.
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() << 0, -1, 0,  //
      -1, 0, 0,               //
      0, 0, -1;               // optical z = -world z
  down.translation() = Eigen::Vector3d(0, 0, 0.2);
  std::vector<float> depth;
  const std::vector<Box> floor = {MakeBox("floor", {0, 0, -0.05}, {20, 20, 0.1})};
  cam.Render(floor, down, &depth);
  EXPECT_TRUE(std::isnan(depth[256 * 512 + 256]));
  // From 1.0 m the centre returns 1.0; the corners (ray length 1.0 * |(1.73, 1.73, 1)| =
  // 2.65 m) return too; from 1.5 m the corner rays are 3.97 m long: beyond 2.88 m.
  down.translation().z() = 1.0;
  cam.Render(floor, down, &depth);
  EXPECT_NEAR(depth[256 * 512 + 256], 1.0, 1e-6);
  down.translation().z() = 1.5;
  cam.Render(floor, down, &depth);
  EXPECT_NEAR(depth[256 * 512 + 256], 1.5, 1e-6);
  EXPECT_TRUE(std::isnan(depth[0]));
  EXPECT_TRUE(std::isnan(depth[511 * 512 + 511]));
  // Sky: nothing at all.
  down.linear() = -down.linear();
  down.linear().col(0) = -down.linear().col(0);  // keep it a rotation: optical z up
  cam.Render(floor, down, &depth);
  EXPECT_TRUE(std::all_of(depth.begin(), depth.end(), [](float z) { return std::isnan(z); }));
}

TEST(DepthCamera, GrazingRaysDropOut) {
  DepthCameraModel m;
  m.noise_stddev_m = 0;
  m.max_range_m = 50;  // range out of the way: only the incidence angle decides
  DepthCamera cam(m);
  // Camera looking horizontally 0.3 m above the floor: floor rays just below the horizon
  // meet it beyond 80 deg from its normal.
  const Eigen::Isometry3d T = HeadCamera(0.0);
  const std::vector<Box> floor = {MakeBox("floor", {0, 0, -0.05}, {200, 200, 0.1})};
  Eigen::Isometry3d low = T;
  low.translation().z() = 0.3;
  std::vector<float> depth;
  cam.Render(floor, low, &depth);
  // Row v looks down by atan((v - cy) / fy); incidence from the normal = 90 deg - that.
  int first_valid_row = -1;
  for (int v = 256; v < 512; ++v)
    if (!std::isnan(depth[v * 512 + 256])) {
      first_valid_row = v;
      break;
    }
  ASSERT_GT(first_valid_row, 256);
  const double down_deg = std::atan((first_valid_row - cam.model().cy) / cam.model().fy) * 180 / M_PI;
  EXPECT_GE(down_deg, 10.0);
  EXPECT_LT(down_deg, 10.5);
  // With the dropout off (90 deg), the same rows return.
  m.grazing_dropout_deg = 90;
  DepthCamera all(m);
  all.Render(floor, low, &depth);
  EXPECT_FALSE(std::isnan(depth[(first_valid_row - 3) * 512 + 256]));
}

TEST(DepthCamera, NearerBoxOccludesAndCullingKeepsVisibleBoxes) {
  DepthCameraModel m;
  m.noise_stddev_m = 0;
  DepthCamera cam(m);
  auto boxes = SteppingScene();
  boxes.push_back(MakeBox("behind", {-2.0, 0, 0.5}, {0.2, 0.2, 0.2}));  // behind the camera
  boxes.push_back(MakeBox("far", {6.0, 0, 0.5}, {0.2, 0.2, 0.2}));      // out of range
  std::vector<float> depth;
  cam.Render(boxes, HeadCamera(), &depth);
  EXPECT_EQ(cam.last_boxes_cast(), 4);
}

}  // namespace
}  // namespace footfall::sim

namespace footfall::sim {
namespace {

TEST(DepthCamera, MillimetreImageRoundsAndMarksMissingAsZero) {
  const std::vector<float> m = {1.2344f, std::nanf(""), 0.0f, 70.0f, 2.0005f};
  std::vector<std::uint16_t> mm;
  ToMillimetres16(m, &mm);
  ASSERT_EQ(mm.size(), m.size());
  EXPECT_EQ(mm[0], 1234);
  EXPECT_EQ(mm[1], 0);
  EXPECT_EQ(mm[2], 0);
  EXPECT_EQ(mm[3], 65535);
  EXPECT_EQ(mm[4], 2001);
}

}  // namespace
}  // namespace footfall::sim
