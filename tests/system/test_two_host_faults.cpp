// The motion host stays safe when the vision host or the link between them fails (issue 9):
// the default graph split over two network namespaces joined by a veth pair, as on two
// machines, free-running (flat ground in CI; the stepping stones on request). The vision host (camera, VIO, mapper,
// planner) and the motion host (robot, controller) are `footfall run --container` child
// processes; this test process joins the motion host's namespace and watches
// /controller/status and /sim/world there, as a tool on that host would.
//
// Timing varies with the machine's load, so the assertions are behaviour with wide
// margins: stopped in double support within 3 steps of the loss with no fall, walking on
// to the goal once plans come again. Success rates over many runs are in
// scripts/evaluate.sh, not here.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall_msgs/types.hpp"
#include "netns_pair.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;

namespace {

constexpr int kDomain = 47;
// FOOTFALL_BINARY runs another build's footfall (scripts/evaluate.sh on a copy of build/).
const std::string kFootfall = std::getenv("FOOTFALL_BINARY") && *std::getenv("FOOTFALL_BINARY")
                                  ? std::getenv("FOOTFALL_BINARY")
                                  : FOOTFALL_BINARY_DIR "/bin/footfall";

bool Replace(std::string* text, const std::string& from, const std::string& to) {
  const auto at = text->find(from);
  if (at == std::string::npos) return false;
  text->replace(at, from.size(), to);
  return true;
}

class Watcher : public fr::Component {
 public:
  explicit Watcher(const fr::ComponentOptions& o) : Component(o) {
    status_sub_ = create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          status_ = s;
          if (s->planner_lost()) saw_lost_ = true;
        });
    world_sub_ = create_subscription<footfall::msg::WorldState>(
        "/sim/world", fr::QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::WorldState>& w) {
          std::lock_guard<std::mutex> lock(mutex_);
          world_ = w;
        });
  }
  std::shared_ptr<const footfall::msg::ControllerStatus> status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  std::shared_ptr<const footfall::msg::WorldState> world() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return world_;
  }
  /// From now on, every plan the planner sends is answered by a forged copy from this
  /// process: the same request, revision + 1, its landing moved 15 cm forward; and by a
  /// replay, verbatim, of the plan two before it (an old plan out of order).
  void StartForging() {
    forged_pub_ = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(4), 8);
    plan_sub_ = create_subscription<footfall::msg::FootstepPlan>(
        "/planning/footsteps", fr::QosProfile::Reliable(4),
        [this](const std::shared_ptr<const footfall::msg::FootstepPlan>& p, const fr::MessageInfo& info) {
          if (!info.from_dds || p->status() != 0 || p->steps().empty()) return;  // not our own forgeries
          auto forged = std::make_shared<footfall::msg::FootstepPlan>(*p);
          forged->revision(p->revision() + 1);
          auto& pos = forged->steps()[0].pose().position();
          pos.x(pos.x() + 0.15);
          forged_pub_->Publish(std::shared_ptr<const footfall::msg::FootstepPlan>(std::move(forged)));
          std::shared_ptr<const footfall::msg::FootstepPlan> old;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            ++forged_;
            seen_.push_back(p);
            if (seen_.size() > 2) {
              old = seen_.front();
              seen_.erase(seen_.begin());
            }
          }
          if (!old) return;
          forged_pub_->Publish(old);
          std::lock_guard<std::mutex> lock(mutex_);
          ++replayed_;
        });
  }
  int forged() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return forged_;
  }
  int replayed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return replayed_;
  }
  bool saw_lost() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return saw_lost_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const footfall::msg::ControllerStatus> status_;
  std::shared_ptr<const footfall::msg::WorldState> world_;
  bool saw_lost_ = false;
  int forged_ = 0, replayed_ = 0;
  std::vector<std::shared_ptr<const footfall::msg::FootstepPlan>> seen_;  // the last real plans
  std::shared_ptr<fr::Publisher<footfall::msg::FootstepPlan>> forged_pub_;
  std::shared_ptr<fr::Subscription<footfall::msg::FootstepPlan>> plan_sub_;
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> status_sub_;
  std::shared_ptr<fr::Subscription<footfall::msg::WorldState>> world_sub_;
};

class TwoHostFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    net_ = std::make_unique<footfall::sim::NetnsPair>(std::to_string(getpid() % 100000), 233);
    if (!net_->Available()) GTEST_SKIP() << "two network namespaces: " << net_->why() << "; skipped";
    dir_ = ft::TempDir("two_host_faults");
    std::string graph = ft::ReadFile(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml");
    // UDP only: the namespaces share /dev/shm, and two real hosts would not.
    ASSERT_TRUE(Replace(&graph, "- dds: {domain_id: 0, transports: [shm, udpv4]",
                        "- dds: {domain_id: " + std::to_string(kDomain) + ", transports: [udpv4]"))
        << "default.yaml's dds line changed; update this test";
    ft::WriteFile(dir_ + "/graph.yaml", graph);
    // The course, with room in the time limit for a stop and a restart: the stepping
    // stones, free-running, two hosts in two network namespaces, as deployed (the CI test
    // of issue 10 that walks them so). It was flat ground until the free-running stones
    // stopped failing: 2026-12-22, 159 of 160 fault runs on the stones reached the goal
    // (the one failure was the plan gate's, fixed; docs/results.md). FOOTFALL_FAULT_COURSE
    // names another course of launch_configs/scenarios (flat, narrow_path, ...).
    const char* env = std::getenv("FOOTFALL_FAULT_COURSE");
    const std::string name = env && *env ? env : "stepping_stones";
    std::string course = ft::ReadFile(FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/" + name + ".yaml");
    const auto at = course.find("time_limit_s: ");
    ASSERT_NE(at, std::string::npos) << name << ".yaml has no time limit";
    course.replace(at, course.find('\n', at) - at, "time_limit_s: 90");
    // The scenario's forbidden_ground reaches the mapper as the graph's launch argument.
    floor_policy_ = course.find("forbidden_ground: true") != std::string::npos ? "forbid_lowest" : "steppable";
    ft::WriteFile(dir_ + "/course.yaml", course);
    ASSERT_TRUE(net_->EnterB());
    fr::ContextOptions o;
    o.dds.domain_id = kDomain;
    o.dds.shared_memory = false;
    ctx_ = std::make_unique<fr::Context>(o);
    fr::ComponentOptions co;
    co.context = ctx_.get();
    co.name = "watcher";
    watcher_ = std::make_unique<Watcher>(co);
    ctx_->Start();
  }
  void TearDown() override {
    vision_.reset();
    motion_.reset();
    if (ctx_) ctx_->Stop();
    watcher_.reset();
    ctx_.reset();
  }

  std::unique_ptr<ft::ChildProcess> Host(const std::string& ns, const std::string& container, int n) {
    return std::make_unique<ft::ChildProcess>(
        std::vector<std::string>{"ip", "netns", "exec", ns, kFootfall, "run", dir_ + "/graph.yaml", "--container", container,
                                 "--duration", "150", "scenario:=" + dir_ + "/course.yaml", "floor_policy:=" + floor_policy_},
        dir_ + "/" + container + std::to_string(n) + ".log");
  }
  void StartVision() { vision_ = Host(net_->a(), "vision_host", ++vision_starts_); }
  void StartMotion() { motion_ = Host(net_->b(), "motion_host", ++motion_starts_); }

  static bool WaitFor(const std::function<bool()>& pred, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return pred();
  }
  unsigned Steps() const {
    const auto s = watcher_->status();
    return s ? s->step_index() : 0;
  }
  std::string Outcome() const {
    const auto w = watcher_->world();
    return w ? w->outcome() + (w->outcome_reason().empty() ? "" : ": " + w->outcome_reason()) : "no WorldState";
  }
  bool StandingWithPlannerLost() const {
    const auto s = watcher_->status();
    return s && s->planner_lost() && s->phase() == 0 && s->state_name() == "standing";
  }
  std::string Logs() const {
    std::string out;
    for (int i = 1; i <= motion_starts_; ++i) out += "\n--- motion host " + std::to_string(i) + ":\n" + ft::ReadFile(dir_ + "/motion_host" + std::to_string(i) + ".log");
    for (int i = 1; i <= vision_starts_; ++i) out += "\n--- vision host " + std::to_string(i) + ":\n" + ft::ReadFile(dir_ + "/vision_host" + std::to_string(i) + ".log");
    return out;
  }
  // Walks onto the stones: 4 steps taken, no verdict yet.
  void WalkOntoTheStones() {
    StartMotion();
    StartVision();
    ASSERT_TRUE(WaitFor([&] { return Steps() >= 4; }, 60)) << "steps " << Steps() << ", " << Outcome() << Logs();
    ASSERT_EQ(watcher_->world()->outcome(), "running") << Outcome() << Logs();
  }

  std::unique_ptr<footfall::sim::NetnsPair> net_;
  std::string dir_, floor_policy_;
  std::unique_ptr<fr::Context> ctx_;
  std::unique_ptr<Watcher> watcher_;
  std::unique_ptr<ft::ChildProcess> vision_, motion_;
  int vision_starts_ = 0, motion_starts_ = 0;
};

TEST_F(TwoHostFaults, VisionHostKilledMidWalkRobotStandsThenWalksOnWhenItReturns) {
  WalkOntoTheStones();
  vision_->Kill(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  const unsigned at_kill = Steps();
  ASSERT_TRUE(WaitFor([&] { return StandingWithPlannerLost(); }, 10)) << "steps " << Steps() << ", " << Outcome() << Logs();
  const double to_stand = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LE(Steps(), at_kill + 3) << "walked on blind";
  std::printf("[fault] vision host SIGKILL at step %u: standing, planner lost, after %.2f s and %u more steps\n", at_kill, to_stand,
              Steps() - at_kill);
  const unsigned stood_at = Steps();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(watcher_->world()->outcome(), "running") << Outcome() << Logs();
  EXPECT_EQ(Steps(), stood_at) << "stepped while the planner was lost";
  const std::string motion_log = ft::ReadFile(dir_ + "/motion_host1.log");
  EXPECT_NE(motion_log.find("planner lost"), std::string::npos) << Logs();
  StartVision();
  const auto restarted = std::chrono::steady_clock::now();
  const bool walking_again = WaitFor([&] { return Steps() > stood_at; }, 30);
  const double to_walk = std::chrono::duration<double>(std::chrono::steady_clock::now() - restarted).count();
  ASSERT_TRUE(walking_again) << "no step after the vision host came back" << Logs();
  ASSERT_TRUE(WaitFor([&] { return watcher_->world()->outcome() != "running"; }, 80)) << Outcome() << Logs();
  std::printf("[fault] vision host restarted: first step after %.2f s; outcome %s\n", to_walk, Outcome().c_str());
  EXPECT_EQ(watcher_->world()->outcome(), "success") << Outcome() << Logs();
  EXPECT_FALSE(watcher_->status()->planner_lost());
  EXPECT_NE(ft::ReadFile(dir_ + "/motion_host1.log").find("planner back"), std::string::npos) << Logs();
}

TEST_F(TwoHostFaults, LinkCutForTwoSecondsRobotStandsThenWalksOn) {
  WalkOntoTheStones();
  ASSERT_TRUE(net_->SetLink(false));
  const unsigned at_cut = Steps();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const bool stood = WaitFor([&] { return StandingWithPlannerLost(); }, 1.0);
  const unsigned steps_in_cut = Steps() - at_cut;
  ASSERT_TRUE(net_->SetLink(true));
  // The watcher shares the motion host's namespace, but its DDS traffic may go by the
  // veth's address, whose link is down during the cut: it may see nothing of the cut, so
  // the status's planner_lost_count, read after it, is the evidence (the controller's own
  // log line too).
  const bool counted = WaitFor([&] {
    const auto st = watcher_->status();
    return st && st->planner_lost_count() > 0;
  }, 5.0);
  EXPECT_TRUE(stood || watcher_->saw_lost() || counted) << "the controller never said it lost its planner" << Logs();
  EXPECT_NE(ft::ReadFile(dir_ + "/motion_host1.log").find("planner lost"), std::string::npos) << Logs();
  EXPECT_LE(steps_in_cut, 3u) << "walked on blind";
  ASSERT_TRUE(WaitFor([&] { return watcher_->world()->outcome() != "running"; }, 80)) << Outcome() << Logs();
  std::printf("[fault] link cut 2 s at step %u: %u steps during the cut, %s; outcome %s\n", at_cut, steps_in_cut,
              stood ? "standing with the planner lost at its end" : "not standing at its end (lost reported)", Outcome().c_str());
  EXPECT_EQ(watcher_->world()->outcome(), "success") << Outcome() << Logs();
}

// The motion host (robot, controller) killed mid-walk and started again under a running
// vision host: the new simulator's /clock starts again from zero, on a new writer. The
// vision host must follow the reset (not wait for time to pass its old clock), drop what
// it holds from the old run (poses, requests, plans), and plan for the new robot, which
// walks the course from its start to the goal.
TEST_F(TwoHostFaults, MotionHostRestartedUnderARunningVisionHostWalksTheCourseAgain) {
  WalkOntoTheStones();
  motion_->Kill(SIGKILL);
  motion_.reset();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(vision_->Running()) << "the vision host died with the motion host" << Logs();
  StartMotion();
  // The new robot starts at step 0: wait for its first status, then for it to walk.
  ASSERT_TRUE(WaitFor([&] { return watcher_->world() && watcher_->world()->header().stamp().sec() < 3 && Steps() == 0; }, 30))
      << "no status from the restarted motion host" << Logs();
  const auto restarted = std::chrono::steady_clock::now();
  const bool walking = WaitFor([&] { return Steps() >= 2; }, 40);
  const double to_walk = std::chrono::duration<double>(std::chrono::steady_clock::now() - restarted).count();
  ASSERT_TRUE(walking) << "the restarted robot got no plan: steps " << Steps() << ", " << Outcome() << Logs();
  ASSERT_TRUE(WaitFor([&] { return watcher_->world()->outcome() != "running"; }, 80)) << Outcome() << Logs();
  std::printf("[fault] motion host SIGKILL and restart: second step %.2f s after the restart; outcome %s\n", to_walk,
              Outcome().c_str());
  EXPECT_EQ(watcher_->world()->outcome(), "success") << Outcome() << Logs();
  EXPECT_TRUE(vision_->Running()) << Logs();
  const std::string vision_log = ft::ReadFile(dir_ + "/vision_host1.log");
  const auto reset_at = vision_log.find("clock reset");
  ASSERT_NE(reset_at, std::string::npos) << Logs();
  // Nothing of the old run refused the new one. Before, the VIO refused every new
  // WorldState as older than the old run's (logged at the 1st, 101st, ... refusal), the
  // planner every request as older than its oldest pose ("(oldest ...)") or its map ("after
  // the request"), and the new robot waited until its clock passed the old run's. (One new
  // WorldState may still come before the /clock reset and be refused; a request refused
  // because the VIO lags under load says "(newest ...)": neither asserted, both timing.)
  const std::string after = vision_log.substr(reset_at);
  EXPECT_EQ(after.find("(101 so far)"), std::string::npos) << Logs();
  EXPECT_EQ(after.find("(oldest"), std::string::npos) << Logs();
  EXPECT_EQ(after.find("after the request"), std::string::npos) << Logs();
}

// A second plan writer on the domain, in another process: every real plan is answered by a
// forged revision with its landing 15 cm off (it made the robot fall before the gate). The
// controller binds its requests to the planner that answered them, refuses the forgeries
// and the out-of-order replays of old plans, counts them, and the robot crosses.
TEST_F(TwoHostFaults, ForgedRevisionsFromAnotherWriterAreRefusedAndTheRobotCrosses) {
  watcher_->StartForging();
  StartMotion();
  StartVision();
  ASSERT_TRUE(WaitFor([&] { return watcher_->world() && watcher_->world()->outcome() != "running"; }, 80)) << Outcome() << Logs();
  EXPECT_EQ(watcher_->world()->outcome(), "success") << Outcome() << Logs();
  const auto st = watcher_->status();
  ASSERT_TRUE(st != nullptr);
  const int sent = watcher_->forged() + watcher_->replayed();
  std::printf("[fault] %d forged revisions and %d old plans replayed out of order: %u refused as foreign, %u plans accepted; "
              "outcome %s\n",
              watcher_->forged(), watcher_->replayed(), st->foreign_plans(), st->plans_accepted(), Outcome().c_str());
  EXPECT_GT(watcher_->forged(), 5);
  EXPECT_GT(watcher_->replayed(), 5);
  EXPECT_GE(st->foreign_plans(), static_cast<unsigned>(sent) / 2) << "forged or replayed plans were not refused as foreign";
  EXPECT_NE(ft::ReadFile(dir_ + "/motion_host1.log").find("a second writer publishes plans"), std::string::npos) << Logs();
}

}  // namespace
