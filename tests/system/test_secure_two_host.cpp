// The two-host graph with DDS Security (issue 11): launch_configs/secure/vision_host.yaml
// and motion_host.yaml in two network namespaces joined by a veth pair, as on two
// machines, keys made for the test by scripts/make_security_keys.sh. This test process
// joins the motion host's namespace with three participants of its own: a watcher with
// the keystore's operator identity (it may read everything), and two outsiders, one with
// no identity and one with a valid-looking identity from another CA, each publishing
// footstep plans the whole time. The robot must walk the course to its goal on the vision
// host's plans, the outsiders must discover no Footfall topic, and the controller must
// never have seen one of their plans (its foreign_plans count, which counts plans from a
// writer other than its planner, stays 0; the outsiders' writers never match its reader).
//
// Flat ground by default (the free-running stepping stones' base rate of about 1 fall in
// 20 would make a CI test flake; README results); FOOTFALL_SECURE_COURSE=stepping_stones
// runs it on the stones.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall_msgs/types.hpp"
#include "netns_pair.hpp"
#include "plan_fixture.hpp"
#include "security_keys.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;
using footfall::msg::FootstepPlan;

namespace {

constexpr int kDomain = 48;
const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";

class Watcher : public fr::Component {
 public:
  explicit Watcher(const fr::ComponentOptions& o) : Component(o) {
    status_sub_ = create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          status_ = s;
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

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const footfall::msg::ControllerStatus> status_;
  std::shared_ptr<const footfall::msg::WorldState> world_;
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> status_sub_;
  std::shared_ptr<fr::Subscription<footfall::msg::WorldState>> world_sub_;
};

// A participant that should not be there, writing plans and looking at the domain.
struct Outsider {
  std::string what;
  std::unique_ptr<fr::DdsParticipant> participant;
  std::unique_ptr<fr::DdsWriter> writer;
  std::unique_ptr<fr::DdsInspector> inspector;
};

bool WaitFor(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return pred();
}

}  // namespace

TEST(SecureTwoHost, RobotWalksOnSecuredPlansAndOutsidersNeverReachTheController) {
  footfall::sim::NetnsPair net(std::to_string(getpid() % 100000), 236);
  if (!net.Available()) GTEST_SKIP() << "two network namespaces: " << net.why() << "; skipped";
  std::string log;
  const std::string keystore = ft::MakeKeystore("secure_two_host", &log);
  ASSERT_FALSE(keystore.empty()) << log;
  const std::string foreign = ft::MakeKeystore("secure_two_host_foreign", &log);
  ASSERT_FALSE(foreign.empty()) << log;
  const std::string dir = ft::TempDir("secure_two_host");

  const char* env = std::getenv("FOOTFALL_SECURE_COURSE");
  const std::string name = env && *env ? env : "flat";
  const std::string course = FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/" + name + ".yaml";
  const std::string floor =
      ft::ReadFile(course).find("forbidden_ground: true") != std::string::npos ? "forbid_lowest" : "steppable";

  ASSERT_TRUE(net.EnterB());
  fr::ContextOptions o;
  o.dds.domain_id = kDomain;
  o.dds.shared_memory = false;
  o.dds.security = ft::Enclave(keystore, "operator");
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "watcher";
  Watcher watcher(co);
  ctx.Start();

  const auto type = [] { return new fr::MessageTraits<FootstepPlan>::PubSubType(); };
  std::vector<Outsider> outsiders;
  for (const auto& [what, security] : {std::pair{std::string("no identity"), fr::DdsSecurity{}},
                                       std::pair{std::string("identity of another CA"), ft::Enclave(foreign, "vision_host")}}) {
    fr::DdsOptions d;
    d.domain_id = kDomain;
    d.shared_memory = false;
    d.security = security;
    Outsider out;
    out.what = what;
    out.participant = std::make_unique<fr::DdsParticipant>(d);
    out.writer = out.participant->CreateWriter("/planning/footsteps", fr::MessageTraits<FootstepPlan>::kDdsTypeName, type,
                                               fr::QosProfile::Reliable(4));
    out.inspector = std::make_unique<fr::DdsInspector>(d);
    outsiders.push_back(std::move(out));
  }

  const std::string ks = "ROS_SECURITY_KEYSTORE=" + keystore, domain = "domain_id:=" + std::to_string(kDomain);
  ft::ChildProcess vision({"ip", "netns", "exec", net.a(), "env", ks, kFootfall, "run",
                           FOOTFALL_SOURCE_DIR "/launch_configs/secure/vision_host.yaml", domain, "floor_policy:=" + floor,
                           "--duration", "150"},
                          dir + "/vision_host.log");
  ft::ChildProcess motion({"ip", "netns", "exec", net.b(), "env", ks, kFootfall, "run",
                           FOOTFALL_SOURCE_DIR "/launch_configs/secure/motion_host.yaml", domain, "scenario:=" + course,
                           "--duration", "150"},
                          dir + "/motion_host.log");
  // Plans the controller would have to refuse as foreign if they reached it: a request
  // it never made, new plans every 50 ms from two writers it must never match.
  std::atomic<bool> stop{false};
  std::thread rogue([&] {
    for (std::uint32_t i = 0; !stop; ++i) {
      const FootstepPlan plan = ft::MakePlan(i);
      for (auto& out : outsiders) out.writer->Write(&plan);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const auto logs = [&] { return "\n--- motion host:\n" + motion.Output() + "\n--- vision host:\n" + vision.Output(); };
  const auto outcome = [&] {
    const auto w = watcher.world();
    return w ? w->outcome() + (w->outcome_reason().empty() ? "" : ": " + w->outcome_reason()) : std::string("no WorldState");
  };
  const bool finished = WaitFor([&] {
    const auto w = watcher.world();
    return w && w->outcome() != "running";
  }, 120);
  stop = true;
  rogue.join();
  const auto status = watcher.status();
  ctx.Stop();
  ASSERT_TRUE(finished) << outcome() << logs();
  EXPECT_EQ(watcher.world()->outcome(), "success") << outcome() << logs();
  ASSERT_NE(status, nullptr) << logs();
  std::printf("[secure] %s: %s, %u steps, %u plans accepted, %u foreign plans\n", name.c_str(), outcome().c_str(),
              status->step_index(), status->plans_accepted(), status->foreign_plans());
  EXPECT_GE(status->plans_accepted(), 3u) << logs();
  EXPECT_EQ(status->foreign_plans(), 0u) << "an outsider's plans reached the controller" << logs();
  for (auto& out : outsiders) {
    SCOPED_TRACE(out.what);
    EXPECT_EQ(out.writer->remote_readers(), 0) << "the controller's reader matched an outsider";
    for (const auto& t : out.inspector->Topics())
      for (const auto& e : t.endpoints)
        EXPECT_EQ(e.participant_guid, out.participant->guid_prefix()) << "an outsider discovered " << t.dds_name;
  }
  EXPECT_NE(motion.Output().find("DDS Security on: enclave /motion_host"), std::string::npos) << logs();
  EXPECT_NE(vision.Output().find("DDS Security on: enclave /vision_host"), std::string::npos) << logs();
}
