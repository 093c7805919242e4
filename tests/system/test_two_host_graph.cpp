// The design card's deployment: the default graph split in two processes, vision host
// (camera, VIO, mapper, planner) and motion host (robot, controller), as on two machines.
// Everything between them crosses Fast DDS (UDP only, as between hosts): WorldState and
// /clock to the vision host, footstep requests to it, plans back. Real time, so the
// assertion is behaviour with a wide margin, not speed: the robot walks six steps on plans
// made in the other process from that process's camera map, and its own judge has seen no
// fall by then.
#include <gtest/gtest.h>

#include <chrono>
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

constexpr int kDomain = 43;

std::string SplitConfig() {
  std::ifstream in(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string from = "- dds: {domain_id: 0, transports: [shm, udpv4]";
  const auto at = text.find(from);
  if (at == std::string::npos) return "";
  std::string out = text;
  out.replace(at, from.size(), "- dds: {domain_id: " + std::to_string(kDomain) + ", transports: [udpv4]");
  return out;
}

class Watcher : public fr::Component {
 public:
  explicit Watcher(const fr::ComponentOptions& o) : Component(o) {
    status_sub_ = create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex);
          status = s;
        });
    world_sub_ = create_subscription<footfall::msg::WorldState>(
        "/sim/world", fr::QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::WorldState>& w) {
          std::lock_guard<std::mutex> lock(mutex);
          world = w;
        });
  }
  std::mutex mutex;
  std::shared_ptr<const footfall::msg::ControllerStatus> status;
  std::shared_ptr<const footfall::msg::WorldState> world;

 private:
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> status_sub_;
  std::shared_ptr<fr::Subscription<footfall::msg::WorldState>> world_sub_;
};

}  // namespace

TEST(TwoHostGraph, RobotWalksOnPlansFromTheOtherProcess) {
  const std::string config = SplitConfig();
  ASSERT_FALSE(config.empty()) << "default.yaml's dds line changed; update this test";
  const std::string dir = ft::TempDir("two_host_graph");
  ft::WriteFile(dir + "/graph.yaml", config);

  fr::ContextOptions o;
  o.dds.domain_id = kDomain;
  o.dds.shared_memory = false;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "watcher";
  Watcher watcher(co);
  ctx.Start();

  // Flat ground (launch arguments of default.yaml): the point here is the loop across
  // processes, and a test in real time on a shared machine should not hang on the stepping
  // stones' margins (docs/scenarios.md has their success rates, lock step and real time).
  const std::string footfall = FOOTFALL_BINARY_DIR "/bin/footfall";
  const std::string flat = "scenario:=flat.yaml", floor = "floor_policy:=steppable";
  ft::ChildProcess vision({footfall, "run", dir + "/graph.yaml", flat, floor, "--container", "vision_host", "--duration", "60"},
                          dir + "/vision.log");
  ft::ChildProcess motion({footfall, "run", dir + "/graph.yaml", flat, floor, "--container", "motion_host", "--duration", "60"},
                          dir + "/motion.log");
  // Six steps, each landing planned on the vision host (the motion host has no planner).
  constexpr unsigned kSteps = 6;
  std::shared_ptr<const footfall::msg::ControllerStatus> status;
  std::shared_ptr<const footfall::msg::WorldState> world;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(45);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(watcher.mutex);
      status = watcher.status;
      world = watcher.world;
    }
    if (status && status->step_index() >= kSteps) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ctx.Stop();
  const std::string logs = "\nmotion host:\n" + motion.Output() + "\nvision host:\n" + vision.Output();
  ASSERT_TRUE(status != nullptr) << "no ControllerStatus reached this process" << logs;
  ASSERT_GE(status->step_index(), kSteps) << "state " << status->state_name() << logs;
  EXPECT_GE(status->plans_accepted(), 3u) << logs;
  ASSERT_TRUE(world != nullptr) << logs;
  EXPECT_TRUE(world->outcome() == "running" || world->outcome() == "success")
      << world->outcome() << ": " << world->outcome_reason() << logs;
  EXPECT_GT(world->pelvis().position().x(), 0.6) << logs;  // six steps of about 0.2 m
}
