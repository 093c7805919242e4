// depth_camera adapter: renders only from a recent, valid WorldState; a stale or malformed
// one gives no frame (and a log line, and a count with its reason on /diagnostics), never a
// frame from a garbage pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "component_harness.hpp"
#include "sim_world.hpp"

namespace footfall::components_test {
namespace {

namespace mc = footfall::msg_conversion;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kW = 48, kH = 40;

class DepthCameraComponentTest : public ::testing::Test {
 protected:
  void Make(const std::string& encoding = "32FC1") {
    camera_ = &g_.Add("footfall::sim::DepthCameraComponent", "depth_camera",
                      {{"width", std::int64_t{kW}}, {"height", std::int64_t{kH}}, {"noise_stddev_m", 0.0},
                       {"encoding", encoding}, {"rate_hz", 30.0}});
    log_ = std::make_unique<LogCapture>(camera_->logger());
    world_pub_ = &g_.Pub<footfall::msg::WorldState>("/sim/world", QosProfile::Reliable(1));
    images_ = &g_.Capture<sensor_msgs::msg::Image>("/camera/depth/image_raw", QosProfile::BestEffort(16));
    info_ = &g_.Capture<sensor_msgs::msg::CameraInfo>("/camera/depth/camera_info", QosProfile::Latched());
    g_.Start();
    g_.Spin();
  }

  // Publishes `w`, then runs the graph until `until_s` in 5 ms steps.
  void WorldThenRun(const footfall::msg::WorldState& w, double until_s) {
    g_.Publish(*world_pub_, w);
    g_.Spin();
    RunTo(until_s);
  }
  void RunTo(double until_s) {
    for (double t = g_.ctx().clock().Now().seconds() + 0.005; t <= until_s + 1e-9; t += 0.005) g_.AdvanceTo(t);
  }

  float CentreDepth32(const sensor_msgs::msg::Image& img) const {
    float d;
    const std::size_t k = (static_cast<std::size_t>(kH / 2) * kW + kW / 2) * 4;
    std::memcpy(&d, img.data().data() + k, 4);
    return d;
  }

  Graph g_;
  runtime::Component* camera_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<footfall::msg::WorldState>* world_pub_ = nullptr;
  Inbox<sensor_msgs::msg::Image>* images_ = nullptr;
  Inbox<sensor_msgs::msg::CameraInfo>* info_ = nullptr;
};

TEST_F(DepthCameraComponentTest, CameraInfoIsLatchedAndMatchesTheImages) {
  Make();
  ASSERT_EQ(info_->size(), 1u);
  const auto& i = info_->back();
  EXPECT_EQ(i.width(), static_cast<std::uint32_t>(kW));
  EXPECT_EQ(i.height(), static_cast<std::uint32_t>(kH));
  EXPECT_GT(i.k()[0], 0.0);
  EXPECT_GT(i.k()[4], 0.0);
  EXPECT_EQ(i.header().frame_id(), "camera_depth_optical");
}

TEST_F(DepthCameraComponentTest, NoFrameBeforeAnyWorldState) {
  Make();
  RunTo(0.2);
  EXPECT_TRUE(images_->empty());
}

TEST_F(DepthCameraComponentTest, RecentValidWorldGivesAFrameStampedAtIt) {
  Make();
  RunTo(0.95);
  WorldThenRun(World(0.95), 1.0);
  ASSERT_FALSE(images_->empty()) << log_->All();
  const auto& img = images_->back();
  EXPECT_EQ(img.encoding(), "32FC1");
  EXPECT_EQ(img.width(), static_cast<std::uint32_t>(kW));
  EXPECT_EQ(img.height(), static_cast<std::uint32_t>(kH));
  EXPECT_EQ(img.step(), static_cast<std::uint32_t>(kW * 4));
  ASSERT_EQ(img.data().size(), static_cast<std::size_t>(kW * kH * 4));
  EXPECT_NEAR(mc::FromTimeMsg(img.header().stamp()), 0.95, 1e-9) << "the frame is stamped with the pose it was taken from";
  EXPECT_NEAR(CentreDepth32(img), 1.0f, 0.01f);
}

TEST_F(DepthCameraComponentTest, Encoding16UC1IsMillimetres) {
  Make("16UC1");
  RunTo(0.95);
  WorldThenRun(World(0.95), 1.0);
  ASSERT_FALSE(images_->empty()) << log_->All();
  const auto& img = images_->back();
  EXPECT_EQ(img.encoding(), "16UC1");
  EXPECT_EQ(img.step(), static_cast<std::uint32_t>(kW * 2));
  ASSERT_EQ(img.data().size(), static_cast<std::size_t>(kW * kH * 2));
  std::uint16_t mm;
  std::memcpy(&mm, img.data().data() + (static_cast<std::size_t>(kH / 2) * kW + kW / 2) * 2, 2);
  EXPECT_NEAR(mm, 1000, 10);
}

TEST_F(DepthCameraComponentTest, StaleWorldGivesNoFrame) {
  Make();
  RunTo(0.8);
  WorldThenRun(World(0.5), 1.0);  // 0.3 s old; max_world_age_s is 0.1
  EXPECT_TRUE(images_->empty());
  EXPECT_TRUE(log_->Contains("old: no frame")) << log_->All();
  EXPECT_GE(camera_->diagnostics().rejected("world_state"), 5u) << "one per 30 Hz capture from 0.8 to 1.0 s";
  EXPECT_NE(camera_->diagnostics().last_reason("world_state").find("s old: no frame (max_world_age_s 0.1)"), std::string::npos)
      << camera_->diagnostics().last_reason("world_state");
}

TEST_F(DepthCameraComponentTest, InvalidCameraPoseGivesNoFrame) {
  Make();
  RunTo(0.95);
  auto w = World(0.95);
  w.camera().orientation().w(kNaN);
  WorldThenRun(w, 1.0);
  EXPECT_TRUE(images_->empty());
  EXPECT_TRUE(log_->Contains("invalid camera pose")) << log_->All();
  EXPECT_EQ(camera_->diagnostics().last_reason("world_state"), "WorldState refused: invalid camera pose");
}

// Each case in its own graph: refusals are logged on the 1st, 31st, ... (rate limited).
TEST_F(DepthCameraComponentTest, BoxWithNonPositiveSizeGivesNoFrame) {
  Make();
  RunTo(0.95);
  auto w = World(0.95);
  w.boxes()[0].size().z(0.0);
  WorldThenRun(w, 1.0);
  EXPECT_TRUE(images_->empty());
  EXPECT_TRUE(log_->Contains("box 'floor' has a non-positive size")) << log_->All();
  EXPECT_NE(camera_->diagnostics().last_reason("world_state").find("box 'floor' has a non-positive size"), std::string::npos);
  const std::uint64_t refused = camera_->diagnostics().rejected("world_state");
  EXPECT_GE(refused, 1u);
  // The next good WorldState is used again.
  WorldThenRun(World(1.0), 1.05);
  EXPECT_FALSE(images_->empty());
  EXPECT_EQ(camera_->diagnostics().rejected("world_state"), refused);
  EXPECT_EQ(camera_->diagnostics().counter("frames"), images_->size());
}

TEST_F(DepthCameraComponentTest, BoxWithInvalidPoseGivesNoFrame) {
  Make();
  RunTo(0.95);
  auto w = World(0.95);
  w.boxes()[0].pose().position().x(kNaN);
  WorldThenRun(w, 1.0);
  EXPECT_TRUE(images_->empty());
  EXPECT_TRUE(log_->Contains("box 'floor' has an invalid pose")) << log_->All();
}

TEST_F(DepthCameraComponentTest, WorldWithoutBoxesGivesNoFrame) {
  Make();
  RunTo(0.95);
  auto w = World(0.95);
  w.boxes().clear();
  WorldThenRun(w, 1.0);
  EXPECT_TRUE(images_->empty());
  EXPECT_TRUE(log_->Contains("no terrain boxes")) << log_->All();
  EXPECT_NE(camera_->diagnostics().last_reason("world_state").find("no terrain boxes"), std::string::npos);
}

TEST_F(DepthCameraComponentTest, RefusalsAreCountedOnDiagnostics) {
  Make();
  auto& diags = g_.Capture<diagnostic_msgs::msg::DiagnosticArray>("/diagnostics", runtime::Diagnostics::Qos());
  RunTo(0.8);
  WorldThenRun(World(0.5), 1.02);  // stale at every capture
  ASSERT_EQ(diags.size(), 1u);
  const auto& s = diags.back().status()[0];
  EXPECT_EQ(s.name(), "depth_camera");
  EXPECT_EQ(s.level(), runtime::Diagnostics::kWarn);
  EXPECT_NE(s.message().find("world_state: WorldState is"), std::string::npos) << s.message();
  std::map<std::string, std::string> values;
  for (const auto& kv : s.values()) values[kv.key()] = kv.value();
  // Every capture from 0.8 s to the status at 1.0 s was refused (later ones count later).
  EXPECT_GE(std::stoull(values["rejected.world_state"]), 5u);
  EXPECT_LE(std::stoull(values["rejected.world_state"]), camera_->diagnostics().rejected("world_state"));
  EXPECT_NE(values["rejected.world_state.last_reason"].find("s old: no frame"), std::string::npos);
  EXPECT_EQ(values.count("frames"), 0u) << "no frame was made";
}

}  // namespace
}  // namespace footfall::components_test
