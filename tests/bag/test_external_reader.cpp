// The bags are read by an MCAP reader nobody here wrote: @mcap/core from the npm registry
// (with @mcap/support's zstd and lz4), and Foxglove's own ros2idl parser and CDR reader for
// the messages, installed into a scratch folder of the build tree.
// Skipped, with the reason, when node or npm is missing or the registry cannot be reached.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

#include "bag_test_files.hpp"
#include "npm_scratch.hpp"
#include "plan_fixture.hpp"
#include "footfall/bag/crc32.hpp"
#include "footfall/bag/mcap_reader.hpp"
#include "footfall/bag/ros2_conventions.hpp"
#include "footfall_msgs/types.hpp"

namespace fb = footfall::bag;
namespace ft = footfall::test;

namespace {

// The scratch folder with the reference client installed, or "" with *why set.
std::string McapCoreFolder(std::string* why) {
  const std::string dir = footfall::test::NpmScratchFolder(std::string(FOOTFALL_BINARY_DIR) + "/bag_npm",
                                                           {"@mcap/core@2", "@mcap/support@1", "@foxglove/crc", "@foxglove/ros2idl-parser", "@foxglove/rosmsg2-serialization"}, why);
  if (dir.empty()) return dir;
  std::filesystem::copy_file(std::string(FOOTFALL_SOURCE_DIR) + "/tests/bag/read_with_mcap_core.mjs", dir + "/read_with_mcap_core.mjs",
                             std::filesystem::copy_options::overwrite_existing);
  return dir;
}

}  // namespace

TEST(ExternalReader, McapCoreReadsOurFilesAndTheirCrcs) {
  std::string why;
  const std::string npm = McapCoreFolder(&why);
  if (npm.empty()) GTEST_SKIP() << why;

  const std::string dir = ft::TempBagDir("external");
  const auto messages = ft::MakeBagMessages(500);
  std::vector<std::string> files;
  for (auto c : {fb::Compression::kNone, fb::Compression::kZstd, fb::Compression::kLz4}) {
    if (!fb::CompressionAvailable(c)) continue;
    const std::string name = fb::CompressionName(c);
    files.push_back(dir + "/" + (name.empty() ? "none" : name) + ".mcap");
    fb::McapWriterOptions o;
    o.compression = c;
    o.chunk_size = 32 * 1024;
    ft::WriteBag(files.back(), messages, o);
  }
  // And one as the recorder writes it: a real FootstepPlan with its ros2idl schema.
  const std::string plan_file = dir + "/plan.mcap";
  std::string plan_schema;
  {
    fb::McapWriter w(plan_file);
    const std::string type = "footfall::msg::dds_::FootstepPlan_";
    plan_schema = fb::Ros2IdlSchema(footfall::runtime::IdlSchema::BuiltIn(), type);
    const auto s = w.AddSchema(fb::RosTypeName(type), "ros2idl", plan_schema);
    const auto ch = w.AddChannel(s, "/planning/footsteps", "cdr");
    footfall::msg::FootstepPlan plan = footfall::test::MakePlan(42);
    footfall::msg::dds_::FootstepPlan_PubSubType t;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(t.m_typeSize);
    ASSERT_TRUE(t.serialize(&plan, &payload));
    for (int i = 0; i < 10; ++i) w.Write(ch, i, 100 + i, 100 + i, payload.data, payload.length);
  }
  files.push_back(plan_file);

  std::string cmd = "cd '" + npm + "' && node read_with_mcap_core.mjs";
  for (const auto& f : files) cmd += " '" + f + "'";
  int code = 0;
  const std::string out = footfall::test::Shell(cmd + " 2>&1", &code);
  ASSERT_EQ(code, 0) << out;
  const auto json = nlohmann::json::parse(out);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const auto& r = json.at(f);
    fb::McapReader ours(f);
    ASSERT_TRUE(ours.ReadSummary());
    EXPECT_EQ(r.at("profile"), "ros2");
    EXPECT_EQ(r.at("streamDone"), true);
    EXPECT_EQ(r.at("orderedByLogTime"), true);
    EXPECT_EQ(r.at("chunkIndexes").get<std::size_t>(), ours.chunk_indexes().size());
    EXPECT_EQ(r.at("recordTypes").at("Chunk").get<std::size_t>(), ours.chunk_indexes().size());
    EXPECT_EQ(r.at("recordTypes").at("DataEnd"), 1);
    EXPECT_EQ(r.at("recordTypes").at("Footer"), 1);
    EXPECT_GT(r.at("recordTypes").at("MessageIndex").get<int>(), 0);
    EXPECT_GT(r.at("recordTypes").at("SummaryOffset").get<int>(), 0);
    EXPECT_EQ(r.at("dataEndCrc"), r.at("dataCrc"));  // the data section CRC, computed by @foxglove/crc
    ASSERT_EQ(r.at("channels").size(), ours.channels().size());
    for (const auto& c : r.at("channels")) {
      const auto& mine = ours.channels().at(c.at("id").get<std::uint16_t>());
      EXPECT_EQ(c.at("topic"), mine.topic);
      EXPECT_EQ(c.at("messageEncoding"), "cdr");
      EXPECT_EQ(c.at("schemaId").get<int>(), mine.schema_id);
    }
    ASSERT_EQ(r.at("schemas").size(), ours.schemas().size());
    for (const auto& s : r.at("schemas")) {
      const auto& mine = ours.schemas().at(s.at("id").get<std::uint16_t>());
      EXPECT_EQ(s.at("name"), mine.name);
      EXPECT_EQ(s.at("encoding"), "ros2idl");
      EXPECT_EQ(s.at("data"), mine.data);
    }
    const std::uint64_t total = ours.statistics()->message_count;
    EXPECT_EQ(r.at("indexedMessages").get<std::uint64_t>(), total);
    EXPECT_EQ(r.at("statisticsMessages").get<std::uint64_t>(), total);
    EXPECT_EQ(r.at("recordTypes").at("Message").get<std::uint64_t>(), total);
    for (const auto& [id, n] : ours.statistics()->channel_message_counts)
      EXPECT_EQ(r.at("counts").at(std::to_string(id)).get<std::uint64_t>(), n) << "channel " << id;
  }
  EXPECT_EQ(json.at(plan_file).at("schemas").at(0).at("name"), "footfall/msg/FootstepPlan");
  // Foxglove's decoder reads the plan's CDR with our schema: every field where it belongs.
  const auto& decoded = json.at(plan_file).at("decoded").at("/planning/footsteps");
  const auto want = footfall::test::MakePlan(42);
  EXPECT_EQ(decoded.at("header").at("frame_id"), "stance_foot");
  EXPECT_EQ(decoded.at("header").at("stamp").at("sec"), want.header().stamp().sec());
  EXPECT_EQ(decoded.at("request_seq"), 42);
  EXPECT_EQ(decoded.at("revision"), want.revision());
  EXPECT_EQ(decoded.at("reason"), want.reason());
  ASSERT_EQ(decoded.at("steps").size(), want.steps().size());
  EXPECT_DOUBLE_EQ(decoded.at("steps").back().at("pose").at("position").at("x").get<double>(),
                   want.steps().back().pose().position().x());
  EXPECT_DOUBLE_EQ(decoded.at("steps").back().at("safety_score").get<double>(), want.steps().back().safety_score());
  EXPECT_EQ(decoded.at("samples"), want.samples());
}
