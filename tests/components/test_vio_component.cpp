// vio adapter: poses only from a valid WorldState, each world stamp once (a VIO does not
// repeat an old pose as new), the camera pose rigidly tied to the pelvis estimate; each
// refused WorldState counted with its reason on /diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "component_harness.hpp"
#include "sim_world.hpp"

namespace footfall::components_test {
namespace {

namespace mc = footfall::msg_conversion;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class VioComponentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // No noise and no drift: the estimate is the truth, so the test can compare.
    vio_ = &g_.Add("footfall::sim::VioComponent", "vio",
                   {{"position_noise_m", 0.0}, {"orientation_noise_rad", 0.0}, {"position_random_walk", 0.0},
                    {"yaw_random_walk", 0.0}});
    log_ = std::make_unique<LogCapture>(vio_->logger());
    world_pub_ = &g_.Pub<footfall::msg::WorldState>("/sim/world", QosProfile::Reliable(1));
    pelvis_ = &g_.Capture<geometry_msgs::msg::PoseStamped>("/vio/pose", QosProfile::BestEffort(64));
    camera_ = &g_.Capture<geometry_msgs::msg::PoseStamped>("/vio/camera_pose", QosProfile::BestEffort(64));
    g_.Start();
  }

  void WorldThenRun(const footfall::msg::WorldState& w, double until_s) {
    g_.Publish(*world_pub_, w);
    g_.Spin();
    for (double t = g_.ctx().clock().Now().seconds() + 0.001; t <= until_s + 1e-9; t += 0.001) g_.AdvanceTo(t);
  }

  Graph g_;
  runtime::Component* vio_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<footfall::msg::WorldState>* world_pub_ = nullptr;
  Inbox<geometry_msgs::msg::PoseStamped>*pelvis_ = nullptr, *camera_ = nullptr;
};

TEST_F(VioComponentTest, ValidWorldGivesOnePelvisAndCameraPoseAtItsStamp) {
  WorldThenRun(World(0.01), 0.05);  // 8 ticks of the 200 Hz timer, one world
  ASSERT_EQ(pelvis_->size(), 1u) << "a world stamp is reported once";
  ASSERT_EQ(camera_->size(), 1u);
  const auto& p = pelvis_->back();
  EXPECT_EQ(p.header().frame_id(), "vio_odom");
  EXPECT_NEAR(mc::FromTimeMsg(p.header().stamp()), 0.01, 1e-9);
  EXPECT_NEAR(mc::FromTimeMsg(camera_->back().header().stamp()), 0.01, 1e-9);
  const Eigen::Isometry3d pelvis = mc::FromMsg(p.pose()), camera = mc::FromMsg(camera_->back().pose());
  // The VIO's frame starts at its first pose; the camera keeps its place on the torso.
  const Eigen::Isometry3d rel_truth = PelvisTruth().inverse() * CameraTruth();
  EXPECT_TRUE((pelvis.inverse() * camera).isApprox(rel_truth, 1e-6));

  WorldThenRun(World(0.02), 0.1);
  EXPECT_EQ(pelvis_->size(), 2u);
}

TEST_F(VioComponentTest, InvalidPelvisOrCameraPoseIsRefused) {
  auto w = World(0.01);
  w.pelvis().position().y(kNaN);
  WorldThenRun(w, 0.05);
  EXPECT_TRUE(pelvis_->empty());
  EXPECT_TRUE(camera_->empty());
  EXPECT_TRUE(log_->Contains("invalid pelvis or camera pose refused")) << log_->All();
  EXPECT_EQ(vio_->diagnostics().last_reason("world_state"), "WorldState with an invalid pelvis or camera pose refused: pelvis");
  auto c = World(0.06);
  c.camera().orientation().z(0.7);  // not a unit quaternion
  WorldThenRun(c, 0.1);
  EXPECT_TRUE(pelvis_->empty());
  EXPECT_TRUE(camera_->empty());
  EXPECT_EQ(vio_->diagnostics().last_reason("world_state"), "WorldState with an invalid pelvis or camera pose refused: camera");
  EXPECT_EQ(vio_->diagnostics().rejected("world_state"), 2u);
  // A good world afterwards is reported.
  WorldThenRun(World(0.11), 0.15);
  EXPECT_EQ(pelvis_->size(), 1u);
}

TEST_F(VioComponentTest, RefusedWorldDoesNotRepeatThePreviousPose) {
  WorldThenRun(World(0.01), 0.05);
  ASSERT_EQ(pelvis_->size(), 1u);
  auto w = World(0.06);
  w.pelvis().orientation().w(kNaN);
  WorldThenRun(w, 0.1);
  EXPECT_EQ(pelvis_->size(), 1u) << "the old pose was sent again as if new";
}

TEST_F(VioComponentTest, WorldGoingBackInTimeGivesNoPose) {
  WorldThenRun(World(0.04), 0.05);
  ASSERT_EQ(pelvis_->size(), 1u);
  WorldThenRun(World(0.03), 0.1);
  EXPECT_EQ(pelvis_->size(), 1u);
  EXPECT_EQ(vio_->diagnostics().rejected("world_state"), 1u);
  EXPECT_EQ(vio_->diagnostics().last_reason("world_state"),
            "WorldState stamped 0.030 s, before the previous one at 0.040 s, refused");
  // The same stamp again is not a refusal: nothing new, nothing sent.
  WorldThenRun(World(0.04), 0.15);
  EXPECT_EQ(pelvis_->size(), 1u);
  EXPECT_EQ(vio_->diagnostics().rejected("world_state"), 1u);
}

TEST_F(VioComponentTest, RefusalsAreCountedOnDiagnostics) {
  auto& diags = g_.Capture<diagnostic_msgs::msg::DiagnosticArray>("/diagnostics", runtime::Diagnostics::Qos());
  WorldThenRun(World(0.01), 0.05);
  auto w = World(0.06);
  w.pelvis().position().y(kNaN);
  WorldThenRun(w, 1.0);
  ASSERT_EQ(diags.size(), 1u);
  const auto& s = diags.back().status()[0];
  EXPECT_EQ(s.name(), "vio");
  EXPECT_EQ(s.level(), runtime::Diagnostics::kWarn);
  std::map<std::string, std::string> values;
  for (const auto& kv : s.values()) values[kv.key()] = kv.value();
  EXPECT_EQ(values["rejected.world_state"], "1");
  EXPECT_EQ(values["rejected.world_state.last_reason"], "WorldState with an invalid pelvis or camera pose refused: pelvis");
  EXPECT_EQ(values["poses"], "1");
}

}  // namespace
}  // namespace footfall::components_test
