// footstep_planner adapter: every request gets an answer; a request or map it cannot use
// gives FootstepPlan status 2 (REJECTED) with a reason and no steps, never an empty OK;
// a good map and request give an OK plan relative to the stance sole.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "component_harness.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/terrain/box_rasterizer.hpp"
#include "map_conversion.hpp"

namespace footfall::components_test {
namespace {

namespace mc = footfall::msg_conversion;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint8_t kOk = 0, kRejected = 2;

// A flat floor at z = 0 of the levelled base frame, x in [-0.5, 2], y in [-1, 1], 1 cm.
footfall::msg::TerrainMap FloorMap(double stamp) {
  mapping::TerrainMap map;
  auto& g = map.geometry;
  g.stamp_s = stamp;
  g.empty = false;
  g.grid.Reset(-0.5, -1.0, 0.01, 250, 200);
  for (int iy = 0; iy < g.grid.height; ++iy)
    for (int ix = 0; ix < g.grid.width; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy * g.grid.width + ix);
      const Eigen::Vector2d c = g.grid.CellCenter(ix, iy);
      g.grid.region[k] = 0;
      g.grid.surface_z[k] = 0.0f;
      g.grid.edge_distance[k] = static_cast<float>(std::min({c.x() + 0.5, 2.0 - c.x(), c.y() + 1.0, 1.0 - c.y()}));
    }
  terrain::PlanarRegion r;
  r.id = 0;
  r.plane = Eigen::Vector4d(0, 0, 1, 0);
  r.boundary = {{-0.5, -1.0}, {2.0, -1.0}, {2.0, 1.0}, {-0.5, 1.0}};
  r.area = 5.0;
  r.centroid = Eigen::Vector3d(0.75, 0, 0);
  g.regions.push_back(r);
  map.status = mapping::MapStatus::kOk;
  map.frame_seq = 1;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.8);
  footfall::msg::TerrainMap msg;
  mapping::MapToMsg(map, base, &msg);
  return msg;
}

// Stepping stones in the levelled base frame (tops at z = 0, the floor between them
// forbidden), rasterized by the ground-truth rasterizer: the stance platform under the
// request's right foot, the landing stone for the left foot (its back edge at
// 0.15 + landing_shift m), a stone for the right foot after it and a far platform.
// `split_at_x` > 0 cuts the landing stone in two regions of the same height there (the
// mapper's split of one stone).
footfall::msg::TerrainMap StonesMap(double stamp, double landing_shift = 0.0, double split_at_x = 0.0) {
  auto box = [](const char* name, double x0, double x1, double y0, double y1) {
    terrain::TerrainBox b;
    b.name = name;
    b.size = Eigen::Vector3d(x1 - x0, y1 - y0, 0.1);
    b.center = Eigen::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.05);
    return b;
  };
  std::vector<terrain::TerrainBox> boxes = {box("stance", -0.4, 0.13, -0.35, 0.35)};
  const double x0 = 0.15 + landing_shift, x1 = 0.55 + landing_shift;
  if (split_at_x > 0.0) {
    boxes.push_back(box("landing_back", x0, split_at_x, 0.0, 0.3));
    boxes.push_back(box("landing_front", split_at_x, x1, 0.0, 0.3));
  } else {
    boxes.push_back(box("landing", x0, x1, 0.0, 0.3));
  }
  boxes.push_back(box("right", 0.45, 0.8, -0.35, -0.05));
  boxes.push_back(box("far", 0.9, 2.0, -0.6, 0.6));
  terrain::BoxRasterizerOptions o;
  o.resolution = 0.01;
  o.stamp_s = stamp;
  o.floor_steppable = false;
  o.floor_z = -0.1;
  mapping::TerrainMap map;
  map.geometry = terrain::RasterizeBoxes(boxes, o);
  map.status = mapping::MapStatus::kOk;
  map.frame_seq = 1;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.8);
  footfall::msg::TerrainMap msg;
  mapping::MapToMsg(map, base, &msg);
  return msg;
}

footfall::msg::FootstepRequest Request(double stamp, std::uint32_t seq) {
  footfall::msg::FootstepRequest r;
  r.header().stamp(mc::ToTimeMsg(stamp));
  r.header().frame_id("base_level");
  r.seq(seq);
  auto& s = r.stance();
  s.side(1);  // right foot stands, the left swings
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.0, -0.1, 0.0);
  s.pose(mc::ToPoseMsg(T));
  s.single_support_s(0.5);
  s.double_support_s(0.2);
  s.swing_height(0.05);
  s.region_id(-1);
  r.swing_target(s);
  r.swing_target().side(0);
  r.command(mc::ToVector3Msg({0.3, 0.0, 0.0}));
  r.time_to_touchdown_s(0.45);  // requested early in the swing, as the controller does
  r.max_steps(0);
  return r;
}

class FootstepPlannerComponentTest : public ::testing::Test {
 protected:
  // The planner's parameters (a derived fixture may set some).
  virtual std::map<std::string, runtime::ParameterValue> Params() const { return {}; }

  void SetUp() override {
    // The sample budget bounds every search, not the wall clock (as in lock step): a slow
    // build (ThreadSanitizer drew 15 of 6000 samples in the default 1.5 ms) plans the same.
    auto params = Params();
    params.emplace("time_budget_us", 1e7);
    planner_ = &g_.Add("footfall::planning::FootstepPlannerComponent", "footstep_planner", params);
    log_ = std::make_unique<LogCapture>(planner_->logger());
    map_pub_ = &g_.Pub<footfall::msg::TerrainMap>("/terrain/map", QosProfile::Reliable(1));
    vio_pub_ = &g_.Pub<geometry_msgs::msg::PoseStamped>("/vio/pose", QosProfile::BestEffort(10));
    request_pub_ = &g_.Pub<footfall::msg::FootstepRequest>("/planning/request", QosProfile::Reliable(4));
    plans_ = &g_.Capture<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(8));
    all_plans_ = &g_.Capture<footfall::msg::FootstepPlan>("/planning/footsteps", QosProfile::Reliable(64));
    g_.Start();
    g_.AdvanceTo(1.0);
    Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
    pelvis.translation() = Eigen::Vector3d(0, 0, 0.8);
    for (double t : {0.99, 1.0, 1.01}) {
      geometry_msgs::msg::PoseStamped p;
      p.header().stamp(mc::ToTimeMsg(t));
      p.header().frame_id("vio_odom");
      p.pose(mc::ToPoseMsg(pelvis));
      g_.Publish(*vio_pub_, p);
    }
    g_.Spin();
  }

  // Whatever a test did: an OK plan has steps and no reason, any other has a reason and
  // no steps (never an empty OK, never steps to walk in a refusal).
  void TearDown() override {
    for (const auto& p : all_plans_->messages) {
      if (p->status() == kOk) {
        EXPECT_FALSE(p->steps().empty()) << "empty OK plan for request " << p->request_seq();
        EXPECT_TRUE(p->reason().empty()) << p->reason();
      } else {
        EXPECT_FALSE(p->reason().empty()) << "status " << int(p->status()) << " without a reason, request " << p->request_seq();
        EXPECT_TRUE(p->steps().empty()) << "a refused plan with steps, request " << p->request_seq();
      }
      EXPECT_EQ(p->header().frame_id(), "stance_foot");
    }
  }

  void SendMap(const footfall::msg::TerrainMap& m) {
    g_.Publish(*map_pub_, m);
    g_.Spin();
  }

  // One request in; exactly one plan out.
  const footfall::msg::FootstepPlan* Ask(const footfall::msg::FootstepRequest& r) {
    plans_->clear();
    g_.Publish(*request_pub_, r);
    g_.Spin();
    EXPECT_EQ(plans_->size(), 1u) << log_->All();
    return plans_->empty() ? nullptr : &plans_->back();
  }

  void ExpectRejected(const footfall::msg::FootstepRequest& r, const std::string& reason_part) {
    const auto* p = Ask(r);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->status(), kRejected) << p->reason();
    EXPECT_EQ(p->request_seq(), r.seq());
    EXPECT_FALSE(p->reason().empty());
    EXPECT_NE(p->reason().find(reason_part), std::string::npos) << "reason: " << p->reason();
    EXPECT_TRUE(p->steps().empty());
  }

  Graph g_;
  runtime::Component* planner_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<footfall::msg::TerrainMap>* map_pub_ = nullptr;
  runtime::Publisher<geometry_msgs::msg::PoseStamped>* vio_pub_ = nullptr;
  runtime::Publisher<footfall::msg::FootstepRequest>* request_pub_ = nullptr;
  Inbox<footfall::msg::FootstepPlan>* plans_ = nullptr;
  Inbox<footfall::msg::FootstepPlan>* all_plans_ = nullptr;
};

TEST_F(FootstepPlannerComponentTest, GoodMapAndRequestGiveOkPlanRelativeToStanceSole) {
  SendMap(FloorMap(1.0));
  const auto* p = Ask(Request(1.0, 7));
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->status(), kOk) << p->reason();
  EXPECT_TRUE(p->reason().empty());
  EXPECT_EQ(p->header().frame_id(), "stance_foot");
  EXPECT_EQ(p->request_seq(), 7u);
  EXPECT_FALSE(p->unsolicited());
  ASSERT_GE(p->steps().size(), 2u);
  ASSERT_LE(p->steps().size(), 4u);
  for (std::size_t i = 0; i < p->steps().size(); ++i) {
    const auto& s = p->steps()[i];
    EXPECT_TRUE(mc::IsValid(s.pose())) << "step " << i;
    EXPECT_EQ(s.side(), i % 2 == 0 ? 0 : 1) << "step " << i << " alternates, the left first";
    EXPECT_NEAR(s.pose().position().z(), 0.0, 0.01) << "step " << i << " on the flat floor";
  }
  // The landing step, in the stance (right) sole's frame: ahead within reach, to the left.
  const auto& first = p->steps()[0].pose().position();
  EXPECT_GE(first.x(), -0.10 - 1e-6);
  EXPECT_LE(first.x(), 0.35 + 1e-6);
  EXPECT_GE(first.y(), 0.10 - 1e-6);
  EXPECT_LE(first.y(), 0.32 + 1e-6);
  // Walking forward: the last step is ahead of the stance foot.
  EXPECT_GT(p->steps().back().pose().position().x(), 0.05);
}

// A new map on which the plan being walked is invalid: the planner pushes a revision
// unasked, and when no plan is possible any more it says so with a reason.
TEST_F(FootstepPlannerComponentTest, MapInvalidatingTheActivePlanPushesARevisionWithAReason) {
  SendMap(FloorMap(1.0));
  const auto* p = Ask(Request(1.0, 11));
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->status(), kOk);
  // Everything ahead of the stance foot is gone (a hole), the stance foot's cells remain.
  auto m = FloorMap(1.0);
  auto& g = m.grid();
  for (std::uint32_t iy = 0; iy < g.height(); ++iy)
    for (std::uint32_t ix = 0; ix < g.width(); ++ix) {
      const double x = g.origin_x() + (ix + 0.5) * g.resolution();
      if (x > 0.12) {
        const std::size_t k = iy * g.width() + ix;
        g.region()[k] = -1;
        g.surface_z()[k] = NAN;
        g.edge_distance()[k] = 0.0f;
      }
    }
  plans_->clear();
  SendMap(m);
  ASSERT_EQ(plans_->size(), 1u) << "no revision for a plan that walks into a hole\n" << log_->All();
  const auto& rev = plans_->back();
  EXPECT_TRUE(rev.unsolicited());
  EXPECT_EQ(rev.request_seq(), 11u);
  EXPECT_EQ(rev.revision(), 1u);
  for (const auto& s : rev.steps()) EXPECT_LT(s.pose().position().x(), 0.12 + 0.01) << "a revised step over the hole";
}

// The FootstepPlan's stance: the stance foot the steps are relative to, in its own frame:
// the identity pose, with the request's side (never the zero quaternion of a default message).
TEST_F(FootstepPlannerComponentTest, PlanStanceIsTheStanceSoleInItsOwnFrame) {
  SendMap(FloorMap(1.0));
  const auto* p = Ask(Request(1.0, 12));
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->status(), kOk) << p->reason();
  EXPECT_EQ(p->stance().side(), 1) << "the request's stance foot is the right one";
  EXPECT_TRUE(mc::IsValid(p->stance().pose()));
  const Eigen::Isometry3d T = mc::FromMsg(p->stance().pose());
  EXPECT_TRUE(T.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) << T.matrix();
  EXPECT_EQ(p->stance().region_id(), -1);
  // A refusal names the stance side too.
  auto left = Request(1.0, 13);
  left.stance().side(0);
  left.header().frame_id("world");
  const auto* r = Ask(left);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->status(), kRejected);
  EXPECT_EQ(r->stance().side(), 0);
  EXPECT_EQ(r->stance().pose().orientation().w(), 1.0);
}

// VIO poses are accepted only in the vio component's frame ("vio_odom"); others are
// refused, counted, and warned about once per 100.
TEST_F(FootstepPlannerComponentTest, VioPoseInAnotherFrameIsRefusedCountedAndRateLimited) {
  SendMap(FloorMap(1.0));
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() = Eigen::Vector3d(0, 0, 0.8);
  for (int i = 0; i < 150; ++i) {
    geometry_msgs::msg::PoseStamped p;
    p.header().stamp(mc::ToTimeMsg(2.0 + 0.005 * i));
    p.header().frame_id("map");
    p.pose(mc::ToPoseMsg(pelvis));
    g_.Publish(*vio_pub_, p);
    g_.Spin();  // one at a time: the subscription's queue keeps the newest 10
  }
  int warnings = 0;
  for (const std::string& l : log_->Lines())
    if (l.find("VIO pose in frame 'map' refused ('vio_odom' expected") != std::string::npos) ++warnings;
  EXPECT_EQ(warnings, 2) << log_->All();  // the 1st and the 101st
  EXPECT_TRUE(log_->Contains("101 so far")) << log_->All();
  // None of them was used: a request at their stamps finds no pose.
  ExpectRejected(Request(2.3, 14), "no VIO pose");
}

// The replan policy in the loop: a map on which the landing is invalid for one frame (its
// stone cut in two regions of the same height, as the mapper sometimes does) brings no
// revision; a map on which the landing stone has moved away from under the heel does, on
// that very map.
TEST_F(FootstepPlannerComponentTest, OneFrameInvalidMapIsAbsorbedAMovedStoneIsRevised) {
  SendMap(StonesMap(1.0));
  const auto* p = Ask(Request(1.0, 15));
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->status(), kOk) << p->reason();
  ASSERT_GE(p->steps().size(), 2u);
  // The landing step in the map frame (the stance sole is at (0, -0.1, 0), yaw 0).
  const double landing_x = p->steps()[0].pose().position().x();
  const double landing_y = p->steps()[0].pose().position().y() - 0.1;
  ASSERT_GT(landing_x, 0.25) << "on the landing stone";
  ASSERT_GT(landing_y, 0.0);
  plans_->clear();
  g_.AdvanceTo(1.0 + 1.0 / 30);
  SendMap(StonesMap(1.0 + 1.0 / 30, 0.0, landing_x));  // cut right under the sole
  g_.AdvanceTo(1.0 + 2.0 / 30);
  SendMap(StonesMap(1.0 + 2.0 / 30));
  EXPECT_TRUE(plans_->empty()) << "a revision for a one-frame split of the landing stone\n" << log_->All();
  // Pulled forward until the heel hangs 4 cm over the gap.
  const double shift = landing_x - 0.11 + 0.04 - 0.15;
  g_.AdvanceTo(1.0 + 3.0 / 30);
  SendMap(StonesMap(1.0 + 3.0 / 30, shift));
  ASSERT_EQ(plans_->size(), 1u) << "no revision for a landing stone pulled from under the heel\n" << log_->All();
  const auto& rev = plans_->back();
  EXPECT_TRUE(rev.unsolicited());
  EXPECT_EQ(rev.request_seq(), 15u);
  EXPECT_EQ(rev.revision(), 1u);
  EXPECT_TRUE(log_->Contains("landing clearly invalid")) << log_->All();
  if (rev.status() == kOk) {
    // The new landing's sole is on a stone of the new map: the moved one (heel inside its
    // new back edge) or, when that is out of reach, back on the stance platform; never over
    // the gap (the stance sole is at x = 0 of the map, so relative x is the map's x).
    const double x = rev.steps()[0].pose().position().x();
    EXPECT_TRUE(x - 0.11 >= 0.15 + shift || x + 0.11 <= 0.13) << "landing at x " << x << "\n" << log_->All();
  }
}

// The paper's rope (Sec. VII-B) caught early: the landing stone pulled 3 cm, the sole still
// valid on it. The ground's reach under the sole shrinks at the heel by what it grows at the
// toe, so the landing is revised on that map (before, only once the heel hung over the gap,
// a frame or two later), and the new landing stands on the stone where it now is.
TEST_F(FootstepPlannerComponentTest, ALandingStoneMovingUnderAStillValidSoleIsRevisedOnThatMap) {
  SendMap(StonesMap(1.0));
  const auto* p = Ask(Request(1.0, 16));
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->status(), kOk) << p->reason();
  const double landing_x = p->steps()[0].pose().position().x();
  const double shift = 0.03;
  ASSERT_GE(landing_x - 0.11, 0.15 + shift + 0.01) << "the sole would not be valid on the moved stone";
  plans_->clear();
  g_.AdvanceTo(1.0 + 1.0 / 30);
  SendMap(StonesMap(1.0 + 1.0 / 30));  // unchanged: nothing to revise
  EXPECT_TRUE(plans_->empty()) << log_->All();
  g_.AdvanceTo(1.0 + 2.0 / 30);
  SendMap(StonesMap(1.0 + 2.0 / 30, shift));
  ASSERT_EQ(plans_->size(), 1u) << "no revision for a landing stone moving under the sole\n" << log_->All();
  const auto& rev = plans_->back();
  EXPECT_TRUE(rev.unsolicited());
  EXPECT_EQ(rev.request_seq(), 16u);
  ASSERT_EQ(rev.status(), kOk) << rev.reason();
  EXPECT_TRUE(log_->Contains("ground under the landing moved")) << log_->All();
  const double x = rev.steps()[0].pose().position().x();
  EXPECT_GE(x - 0.11, 0.15 + shift) << "landing at x " << x;
  EXPECT_LE(x + 0.11, 0.55 + shift) << "landing at x " << x;
  // The same map again: the revision's own map is the reference now, nothing moved since.
  plans_->clear();
  g_.AdvanceTo(1.0 + 3.0 / 30);
  SendMap(StonesMap(1.0 + 3.0 / 30, shift));
  EXPECT_TRUE(plans_->empty()) << log_->All();
}

TEST_F(FootstepPlannerComponentTest, RequestBeforeAnyMapIsRejected) {
  ExpectRejected(Request(1.0, 1), "no terrain map yet");
}

TEST_F(FootstepPlannerComponentTest, RequestWithNanStanceIsRejected) {
  SendMap(FloorMap(1.0));
  auto r = Request(1.0, 2);
  r.stance().pose().position().x(kNaN);
  ExpectRejected(r, "stance foot");
  auto q = Request(1.0, 3);
  q.stance().pose().orientation().w(0.5);  // not a unit quaternion
  ExpectRejected(q, "stance foot");
  auto s = Request(1.0, 4);
  s.stance().side(2);
  ExpectRejected(s, "bad side");
  auto d = Request(1.0, 5);
  d.stance().single_support_s(kNaN);
  ExpectRejected(d, "stance foot");
}

TEST_F(FootstepPlannerComponentTest, RequestInWrongFrameIsRejected) {
  SendMap(FloorMap(1.0));
  auto r = Request(1.0, 3);
  r.header().frame_id("world");
  ExpectRejected(r, "frame 'world'");
}

// The planner's refusals are on /diagnostics too, with the reason.
TEST_F(FootstepPlannerComponentTest, RefusedRequestIsCountedOnDiagnostics) {
  auto& diag = g_.Capture<diagnostic_msgs::msg::DiagnosticArray>("/diagnostics", QosProfile::Reliable(10));
  SendMap(FloorMap(1.0));
  auto r = Request(1.0, 3);
  r.header().frame_id("world");
  ExpectRejected(r, "frame 'world'");
  g_.AdvanceTo(3.5);  // past the next diagnostics period
  bool counted = false, reason = false;
  for (const auto& a : diag.messages)
    for (const auto& st : a->status())
      if (st.name() == "footstep_planner")
        for (const auto& kv : st.values()) {
          counted |= kv.key() == "rejected.request" && kv.value() == "1";
          reason |= kv.key() == "rejected.request.last_reason" && kv.value().find("frame 'world'") != std::string::npos;
        }
  EXPECT_TRUE(counted) << diag.messages.size() << " arrays";
  EXPECT_TRUE(reason);
}

TEST_F(FootstepPlannerComponentTest, NanCommandOrTooManyStepsIsRejected) {
  SendMap(FloorMap(1.0));
  auto r = Request(1.0, 4);
  r.command().x(kNaN);
  ExpectRejected(r, "velocity");
  auto m = Request(1.0, 5);
  m.max_steps(9);
  ExpectRejected(m, "max_steps 9");
}

TEST_F(FootstepPlannerComponentTest, RequestWithoutVioPoseAtItsStampIsRejected) {
  SendMap(FloorMap(1.0));
  ExpectRejected(Request(5.0, 6), "no VIO pose");
}

TEST_F(FootstepPlannerComponentTest, MapWithLayersNotMatchingWidthTimesHeightIsRefused) {
  auto m = FloorMap(1.0);
  m.grid().surface_z().pop_back();
  SendMap(m);
  EXPECT_TRUE(log_->Contains("grid layers do not match width x height")) << log_->All();
  ExpectRejected(Request(1.0, 8), "no terrain map yet");
}

TEST_F(FootstepPlannerComponentTest, MalformedMapReplacesTheGoodOneAndIsNeverPlannedOn) {
  SendMap(FloorMap(1.0));
  ASSERT_EQ(Ask(Request(1.0, 1))->status(), kOk);
  auto m = FloorMap(1.0);
  m.grid().width(m.grid().width() + 1);  // layers no longer width x height
  SendMap(m);
  ExpectRejected(Request(1.0, 2), "no terrain map yet");
  auto bad_plane = FloorMap(1.0);
  bad_plane.regions()[0].plane()[2] = kNaN;
  SendMap(bad_plane);
  EXPECT_TRUE(log_->Contains("bad plane")) << log_->All();
  ExpectRejected(Request(1.0, 3), "no terrain map yet");
  auto bad_res = FloorMap(1.0);
  bad_res.grid().resolution(0.0);
  SendMap(bad_res);
  EXPECT_TRUE(log_->Contains("non-positive resolution")) << log_->All();
  ExpectRejected(Request(1.0, 4), "no terrain map yet");
}

TEST_F(FootstepPlannerComponentTest, MapWithNanInSteppableCellsIsRefused) {
  for (int layer = 0; layer < 2; ++layer) {
    SendMap(FloorMap(1.0));
    ASSERT_EQ(Ask(Request(1.0, 20 + layer))->status(), kOk);
    auto m = FloorMap(1.0);
    auto& g = m.grid();
    for (std::size_t k = 0; k < g.region().size(); ++k) (layer == 0 ? g.surface_z()[k] : g.edge_distance()[k]) = NAN;
    SendMap(m);
    EXPECT_TRUE(log_->Contains(layer == 0 ? "surface_z nan" : "edge_distance nan")) << log_->All();
    ExpectRejected(Request(1.0, 30 + layer), "no terrain map yet");
  }
}

TEST_F(FootstepPlannerComponentTest, MapInWrongFrameOrWithBadPoseIsRefusedAndNotPlannedOn) {
  SendMap(FloorMap(1.0));
  ASSERT_EQ(Ask(Request(1.0, 1))->status(), kOk);
  auto m = FloorMap(1.0);
  m.header().frame_id("world");
  SendMap(m);
  EXPECT_TRUE(log_->Contains("TerrainMap in frame 'world' refused")) << log_->All();
  ExpectRejected(Request(1.0, 2), "no terrain map yet");

  SendMap(FloorMap(1.0));
  ASSERT_EQ(Ask(Request(1.0, 3))->status(), kOk);
  auto p = FloorMap(1.0);
  p.base_pose().position().z(kNaN);
  SendMap(p);
  EXPECT_TRUE(log_->Contains("invalid base pose refused")) << log_->All();
  ExpectRejected(Request(1.0, 4), "no terrain map yet");
}

TEST_F(FootstepPlannerComponentTest, EmptyMapGivesRejectedWithReason) {
  SendMap(FloorMap(1.0));
  footfall::msg::TerrainMap empty;
  mapping::TerrainMap e;
  e.geometry.stamp_s = 1.0;
  e.status = mapping::MapStatus::kNoValidDepth;
  e.empty_reason = "every pixel NaN";
  mapping::MapToMsg(e, Eigen::Isometry3d::Identity(), &empty);
  SendMap(empty);
  ExpectRejected(Request(1.0, 9), "empty");
}

TEST_F(FootstepPlannerComponentTest, MapTooOldForTheRequestGivesRejectedWithReason) {
  SendMap(FloorMap(0.2));  // 0.8 s before the request; max_map_age_s is 0.5
  const auto* p = Ask(Request(1.0, 10));
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->status(), kOk);
  EXPECT_FALSE(p->reason().empty());
  EXPECT_TRUE(p->steps().empty());
}


TEST_F(FootstepPlannerComponentTest, RequestNewerThanTheVioWaitsForItsPoseThenIsAnswered) {
  SendMap(FloorMap(1.0));
  plans_->clear();
  // The newest VIO pose is at 1.01 s: 15 ms is beyond pose_extrapolation_s (12 ms).
  g_.Publish(*request_pub_, Request(1.025, 21));
  g_.Spin();
  EXPECT_TRUE(plans_->empty()) << "answered before the VIO reached the request's stamp";
  geometry_msgs::msg::PoseStamped p;
  p.header().stamp(mc::ToTimeMsg(1.03));
  p.header().frame_id("vio_odom");
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() = Eigen::Vector3d(0, 0, 0.8);
  p.pose(mc::ToPoseMsg(pelvis));
  g_.Publish(*vio_pub_, p);
  g_.Spin();
  ASSERT_EQ(plans_->size(), 1u) << log_->All();
  EXPECT_EQ(plans_->back().status(), kOk) << plans_->back().reason();
  EXPECT_EQ(plans_->back().request_seq(), 21u);
}

// With pose_extrapolation_s set, a request a few ms newer than the newest VIO pose (the
// usual case: the VIO runs at 200 Hz) is answered at once, the pose carried forward; a
// larger gap still waits.
class FootstepPlannerExtrapolatingTest : public FootstepPlannerComponentTest {
 protected:
  std::map<std::string, runtime::ParameterValue> Params() const override { return {{"pose_extrapolation_s", 0.012}}; }
};

TEST_F(FootstepPlannerExtrapolatingTest, RequestJustNewerThanTheVioIsAnsweredAtOnce) {
  SendMap(FloorMap(1.0));
  plans_->clear();
  g_.Publish(*request_pub_, Request(1.04, 23));  // 30 ms after the newest pose: waits
  g_.Spin();
  EXPECT_TRUE(plans_->empty()) << "answered 30 ms ahead of the VIO";
  plans_->clear();
  g_.Publish(*request_pub_, Request(1.018, 22));  // 8 ms after the newest pose
  g_.Spin();
  ASSERT_EQ(plans_->size(), 1u) << "waited for the VIO" << log_->All();
  EXPECT_EQ(plans_->back().status(), kOk) << plans_->back().reason();
  EXPECT_EQ(plans_->back().request_seq(), 22u);
}

}  // namespace
}  // namespace footfall::components_test
