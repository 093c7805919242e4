// Clocks across hosts (issue 9): on wall time the controller compares stamps made on two
// machines, so it estimates the planner host's clock offset (DDS source timestamps against
// reception) and refuses plans while it exceeds max_clock_offset_s. The default graph on
// wall time, split into its two containers; the vision host runs under libfaketime with
// its clock 2 s ahead, as an unsynchronised PC would. Without the skew the same graph
// shows no offset refusal (the estimate does not cry wolf).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall_msgs/types.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;

namespace {

// One domain per test: CTest runs them side by side, and a skewed vision host must not
// answer the other test's motion host.
constexpr int kSkewedDomain = 93, kSyncedDomain = 94;
const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";

class StatusWatcher : public fr::Component {
 public:
  explicit StatusWatcher(const fr::ComponentOptions& o) : Component(o) {
    sub_ = create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          status_ = s;
        });
  }
  std::shared_ptr<const footfall::msg::ControllerStatus> status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const footfall::msg::ControllerStatus> status_;
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> sub_;
};

class ClockOffset : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v faketime > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "faketime (Debian package faketime) is not installed; skipped";
    dir_ = ft::TempDir("clock_offset");
  }
  // The default graph on wall time on `domain`, and a watcher of /controller/status there.
  void Prepare(int domain) {
    std::string graph = ft::ReadFile(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml");
    auto replace = [&](const std::string& from, const std::string& to) {
      const auto at = graph.find(from);
      ASSERT_NE(at, std::string::npos) << "default.yaml changed: no '" << from << "'";
      graph.replace(at, from.size(), to);
    };
    replace("- clock: {type: sim}", "- clock: {type: wall}");
    replace("domain_id: 0", "domain_id: " + std::to_string(domain));
    ft::WriteFile(dir_ + "/graph.yaml", graph);
    fr::ContextOptions o;
    o.dds.domain_id = domain;
    ctx_ = std::make_unique<fr::Context>(o);
    fr::ComponentOptions co;
    co.context = ctx_.get();
    co.name = "status_watcher";
    watcher_ = std::make_unique<StatusWatcher>(co);
    ctx_->Start();
  }
  void TearDown() override {
    vision_.reset();
    motion_.reset();
    if (ctx_) ctx_->Stop();
    watcher_.reset();
    ctx_.reset();
  }

  // Both containers for about 10 s; the vision host's clock `skew` ahead ("" = none).
  void Run(const std::string& skew, int domain) {
    Prepare(domain);
    const std::vector<std::string> args = {"run", dir_ + "/graph.yaml", "--duration", "10", "scenario:=flat.yaml",
                                           "floor_policy:=steppable"};
    std::vector<std::string> motion = {kFootfall};
    motion.insert(motion.end(), args.begin(), args.end());
    motion.insert(motion.end(), {"--container", "motion_host"});
    std::vector<std::string> vision;
    if (!skew.empty()) vision = {"env", "FAKETIME_DONT_FAKE_MONOTONIC=1", "faketime", "-f", skew};
    vision.push_back(kFootfall);
    vision.insert(vision.end(), args.begin(), args.end());
    vision.insert(vision.end(), {"--container", "vision_host"});
    motion_ = std::make_unique<ft::ChildProcess>(motion, dir_ + "/motion.log");
    vision_ = std::make_unique<ft::ChildProcess>(vision, dir_ + "/vision.log");
    ASSERT_TRUE(motion_->Wait(40)) << "motion host did not end";
    ASSERT_TRUE(vision_->Wait(40)) << "vision host did not end";
  }
  std::string Logs() const { return "\n--- motion:\n" + ft::ReadFile(dir_ + "/motion.log") + "\n--- vision:\n" + ft::ReadFile(dir_ + "/vision.log"); }

  std::string dir_;
  std::unique_ptr<fr::Context> ctx_;
  std::unique_ptr<StatusWatcher> watcher_;
  std::unique_ptr<ft::ChildProcess> vision_, motion_;
};

TEST_F(ClockOffset, PlannerHostTwoSecondsAheadIsRefusedWithTheOffsetAndTheRobotStands) {
  Run("+2s", kSkewedDomain);
  const std::string motion = ft::ReadFile(dir_ + "/motion.log");
  EXPECT_NE(motion.find("the planner's clock is 2.0"), std::string::npos) << Logs();
  EXPECT_NE(motion.find("s ahead of this host's (limit 0.050 s): sync the two hosts"), std::string::npos) << Logs();
  const auto st = watcher_->status();
  ASSERT_TRUE(st != nullptr) << "no /controller/status reached this process" << Logs();
  EXPECT_EQ(st->plans_accepted(), 0u) << Logs();
  EXPECT_GT(st->plans_rejected(), 0u) << Logs();
  EXPECT_EQ(st->step_index(), 0u) << "the robot walked on plans from an unsynchronised host" << Logs();
  EXPECT_NEAR(st->planner_clock_offset_ms(), -2000.0, 200.0) << Logs();
}

TEST_F(ClockOffset, SynchronisedHostsShowNoOffsetRefusal) {
  Run("", kSyncedDomain);
  EXPECT_EQ(ft::ReadFile(dir_ + "/motion.log").find("sync the two hosts"), std::string::npos) << Logs();
  const auto st = watcher_->status();
  ASSERT_TRUE(st != nullptr) << "no /controller/status reached this process" << Logs();
  EXPECT_LT(std::abs(st->planner_clock_offset_ms()), 50.0) << Logs();
}

}  // namespace
