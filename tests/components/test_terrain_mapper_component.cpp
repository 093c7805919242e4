// terrain_mapper adapter: a depth frame it cannot use (undecodable, in another frame,
// stale) gives an empty TerrainMap that says why (or, without a VIO pose, is dropped and
// logged), never the previous map again; inputs in the wrong frame are refused; every
// refusal is counted on /diagnostics; maps good and empty are numbered by one counter; a
// good frame gives a map in the levelled base frame even when the pelvis is tilted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "component_harness.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "map_conversion.hpp"

namespace footfall::components_test {
namespace {

namespace mc = footfall::msg_conversion;

constexpr int kW = 160, kH = 160;
constexpr double kF = 80.0;  // 90 deg field of view

sensor_msgs::msg::CameraInfo Info(int w = kW, int h = kH) {
  sensor_msgs::msg::CameraInfo i;
  i.header().frame_id("camera_depth_optical");
  i.width(static_cast<std::uint32_t>(w));
  i.height(static_cast<std::uint32_t>(h));
  i.k({kF, 0, 0.5 * w, 0, kF, 0.5 * h, 0, 0, 1});
  return i;
}

sensor_msgs::msg::Image Depth32(double stamp, float depth_m, int w = kW, int h = kH) {
  sensor_msgs::msg::Image img;
  img.header().stamp(mc::ToTimeMsg(stamp));
  img.header().frame_id("camera_depth_optical");
  img.width(static_cast<std::uint32_t>(w));
  img.height(static_cast<std::uint32_t>(h));
  img.encoding("32FC1");
  img.is_bigendian(0);
  img.step(static_cast<std::uint32_t>(w * 4));
  std::vector<float> d(static_cast<std::size_t>(w) * h, depth_m);
  img.data().resize(d.size() * 4);
  std::memcpy(img.data().data(), d.data(), d.size() * 4);
  return img;
}

// The optical frame looking straight down (z down, x to the robot's right, y backwards).
Eigen::Matrix3d LookingDown() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);
  r.col(1) = Eigen::Vector3d(-1, 0, 0);
  r.col(2) = Eigen::Vector3d(0, 0, -1);
  return r;
}

geometry_msgs::msg::PoseStamped PoseAt(double stamp, const Eigen::Isometry3d& T) {
  geometry_msgs::msg::PoseStamped p;
  p.header().stamp(mc::ToTimeMsg(stamp));
  p.header().frame_id("vio_odom");
  p.pose(mc::ToPoseMsg(T));
  return p;
}

class TerrainMapperComponentTest : public ::testing::Test {
 protected:
  virtual std::map<std::string, runtime::ParameterValue> Params() const { return {{"publish_points", false}}; }

  void SetUp() override {
    mapper_ = &g_.Add("footfall::mapping::TerrainMapperComponent", "terrain_mapper", Params());
    log_ = std::make_unique<LogCapture>(mapper_->logger());
    info_pub_ = &g_.Pub<sensor_msgs::msg::CameraInfo>("/camera/depth/camera_info", QosProfile::Latched());
    image_pub_ = &g_.Pub<sensor_msgs::msg::Image>("/camera/depth/image_raw", QosProfile::BestEffort(2));
    pelvis_pub_ = &g_.Pub<geometry_msgs::msg::PoseStamped>("/vio/pose", QosProfile::BestEffort(10));
    camera_pub_ = &g_.Pub<geometry_msgs::msg::PoseStamped>("/vio/camera_pose", QosProfile::BestEffort(10));
    maps_ = &g_.Capture<footfall::msg::TerrainMap>("/terrain/map", QosProfile::Reliable(8));
    diagnostics_ = &g_.Capture<diagnostic_msgs::msg::DiagnosticArray>("/diagnostics", runtime::Diagnostics::Qos());
    g_.Start();
  }

  // Pelvis 0.8 m up, pitched by `pitch` rad; the camera 1 m up at x = 0.5 looking down.
  void PublishPoses(double stamp, double pitch = 0.0, const std::string& pelvis_frame = "vio_odom",
                    const std::string& camera_frame = "vio_odom") {
    Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
    pelvis.translation() = Eigen::Vector3d(0, 0, 0.8);
    pelvis.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
    camera.translation() = Eigen::Vector3d(0.5, 0, 1.0);
    camera.linear() = LookingDown();
    for (double t : {stamp - 0.005, stamp + 0.005}) {
      auto p = PoseAt(t, pelvis);
      p.header().frame_id(pelvis_frame);
      g_.Publish(*pelvis_pub_, p);
      auto c = PoseAt(t, camera);
      c.header().frame_id(camera_frame);
      g_.Publish(*camera_pub_, c);
    }
    g_.Spin();
  }

  void PublishInfo() {
    g_.Publish(*info_pub_, Info());
    g_.Spin();
  }

  // One frame in; the one map it produced out (fails the test if not exactly one).
  const footfall::msg::TerrainMap* Frame(const sensor_msgs::msg::Image& img) {
    maps_->clear();
    g_.Publish(*image_pub_, img);
    g_.Spin();
    EXPECT_EQ(maps_->size(), 1u) << log_->All();
    return maps_->empty() ? nullptr : &maps_->back();
  }

  void ExpectEmptyWithReason(const footfall::msg::TerrainMap* m, const std::string& reason_part) {
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->empty());
    EXPECT_NE(m->empty_reason().find(reason_part), std::string::npos) << "reason: " << m->empty_reason();
    EXPECT_TRUE(m->regions().empty());
    EXPECT_EQ(m->grid().width() * m->grid().height(), 0u);
  }

  // No map published so far is a good one.
  void ExpectNoGoodMap() const {
    for (const auto& m : maps_->messages) EXPECT_TRUE(m->empty()) << "a map was built from a refused input";
  }

  runtime::Diagnostics& diag() { return mapper_->diagnostics(); }

  Graph g_;
  runtime::Component* mapper_ = nullptr;
  std::unique_ptr<LogCapture> log_;
  runtime::Publisher<sensor_msgs::msg::CameraInfo>* info_pub_ = nullptr;
  runtime::Publisher<sensor_msgs::msg::Image>* image_pub_ = nullptr;
  runtime::Publisher<geometry_msgs::msg::PoseStamped>*pelvis_pub_ = nullptr, *camera_pub_ = nullptr;
  Inbox<footfall::msg::TerrainMap>* maps_ = nullptr;
  Inbox<diagnostic_msgs::msg::DiagnosticArray>* diagnostics_ = nullptr;
};

TEST_F(TerrainMapperComponentTest, GoodFrameGivesTheFloorInTheLevelledBaseFrame) {
  PublishInfo();
  PublishPoses(1.0);
  const auto* m = Frame(Depth32(1.0, 1.0f));
  ASSERT_NE(m, nullptr);
  ASSERT_FALSE(m->empty()) << m->empty_reason();
  EXPECT_EQ(m->header().frame_id(), "base_level");
  ASSERT_FALSE(m->regions().empty());
  const auto& plane = m->regions()[0].plane();
  EXPECT_GT(plane[2], 0.999);
  // The floor (world z = 0) is 0.8 m below the pelvis, the levelled frame's origin.
  EXPECT_NEAR(-plane[3] / plane[2], -0.8, 0.02);
  // What the mapper sends, the planner's reader accepts.
  terrain::SteppableGeometry g;
  EXPECT_EQ(mapping::GeometryFromMsg(*m, &g), "");
  EXPECT_FALSE(g.empty);
  EXPECT_GT(g.grid.width * g.grid.height, 0);
}

// The mapper core wants the optical frame in the LEVELLED base frame: a pitched pelvis must
// not tilt the map (walking pitches it by a few degrees every step).
TEST_F(TerrainMapperComponentTest, PitchedPelvisDoesNotTiltTheMap) {
  PublishInfo();
  PublishPoses(1.0, 0.15);  // 8.6 deg
  const auto* m = Frame(Depth32(1.0, 1.0f));
  ASSERT_NE(m, nullptr);
  ASSERT_FALSE(m->empty()) << m->empty_reason();
  ASSERT_FALSE(m->regions().empty());
  const auto& r = m->regions()[0];
  EXPECT_GT(r.plane()[2], 0.999) << "plane normal " << r.plane()[0] << " " << r.plane()[1] << " " << r.plane()[2];
  EXPECT_NEAR(-(r.plane()[0] * 1.0 + r.plane()[3]) / r.plane()[2], -0.8, 0.02) << "floor height at x = 1 m";
}

TEST_F(TerrainMapperComponentTest, WrongEncodingGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.encoding("rgb8");
  ExpectEmptyWithReason(Frame(img), "encoding 'rgb8'");
  EXPECT_TRUE(log_->Contains("encoding 'rgb8'")) << log_->All();
}

TEST_F(TerrainMapperComponentTest, SizeDisagreeingWithCameraInfoGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  ExpectEmptyWithReason(Frame(Depth32(1.0, 1.0f, kW / 2, kH)), "CameraInfo says 160 x 160");
}

TEST_F(TerrainMapperComponentTest, WrongStepOrDataSizeGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.data().resize(img.data().size() - 4);  // one pixel short
  ExpectEmptyWithReason(Frame(img), "wrong step or size");
  auto img16 = Depth32(1.0, 1.0f);
  img16.encoding("16UC1");  // 32-bit data labelled 16-bit: twice the bytes expected
  ExpectEmptyWithReason(Frame(img16), "16UC1 image with a wrong step or size");
}

TEST_F(TerrainMapperComponentTest, BigEndianImageGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.is_bigendian(1);
  ExpectEmptyWithReason(Frame(img), "big-endian");
}

TEST_F(TerrainMapperComponentTest, AllNanFrameGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  const auto* m = Frame(Depth32(1.0, std::numeric_limits<float>::quiet_NaN()));
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->empty());
  EXPECT_FALSE(m->empty_reason().empty());
  EXPECT_TRUE(m->regions().empty());
}

TEST_F(TerrainMapperComponentTest, BadFrameAfterGoodOneNeverRepeatsTheOldMap) {
  PublishInfo();
  PublishPoses(1.0);
  const auto* good = Frame(Depth32(1.0, 1.0f));
  ASSERT_NE(good, nullptr);
  ASSERT_FALSE(good->empty());
  PublishPoses(1.1);
  const auto* m = Frame(Depth32(1.1, std::numeric_limits<float>::quiet_NaN()));
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->empty());
  EXPECT_TRUE(m->regions().empty());
  EXPECT_EQ(m->grid().region().size(), 0u) << "the good frame's grid was sent again";
  EXPECT_NEAR(mc::FromTimeMsg(m->header().stamp()), 1.1, 1e-9);
}

TEST_F(TerrainMapperComponentTest, FrameWithoutVioPoseIsDroppedAndLogged) {
  PublishInfo();
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty()) << "a map without a pose to place it";
  EXPECT_TRUE(log_->Contains("no VIO pose")) << log_->All();

  // Poses that are too far from the frame's stamp are no better.
  PublishPoses(2.0);
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty());
}

TEST_F(TerrainMapperComponentTest, InvalidVioPoseIsRefusedAndLogged) {
  PublishInfo();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  auto p = PoseAt(0.995, T);
  p.pose().position().x(std::numeric_limits<double>::quiet_NaN());
  g_.Publish(*pelvis_pub_, p);
  auto q = PoseAt(1.005, T);
  q.pose().orientation().w(2.0);  // not a unit quaternion
  g_.Publish(*pelvis_pub_, q);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("VIO pose with NaN or a non-unit quaternion refused")) << log_->All();
  // Only the camera pose arrives valid: the frame has no pelvis pose and is dropped.
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() = LookingDown();
  g_.Publish(*camera_pub_, PoseAt(0.995, camera));
  g_.Publish(*camera_pub_, PoseAt(1.005, camera));
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty());
}

TEST_F(TerrainMapperComponentTest, FrameBeforeCameraInfoIsDroppedAndLogged) {
  PublishPoses(1.0);
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty());
  EXPECT_TRUE(log_->Contains("before CameraInfo")) << log_->All();
}

// A header claiming an absurd image must not make the mapper allocate for it.
TEST_F(TerrainMapperComponentTest, AbsurdOrNonFiniteCameraInfoIsRefused) {
  for (int c = 0; c < 3; ++c) {
    auto info = Info();
    if (c == 0) info.width(100000);
    if (c == 1) info.height(1u << 31);
    if (c == 2) info.k()[2] = std::numeric_limits<double>::quiet_NaN();
    g_.Publish(*info_pub_, info);
    g_.Spin();
  }
  EXPECT_TRUE(log_->Contains("100000 x 160 refused")) << log_->All();
  PublishPoses(1.0);
  maps_->clear();
  auto img = Depth32(1.0, 1.0f, 16, 16);
  img.width(100000);
  img.height(160);
  g_.Publish(*image_pub_, img);
  g_.Spin();
  EXPECT_TRUE(maps_->empty());
  EXPECT_TRUE(log_->Contains("before CameraInfo")) << log_->All();
}

TEST_F(TerrainMapperComponentTest, Good16UC1FrameIsMillimetres) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.encoding("16UC1");
  img.step(kW * 2);
  std::vector<std::uint16_t> mm(static_cast<std::size_t>(kW) * kH, 1000);
  mm[5] = 0;  // no return
  img.data().resize(mm.size() * 2);
  std::memcpy(img.data().data(), mm.data(), mm.size() * 2);
  const auto* m = Frame(img);
  ASSERT_NE(m, nullptr);
  ASSERT_FALSE(m->empty()) << m->empty_reason();
  ASSERT_FALSE(m->regions().empty());
  EXPECT_NEAR(-m->regions()[0].plane()[3] / m->regions()[0].plane()[2], -0.8, 0.02);
}

TEST_F(TerrainMapperComponentTest, BadCameraInfoIsRefusedAndLogged) {
  auto info = Info();
  info.k()[0] = 0.0;
  g_.Publish(*info_pub_, info);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("refused")) << log_->All();
  PublishPoses(1.0);
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty()) << "a frame mapped with fx = 0";
}

// The frames the depth camera and the VIO send (camera_depth_optical, vio_odom) are checked:
// an image in another frame would be placed with the wrong intrinsics or pose.
TEST_F(TerrainMapperComponentTest, ImageInAnotherFrameGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.header().frame_id("camera_color_optical");
  ExpectEmptyWithReason(Frame(img), "frame_id 'camera_color_optical' ('camera_depth_optical' expected)");
  ExpectNoGoodMap();
  EXPECT_EQ(diag().rejected("image"), 1u);
  EXPECT_NE(diag().last_reason("image").find("frame_id 'camera_color_optical'"), std::string::npos) << diag().last_reason("image");
  EXPECT_TRUE(log_->Contains("frame_id 'camera_color_optical'")) << log_->All();
}

TEST_F(TerrainMapperComponentTest, CameraInfoInAnotherFrameIsRefused) {
  auto info = Info();
  info.header().frame_id("camera_color_optical");
  g_.Publish(*info_pub_, info);
  g_.Spin();
  EXPECT_TRUE(log_->Contains("CameraInfo in frame 'camera_color_optical' refused ('camera_depth_optical' expected)"))
      << log_->All();
  EXPECT_EQ(diag().rejected("camera_info"), 1u);
  PublishPoses(1.0);
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty()) << "a frame mapped with another camera's intrinsics";
  EXPECT_EQ(diag().rejected("image_dropped"), 1u);
  EXPECT_NE(diag().last_reason("image_dropped").find("before CameraInfo"), std::string::npos);
}

TEST_F(TerrainMapperComponentTest, VioPosesInAnotherFrameAreRefused) {
  PublishInfo();
  PublishPoses(1.0, 0.0, "map", "vio_odom");  // pelvis poses in the wrong frame
  EXPECT_EQ(diag().rejected("vio_pose"), 2u);
  EXPECT_EQ(diag().rejected("vio_camera_pose"), 0u);
  EXPECT_EQ(diag().last_reason("vio_pose"), "VIO pose in frame 'map' refused ('vio_odom' expected)");
  EXPECT_TRUE(log_->Contains("VIO pose in frame 'map' refused")) << log_->All();
  maps_->clear();
  g_.Publish(*image_pub_, Depth32(1.0, 1.0f));
  g_.Spin();
  EXPECT_TRUE(maps_->empty()) << "a map placed with a pose from another frame";
  // The camera pose topic is checked as well.
  PublishPoses(2.0, 0.0, "vio_odom", "odom");
  EXPECT_EQ(diag().rejected("vio_camera_pose"), 2u);
  g_.Publish(*image_pub_, Depth32(2.0, 1.0f));  // waits for a camera pose that never comes
  g_.Spin();
  EXPECT_TRUE(maps_->empty());
  EXPECT_EQ(diag().rejected("image_dropped"), 1u);
}

// Stale is measured against the newest VIO pose (max_image_age_s, 0.25 s by default).
TEST_F(TerrainMapperComponentTest, StaleImageGivesEmptyMapWithReason) {
  PublishInfo();
  PublishPoses(1.0);
  PublishPoses(1.5);  // the robot has moved on: its newest pose is at 1.505 s
  ExpectEmptyWithReason(Frame(Depth32(1.0, 1.0f)), "stale: stamped 1.000 s, 0.505 s before the newest VIO pose");
  ExpectNoGoodMap();
  EXPECT_EQ(diag().rejected("image"), 1u);
  EXPECT_NE(diag().last_reason("image").find("stale"), std::string::npos);
  // A fresh frame is mapped again.
  const auto* m = Frame(Depth32(1.5, 1.0f));
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->empty()) << m->empty_reason();
}

// backend: pcl runs PCL's stages into the same TerrainMap; pcd_file gets the cloud of
// the pcd_frame-th frame (here the 2nd), once.
class TerrainMapperPclBackendTest : public TerrainMapperComponentTest {
 protected:
  std::map<std::string, runtime::ParameterValue> Params() const override {
    return {{"publish_points", true}, {"backend", std::string("pcl")}, {"pcd_file", pcd_path_}, {"pcd_frame", std::int64_t{2}}};
  }
  void SetUp() override {
    std::filesystem::remove(pcd_path_);
    TerrainMapperComponentTest::SetUp();
  }
  void TearDown() override { std::filesystem::remove(pcd_path_); }
  std::string pcd_path_ = (std::filesystem::temp_directory_path() / "footfall_terrain_mapper_test.pcd").string();
};

TEST_F(TerrainMapperPclBackendTest, PclBackendMapsTheFloorAndDumpsTheAskedFrameAsPcd) {
  PublishInfo();
  PublishPoses(1.0);
  const auto* m = Frame(Depth32(1.0, 1.0f));
  ASSERT_NE(m, nullptr);
  ASSERT_FALSE(m->empty()) << m->empty_reason();
  ASSERT_FALSE(m->regions().empty());
  EXPECT_NEAR(-m->regions()[0].plane()[3] / m->regions()[0].plane()[2], -0.8, 0.02);
  terrain::SteppableGeometry g;
  EXPECT_EQ(mapping::GeometryFromMsg(*m, &g), "");
  EXPECT_FALSE(std::filesystem::exists(pcd_path_)) << "frame 1 is not the asked one";
  PublishPoses(1.1);
  ASSERT_NE(Frame(Depth32(1.1, 1.0f)), nullptr);
  ASSERT_TRUE(std::filesystem::exists(pcd_path_)) << log_->All();
  std::ifstream in(pcd_path_, std::ios::binary);
  std::stringstream head;
  head << in.rdbuf();
  // Every pixel of the 160 x 160 frame is valid: the cloud before the crop has them all.
  EXPECT_NE(head.str().find("FIELDS x y z"), std::string::npos);
  EXPECT_NE(head.str().find("POINTS 25600"), std::string::npos) << head.str().substr(0, 300);
  EXPECT_NE(head.str().find("DATA binary"), std::string::npos);
  // Once: frame 3 does not rewrite it.
  std::filesystem::remove(pcd_path_);
  PublishPoses(1.2);
  ASSERT_NE(Frame(Depth32(1.2, 1.0f)), nullptr);
  EXPECT_FALSE(std::filesystem::exists(pcd_path_));
}

TEST(TerrainMapperBackendParameter, UnknownBackendIsRefusedNamingTheChoices) {
  Graph g;  // loads the component libraries
  try {
    g.Add("footfall::mapping::TerrainMapperComponent", "terrain_mapper", {{"backend", std::string("opencv")}});
    FAIL() << "backend 'opencv' accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'backend' = 'opencv' is not one of: native, pcl"), std::string::npos)
        << e.what();
  }
}

class TerrainMapperLenientAgeTest : public TerrainMapperComponentTest {
 protected:
  std::map<std::string, runtime::ParameterValue> Params() const override {
    return {{"publish_points", false}, {"max_image_age_s", 1.0}};
  }
};

// The same frame as above, with max_image_age_s 1 s: a good map (so the refusal above was
// the age, nothing else).
TEST_F(TerrainMapperLenientAgeTest, MaxImageAgeIsAParameter) {
  PublishInfo();
  PublishPoses(1.0);
  PublishPoses(1.5);
  const auto* m = Frame(Depth32(1.0, 1.0f));
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->empty()) << m->empty_reason();
}

// Good and empty maps are numbered by one counter: a planner can order them and never sees
// two maps with the same number.
TEST_F(TerrainMapperComponentTest, GoodAndEmptyMapsNeverShareAFrameSeq) {
  PublishInfo();
  std::vector<std::uint32_t> seqs;
  std::vector<bool> empty;
  auto record = [&](const footfall::msg::TerrainMap* m) {
    ASSERT_NE(m, nullptr);
    seqs.push_back(m->frame_seq());
    empty.push_back(m->empty());
  };
  PublishPoses(1.0);
  record(Frame(Depth32(1.0, 1.0f)));  // good
  auto bad = Depth32(1.0, 1.0f);
  bad.encoding("rgb8");
  record(Frame(bad));  // empty: undecodable
  PublishPoses(1.1);
  record(Frame(Depth32(1.1, 1.0f)));  // good
  record(Frame(Depth32(1.1, std::numeric_limits<float>::quiet_NaN())));  // empty: the core finds no depth
  PublishPoses(1.5);
  record(Frame(Depth32(1.1, 1.0f)));  // empty: stale
  record(Frame(Depth32(1.5, 1.0f)));  // good
  EXPECT_EQ(empty, (std::vector<bool>{false, true, false, true, true, false}));
  EXPECT_EQ(seqs, (std::vector<std::uint32_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(diag().counter("maps"), 3u);
  EXPECT_EQ(diag().counter("maps_empty"), 3u);
  EXPECT_EQ(diag().rejected("image"), 3u) << "undecodable, no valid depth, stale";
}

// What the mapper refused reaches /diagnostics once a second of its clock, with reasons.
TEST_F(TerrainMapperComponentTest, RefusalsAreCountedOnDiagnostics) {
  PublishInfo();
  PublishPoses(1.0);
  auto img = Depth32(1.0, 1.0f);
  img.encoding("rgb8");
  Frame(img);
  Frame(Depth32(1.0, 1.0f));
  g_.AdvanceTo(1.0);
  ASSERT_EQ(diagnostics_->size(), 1u);
  ASSERT_EQ(diagnostics_->back().status().size(), 1u);
  const auto& s = diagnostics_->back().status()[0];
  EXPECT_EQ(s.name(), "terrain_mapper");
  EXPECT_EQ(s.level(), runtime::Diagnostics::kWarn);
  EXPECT_NE(s.message().find("image: bad frame: encoding 'rgb8'"), std::string::npos) << s.message();
  std::map<std::string, std::string> values;
  for (const auto& kv : s.values()) values[kv.key()] = kv.value();
  EXPECT_EQ(values["rejected.image"], "1");
  EXPECT_EQ(values["rejected.image.last_reason"], "bad frame: encoding 'rgb8' (32FC1 or 16UC1 expected)");
  EXPECT_EQ(values["maps"], "1");
  EXPECT_EQ(values["maps_empty"], "1");
  // A quiet second: OK again.
  g_.AdvanceTo(2.0);
  ASSERT_EQ(diagnostics_->size(), 2u);
  EXPECT_EQ(diagnostics_->back().status()[0].level(), runtime::Diagnostics::kOk);
}

}  // namespace
}  // namespace footfall::components_test
