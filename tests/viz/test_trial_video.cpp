// The trial video: MuJoCo's renderer offscreen into an .mp4, read back with OpenCV. Skips
// (with the reason) where the machine has no offscreen OpenGL.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "footfall/sim/sim_robot.hpp"
#include "footfall/viz/offscreen_gl.hpp"
#include "footfall/viz/trial_video.hpp"

namespace fv = footfall::viz;
namespace fsim = footfall::sim;

namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("footfall_test_trial_video_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

fsim::Scenario Flat() {
  fsim::Scenario s;
  s.name = "video_test";
  s.goal_x = 3.0;
  return s;
}

std::vector<cv::Mat> ReadFrames(const std::string& path, cv::Size* size) {
  cv::VideoCapture in(path);
  EXPECT_TRUE(in.isOpened()) << path;
  *size = {static_cast<int>(in.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(in.get(cv::CAP_PROP_FRAME_HEIGHT))};
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (in.read(f)) frames.push_back(f.clone());
  return frames;
}

// Pixels of the revision marks' orange (BGR), which nothing else in the scene has.
int OrangePixels(const cv::Mat& bgr) {
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const auto p = bgr.at<cv::Vec3b>(y, x);
      n += p[2] > 170 && p[1] > 70 && p[1] < 170 && p[0] < 70;
    }
  return n;
}

}  // namespace

TEST(TrialVideo, RejectsBadOptionsByName) {
  fv::VideoOptions o;
  o.width = 641;
  EXPECT_THROW(
      try { o.Validate(); } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "VideoOptions: width 641 must be even, in [16, 4096]");
        throw;
      },
      std::invalid_argument);
  o = {};
  o.fourccs = {"h264x"};
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.camera_elevation_deg = 10;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.fps = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

// Half a second of a standing robot, then the verdict held for a second: 16 + 30 frames of
// 640x480, not blank, each differing from the one before while the clock in the caption
// runs, and the orange revision marks visible once they are drawn.
TEST(TrialVideo, WritesFramesOfTheRightSizeAndCount) {
  fsim::SimRobot robot(Flat());
  const std::string path = TempPath("standing.mp4");
  std::unique_ptr<fv::TrialVideo> video;
  try {
    video = std::make_unique<fv::TrialVideo>(path, robot.model());
  } catch (const fv::OffscreenGlUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  std::vector<fv::FootMark> marks;
  while (robot.time() < 0.5 - 1e-9) {
    robot.Step();
    if (!video->Due(robot.time())) continue;
    if (robot.time() > 0.25 && marks.empty()) {
      marks.push_back({{0.3, 0.1, 0.0}, 0.0, fv::FootMark::Kind::kPlanned});
      marks.push_back({{0.5, -0.4, 0.0}, 0.2, fv::FootMark::Kind::kRevision});
      marks.push_back({{0.0, 0.1, 0.0}, 0.0, fv::FootMark::Kind::kExecuted});
    }
    fv::Caption c;
    c.rows = {{"time", std::to_string(robot.time())}, {"step", "0"}};
    video->AddFrame(robot.data(), robot.truth().pelvis.translation(), marks, c);
  }
  video->Hold(robot.data(), marks, {{{"outcome", "success"}}, "held"}, 1.0);
  video->Close();
  EXPECT_EQ(video->frames(), 16 + 30);
  EXPECT_GT(video->seconds(), 0.0);

  cv::Size size;
  const auto frames = ReadFrames(path, &size);
  ASSERT_EQ(frames.size(), 46u) << "codec " << video->codec();
  EXPECT_EQ(size, cv::Size(640, 480));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    cv::Scalar mean, sd;
    cv::meanStdDev(frames[i], mean, sd);
    EXPECT_GT(sd[0] + sd[1] + sd[2], 15.0) << "frame " << i << " is blank";
  }
  for (std::size_t i = 1; i < 16; ++i) EXPECT_GT(cv::norm(frames[i], frames[i - 1], cv::NORM_L1), 0.0) << "frame " << i;
  EXPECT_LT(OrangePixels(frames[2]), 20) << "orange before any revision mark";
  EXPECT_GT(OrangePixels(frames[14]), 150) << "no revision mark drawn";
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(TrialVideo, RefusesAFileItCannotWrite) {
  fsim::SimRobot robot(Flat());
  try {
    fv::TrialVideo video("/nonexistent_folder_for_footfall/x.mp4", robot.model());
    FAIL() << "opened an unwritable path";
  } catch (const fv::OffscreenGlUnavailable& e) {
    GTEST_SKIP() << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open '/nonexistent_folder_for_footfall/x.mp4' with any of mp4v, avc1"),
              std::string::npos)
        << e.what();
  }
}
