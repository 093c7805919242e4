// The round trip of issue 12: a lock-step scenario run recorded with `footfall scenario
// --record`, played into the mapper and planner of launch_configs/replay.yaml with
// `footfall bag play --lockstep`, gives the same maps and plans, byte for byte (but for the
// two wall-clock durations, replay_compare.hpp). The course is a short stepping-stones
// walk whose fourth stone is pulled mid-swing, so the plans include unsolicited revisions
// (the planner's map-driven path) as well as answers to requests. No DDS anywhere.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "footfall/bag/bag_info.hpp"
#include "footfall/bag/lockstep_player.hpp"
#include "footfall/bag/lockstep_recorder.hpp"
#include "footfall/bag/mcap_reader.hpp"
#include "footfall/bag/mcap_writer.hpp"
#include "footfall/bag/replay_compare.hpp"
#include "footfall/bag/typed_cdr.hpp"
#include "npm_scratch.hpp"

namespace fb = footfall::bag;
namespace ft = footfall::test;

namespace {

const std::string kFootfall = std::string(FOOTFALL_BINARY_DIR) + "/bin/footfall";
const std::string kReplayGraph = std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/replay.yaml";

// moving_stone.yaml's first five stones, then the goal platform: about 8 s simulated.
const char* kCourse = R"(name: short_moving_stone
description: five stones, s4 pulled 8 cm forward early in the swing onto it
seed: 3
time_limit_s: 16
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0.0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.3,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s2, center: [0.6, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s3, center: [0.9,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s4, center: [1.2, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s5, center: [1.5,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: goal, center: [2.1, 0.0, 0.05], size: [0.7, 0.7, 0.1]}
events:
  - {when: {step: 4, phase: swing, fraction: 0.3}, move: s4, by: [0.08, 0.0, 0.0], over_s: 0.1}
goal: {x: 1.9}
)";

struct Sample {
  std::uint64_t log_time;
  fb::RawSample bytes;
};

// Every sample of the named topics, in file order.
std::map<std::string, std::vector<Sample>> ReadTopics(const std::string& path, const std::vector<std::string>& topics) {
  fb::McapReader reader(path);
  EXPECT_TRUE(reader.ReadSummary()) << path << ": " << reader.summary_problem();
  std::map<std::string, std::vector<Sample>> out;
  reader.Scan([&](const fb::mcap::Channel& c, const fb::mcap::MessageView& m) {
    if (std::find(topics.begin(), topics.end(), c.topic) == topics.end()) return;
    out[c.topic].push_back({m.log_time, fb::RawSample(m.data, m.data + m.size)});
  });
  return out;
}

std::string ChannelPublisher(const std::string& path, const std::string& topic) {
  fb::McapReader reader(path);
  reader.ReadSummary();
  for (const auto& [id, c] : reader.channels())
    if (c.topic == topic) {
      auto it = c.metadata.find(fb::kPublisherMetadataKey);
      return it == c.metadata.end() ? "(none)" : it->second;
    }
  return "(no channel)";
}

}  // namespace

TEST(LockstepReplay, RecordedRunReplaysToTheSameMapsAndPlans) {
  const std::string dir = ft::TempDir("lockstep_replay");
  const std::string course = dir + "/short_moving_stone.yaml";
  ft::WriteFile(course, kCourse);
  const std::string recorded = dir + "/run.mcap", replayed = dir + "/replayed.mcap";

  // 1. The run, in lock step, recorded from inside its process.
  {
    ft::ChildProcess run({kFootfall, "scenario", course, "--record", recorded}, dir + "/scenario.log");
    ASSERT_TRUE(run.Wait(240)) << run.Output();
    ASSERT_EQ(run.exit_code(), 0) << run.Output();  // the course is walked
    ASSERT_NE(run.Output().find("in process, lock step"), std::string::npos) << run.Output();
  }
  EXPECT_EQ(ChannelPublisher(recorded, "/terrain/map"), "terrain_mapper");
  EXPECT_EQ(ChannelPublisher(recorded, "/planning/footsteps"), "footstep_planner");
  EXPECT_EQ(ChannelPublisher(recorded, "/planning/request"), "");  // the controller, from the robot's step
  EXPECT_EQ(ChannelPublisher(recorded, "/vio/pose"), "vio");

  // 2. Played into the mapper and planner alone, in lock step, their outputs recorded.
  {
    ft::ChildProcess play({kFootfall, "bag", "play", recorded, "--lockstep", "--graph", kReplayGraph, "--arg",
                           "floor_policy:=forbid_lowest", "-o", replayed, "--expect-identical"},
                          dir + "/play.log");
    ASSERT_TRUE(play.Wait(240)) << play.Output();
    EXPECT_EQ(play.exit_code(), 0) << play.Output();
    EXPECT_NE(play.Output().find("/planning/footsteps"), std::string::npos) << play.Output();
  }

  // 3. Compared here, from the two files, not trusting the player's own comparison.
  const std::vector<std::string> topics = {"/terrain/map", "/planning/footsteps"};
  auto before = ReadTopics(recorded, topics);
  auto after = ReadTopics(replayed, topics);
  const std::map<std::string, std::string> types = {{"/terrain/map", "footfall::msg::dds_::TerrainMap_"},
                                                    {"/planning/footsteps", "footfall::msg::dds_::FootstepPlan_"}};
  for (const auto& topic : topics) {
    const auto& a = before[topic];
    const auto& b = after[topic];
    ASSERT_EQ(a.size(), b.size()) << topic;
    std::size_t raw_equal = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].log_time, b[i].log_time) << topic << " sample " << i << ": published at another simulated time";
      const fb::RawSample ma = fb::MaskWallClockFields(types.at(topic), a[i].bytes.data(), a[i].bytes.size());
      const fb::RawSample mb = fb::MaskWallClockFields(types.at(topic), b[i].bytes.data(), b[i].bytes.size());
      EXPECT_EQ(fb::FirstDifference(ma, mb), -1) << topic << " sample " << i << " differs";
      EXPECT_EQ(ma.size(), a[i].bytes.size()) << "masking changes only the field's value, not the layout";
      raw_equal += a[i].bytes == b[i].bytes;
    }
    // The wall-clock durations do differ between runs: the exclusion is needed, and only
    // they were excluded (everything else was compared above with them zeroed).
    EXPECT_LT(raw_equal, a.size()) << topic;
  }

  // The run did what makes the comparison worth something: maps with regions, plans with
  // steps, and the planner's unasked revisions after the stone moved.
  std::size_t regions = 0, steps = 0, revisions = 0;
  for (const auto& s : before["/terrain/map"]) {
    footfall::msg::TerrainMap m;
    ASSERT_TRUE(fb::FromCdr(s.bytes.data(), s.bytes.size(), &m));
    regions += m.regions().size();
  }
  for (const auto& s : before["/planning/footsteps"]) {
    footfall::msg::FootstepPlan p;
    ASSERT_TRUE(fb::FromCdr(s.bytes.data(), s.bytes.size(), &p));
    steps += p.steps().size();
    revisions += p.unsolicited();
  }
  EXPECT_GT(before["/terrain/map"].size(), 100u);
  EXPECT_GT(regions, before["/terrain/map"].size());
  EXPECT_GT(before["/planning/footsteps"].size(), 5u);
  EXPECT_GT(steps, 10u);
  EXPECT_GE(revisions, 1u);

  // The recording names each channel's publisher, one channel per (topic, component).
  const fb::BagInfo info = fb::ReadBagInfo(recorded);
  std::size_t diagnostics_channels = 0;
  for (const auto& c : info.channels) {
    ASSERT_TRUE(c.publisher.has_value()) << c.topic;
    diagnostics_channels += c.topic == "/diagnostics";
  }
  EXPECT_GE(diagnostics_channels, 4u) << "every component publishes /diagnostics";
  EXPECT_EQ(info.start_ns, 0u) << "simulated time, from 0";
  EXPECT_NE(fb::FormatBagInfo(info).find("Published by: terrain_mapper"), std::string::npos);

  // An MCAP reader nobody here wrote takes the lock-step file (several channels per
  // topic, simulated log times) with every CRC: @mcap/core, when npm can install it.
  std::string why;
  const std::string npm = ft::NpmScratchFolder(std::string(FOOTFALL_BINARY_DIR) + "/bag_npm",
                                               {"@mcap/core@2", "@mcap/support@1", "@foxglove/crc", "@foxglove/ros2idl-parser",
                                                "@foxglove/rosmsg2-serialization"},
                                               &why);
  if (npm.empty()) {
    std::printf("note: @mcap/core not checked: %s\n", why.c_str());
  } else {
    std::filesystem::copy_file(std::string(FOOTFALL_SOURCE_DIR) + "/tests/bag/read_with_mcap_core.mjs", npm + "/read_with_mcap_core.mjs",
                               std::filesystem::copy_options::overwrite_existing);
    int code = 0;
    const std::string out = ft::Shell("cd '" + npm + "' && node read_with_mcap_core.mjs '" + recorded + "' 2>&1", &code);
    ASSERT_EQ(code, 0) << out.substr(0, 2000);
    const auto j = nlohmann::json::parse(out)[recorded];
    EXPECT_EQ(j["indexedMessages"], info.messages);
    EXPECT_EQ(j["statisticsMessages"], info.messages);
    EXPECT_EQ(j["channels"].size(), info.channels.size());
    EXPECT_TRUE(j["streamDone"].get<bool>());
    EXPECT_EQ(j["dataEndCrc"], j["dataCrc"]);
    EXPECT_EQ(j["decoded"]["/terrain/map"]["header"]["frame_id"], "base_level");
  }

  // 4. The comparison can fail: the same bag into a mapper that keeps the floor (the
  // recorded one forbade it) gives other maps, and the player says so.
  fb::LockstepPlayOptions o;
  o.graph_path = kReplayGraph;
  o.args["floor_policy"] = "steppable";
  const fb::LockstepPlayResult r = fb::PlayBagLockstep(recorded, o);
  ASSERT_TRUE(r.exact);
  bool map_differs = false;
  for (const auto& out : r.outputs)
    if (out.topic == "/terrain/map") map_differs = out.identical < out.recorded && !out.first_mismatch.empty();
  EXPECT_TRUE(map_differs) << fb::FormatLockstepResult(r);
}

TEST(LockstepReplay, AFullDiskStopsTheRecordingWithAReadableFileNotTheRun) {
  const std::string dir = ft::TempDir("lockstep_full");
  const std::string course = dir + "/short_moving_stone.yaml", bag = dir + "/cut.mcap";
  ft::WriteFile(course, kCourse);
  // A file size limit of 20000 blocks (about 10 MB in /bin/sh's 512-byte blocks): the
  // recording (about 128 MB) is cut after a second or so of the trial.
  ft::ChildProcess run({"/bin/sh", "-c", "ulimit -f 20000; exec '" + kFootfall + "' scenario '" + course + "' --record '" + bag + "'"},
                       dir + "/scenario.log");
  ASSERT_TRUE(run.Wait(240)) << run.Output();
  EXPECT_EQ(run.exit_code(), 0) << "the trial itself is walked: " << run.Output();
  EXPECT_NE(run.Output().find("STOPPED: cannot write"), std::string::npos) << run.Output();
  const fb::BagInfo info = fb::ReadBagInfo(bag);  // no throw: the file ends on a record boundary
  EXPECT_GT(info.messages, 100u);
  EXPECT_LT(info.end_ns, 7'000'000'000u) << "cut early";
}

TEST(LockstepReplay, ABagRecordedOverDdsNeedsItsInputsNamed) {
  const std::string dir = ft::TempDir("lockstep_dds_bag");
  const std::string path = dir + "/dds.mcap";
  {
    // As BagRecorder writes: no channel names its publishing component.
    fb::McapWriter w(path);
    const auto schema = w.AddSchema("rosgraph_msgs/msg/Clock", "ros2idl", "");
    const auto ch = w.AddChannel(schema, "/clock", "cdr");
    rosgraph_msgs::msg::Clock c;
    c.clock().sec(1);
    fb::RawSample cdr;
    ASSERT_TRUE(fb::ToCdr(c, &cdr));
    w.Write(ch, 0, 1, 1, cdr.data(), cdr.size());
    w.Close();
  }
  fb::LockstepPlayOptions o;
  o.graph_path = kReplayGraph;
  try {
    fb::PlayBagLockstep(path, o);
    FAIL() << "played a DDS-recorded bag without --topics";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not recorded in lock step"), std::string::npos) << e.what();
  }
  o.topics = {"/clock"};
  const auto r = fb::PlayBagLockstep(path, o);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.clock_steps, 1u);
  for (const auto& out : r.outputs) EXPECT_EQ(out.recorded, 0u) << out.topic << ": nothing to compare with";
}
