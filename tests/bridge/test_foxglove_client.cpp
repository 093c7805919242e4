// `footfall bridge` spoken to by a client nobody here wrote: @foxglove/ws-protocol's
// FoxgloveClient from the npm registry (with Foxglove's ros2idl parser and CDR reader),
// installed into a scratch folder of the build tree. It lists the channels with their
// schemas, subscribes to /planning/footsteps and receives a plan whose bytes decode to what
// was published. Skipped, with the reason, where node or npm is missing or the registry
// cannot be reached. DDS domain 67.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "footfall/bridge/dds_bridge.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall_msgs/types.hpp"
#include "plan_fixture.hpp"

namespace fr = footfall::runtime;
namespace fb = footfall::bridge;

namespace {

std::string Shell(const std::string& cmd, int* code) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    *code = -1;
    return out;
  }
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// The scratch folder with the client installed, or "" with *why set.
std::string ClientFolder(std::string* why) {
  int code = 0;
  Shell("command -v node >/dev/null && command -v npm >/dev/null", &code);
  if (code != 0) {
    *why = "node or npm is not installed (Debian: apt-get install nodejs npm)";
    return "";
  }
  const std::string dir = std::string(FOOTFALL_BINARY_DIR) + "/bridge_npm";
  if (!std::filesystem::exists(dir + "/node_modules/@foxglove/ws-protocol/package.json") ||
      !std::filesystem::exists(dir + "/node_modules/ws/package.json") ||
      !std::filesystem::exists(dir + "/node_modules/@foxglove/rosmsg2-serialization/package.json")) {
    std::filesystem::create_directories(dir);
    const std::string log = Shell("cd '" + dir + "' && (test -f package.json || npm init -y >/dev/null) && " +
                                      "timeout 240 npm install --no-audit --no-fund --loglevel=error " +
                                      "@foxglove/ws-protocol@0.8 ws@8 @foxglove/ros2idl-parser @foxglove/rosmsg2-serialization 2>&1",
                                  &code);
    if (code != 0) {
      *why = "npm could not install @foxglove/ws-protocol (registry unreachable?): " + log.substr(0, 500);
      return "";
    }
  }
  std::filesystem::copy_file(std::string(FOOTFALL_SOURCE_DIR) + "/tests/bridge/foxglove_client.mjs", dir + "/foxglove_client.mjs",
                             std::filesystem::copy_options::overwrite_existing);
  return dir;
}

class Planner : public fr::Component {
 public:
  explicit Planner(const fr::ComponentOptions& o) : Component(o) {
    plans = create_publisher<footfall::msg::FootstepPlan>("/planning/footsteps", fr::QosProfile::Reliable(10));
  }
  std::shared_ptr<fr::Publisher<footfall::msg::FootstepPlan>> plans;
};

}  // namespace

TEST(FoxgloveClient, ListsChannelsSubscribesAndDecodesAPlan) {
  std::string why;
  const std::string npm = ClientFolder(&why);
  if (npm.empty()) GTEST_SKIP() << why;

  fr::ContextOptions co;
  co.dds.domain_id = 67;
  fr::Context ctx(co);
  fr::ComponentOptions po;
  po.context = &ctx;
  po.name = "planner";
  Planner planner(po);
  ctx.Start();

  fb::DdsBridgeOptions bo;
  bo.dds.domain_id = 67;
  bo.server.address = "127.0.0.1";
  bo.server.port = 0;
  fb::DdsBridge bridge(bo);

  // The same plan over and over, until the client has one (it connects, discovers and
  // subscribes in its own time).
  const footfall::msg::FootstepPlan plan = footfall::test::MakePlan(42);
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    while (!done) {
      planner.plans->Publish(plan);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  int code = 0;
  const std::string out = Shell("cd '" + npm + "' && node foxglove_client.mjs ws://127.0.0.1:" + std::to_string(bridge.port()) +
                                    " /planning/footsteps 2>&1",
                                &code);
  done = true;
  publisher.join();
  ASSERT_EQ(code, 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["serverInfo"]["capabilities"], nlohmann::json::array()) << "no client publishing unless asked for";
  bool found = false;
  for (const auto& c : j["channels"]) {
    if (c["topic"] != "/planning/footsteps") continue;
    found = true;
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaName"], "footfall/msg/FootstepPlan");
    EXPECT_EQ(c["schemaEncoding"], "ros2idl");
    EXPECT_GT(c["schemaLength"].get<int>(), 100);
  }
  EXPECT_TRUE(found) << out;

  // The bytes are the CDR of the plan (encapsulation header included), and Foxglove's
  // reader decodes them to its fields.
  footfall::msg::dds_::FootstepPlan_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(const_cast<footfall::msg::FootstepPlan*>(&plan), &payload));
  std::string hex;
  for (std::uint32_t i = 0; i < payload.length; ++i) hex += fmt::format("{:02x}", payload.data[i]);
  EXPECT_EQ(j["hex"], hex);
  const auto& d = j["decoded"];
  EXPECT_EQ(d["request_seq"], 42);
  EXPECT_EQ(d["reason"], "plan 42");
  EXPECT_EQ(d["header"]["frame_id"], "stance_foot");
  EXPECT_EQ(d["steps"].size(), plan.steps().size());
}
