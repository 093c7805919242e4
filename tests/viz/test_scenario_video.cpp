// `footfall scenario --video` as the runner does it: which footsteps a frame marks, and a
// short lock-step trial rendered whole (skipped, with the reason, without offscreen GL).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "footfall/viz/offscreen_gl.hpp"
#include "scenario_run.hpp"
#include "scenario_video.hpp"

namespace fsim = footfall::sim;
namespace fv = footfall::viz;

namespace {

fsim::PlannedStep Step(double x, int index, bool unsolicited) {
  fsim::PlannedStep s;
  s.world = {x, 0, 0};
  s.index = index;
  s.unsolicited = unsolicited;
  return s;
}

std::vector<fv::FootMark::Kind> Kinds(const std::vector<fv::FootMark>& marks) {
  std::vector<fv::FootMark::Kind> k;
  for (const auto& m : marks) k.push_back(m.kind);
  return k;
}

}  // namespace

TEST(VideoFootMarks, NewestPlanBlueItsNewerRevisionOrangeExecutedGreen) {
  using K = fv::FootMark::Kind;
  // plan A (x 1, 2), a revision of A (x 3), plan B (x 4, 5), a revision of B (x 6, 7).
  std::vector<fsim::PlannedStep> planned = {Step(1, 0, false), Step(2, 1, false), Step(3, 0, true),
                                            Step(4, 0, false), Step(5, 1, false)};
  fsim::Touchdown t;
  t.sole = {0.5, 0, 0};
  auto marks = fsim::VideoFootMarks(planned, {t});
  ASSERT_EQ(Kinds(marks), (std::vector<K>{K::kPlanned, K::kPlanned, K::kExecuted}));
  EXPECT_EQ(marks[0].sole.x(), 4);  // plan B; A's revision is older than B and not shown
  EXPECT_EQ(marks[1].sole.x(), 5);
  planned.push_back(Step(6, 0, true));
  planned.push_back(Step(7, 1, true));
  marks = fsim::VideoFootMarks(planned, {});
  ASSERT_EQ(Kinds(marks), (std::vector<K>{K::kPlanned, K::kPlanned, K::kRevision, K::kRevision}));
  EXPECT_EQ(marks[2].sole.x(), 6);
  EXPECT_TRUE(fsim::VideoFootMarks({}, {}).empty());
}

TEST(VideoCaption, ShortensALongOutcomeAndNamesTheRun) {
  const auto c = fsim::VideoCaption("flat", 7, 1.234, 3, "fall: " + std::string(100, 'x'));
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_EQ(c.rows[0].second, "1.23 s");
  EXPECT_EQ(c.rows[1].second, "3");
  EXPECT_EQ(c.rows[2].second.size(), 56u);
  EXPECT_EQ(c.rows[2].second.substr(53), "...");
  EXPECT_EQ(c.footer.substr(0, 13), "flat, seed 7\n");
  EXPECT_EQ(fsim::VideoPath("out", 7), "out/trial_7.mp4");
  EXPECT_EQ(fsim::VideoPath("", 7), "trial_7.mp4");
}

TEST(ScenarioVideo, RefusedInFreeRunningMode) {
  fsim::ScenarioRunOptions o;
  o.scenario_path = FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/flat.yaml";
  o.graph_path = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  o.realtime = true;
  o.video_path = "x.mp4";
  try {
    fsim::RunScenario(o);
    FAIL() << "ran";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--video renders in lock step only"), std::string::npos) << e.what();
  }
}

// Three simulated seconds of the flat course (then a timeout): one frame per 1/30 s of
// simulated time and the verdict held a second, 640x480, read back from the file; and the
// same trial without a video walks exactly the same (the renderer only reads).
TEST(ScenarioVideo, ShortTrialHasOneFramePerThirtiethAndTheSameRun) {
  const auto dir = std::filesystem::temp_directory_path() / ("footfall_test_scenario_video_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string scenario = (dir / "short_flat.yaml").string();
  {
    std::ifstream in(FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/flat.yaml");
    std::ofstream out(scenario);
    std::string line;
    while (std::getline(in, line)) out << (line.rfind("time_limit_s:", 0) == 0 ? "time_limit_s: 3" : line) << "\n";
  }
  fsim::ScenarioRunOptions o;
  o.scenario_path = scenario;
  o.graph_path = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  o.progress = false;
  const auto plain = fsim::RunScenario(o);
  o.video_path = (dir / "trial.mp4").string();
  fsim::ScenarioRunResult r;
  try {
    r = fsim::RunScenario(o);
  } catch (const fv::OffscreenGlUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  EXPECT_EQ(r.outcome, "timeout") << r.reason;
  EXPECT_EQ(r.outcome, plain.outcome);
  EXPECT_EQ(r.sim_time_s, plain.sim_time_s);
  ASSERT_EQ(r.touchdowns.size(), plain.touchdowns.size());
  for (std::size_t i = 0; i < r.touchdowns.size(); ++i) EXPECT_EQ(r.touchdowns[i].sole, plain.touchdowns[i].sole) << i;
  EXPECT_EQ(r.planned.size(), plain.planned.size());

  const int expected = static_cast<int>(std::floor(r.sim_time_s * 30 + 1e-6)) + 1 + 30;
  EXPECT_EQ(r.video_frames, expected);
  cv::VideoCapture in(o.video_path);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 640);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 480);
  int n = 0, blank = 0, same = 0;
  cv::Mat f, prev;
  while (in.read(f)) {
    cv::Scalar mean, sd;
    cv::meanStdDev(f, mean, sd);
    blank += sd[0] + sd[1] + sd[2] < 15.0;
    // While the clock runs (not the held verdict) each frame differs from the last.
    if (n > 0 && n < expected - 30) same += cv::norm(f, prev, cv::NORM_L1) == 0;
    prev = f.clone();
    ++n;
  }
  EXPECT_EQ(n, expected);
  EXPECT_EQ(blank, 0);
  EXPECT_EQ(same, 0);
  std::filesystem::remove_all(dir);
}
