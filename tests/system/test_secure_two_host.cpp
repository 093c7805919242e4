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
// The link itself: every packet of the motion host's namespace is captured (a packet
// socket, root; no tshark needed), and no RTPS message from the two hosts may hold a topic
// name, a type name or a plan's, request's or world state's text, the authentication
// handshake aside: it carries each host's signed permissions document, topic list
// included, in plain text, as DDS Security 1.1 specifies (docs/security.md).
//
// Flat ground by default (the free-running stepping stones' base rate of about 1 fall in
// 20 would make a CI test flake; README results); FOOTFALL_SECURE_COURSE=stepping_stones
// runs it on the stones.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <linux/if_ether.h>
#include <netinet/ip.h>
#include <netinet/udp.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall_msgs/types.hpp"
#include "netns_pair.hpp"
#include "plan_fixture.hpp"
#include "scenario_run.hpp"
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

// Captures the UDP payloads of RTPS messages on every interface of the calling thread's
// network namespace until Stop().
class LinkCapture {
 public:
  LinkCapture() : fd_(socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL))) {
    if (fd_ < 0) return;
    timeval tv{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    thread_ = std::thread([this] { Run(); });
  }
  ~LinkCapture() { Stop(); }
  bool ok() const { return fd_ >= 0; }
  /// The RTPS payloads seen (each starts with "RTPS", then version, vendor, GUID prefix).
  std::vector<std::vector<std::uint8_t>> Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    return std::move(messages_);
  }

 private:
  void Run() {
    std::vector<std::uint8_t> buf(65536);
    while (!stop_) {
      const ssize_t n = recv(fd_, buf.data(), buf.size(), 0);
      if (n <= 0) continue;
      // Ethernet (veth and loopback alike), IPv4, UDP, then the RTPS message.
      if (n < 14 + 20 + 8 + 20 || buf[12] != 0x08 || buf[13] != 0x00) continue;
      const auto* ip = reinterpret_cast<const iphdr*>(buf.data() + 14);
      if (ip->protocol != IPPROTO_UDP) continue;
      const std::size_t payload = 14 + ip->ihl * 4u + 8u;
      if (payload + 20 > static_cast<std::size_t>(n) || std::memcmp(buf.data() + payload, "RTPS", 4) != 0) continue;
      if (messages_.size() < 200000) messages_.emplace_back(buf.begin() + static_cast<long>(payload), buf.begin() + n);
    }
  }
  int fd_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::vector<std::vector<std::uint8_t>> messages_;
};

bool Holds(const std::vector<std::uint8_t>& m, const std::string& text) {
  return std::search(m.begin(), m.end(), text.begin(), text.end()) != m.end();
}

std::array<std::uint8_t, 12> PrefixOf(const std::vector<std::uint8_t>& m) {
  std::array<std::uint8_t, 12> p{};
  std::copy(m.begin() + 8, m.begin() + 20, p.begin());
  return p;
}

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
  LinkCapture capture;  // in the motion host's namespace: its traffic and the vision host's
  ASSERT_TRUE(capture.ok()) << "cannot open a packet socket: " << std::strerror(errno);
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
  const auto messages = capture.Stop();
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
  // The link: what the hosts sent (every RTPS message whose GUID prefix is none of this
  // process's participants) holds no readable name or text, except the PKI-DH handshake:
  // DDS Security 1.1 sends the permissions document (c.perm, signed, not encrypted) in the
  // handshake request and reply, and it lists the topics. Those messages are counted apart;
  // their plain text also shows that the capture would read a name if one were there.
  std::vector<std::array<std::uint8_t, 12>> ours{ctx.dds()->guid_prefix_bytes()};
  for (const auto& out : outsiders) ours.push_back(out.participant->guid_prefix_bytes());
  const std::vector<std::string> readable = {"rt/planning", "rt/sim/world", "rt/terrain", "rt/clock", "footfall::msg",
                                             "stance_foot", "base_level"};
  std::size_t from_hosts = 0, handshakes = 0, handshakes_with_names = 0;
  std::map<std::string, int> leaks;
  for (const auto& m : messages) {
    if (std::find(ours.begin(), ours.end(), PrefixOf(m)) != ours.end()) continue;
    ++from_hosts;
    if (Holds(m, "DDS:Auth:PKI-DH")) {
      ++handshakes;
      handshakes_with_names += Holds(m, "rt/planning/footsteps");
      continue;
    }
    for (const auto& text : readable)
      if (Holds(m, text)) ++leaks[text];
  }
  std::printf("[secure] link: %zu RTPS messages captured, %zu from the hosts, %zu of them PKI-DH handshake messages "
              "(%zu carrying the permissions' topic names)\n",
              messages.size(), from_hosts, handshakes, handshakes_with_names);
  EXPECT_GT(from_hosts, 1000u) << "the capture saw too little of the hosts' traffic to judge";
  EXPECT_GT(handshakes_with_names, 0u) << "the capture never read the handshake's plain text: it cannot judge";
  for (const auto& [text, count] : leaks) ADD_FAILURE() << count << " messages from the hosts hold '" << text << "'";
  EXPECT_NE(motion.Output().find("DDS Security on: enclave /motion_host"), std::string::npos) << logs();
  EXPECT_NE(vision.Output().find("DDS Security on: enclave /vision_host"), std::string::npos) << logs();
}

// `footfall scenario --two-host` secured by the environment alone, as a ROS 2 user would:
// ROS_SECURITY_ENABLE=true and ROS_SECURITY_KEYSTORE; the runner's process (container
// motion_host, with the runner's observer) and the vision host child (--container
// vision_host) take the enclaves of their container names.
TEST(SecureTwoHost, ScenarioRunnerTwoHostSecuredByTheEnvironment) {
  {
    footfall::sim::NetnsPair probe(std::to_string(getpid() % 100000) + "p", 237);
    if (!probe.Available()) GTEST_SKIP() << "two network namespaces: " << probe.why() << "; skipped";
  }
  std::string log;
  const std::string keystore = ft::MakeKeystore("secure_scenario", &log);
  ASSERT_FALSE(keystore.empty()) << log;
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_KEYSTORE", keystore.c_str(), 1);
  footfall::sim::ScenarioRunOptions o;
  o.scenario_path = FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/flat.yaml";
  o.graph_path = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  o.two_host = true;
  o.progress = false;
  o.footfall_binary = kFootfall;
  o.work_dir = ft::TempDir("secure_scenario");
  const auto r = footfall::sim::RunScenario(o);
  unsetenv("ROS_SECURITY_ENABLE");
  unsetenv("ROS_SECURITY_KEYSTORE");
  // A plain motion host would never match the secured vision host (the run would throw
  // "the vision host did not join"), so a walk shows both were secured.
  const std::string vision_log = ft::ReadFile(r.vision_host_log);
  EXPECT_EQ(r.mode, "two-host (two network namespaces, multicast discovery)");
  EXPECT_EQ(r.outcome, "success") << r.reason << "\nvision host:\n" << vision_log;
  EXPECT_NE(vision_log.find("DDS Security on: enclave /vision_host (" + keystore + "/enclaves/vision_host)"),
            std::string::npos)
      << vision_log;
}
