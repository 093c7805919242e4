// DDS Security: how the ROS_SECURITY_* variables and a launch config's `security:` entry
// decide a participant's enclave (ResolveSecurity), the entry's validation, the in-process
// path staying zero copy with security on, and two processes with keys from
// scripts/make_security_keys.sh: the two hosts talk, an operator may read but not publish
// plans, and a participant without an identity of the keystore's CA sees and reaches
// nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "plan_fixture.hpp"
#include "security_keys.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;
using footfall::msg::FootstepPlan;

namespace {

const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";

bool WaitFor(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return pred();
}

// An enclave folder holding the six files by name (ResolveSecurity checks presence only;
// Fast DDS checks the contents, in the tests with real keys below).
std::string FakeKeystore(const std::string& enclave) {
  const std::string ks = ft::TempDir("fake_keystore");
  const std::string dir = ks + "/enclaves/" + enclave;
  std::filesystem::create_directories(dir);
  for (const char* f : fr::kEnclaveFiles) ft::WriteFile(dir + "/" + f, "x");
  return ks;
}

fr::SecurityConfig ConfigEntry(const std::string& enclave, const std::string& keystore = "") {
  fr::SecurityConfig c;
  c.present = true;
  c.enclave = enclave;
  c.keystore = keystore;
  c.where = "g.yaml:3:5";
  return c;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// ---- ResolveSecurity: the ROS 2 variables and the config entry ------------------------

TEST(DdsSecurityResolve, OffWithoutEntryOrVariable) {
  std::string warning = "stale";
  const auto s = fr::ResolveSecurity({}, "vision_host", {}, &warning);
  EXPECT_FALSE(s.enabled);
  EXPECT_TRUE(s.ParticipantProperties().empty());
  EXPECT_EQ(warning, "");
}

TEST(DdsSecurityResolve, ConfigEntryWithKeystoreFromTheEnvironment) {
  const std::string ks = FakeKeystore("vision_host");
  fr::SecurityEnvironment env;
  env.keystore = ks;
  const auto s = fr::ResolveSecurity(ConfigEntry("/vision_host"), "", env, nullptr);
  ASSERT_TRUE(s.enabled);
  EXPECT_EQ(s.enclave, "/vision_host");
  EXPECT_EQ(s.enclave_dir, ks + "/enclaves/vision_host");
  // The nine properties of Fast DDS's built-in plugins, files as file:// URIs.
  std::map<std::string, std::string> props;
  for (const auto& [k, v] : s.ParticipantProperties()) props[k] = v;
  EXPECT_EQ(props.size(), 9u);
  EXPECT_EQ(props["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(props["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(props["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(props["dds.sec.auth.builtin.PKI-DH.identity_certificate"], "file://" + ks + "/enclaves/vision_host/cert.pem");
  EXPECT_EQ(props["dds.sec.auth.builtin.PKI-DH.private_key"], "file://" + ks + "/enclaves/vision_host/key.pem");
  EXPECT_EQ(props["dds.sec.access.builtin.Access-Permissions.governance"],
            "file://" + ks + "/enclaves/vision_host/governance.p7s");
  EXPECT_EQ(props["dds.sec.access.builtin.Access-Permissions.permissions"],
            "file://" + ks + "/enclaves/vision_host/permissions.p7s");
}

TEST(DdsSecurityResolve, EnableVariableUsesTheOneContainerAsEnclave) {
  const std::string ks = FakeKeystore("motion_host");
  fr::SecurityEnvironment env;
  env.enable = "true";
  env.keystore = ks;
  const auto s = fr::ResolveSecurity({}, "motion_host", env, nullptr);
  ASSERT_TRUE(s.enabled);
  EXPECT_EQ(s.enclave, "/motion_host");
  // Two containers in one process: no enclave to guess.
  EXPECT_NE(ErrorOf([&] { fr::ResolveSecurity({}, "", env, nullptr); }).find("no enclave"), std::string::npos);
}

TEST(DdsSecurityResolve, OverrideVariableBeatsTheConfigAndConfigKeystoreBeatsTheVariable) {
  const std::string ks = FakeKeystore("operator");
  fr::SecurityEnvironment env;
  env.enclave_override = "operator";
  env.keystore = "/nonexistent";
  const auto s = fr::ResolveSecurity(ConfigEntry("/vision_host", ks), "vision_host", env, nullptr);
  ASSERT_TRUE(s.enabled);
  EXPECT_EQ(s.enclave, "/operator");
  EXPECT_EQ(s.enclave_dir, ks + "/enclaves/operator");
}

TEST(DdsSecurityResolve, MissingFilesFailUnderEnforceTheConfigsDefault) {
  const std::string ks = FakeKeystore("vision_host");
  std::filesystem::remove(ks + "/enclaves/vision_host/key.pem");
  std::filesystem::remove(ks + "/enclaves/vision_host/permissions.p7s");
  fr::SecurityEnvironment env;
  env.keystore = ks;
  const std::string e = ErrorOf([&] { fr::ResolveSecurity(ConfigEntry("/vision_host"), "", env, nullptr); });
  EXPECT_NE(e.find("DDS Security (g.yaml:3:5, strategy Enforce): enclave /vision_host: key.pem, permissions.p7s "
                   "missing or unreadable in " + ks + "/enclaves/vision_host"),
            std::string::npos)
      << e;
  const std::string none = ErrorOf([&] { fr::ResolveSecurity(ConfigEntry("/nobody"), "", env, nullptr); });
  EXPECT_NE(none.find("enclave /nobody: no folder " + ks + "/enclaves/nobody"), std::string::npos) << none;
}

TEST(DdsSecurityResolve, PermissiveRunsWithoutSecurityAndSaysSo) {
  fr::SecurityEnvironment env;
  env.keystore = ft::TempDir("empty_keystore");
  env.strategy = "Permissive";
  std::string warning;
  const auto s = fr::ResolveSecurity(ConfigEntry("/vision_host"), "", env, &warning);
  EXPECT_FALSE(s.enabled);
  EXPECT_NE(warning.find("strategy Permissive): enclave /vision_host: no folder"), std::string::npos) << warning;
  EXPECT_NE(warning.find("running WITHOUT security"), std::string::npos) << warning;
  // ROS 2's default without a config entry is Permissive too.
  env.strategy.reset();
  env.enable = "true";
  EXPECT_FALSE(fr::ResolveSecurity({}, "vision_host", env, &warning).enabled);
  EXPECT_NE(warning.find("strategy Permissive"), std::string::npos) << warning;
}

TEST(DdsSecurityResolve, EnableFalseTurnsAConfigOffWithAWarning) {
  fr::SecurityEnvironment env;
  env.enable = "false";
  std::string warning;
  EXPECT_FALSE(fr::ResolveSecurity(ConfigEntry("/vision_host"), "", env, &warning).enabled);
  EXPECT_EQ(warning, "ROS_SECURITY_ENABLE=false: running WITHOUT DDS Security although g.yaml:3:5 asks for it");
}

TEST(DdsSecurityResolve, BadVariablesAndNamesAreRefused) {
  fr::SecurityEnvironment env;
  env.enable = "1";
  EXPECT_EQ(ErrorOf([&] { fr::ResolveSecurity({}, "", env, nullptr); }), "ROS_SECURITY_ENABLE='1' must be true or false");
  env.enable = "true";
  env.strategy = "enforce";
  EXPECT_EQ(ErrorOf([&] { fr::ResolveSecurity({}, "", env, nullptr); }),
            "ROS_SECURITY_STRATEGY='enforce' must be Enforce or Permissive");
  env.strategy.reset();
  EXPECT_NE(ErrorOf([&] { fr::ResolveSecurity({}, "vision_host", env, nullptr); }).find("no keystore: set ROS_SECURITY_KEYSTORE"),
            std::string::npos);
  EXPECT_EQ(fr::NormalizeEnclaveName("vision_host"), "/vision_host");
  EXPECT_EQ(fr::NormalizeEnclaveName("/robots/motion_host"), "/robots/motion_host");
  for (const char* bad : {"", "/", "a//b", "/a/", "../private", "a b"})
    EXPECT_THROW(fr::NormalizeEnclaveName(bad), fr::SecurityError) << bad;
}

// ---- the launch config's security entry ----------------------------------------------

namespace {

std::string Graph(const std::string& security_entry) {
  return "launch:\n  - dds: {domain_id: 0}\n" + security_entry +
         "  - node_container:\n      name: host\n      composable_node:\n"
         "        - {pkg: footfall_test_components, plugin: footfall::test::PlanTalker, name: talker}\n";
}

std::string ParseError(const std::string& text, const std::string& file = "g.yaml") {
  return ErrorOf([&] { fr::ParseLaunchConfig(text, file); });
}

}  // namespace

TEST(LaunchConfigSecurity, EntryNamesTheEnclaveAndAKeystoreBesideTheFile) {
  const std::string dir = ft::TempDir("security_entry");
  std::filesystem::create_directories(dir + "/keys");
  const auto cfg = fr::ParseLaunchConfig(Graph("  - security: {enclave: vision_host, keystore: keys}\n"), dir + "/g.yaml");
  EXPECT_TRUE(cfg.security.present);
  EXPECT_EQ(cfg.security.enclave, "/vision_host");
  EXPECT_EQ(cfg.security.keystore, dir + "/keys");
  EXPECT_EQ(cfg.security.where, dir + "/g.yaml:3:15");
  EXPECT_FALSE(cfg.dds.security.enabled);  // the Graph resolves it with the environment
  EXPECT_FALSE(fr::ParseLaunchConfig(Graph(""), "g.yaml").security.present);
}

TEST(LaunchConfigSecurity, MistakesNameFileLineColumnAndKey) {
  EXPECT_EQ(ParseError(Graph("  - security: {enclave: /a, keystor: x}\n")),
            "g.yaml:3:29: launch[1].security.keystor: unknown key (allowed: enclave, keystore)");
  EXPECT_EQ(ParseError(Graph("  - security: {keystore: /tmp}\n")), "g.yaml:3:15: launch[1].security.enclave: is required");
  EXPECT_NE(ParseError(Graph("  - security: {enclave: ../private}\n"))
                .find("g.yaml:3:25: launch[1].security.enclave: enclave name '../private': '.' is not allowed"),
            std::string::npos);
  EXPECT_NE(ParseError(Graph("  - security: {enclave: /a, keystore: /nonexistent/keys}\n"))
                .find("g.yaml:3:39: launch[1].security.keystore: '/nonexistent/keys' is not a folder"),
            std::string::npos);
  EXPECT_EQ(ParseError(Graph("  - security: {enclave: /a, keystore: ''}\n")),
            "g.yaml:3:39: launch[1].security.keystore: must not be empty (leave it out to use ROS_SECURITY_KEYSTORE)");
  EXPECT_EQ(ParseError(Graph("  - security: [vision_host]\n")), "g.yaml:3:15: launch[1].security: must be a mapping");
  EXPECT_EQ(ParseError(Graph("  - security: {enclave: /a}\n  - security: {enclave: /b}\n")),
            "g.yaml:4:5: launch[2].security: a second security entry (the first is at g.yaml:3:5)");
}

// ---- with real keys ---------------------------------------------------------------------

class SecuredDds : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    keystore_ = ft::MakeKeystore("dds_security", &log_);
    foreign_keystore_ = ft::MakeKeystore("dds_security_foreign", &log_);
  }
  void SetUp() override {
    ASSERT_FALSE(keystore_.empty()) << "make_security_keys.sh failed:\n" << log_;
    ASSERT_FALSE(foreign_keystore_.empty()) << "make_security_keys.sh failed:\n" << log_;
  }
  static fr::ContextOptions Options(int domain, const fr::DdsSecurity& security) {
    fr::ContextOptions o;
    o.dds.domain_id = domain;
    o.dds.shared_memory = false;
    o.dds.security = security;
    return o;
  }
  static std::string keystore_, foreign_keystore_, log_;
};
std::string SecuredDds::keystore_, SecuredDds::foreign_keystore_, SecuredDds::log_;

TEST_F(SecuredDds, InProcessDeliveryStaysZeroCopyAndNeverReachesDds) {
  // The vision host's own map topic: the mapper publishes it, the planner beside it reads it.
  fr::Context ctx(Options(61, ft::Enclave(keystore_, "vision_host")));
  ASSERT_NE(ctx.dds(), nullptr);
  std::shared_ptr<const footfall::msg::TerrainMap> got;
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "mapper_and_planner";
  fr::Component host(co);
  auto pub = host.create_publisher<footfall::msg::TerrainMap>("/terrain/map", fr::QosProfile::Reliable(1));
  fr::SubscriptionOptions inline_delivery;
  inline_delivery.delivery = fr::Delivery::kInline;
  auto sub = host.create_subscription<footfall::msg::TerrainMap>(
      "/terrain/map", fr::QosProfile::Reliable(1), [&](const std::shared_ptr<const footfall::msg::TerrainMap>& m) { got = m; },
      inline_delivery);
  auto map = std::make_shared<footfall::msg::TerrainMap>();
  map->header().frame_id("secured");
  const footfall::msg::TerrainMap* sent = map.get();
  pub->Publish(std::move(map));
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got.get(), sent);  // the publisher's object itself: nothing serialised or encrypted
  const auto info = ctx.Topics();
  const auto it = std::find_if(info.begin(), info.end(), [](const fr::TopicInfo& t) { return t.name == "/terrain/map"; });
  ASSERT_NE(it, info.end());
  EXPECT_EQ(it->counters.sent_to_dds, 0u);
}

TEST_F(SecuredDds, OperatorMayReadPlansButNotPublishThem) {
  fr::DdsOptions o;
  o.domain_id = 71;  // the bag tests use 61-66
  o.shared_memory = false;
  o.security = ft::Enclave(keystore_, "operator");
  fr::DdsParticipant operator_participant(o);
  const auto type = [] { return new fr::MessageTraits<FootstepPlan>::PubSubType(); };
  const std::string e = ErrorOf([&] {
    operator_participant.CreateWriter("/planning/footsteps", fr::MessageTraits<FootstepPlan>::kDdsTypeName, type,
                                      fr::QosProfile::Reliable(4));
  });
  EXPECT_NE(e.find("cannot create DDS writer on '/planning/footsteps'"), std::string::npos) << e;
  EXPECT_NE(e.find("enclave /operator"), std::string::npos) << e;
  EXPECT_NE(e.find("is publishing to it permitted?"), std::string::npos) << e;
  // Reading is what the operator is for.
  EXPECT_NO_THROW(operator_participant.CreateReader(
      "/planning/footsteps", fr::MessageTraits<FootstepPlan>::kDdsTypeName, type, fr::QosProfile::Reliable(4),
      [] { return std::make_shared<FootstepPlan>(); }, [](std::shared_ptr<void>, const fr::MessageInfo&) {}));
}

namespace {

std::string SecuredTalker(int domain, int count, const std::string& keystore) {
  return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [udpv4]}}
  - security: {{enclave: /vision_host, keystore: {}}}
  - node_container:
      name: vision_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param:
            - {{name: topic, value: /planning/footsteps}}
            - {{name: count, value: {}}}
            - {{name: period_s, value: 0.05}}
            - {{name: wait_for_subscribers, value: 1}}
)",
                     domain, keystore, count);
}

std::string SecuredListener(int domain, const std::string& out_file) {
  // No keystore in the file: ROS_SECURITY_KEYSTORE gives it, as on a ROS 2 machine.
  return fmt::format(R"(launch:
  - dds: {{domain_id: {}, transports: [udpv4]}}
  - security: {{enclave: /motion_host}}
  - node_container:
      name: motion_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
          param:
            - {{name: topic, value: /planning/footsteps}}
            - {{name: out_file, value: "{}"}}
)",
                     domain, out_file);
}

std::vector<std::string> Lines(const std::string& file) {
  std::vector<std::string> v;
  std::stringstream ss(ft::ReadFile(file));
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

}  // namespace

TEST_F(SecuredDds, TwoHostsTalkAndOutsidersSeeAndReachNothing) {
  constexpr int kDomain = 72, kPlans = 60;
  const std::string dir = ft::TempDir("secured_hosts");
  const std::string out_file = dir + "/received.txt";
  ft::WriteFile(dir + "/vision.yaml", SecuredTalker(kDomain, kPlans, keystore_));
  ft::WriteFile(dir + "/motion.yaml", SecuredListener(kDomain, out_file));

  // The outsiders join first, so they are there for the whole exchange: one with no
  // identity, one with a valid-looking identity of another CA. Each publishes a plan that
  // the listener must never write down, and looks at the domain.
  const auto type = [] { return new fr::MessageTraits<FootstepPlan>::PubSubType(); };
  const FootstepPlan rogue_plan = ft::MakePlan(999);
  struct Outsider {
    std::unique_ptr<fr::DdsParticipant> participant;
    std::unique_ptr<fr::DdsWriter> writer;
    std::unique_ptr<fr::DdsInspector> inspector;
  };
  std::vector<Outsider> outsiders;
  for (const fr::DdsSecurity& s : {fr::DdsSecurity{}, ft::Enclave(foreign_keystore_, "vision_host")}) {
    fr::DdsOptions o;
    o.domain_id = kDomain;
    o.shared_memory = false;
    o.security = s;
    Outsider out;
    out.participant = std::make_unique<fr::DdsParticipant>(o);
    out.writer = out.participant->CreateWriter("/planning/footsteps", fr::MessageTraits<FootstepPlan>::kDdsTypeName, type,
                                               fr::QosProfile::Reliable(4));
    out.inspector = std::make_unique<fr::DdsInspector>(o);
    outsiders.push_back(std::move(out));
  }
  const std::string env = "ROS_SECURITY_KEYSTORE=" + keystore_;
  ft::ChildProcess motion({"env", env, kFootfall, "run", dir + "/motion.yaml", "--duration", "60"}, dir + "/motion.log");
  ft::ChildProcess vision({"env", "-u", "ROS_SECURITY_KEYSTORE", kFootfall, "run", dir + "/vision.yaml", "--duration", "60"},
                          dir + "/vision.log");
  std::atomic<bool> stop{false};
  std::thread rogue([&] {
    while (!stop) {
      for (auto& o : outsiders) o.writer->Write(&rogue_plan);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const bool all = WaitFor([&] { return Lines(out_file).size() >= static_cast<std::size_t>(kPlans); }, 45);
  stop = true;
  rogue.join();
  const std::string logs = "\nvision:\n" + vision.Output() + "\nmotion:\n" + motion.Output();
  ASSERT_TRUE(all) << "received " << Lines(out_file).size() << logs;
  const auto got = Lines(out_file);
  EXPECT_EQ(std::count(got.begin(), got.end(), ft::PlanDigest(rogue_plan)), 0) << "an outsider's plan got through";
  EXPECT_EQ(got.size(), static_cast<std::size_t>(kPlans)) << logs;
  for (std::uint32_t i = 0; i < kPlans && i < got.size(); ++i)
    EXPECT_EQ(got[i], ft::PlanDigest(ft::MakePlan(i))) << "plan " << i;
  EXPECT_NE(motion.Output().find("DDS Security on: enclave /motion_host (" + keystore_ + "/enclaves/motion_host)"),
            std::string::npos)
      << logs;
  for (std::size_t k = 0; k < outsiders.size(); ++k) {
    SCOPED_TRACE(k == 0 ? "no identity" : "identity of another CA");
    EXPECT_EQ(outsiders[k].writer->remote_readers(), 0);  // the listener never matched it
    for (const auto& t : outsiders[k].inspector->Topics())
      for (const auto& e : t.endpoints)  // its own writer is all it may see
        EXPECT_EQ(e.participant_guid, outsiders[k].participant->guid_prefix()) << t.dds_name;
  }
}

TEST_F(SecuredDds, OperatorInspectsASecuredGraphWithFootfallTopic) {
  constexpr int kDomain = 73;
  const std::string dir = ft::TempDir("secured_inspect");
  ft::WriteFile(dir + "/vision.yaml", SecuredTalker(kDomain, 100000, keystore_));
  ft::ChildProcess vision({kFootfall, "run", dir + "/vision.yaml", "--duration", "60"}, dir + "/vision.log");
  // The talker waits for a subscriber: the operator's echo is one.
  ft::ChildProcess echo({kFootfall, "topic", "echo", "/planning/footsteps", "--domain", std::to_string(kDomain), "--enclave",
                         "operator", "--keystore", keystore_, "--count", "2", "--wait", "30", "--timeout", "40"},
                        dir + "/echo.log");
  ASSERT_TRUE(echo.Wait(50)) << echo.Output();
  EXPECT_EQ(echo.exit_code(), 0) << echo.Output() << "\nvision:\n" << vision.Output();
  EXPECT_NE(echo.Output().find("frame_id: 'stance_foot'"), std::string::npos) << echo.Output();
  // Without an identity the same command sees no publisher at all.
  ft::ChildProcess plain({kFootfall, "topic", "echo", "/planning/footsteps", "--domain", std::to_string(kDomain), "--wait",
                          "3", "--count", "1"},
                         dir + "/plain.log");
  ASSERT_TRUE(plain.Wait(20)) << plain.Output();
  EXPECT_EQ(plain.exit_code(), 1) << plain.Output();
  EXPECT_NE(plain.Output().find("no publisher of '/planning/footsteps' seen"), std::string::npos) << plain.Output();
}

TEST_F(SecuredDds, EnforceStartsNothingWhenTheEnclaveIsMissing) {
  const std::string dir = ft::TempDir("secured_enforce");
  ft::WriteFile(dir + "/motion.yaml", SecuredListener(65, dir + "/received.txt"));
  ft::ChildProcess run({"env", "ROS_SECURITY_KEYSTORE=" + foreign_keystore_ + "/nonexistent", kFootfall, "run",
                        dir + "/motion.yaml", "--duration", "5"},
                       dir + "/run.log");
  ASSERT_TRUE(run.Wait(20)) << run.Output();
  EXPECT_EQ(run.exit_code(), 2) << run.Output();
  EXPECT_NE(run.Output().find("DDS Security (" + dir + "/motion.yaml:3:15, strategy Enforce): enclave /motion_host: no folder"),
            std::string::npos)
      << run.Output();
  EXPECT_NE(run.Output().find("nothing was started."), std::string::npos) << run.Output();
}
