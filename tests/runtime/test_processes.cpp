// The graph across process and host boundaries: the same components in two processes
// deliver over DDS with identical content; `footfall topic` inspects another process;
// two network namespaces joined by a veth pair stand in for the vision and motion hosts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <mutex>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "plan_fixture.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;
using footfall::msg::FootstepPlan;

namespace {

const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";

std::string TalkerConfig(int domain, int count, double period, int wait_for, const std::string& transports) {
  return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [{}]}}
  - node_container:
      name: vision_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param:
            - {{name: count, value: {}}}
            - {{name: period_s, value: {}}}
            - {{name: wait_for_subscribers, value: {}}}
)",
                     domain, transports, count, period, wait_for);
}

std::string ListenerConfig(int domain, const std::string& out_file, const std::string& transports) {
  return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [{}]}}
  - node_container:
      name: motion_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
          param:
            - {{name: out_file, value: "{}"}}
)",
                     domain, transports, out_file);
}

class Collector : public fr::Component {
 public:
  explicit Collector(const fr::ComponentOptions& o) : Component(o) {
    sub = create_subscription<FootstepPlan>("/test/plans", fr::QosProfile::Reliable(100),
                                            [this](const std::shared_ptr<const FootstepPlan>& p) {
                                              std::lock_guard<std::mutex> lock(mutex);
                                              got.push_back(p);
                                            });
  }
  std::size_t Count() {
    std::lock_guard<std::mutex> lock(mutex);
    return got.size();
  }
  std::mutex mutex;
  std::vector<std::shared_ptr<const FootstepPlan>> got;
  std::shared_ptr<fr::Subscription<FootstepPlan>> sub;
};

bool WaitFor(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return pred();
}

int Sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

}  // namespace

TEST(Processes, TwoProcessesDeliverOverDdsWithIdenticalContent) {
  const std::string dir = ft::TempDir("two_proc");
  ft::WriteFile(dir + "/talker.yaml", TalkerConfig(31, 20, 0.01, 1, "shm, udpv4"));
  fr::ContextOptions o;
  o.dds.domain_id = 31;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "collector";
  Collector collector(co);
  ctx.Start();
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "30"}, dir + "/talker.log");
  ASSERT_TRUE(WaitFor([&] { return collector.Count() >= 20; }, 30)) << talker.Output();
  std::lock_guard<std::mutex> lock(collector.mutex);
  ASSERT_EQ(collector.got.size(), 20u);
  for (std::uint32_t i = 0; i < 20; ++i)
    EXPECT_EQ(ft::PlanDigest(*collector.got[i]), ft::PlanDigest(ft::MakePlan(i))) << "sample " << i;
  ctx.Stop();
}

TEST(Processes, TopicEchoPrintsASampleFromAnotherProcess) {
  const std::string dir = ft::TempDir("echo");
  ft::WriteFile(dir + "/talker.yaml", TalkerConfig(32, 100000, 0.05, 0, "shm, udpv4"));
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "60"}, dir + "/talker.log");
  ft::ChildProcess echo({kFootfall, "topic", "echo", "/test/plans", "--domain", "32", "--count", "2", "--wait", "20",
                         "--timeout", "20"},
                        dir + "/echo.log");
  ASSERT_TRUE(echo.Wait(45)) << echo.Output();
  EXPECT_EQ(echo.exit_code(), 0) << echo.Output();
  const std::string out = echo.Output();
  EXPECT_NE(out.find("frame_id: 'stance_foot'"), std::string::npos) << out;
  EXPECT_NE(out.find("request_seq: "), std::string::npos) << out;
  EXPECT_NE(out.find("steps:\n- side: 1\n"), std::string::npos) << out;
  EXPECT_NE(out.find("---"), std::string::npos) << out;

  ft::ChildProcess list({kFootfall, "topic", "list", "-t", "--domain", "32", "--wait", "6"}, dir + "/list.log");
  ASSERT_TRUE(list.Wait(30));
  EXPECT_NE(list.Output().find("/test/plans [footfall::msg::dds_::FootstepPlan_]"), std::string::npos)
      << list.Output();
  ft::ChildProcess info({kFootfall, "topic", "info", "/test/plans", "--domain", "32", "--wait", "20"}, dir + "/info.log");
  ASSERT_TRUE(info.Wait(30));
  EXPECT_NE(info.Output().find("Publisher count: 1"), std::string::npos) << info.Output();
}

TEST(Processes, BadLaunchConfigExitsNonZeroAndStartsNothing) {
  const std::string dir = ft::TempDir("bad");
  ft::WriteFile(dir + "/bad.yaml",
                "launch:\n  - node_container:\n      name: a\n      composable_node:\n"
                "        - {pkg: footfall_test_components, plugin: footfall::test::PlanTalker, name: t,\n"
                "           param: [{name: count, value: -3}]}\n");
  ft::ChildProcess run({kFootfall, "run", dir + "/bad.yaml"}, dir + "/run.log");
  ASSERT_TRUE(run.Wait(30));
  EXPECT_EQ(run.exit_code(), 2);
  const std::string out = run.Output();
  EXPECT_NE(out.find("bad.yaml:6:41: launch[0].node_container.composable_node[0].param[0].value: component 't'"), std::string::npos) << out;
  EXPECT_NE(out.find("parameter 'count' = -3 is outside [0, 1000000]"), std::string::npos) << out;
  EXPECT_NE(out.find("nothing was started"), std::string::npos) << out;
}

TEST(Processes, RunTakesLaunchArgumentsAndPrintsEffectiveParameters) {
  const std::string dir = ft::TempDir("params");
  const std::string out_file = dir + "/received.txt";
  ft::WriteFile(dir + "/graph.yaml", fmt::format(R"yaml(launch:
  - arg: {{name: count, default: 20, description: "plans to send"}}
  - arg: {{name: out}}
  - dds: {{enabled: false}}
  - node_container:
      name: host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param: [{{name: count, value: $(var count)}}, {{name: period_s, value: 0.001}}]
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
          param: [{{name: out_file, value: "$(var out)"}}]
)yaml"));
  ft::ChildProcess print({kFootfall, "run", dir + "/graph.yaml", "count:=5", "out:=" + out_file, "--print-params",
                          "--dump-params", dir + "/params.json"},
                         dir + "/print.log");
  ASSERT_TRUE(print.Wait(30));
  EXPECT_EQ(print.exit_code(), 0) << print.Output();
  const std::string out = print.Output();
  EXPECT_NE(out.find("footfall run: launch arguments: count:=5 (command line), out:=" + out_file + " (command line)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("  count = 5  [arg: " + dir + "/graph.yaml:11:40 ($(var count) = 5 from the command line)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("  period_s = 0.001  [config: " + dir + "/graph.yaml:11:79: launch[3].node_container.composable_node[0].param[1].value]"), std::string::npos) << out;
  EXPECT_NE(out.find("  topic = /test/plans  [default of the component]"), std::string::npos) << out;
  const std::string json = ft::ReadFile(dir + "/params.json");
  EXPECT_NE(json.find("\"name\": \"talker\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"source\": \"arg\""), std::string::npos) << json;
  // Nothing ran: the talker never sent, the listener never wrote.
  EXPECT_FALSE(std::filesystem::exists(out_file));

  // An argument the file does not declare, and one it needs but is not given.
  ft::ChildProcess extra({kFootfall, "run", dir + "/graph.yaml", "out:=x", "cuont:=5"}, dir + "/extra.log");
  ASSERT_TRUE(extra.Wait(30));
  EXPECT_EQ(extra.exit_code(), 2);
  EXPECT_NE(extra.Output().find("launch argument 'cuont' (given as cuont:=5) is not declared (declared: count, out)"),
            std::string::npos)
      << extra.Output();
  ft::ChildProcess missing({kFootfall, "run", dir + "/graph.yaml"}, dir + "/missing.log");
  ASSERT_TRUE(missing.Wait(30));
  EXPECT_EQ(missing.exit_code(), 2);
  EXPECT_NE(missing.Output().find("graph.yaml:3:10: launch[1].arg: launch argument 'out' has no default and was not given"),
            std::string::npos)
      << missing.Output();
}

TEST(Processes, DefaultGraphPrintsItsRunSettingsWithTheirSources) {
  // The paper's run in one file: what `footfall run launch_configs/default.yaml` uses.
  const std::string dir = ft::TempDir("default_params");
  ft::ChildProcess print({kFootfall, "run", FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml", "walk_speed:=0.25",
                          "--print-params"},
                         dir + "/print.log");
  ASSERT_TRUE(print.Wait(120));
  const std::string out = print.Output();
  EXPECT_EQ(print.exit_code(), 0) << out;
  for (const std::string line :
       {"  floor_policy = forbid_lowest  [arg: ", "  walk_speed = 0.25  [arg: ", "  scenario = stepping_stones.yaml  [arg: ",
        "  realtime = true  [arg: ", "  time_budget_us = 1500.0  [arg: ", "  seed = 1  [arg: "})
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  EXPECT_NE(out.find("walk_speed:=0.25 (command line)"), std::string::npos) << out;
  EXPECT_NE(out.find("floor_policy:=forbid_lowest (default in " FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml:"),
            std::string::npos)
      << out;
}

TEST(Processes, TwoHostsInNetworkNamespacesExchangeFootstepPlans) {
  if (geteuid() != 0) GTEST_SKIP() << "two-host test needs root to create network namespaces; skipped";
  const std::string tag = std::to_string(getpid() % 100000);
  const std::string na = "ffa" + tag, nb = "ffb" + tag, va = "ffva" + tag, vb = "ffvb" + tag;
  if (Sh("ip netns add " + na) != 0) GTEST_SKIP() << "cannot create network namespaces here (ip netns add failed)";
  struct Cleanup {
    std::string a, b;
    ~Cleanup() {
      Sh("ip netns del " + a);
      Sh("ip netns del " + b);
    }
  } cleanup{na, nb};
  ASSERT_EQ(Sh("ip netns add " + nb), 0);
  ASSERT_EQ(Sh("ip link add " + va + " type veth peer name " + vb), 0);
  ASSERT_EQ(Sh("ip link set " + va + " netns " + na), 0);
  ASSERT_EQ(Sh("ip link set " + vb + " netns " + nb), 0);
  ASSERT_EQ(Sh("ip -n " + na + " addr add 10.231.7.1/24 dev " + va), 0);
  ASSERT_EQ(Sh("ip -n " + nb + " addr add 10.231.7.2/24 dev " + vb), 0);
  for (const auto& [ns, dev] : {std::pair{na, va}, std::pair{nb, vb}}) {
    ASSERT_EQ(Sh("ip -n " + ns + " link set lo up"), 0);
    ASSERT_EQ(Sh("ip -n " + ns + " link set " + dev + " up"), 0);
    Sh("ip -n " + ns + " route add 224.0.0.0/4 dev " + dev);  // multicast discovery over the veth
  }
  const std::string dir = ft::TempDir("two_hosts");
  const std::string out_file = dir + "/received.txt";
  // UDP only: the namespaces share /dev/shm, and a real second host would not.
  ft::WriteFile(dir + "/motion.yaml", ListenerConfig(33, out_file, "udpv4"));
  ft::WriteFile(dir + "/vision.yaml", TalkerConfig(33, 20, 0.02, 1, "udpv4"));
  ft::ChildProcess motion({"ip", "netns", "exec", nb, kFootfall, "run", dir + "/motion.yaml", "--duration", "40"},
                          dir + "/motion.log");
  ft::ChildProcess vision({"ip", "netns", "exec", na, kFootfall, "run", dir + "/vision.yaml", "--duration", "40"},
                          dir + "/vision.log");
  auto lines = [&] {
    std::vector<std::string> v;
    std::stringstream ss(ft::ReadFile(out_file));
    for (std::string l; std::getline(ss, l);) v.push_back(l);
    return v;
  };
  ASSERT_TRUE(WaitFor([&] { return lines().size() >= 20; }, 40))
      << "received " << lines().size() << "\nvision:\n" << vision.Output() << "\nmotion:\n" << motion.Output();
  const auto got = lines();
  for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(got[i], ft::PlanDigest(ft::MakePlan(i))) << "plan " << i;
}

TEST(Processes, ComponentBuiltOutsideTheTreeJoinsAGraph) {
  const std::string dir = ft::TempDir("out_of_tree");
  const std::string src = FOOTFALL_SOURCE_DIR "/tests/runtime/out_of_tree";
  ASSERT_EQ(std::system(("cmake -S " + src + " -B " + dir + "/build -DCMAKE_BUILD_TYPE=Release -Dfootfall_DIR=" +
                         FOOTFALL_BINARY_DIR + " > " + dir + "/configure.log 2>&1")
                            .c_str()),
            0)
      << ft::ReadFile(dir + "/configure.log");
  ASSERT_EQ(std::system(("cmake --build " + dir + "/build > " + dir + "/build.log 2>&1").c_str()), 0)
      << ft::ReadFile(dir + "/build.log");
  const std::string out_file = dir + "/doubled.txt";
  ft::WriteFile(dir + "/graph.yaml", fmt::format(R"(launch:
  - dds: {{enabled: false}}
  - node_container:
      name: host
      composable_node:
        - {{pkg: my_footfall_components, plugin: my_pkg::PlanDoubler, name: doubler}}
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
          param: [{{name: topic, value: /test/doubled}}, {{name: out_file, value: "{}"}}]
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param: [{{name: count, value: 5}}, {{name: period_s, value: 0.01}}]
)",
                                                 out_file));
  setenv("FOOTFALL_COMPONENT_PATH", (dir + "/build").c_str(), 1);
  ft::ChildProcess run({kFootfall, "run", dir + "/graph.yaml", "--duration", "3"}, dir + "/run.log");
  ASSERT_TRUE(run.Wait(30));
  unsetenv("FOOTFALL_COMPONENT_PATH");
  EXPECT_EQ(run.exit_code(), 0) << run.Output();
  std::stringstream ss(ft::ReadFile(out_file));
  std::vector<std::string> got;
  for (std::string l; std::getline(ss, l);) got.push_back(l);
  ASSERT_EQ(got.size(), 5u) << run.Output();
  for (std::uint32_t i = 0; i < 5; ++i) {
    auto expected = ft::MakePlan(i);
    expected.request_seq(2 * i);
    EXPECT_EQ(got[i], ft::PlanDigest(expected));
  }
}

TEST(Processes, CycloneDdsReaderReceivesAFootfallTopic) {
  const std::string dir = ft::TempDir("cyclone");
  // Plans keep coming for a while: Cyclone's discovery over loopback can take seconds and
  // a reliable volatile reader only gets what is written after it matched.
  ft::WriteFile(dir + "/talker.yaml", TalkerConfig(34, 400, 0.05, 1, "udpv4"));
  ft::ChildProcess reader({FOOTFALL_BINARY_DIR "/bin/cyclone_plan_reader", "34", "rt/test/plans", "5", "40"},
                          dir + "/reader.log");
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "45"}, dir + "/talker.log");
  ASSERT_TRUE(reader.Wait(50)) << reader.Output();
  EXPECT_EQ(reader.exit_code(), 0) << reader.Output() << "\ntalker:\n" << talker.Output();
  std::stringstream ss(reader.Output());
  int compared = 0;
  for (std::string line; std::getline(ss, line);) {
    if (line.rfind("PLAN ", 0) != 0) continue;
    const std::string digest = line.substr(5);
    // The fourth field is request_seq: the plan number the talker sent.
    std::stringstream fields(digest);
    std::string f;
    for (int k = 0; k < 4; ++k) std::getline(fields, f, '/');
    const auto seq = static_cast<std::uint32_t>(std::stoul(f));
    EXPECT_EQ(digest, ft::PlanDigest(ft::MakePlan(seq)));
    ++compared;
  }
  EXPECT_EQ(compared, 5);
}

TEST(Processes, DiscoveryServerConnectsProcessesWithoutMulticast) {
  // Both sides are clients of a `fastdds discovery` server; no multicast discovery at all.
  const std::string dir = ft::TempDir("discovery_server");
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  const std::string server = "127.0.0.1:" + std::to_string(port);
  ft::ChildProcess ds({"fastdds", "discovery", "-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)},
                      dir + "/server.log");
  std::string cfg = TalkerConfig(35, 10, 0.02, 1, "udpv4");
  cfg.replace(cfg.find("transports: [udpv4]}"), 20,
              "transports: [udpv4], discovery: {mode: server, server: \"" + server + "\", server_id: 0}}");
  ft::WriteFile(dir + "/talker.yaml", cfg);
  fr::ContextOptions o;
  o.dds.domain_id = 35;
  o.dds.shared_memory = false;
  o.dds.discovery = fr::DdsOptions::Discovery::kServer;
  o.dds.server = server;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "collector";
  Collector collector(co);
  ctx.Start();
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "30"}, dir + "/talker.log");
  ASSERT_TRUE(WaitFor([&] { return collector.Count() >= 10; }, 30))
      << "talker:\n" << talker.Output() << "\nserver:\n" << ds.Output();
  std::lock_guard<std::mutex> lock(collector.mutex);
  for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(ft::PlanDigest(*collector.got[i]), ft::PlanDigest(ft::MakePlan(i)));
  ctx.Stop();
}

TEST(Processes, SampleFromAnotherProcessCarriesThatProcesssWriterGuid) {
  const std::string dir = ft::TempDir("writer_guid");
  ft::WriteFile(dir + "/talker.yaml", TalkerConfig(51, 5, 0.01, 1, "shm, udpv4"));
  fr::ContextOptions o;
  o.dds.domain_id = 51;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "collector";
  fr::Component c(co);
  auto local_pub = c.create_publisher<FootstepPlan>("/test/plans", fr::QosProfile::Reliable(100));
  std::mutex mutex;
  std::vector<fr::MessageInfo> infos;
  auto sub = c.create_subscription<FootstepPlan>(
      "/test/plans", fr::QosProfile::Reliable(100),
      [&](const std::shared_ptr<const FootstepPlan>&, const fr::MessageInfo& i) {
        std::lock_guard<std::mutex> lock(mutex);
        infos.push_back(i);
      });
  ctx.Start();
  local_pub->Publish(std::make_shared<const FootstepPlan>());
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "30"}, dir + "/talker.log");
  ASSERT_TRUE(WaitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return infos.size() >= 6;
      },
      30))
      << talker.Output();
  std::lock_guard<std::mutex> lock(mutex);
  const auto own_prefix = ctx.dds()->guid_prefix_bytes();
  ASSERT_EQ(infos[0].publisher_guid, local_pub->guid());
  EXPECT_FALSE(infos[0].from_dds);
  const fr::Guid remote = infos[1].publisher_guid;
  EXPECT_NE(remote, local_pub->guid());
  EXPECT_FALSE(std::equal(own_prefix.begin(), own_prefix.end(), remote.begin()))
      << "the remote writer has this process's prefix: " << fr::GuidToString(remote);
  for (std::size_t k = 1; k < infos.size(); ++k) {
    EXPECT_TRUE(infos[k].from_dds) << k;
    EXPECT_EQ(infos[k].publisher_guid, remote) << "one writer sent every remote sample: " << k;
    EXPECT_GT(infos[k].source_timestamp_ns, 0);
    // The same host's CLOCK_REALTIME on both sides: received within a minute of sending.
    EXPECT_LT(std::abs(infos[k].reception_timestamp_ns - infos[k].source_timestamp_ns), 60 * fr::kNsPerSecond);
  }
  ctx.Stop();
}

namespace {

std::string LatchedTalkerConfig(int domain, int seq) {
  return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [shm, udpv4]}}
  - node_container:
      name: camera_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::LatchedTalker
          name: latched
          param:
            - {{name: seq, value: {}}}
)",
                     domain, seq);
}

}  // namespace

TEST(Processes, LatchedSampleReachesAReaderInAnotherProcessStartedAfterThePublish) {
  const std::string dir = ft::TempDir("latched_remote");
  ft::WriteFile(dir + "/talker.yaml", LatchedTalkerConfig(52, 7));
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "60"}, dir + "/talker.log");
  // The sample is published in the talker's constructor; only then does this reader exist.
  ASSERT_TRUE(WaitFor([&] { return talker.Output().find("published latched plan 7") != std::string::npos; }, 30))
      << talker.Output();
  fr::ContextOptions o;
  o.dds.domain_id = 52;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "late_reader";
  fr::Component c(co);
  std::mutex mutex;
  std::vector<std::shared_ptr<const FootstepPlan>> got;
  auto sub = c.create_subscription<FootstepPlan>("/test/latched", fr::QosProfile::Latched(),
                                                 [&](const std::shared_ptr<const FootstepPlan>& p) {
                                                   std::lock_guard<std::mutex> lock(mutex);
                                                   got.push_back(p);
                                                 });
  ctx.Start();
  ASSERT_TRUE(WaitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return !got.empty();
      },
      30))
      << talker.Output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a second copy would show by now
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(ft::PlanDigest(*got[0]), ft::PlanDigest(ft::MakePlan(7)));
  ctx.Stop();
}

TEST(Processes, TopicEchoPrintsALatchedSamplePublishedBeforeItStarted) {
  const std::string dir = ft::TempDir("latched_echo");
  ft::WriteFile(dir + "/talker.yaml", LatchedTalkerConfig(53, 9));
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "60"}, dir + "/talker.log");
  ASSERT_TRUE(WaitFor([&] { return talker.Output().find("published latched plan 9") != std::string::npos; }, 30))
      << talker.Output();
  ft::ChildProcess echo({kFootfall, "topic", "echo", "/test/latched", "--domain", "53", "--count", "1", "--wait", "20",
                         "--timeout", "20"},
                        dir + "/echo.log");
  ASSERT_TRUE(echo.Wait(45)) << echo.Output();
  EXPECT_EQ(echo.exit_code(), 0) << echo.Output() << "\ntalker:\n" << talker.Output();
  EXPECT_NE(echo.Output().find("request_seq: 9"), std::string::npos) << echo.Output();
}

namespace {

/// An inline subscriber on /test/plans that checks where its callback runs, while its
/// strand is kept busy with tasks of its own.
class StrandProbe : public fr::Component {
 public:
  explicit StrandProbe(const fr::ComponentOptions& o) : Component(o) {
    sub = create_subscription<FootstepPlan>(
        "/test/plans", fr::QosProfile::Reliable(100),
        [this](const std::shared_ptr<const FootstepPlan>&) {
          if (fr::Strand::Current() != strand_.get()) off_strand++;
          if (busy.load()) overlaps++;
          calls++;
        },
        {fr::Delivery::kInline});
  }
  /// Keeps a chain of 1 ms strand tasks going until `stop`.
  void KeepBusy() {
    Post([this] {
      busy = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      busy = false;
      if (!stop.load()) KeepBusy();
    });
  }
  std::atomic<bool> busy{false}, stop{false};
  std::atomic<int> calls{0}, off_strand{0}, overlaps{0};
  std::shared_ptr<fr::Subscription<FootstepPlan>> sub;
};

}  // namespace

TEST(Processes, InlineSubscriptionFedFromAnotherProcessRunsOnItsStrand) {
  const std::string dir = ft::TempDir("inline_dds");
  ft::WriteFile(dir + "/talker.yaml", TalkerConfig(54, 20, 0.01, 1, "shm, udpv4"));
  fr::ContextOptions o;
  o.dds.domain_id = 54;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "probe";
  StrandProbe probe(co);
  ctx.Start();
  probe.KeepBusy();
  ft::ChildProcess talker({kFootfall, "run", dir + "/talker.yaml", "--duration", "30"}, dir + "/talker.log");
  ASSERT_TRUE(WaitFor([&] { return probe.calls.load() >= 20; }, 30)) << talker.Output();
  probe.stop = true;
  EXPECT_EQ(probe.off_strand.load(), 0) << "callbacks ran off the component's strand (a DDS listener thread)";
  EXPECT_EQ(probe.overlaps.load(), 0) << "callbacks overlapped a task of the component's own strand";
  ctx.Stop();
}
