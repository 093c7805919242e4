// Recording a live graph over DDS and playing it back: the same bytes reach a subscriber;
// a recorder killed with SIGKILL leaves a file that `bag info`, `bag play` and
// `bag recover` still read; `footfall bag info` names the record and offset of damage.
// Each test has its own DDS domain (61-66).
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "bag_test_files.hpp"
#include "child_process.hpp"
#include "footfall/bag/bag_info.hpp"
#include "footfall/bag/bag_player.hpp"
#include "footfall/bag/bag_recorder.hpp"
#include "footfall/bag/bag_recover.hpp"
#include "footfall/bag/mcap_reader.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "plan_fixture.hpp"

namespace fb = footfall::bag;
namespace fr = footfall::runtime;
namespace ft = footfall::test;
using footfall::msg::FootstepPlan;

namespace {

const std::string kFootfall = std::string(FOOTFALL_BINARY_DIR) + "/bin/footfall";

bool WaitFor(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return pred();
}

fr::ContextOptions OnDomain(int domain) {
  fr::ContextOptions o;
  o.dds.domain_id = domain;
  return o;
}

fr::ComponentOptions Named(fr::Context* ctx, const std::string& name) {
  fr::ComponentOptions co;
  co.context = ctx;
  co.name = name;
  return co;
}

class Talker : public fr::Component {
 public:
  explicit Talker(const fr::ComponentOptions& o) : Component(o) {
    plans = create_publisher<FootstepPlan>("/test/plans", fr::QosProfile::Reliable(100));
    latched = create_publisher<FootstepPlan>("/test/latched", fr::QosProfile::Latched());
  }
  std::shared_ptr<fr::Publisher<FootstepPlan>> plans, latched;
};

class Collector : public fr::Component {
 public:
  explicit Collector(const fr::ComponentOptions& o) : Component(o) {
    sub = create_subscription<FootstepPlan>("/test/plans", fr::QosProfile::Reliable(1000),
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

// Collects /test/plans as raw bytes from another participant.
struct RawCollector {
  explicit RawCollector(int domain) {
    fr::DdsOptions o;
    o.domain_id = domain;
    o.participant_name = "raw_collector";
    participant = std::make_unique<fr::DdsParticipant>(o);
    const std::string type = "footfall::msg::dds_::FootstepPlan_";
    reader = participant->CreateReader(
        "/test/plans", type, fb::RawTypeFactory(type), fr::QosProfile::Reliable(1000),
        [] { return std::make_shared<fb::RawSample>(); },
        [this](std::shared_ptr<void> s, const fr::MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex);
          got.push_back(*std::static_pointer_cast<fb::RawSample>(s));
        });
  }
  std::size_t Count() {
    std::lock_guard<std::mutex> lock(mutex);
    return got.size();
  }
  std::unique_ptr<fr::DdsParticipant> participant;
  std::unique_ptr<fr::DdsReader> reader;
  std::mutex mutex;
  std::vector<fb::RawSample> got;
};

FootstepPlan Decode(const std::uint8_t* data, std::size_t size) {
  footfall::msg::dds_::FootstepPlan_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  FootstepPlan p;
  EXPECT_TRUE(type.deserialize(&payload, &p));
  return p;
}

// The bag's messages on `topic`, in file order.
std::vector<fb::RawSample> BagMessages(const std::string& path, const std::string& topic) {
  fb::McapReader r(path);
  std::vector<fb::RawSample> out;
  r.Scan([&](const auto& c, const auto& m) { if (c.topic == topic) out.emplace_back(m.data, m.data + m.size); }, true);
  return out;
}

}  // namespace

TEST(BagRecordPlay, RecordsALiveGraphAndPlaysTheSameBytesBack) {
  const std::string path = ft::TempBagDir("live") + "/live.mcap";
  constexpr int kPlans = 50;
  {
    fr::Context ctx(OnDomain(61));
    Talker talker(Named(&ctx, "talker"));
    ctx.Start();
    talker.latched->Publish(ft::MakePlan(999));  // before the recorder: it must get it anyway

    fb::BagRecorderOptions o;
    o.dds.domain_id = 61;
    o.flush_period_s = 0.2;
    fb::BagRecorder recorder(path, o);
    ASSERT_TRUE(WaitFor([&] { return recorder.status().topics.size() == 2; }, 20));
    // The recorder's readers have matched the talker's writers.
    ASSERT_TRUE(WaitFor(
        [&] {
          int matched = 0;
          for (const auto& t : ctx.Topics()) matched += t.remote_readers > 0 && t.name.rfind("/test/", 0) == 0;
          return matched == 2;
        },
        20));
    for (std::uint32_t i = 0; i < kPlans; ++i) {
      talker.plans->Publish(ft::MakePlan(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(WaitFor([&] { return recorder.status().messages >= kPlans + 1; }, 20))
        << recorder.status().messages << " recorded";
    const auto s = recorder.Stop();
    EXPECT_FALSE(s.failed) << s.error;
    EXPECT_EQ(s.dropped, 0u);
    EXPECT_EQ(s.messages, kPlans + 1u);
    ctx.Stop();
  }

  const fb::BagInfo info = fb::ReadBagInfo(path);
  EXPECT_TRUE(info.from_summary);
  ASSERT_EQ(info.channels.size(), 2u);
  for (const auto& c : info.channels) {
    EXPECT_EQ(c.type, "footfall/msg/FootstepPlan");
    EXPECT_EQ(c.schema_encoding, "ros2idl");
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_EQ(c.messages, c.topic == "/test/plans" ? kPlans : 1u) << c.topic;
  }
  const auto recorded = BagMessages(path, "/test/plans");
  ASSERT_EQ(recorded.size(), static_cast<std::size_t>(kPlans));
  for (std::uint32_t i = 0; i < kPlans; ++i)
    EXPECT_EQ(ft::PlanDigest(Decode(recorded[i].data(), recorded[i].size())), ft::PlanDigest(ft::MakePlan(i)));
  const auto latched = BagMessages(path, "/test/latched");
  ASSERT_EQ(latched.size(), 1u);
  EXPECT_EQ(ft::PlanDigest(Decode(latched[0].data(), latched[0].size())), ft::PlanDigest(ft::MakePlan(999)));

  // Play into a fresh graph on another domain: a component and a raw reader.
  fr::Context ctx(OnDomain(62));
  Collector collector(Named(&ctx, "collector"));
  ctx.Start();
  RawCollector raw(62);
  fb::BagPlayerOptions po;
  po.dds.domain_id = 62;
  po.rate = 0;
  po.topics = {"/test/plans"};
  po.wait_for_readers_s = 20;
  po.readers_per_topic = 2;  // the component and the raw reader
  const auto played = fb::PlayBag(path, po);
  EXPECT_EQ(played.published, static_cast<std::uint64_t>(kPlans));
  ASSERT_TRUE(WaitFor([&] { return collector.Count() >= kPlans && raw.Count() >= kPlans; }, 20))
      << collector.Count() << " " << raw.Count();
  std::lock_guard<std::mutex> lock(collector.mutex);
  for (std::uint32_t i = 0; i < kPlans; ++i) {
    EXPECT_EQ(ft::PlanDigest(*collector.got[i]), ft::PlanDigest(ft::MakePlan(i))) << i;
    EXPECT_EQ(raw.got[i], recorded[i]) << "bytes of message " << i;
  }
  ctx.Stop();
}

TEST(BagRecordPlay, ASigkilledRecordersFileIsReadPlayedAndRecovered) {
  const std::string dir = ft::TempBagDir("killed");
  const std::string path = dir + "/killed.mcap";
  fr::Context ctx(OnDomain(63));
  Talker talker(Named(&ctx, "talker"));
  ctx.Start();
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    for (std::uint32_t i = 0; !stop; ++i) {
      talker.plans->Publish(ft::MakePlan(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  {
    ft::ChildProcess rec({kFootfall, "bag", "record", "/test/plans", "-o", path, "--domain", "63", "--chunk-kib", "4"},
                         dir + "/record.log");
    struct stat st {};
    ASSERT_TRUE(WaitFor([&] { return ::stat(path.c_str(), &st) == 0 && st.st_size > 40 * 1024; }, 40))
        << rec.Output();
    rec.Kill(SIGKILL);
  }
  stop = true;
  pub.join();
  ctx.Stop();

  const fb::BagInfo info = fb::ReadBagInfo(path);
  EXPECT_FALSE(info.from_summary);
  EXPECT_NE(info.summary_problem.find("does not end with the MCAP magic"), std::string::npos) << info.summary_problem;
  ASSERT_EQ(info.channels.size(), 1u);
  EXPECT_EQ(info.channels[0].topic, "/test/plans");
  EXPECT_GT(info.messages, 20u);
  EXPECT_EQ(info.channels[0].messages, info.messages);
  EXPECT_GE(info.chunks, 3u);
  // The recorded plans are consecutive (a reliable reader loses none once matched).
  const auto recorded = BagMessages(path, "/test/plans");
  ASSERT_EQ(recorded.size(), info.messages);
  const std::uint32_t first = Decode(recorded[0].data(), recorded[0].size()).request_seq();
  for (std::size_t i = 0; i < recorded.size(); ++i)
    EXPECT_EQ(ft::PlanDigest(Decode(recorded[i].data(), recorded[i].size())),
              ft::PlanDigest(ft::MakePlan(first + static_cast<std::uint32_t>(i))));

  // `footfall bag info` reads it too, and says what is missing.
  ft::ChildProcess cli({kFootfall, "bag", "info", path}, dir + "/info.log");
  ASSERT_TRUE(cli.Wait(30));
  EXPECT_EQ(cli.exit_code(), 0) << cli.Output();
  EXPECT_NE(cli.Output().find("/test/plans"), std::string::npos) << cli.Output();
  EXPECT_NE(cli.Output().find("footfall bag recover"), std::string::npos) << cli.Output();

  // Recovered: a complete, indexed file with the same messages.
  const auto recovered = fb::RecoverBag(path, dir + "/recovered.mcap");
  EXPECT_EQ(recovered.messages, info.messages);
  fb::McapReader r(dir + "/recovered.mcap");
  ASSERT_TRUE(r.ReadSummary());
  EXPECT_NO_THROW(r.VerifyIndexes());
  EXPECT_EQ(r.statistics()->message_count, info.messages);
  EXPECT_EQ(BagMessages(dir + "/recovered.mcap", "/test/plans"), recorded);

  // Played as it is, cut: every complete message reaches a subscriber.
  fr::Context ctx2(OnDomain(64));
  Collector collector(Named(&ctx2, "collector"));
  ctx2.Start();
  fb::BagPlayerOptions po;
  po.dds.domain_id = 64;
  po.rate = 0;
  po.wait_for_readers_s = 20;
  const auto played = fb::PlayBag(path, po);
  EXPECT_EQ(played.published, info.messages);
  ASSERT_FALSE(played.warnings.empty());
  ASSERT_TRUE(WaitFor([&] { return collector.Count() >= info.messages; }, 20)) << collector.Count();
  ctx2.Stop();
}

// A file size limit (ulimit -f) fails write() as a full disk does.
TEST(BagRecordPlay, AFullDiskStopsTheRecorderWithAClearMessageAndAReadableFile) {
  const std::string dir = ft::TempBagDir("full");
  const std::string path = dir + "/full.mcap";
  fr::Context ctx(OnDomain(66));
  Talker talker(Named(&ctx, "talker"));
  ctx.Start();
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    for (std::uint32_t i = 0; !stop; ++i) {
      talker.plans->Publish(ft::MakePlan(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  ft::ChildProcess rec({"/bin/sh", "-c",
                        "ulimit -f 400 && exec " + kFootfall + " bag record /test/plans -o " + path +
                            " --domain 66 --chunk-kib 8 --compression none"},
                       dir + "/record.log");
  const bool exited = rec.Wait(60);
  stop = true;
  pub.join();
  ctx.Stop();
  ASSERT_TRUE(exited) << rec.Output();
  EXPECT_EQ(rec.exit_code(), 1) << rec.Output();
  EXPECT_NE(rec.Output().find("STOPPED: cannot write"), std::string::npos) << rec.Output();
  EXPECT_NE(rec.Output().find("File too large"), std::string::npos) << rec.Output();
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_LE(st.st_size, 400 * 512);  // /bin/sh's ulimit -f counts 512-byte blocks
  // Readable: the failed chunk was cut off, so the file ends on a record boundary; the
  // summary is there when it fitted in the room the cut freed, else recover adds it.
  const auto recorded = BagMessages(path, "/test/plans");
  EXPECT_GT(recorded.size(), 50u);
  const std::uint32_t first = Decode(recorded[0].data(), recorded[0].size()).request_seq();
  for (std::size_t i = 0; i < recorded.size(); ++i)
    EXPECT_EQ(Decode(recorded[i].data(), recorded[i].size()).request_seq(), first + i) << "a gap at " << i;
  fb::McapReader r(path);
  if (r.ReadSummary()) {
    EXPECT_NO_THROW(r.VerifyIndexes());
    EXPECT_EQ(r.statistics()->message_count, recorded.size());
  } else {
    EXPECT_EQ(fb::RecoverBag(path, dir + "/recovered.mcap").messages, recorded.size());
  }
}

TEST(BagRecordPlay, TheToolNamesTheRecordAndOffsetOfDamage) {
  const std::string dir = ft::TempBagDir("tool_damage");
  fb::McapWriterOptions o;
  o.chunk_size = 8 * 1024;
  ft::WriteBag(dir + "/ok.mcap", ft::MakeBagMessages(100), o);
  auto bytes = ft::ReadBytes(dir + "/ok.mcap");
  std::uint64_t chunk_at = 0;
  {
    fb::McapReader r(dir + "/ok.mcap");
    ASSERT_TRUE(r.ReadSummary());
    chunk_at = r.chunk_indexes()[2].chunk_start_offset;
  }
  bytes[chunk_at + 60] ^= 0x01;
  ft::WriteBytes(dir + "/bad.mcap", bytes, bytes.size());
  // The summary is intact, so info (which reads only the summary) succeeds; play reads
  // the chunks and refuses.
  ft::ChildProcess play({kFootfall, "bag", "play", dir + "/bad.mcap", "--domain", "65", "--rate", "0",
                         "--wait-for-readers", "0"},
                        dir + "/play.log");
  ASSERT_TRUE(play.Wait(60));
  EXPECT_EQ(play.exit_code(), 1) << play.Output();
  EXPECT_NE(play.Output().find("record: Chunk, offset " + std::to_string(chunk_at)), std::string::npos)
      << play.Output();
  // A file cut inside its summary: no footer, so info scans and names the cut.
  ft::WriteBytes(dir + "/cut.mcap", ft::ReadBytes(dir + "/ok.mcap"), bytes.size() - 40);
  ft::ChildProcess info({kFootfall, "bag", "info", dir + "/cut.mcap"}, dir + "/info.log");
  ASSERT_TRUE(info.Wait(30));
  EXPECT_EQ(info.exit_code(), 0) << info.Output();
  EXPECT_NE(info.Output().find("Messages:          100"), std::string::npos) << info.Output();
  EXPECT_NE(info.Output().find("does not end with the MCAP magic"), std::string::npos) << info.Output();
  // Not an MCAP file at all.
  ft::WriteFile(dir + "/text.mcap", "hello, this is not a bag at all\n");
  ft::ChildProcess foreign({kFootfall, "bag", "info", dir + "/text.mcap"}, dir + "/foreign.log");
  ASSERT_TRUE(foreign.Wait(30));
  EXPECT_EQ(foreign.exit_code(), 1);
  EXPECT_NE(foreign.Output().find("record: magic, offset 0"), std::string::npos) << foreign.Output();
}
