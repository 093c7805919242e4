// The MCAP writer and reader against each other and against the specification's layout:
// records, CRCs, message and chunk indexes, statistics, with and without compression.
#include <gtest/gtest.h>

#include <cstring>

#include "bag_test_files.hpp"
#include "footfall/bag/crc32.hpp"
#include "footfall/bag/mcap_reader.hpp"

namespace fb = footfall::bag;
namespace ft = footfall::test;

namespace {

std::uint64_t Le64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace

TEST(Crc32, MatchesTheCheckValueOfCrc32IsoHdlc) {
  const char* s = "123456789";
  EXPECT_EQ(fb::Crc32(s, 9), 0xCBF43926u);
  // Continuing over pieces gives the CRC of the whole, for every split point.
  std::vector<std::uint8_t> data(1000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7 + 3);
  const std::uint32_t whole = fb::Crc32(data.data(), data.size());
  for (std::size_t cut : {0u, 1u, 7u, 8u, 9u, 500u, 999u, 1000u})
    EXPECT_EQ(fb::Crc32Update(fb::Crc32(data.data(), cut), data.data() + cut, data.size() - cut), whole) << cut;
}

class RoundTrip : public ::testing::TestWithParam<fb::Compression> {};

TEST_P(RoundTrip, EveryMessageComesBackWithItsBytesTimesAndChannel) {
  if (!fb::CompressionAvailable(GetParam())) GTEST_SKIP() << "compression not in this build";
  const std::string dir = ft::TempBagDir("roundtrip");
  const std::string path = dir + "/a.mcap";
  const auto messages = ft::MakeBagMessages(600);
  fb::McapWriterOptions o;
  o.compression = GetParam();
  o.chunk_size = 64 * 1024;  // several chunks
  ft::WriteBag(path, messages, o);

  fb::McapReader r(path);
  EXPECT_EQ(r.header().profile, "ros2");
  ASSERT_TRUE(r.ReadSummary()) << r.summary_problem();
  ASSERT_EQ(r.schemas().size(), 2u);
  EXPECT_EQ(r.schemas().at(2).name, "test/msg/B");
  EXPECT_EQ(r.schemas().at(2).encoding, "ros2idl");
  ASSERT_EQ(r.channels().size(), 3u);
  EXPECT_EQ(r.channels().at(1).topic, "/a");
  EXPECT_EQ(r.channels().at(3).schema_id, 1);
  EXPECT_EQ(r.channels().at(1).metadata.count("offered_qos_profiles"), 1u);
  ASSERT_TRUE(r.statistics().has_value());
  EXPECT_EQ(r.statistics()->message_count, messages.size());
  EXPECT_EQ(r.statistics()->channel_message_counts.at(2), 200u);
  EXPECT_EQ(r.statistics()->message_start_time, messages.front().log_time);
  EXPECT_EQ(r.statistics()->message_end_time, messages.back().log_time);
  EXPECT_GT(r.statistics()->chunk_count, 5u);
  EXPECT_EQ(r.chunk_indexes().size(), r.statistics()->chunk_count);
  for (const auto& ci : r.chunk_indexes()) {
    EXPECT_EQ(ci.compression, fb::CompressionName(GetParam()));
    EXPECT_EQ(ci.message_index_offsets.size(), 3u);
    if (GetParam() != fb::Compression::kNone) {
      EXPECT_LT(ci.compressed_size, ci.uncompressed_size);
    }
  }
  EXPECT_NO_THROW(r.VerifyIndexes());

  std::size_t i = 0;
  const auto scan = r.Scan([&](const fb::mcap::Channel& c, const fb::mcap::MessageView& m) {
    ASSERT_LT(i, messages.size());
    const auto& want = messages[i++];
    EXPECT_EQ(c.id, want.channel);
    EXPECT_EQ(m.sequence, want.sequence);
    EXPECT_EQ(m.log_time, want.log_time);
    EXPECT_EQ(m.publish_time, want.publish_time);
    ASSERT_EQ(m.size, want.data.size());
    EXPECT_EQ(std::memcmp(m.data, want.data.data(), m.size), 0) << "message " << i - 1;
  });
  EXPECT_EQ(i, messages.size());
  EXPECT_TRUE(scan.reached_data_end);
  EXPECT_FALSE(scan.truncation.has_value());
  EXPECT_EQ(scan.chunks, r.chunk_indexes().size());
}

TEST_P(RoundTrip, TheLayoutIsTheSpecifications) {
  if (!fb::CompressionAvailable(GetParam())) GTEST_SKIP() << "compression not in this build";
  const std::string dir = ft::TempBagDir("layout");
  const std::string path = dir + "/a.mcap";
  fb::McapWriterOptions o;
  o.compression = GetParam();
  ft::WriteBag(path, ft::MakeBagMessages(30), o);
  const auto f = ft::ReadBytes(path);
  ASSERT_GT(f.size(), 60u);
  // Magic at both ends, the Header first, the Footer (op 0x02, 20 bytes) last.
  EXPECT_EQ(std::memcmp(f.data(), fb::mcap::kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(f.data() + f.size() - 8, fb::mcap::kMagic, 8), 0);
  EXPECT_EQ(f[8], fb::mcap::kHeader);
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(f[footer], fb::mcap::kFooter);
  EXPECT_EQ(Le64(&f[footer + 1]), 20u);
  const std::uint64_t summary_start = Le64(&f[footer + 9]);
  const std::uint64_t summary_offset_start = Le64(&f[footer + 17]);
  // The record before the summary is the Data End, whose CRC covers everything before it.
  const std::size_t data_end = summary_start - 13;
  ASSERT_EQ(f[data_end], fb::mcap::kDataEnd);
  std::uint32_t data_crc = 0;
  std::memcpy(&data_crc, &f[data_end + 9], 4);
  EXPECT_EQ(data_crc, fb::Crc32(f.data(), data_end));
  // The summary CRC: from the summary's start through summary_offset_start.
  std::uint32_t summary_crc = 0;
  std::memcpy(&summary_crc, &f[footer + 25], 4);
  EXPECT_EQ(summary_crc, fb::Crc32(&f[summary_start], footer + 25 - summary_start));
  // Summary Offsets: one per group, each pointing at a run of records of its opcode.
  std::size_t at = summary_offset_start;
  int groups = 0;
  while (at < footer) {
    ASSERT_EQ(f[at], fb::mcap::kSummaryOffset);
    const std::uint8_t op = f[at + 9];
    const std::uint64_t start = Le64(&f[at + 10]), length = Le64(&f[at + 18]);
    EXPECT_EQ(f[start], op) << "group " << int(op);
    EXPECT_LE(start + length, summary_offset_start);
    at += 9 + Le64(&f[at + 1]);
    ++groups;
  }
  EXPECT_EQ(groups, 4);  // Schema, Channel, ChunkIndex, Statistics
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(fb::Compression::kNone, fb::Compression::kZstd, fb::Compression::kLz4),
                         [](const auto& info) {
                           const auto n = fb::CompressionName(info.param);
                           return n.empty() ? std::string("none") : n;
                         });

TEST(McapWriter, AnEmptyFileHasAHeaderASummaryAndAFooter) {
  const std::string path = ft::TempBagDir("empty") + "/e.mcap";
  { fb::McapWriter w(path); }
  fb::McapReader r(path);
  ASSERT_TRUE(r.ReadSummary());
  EXPECT_EQ(r.statistics()->message_count, 0u);
  EXPECT_TRUE(r.chunk_indexes().empty());
  const auto scan = r.Scan([](const auto&, const auto&) { FAIL() << "no message expected"; });
  EXPECT_TRUE(scan.reached_data_end);
}

TEST(McapWriter, RefusesUnknownChannelsAndSchemas) {
  const std::string path = ft::TempBagDir("refuse") + "/r.mcap";
  fb::McapWriter w(path);
  EXPECT_THROW(w.AddChannel(3, "/x", "cdr"), std::invalid_argument);
  const std::uint8_t b[4] = {0, 1, 0, 0};
  EXPECT_THROW(w.Write(1, 0, 0, 0, b, 4), std::invalid_argument);
  EXPECT_EQ(w.AddSchema("s", "ros2idl", "x"), w.AddSchema("s", "ros2idl", "x"));  // the same schema once
}

TEST(McapReader, SkipsChunksWithoutWantedChannelsByTheirIndex) {
  const std::string path = ft::TempBagDir("filter") + "/f.mcap";
  // Channel 2's messages only in the second half, chunked finely.
  auto messages = ft::MakeBagMessages(300);
  for (std::size_t i = 0; i < messages.size(); ++i) messages[i].channel = i < 150 ? 1 : 2;
  fb::McapWriterOptions o;
  o.chunk_size = 8 * 1024;
  ft::WriteBag(path, messages, o);
  fb::McapReader r(path);
  ASSERT_TRUE(r.ReadSummary());
  std::size_t got = 0;
  const auto scan = r.Scan([&](const auto& c, const auto&) { EXPECT_EQ(c.topic, "/b"); ++got; }, false,
                           [](const fb::mcap::Channel& c) { return c.topic == "/b"; });
  EXPECT_EQ(got, 150u);
  EXPECT_LT(scan.chunks, r.chunk_indexes().size());  // chunks of /a only were not read
}
