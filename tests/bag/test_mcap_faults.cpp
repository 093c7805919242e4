// Damaged files: cut at every kind of place, bytes flipped, a disk that fills. The reader
// names the record and offset and never crashes; a cut file gives back its complete chunks.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <csignal>
#include <cstring>

#include "bag_test_files.hpp"
#include "footfall/bag/mcap_reader.hpp"

namespace fb = footfall::bag;
namespace ft = footfall::test;

namespace {

struct Scanned {
  std::vector<std::pair<std::uint16_t, std::uint64_t>> ids;  // (channel, log_time)
  fb::McapScanResult result;
};

Scanned ScanTolerant(const std::string& path) {
  fb::McapReader r(path);
  Scanned s;
  s.result = r.Scan([&](const auto& c, const auto& m) { s.ids.emplace_back(c.id, m.log_time); }, true);
  return s;
}

}  // namespace

TEST(McapFaults, ACutFileGivesBackItsCompleteChunksAndNamesWhereItEnds) {
  const std::string dir = ft::TempBagDir("cut");
  const auto messages = ft::MakeBagMessages(400);
  fb::McapWriterOptions o;
  o.chunk_size = 16 * 1024;
  ft::WriteBag(dir + "/whole.mcap", messages, o);
  const auto bytes = ft::ReadBytes(dir + "/whole.mcap");
  fb::McapReader whole(dir + "/whole.mcap");
  ASSERT_TRUE(whole.ReadSummary());
  const auto& chunks = whole.chunk_indexes();
  ASSERT_GT(chunks.size(), 5u);

  // Cut at 97 places spread over the file, and right inside/after the third chunk.
  std::vector<std::size_t> cuts;
  for (int k = 1; k < 98; ++k) cuts.push_back(bytes.size() * static_cast<std::size_t>(k) / 98);
  cuts.push_back(chunks[2].chunk_start_offset + 5);
  cuts.push_back(chunks[2].chunk_start_offset + chunks[2].chunk_length + chunks[2].message_index_length);
  std::uint64_t summary_start = 0;  // the data section (with its Data End) ends here
  for (int i = 0; i < 8; ++i) summary_start |= static_cast<std::uint64_t>(bytes[bytes.size() - 37 + 9 + i]) << (8 * i);
  std::uint64_t header_end = 17;
  for (int i = 0; i < 8; ++i) header_end += static_cast<std::uint64_t>(bytes[9 + i]) << (8 * i);
  for (std::size_t cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    const std::string path = dir + "/cut.mcap";
    ft::WriteBytes(path, bytes, cut);
    if (cut < header_end) {  // no complete Header: refused at once
      EXPECT_THROW(fb::McapReader r(path), fb::mcap::McapError);
      continue;
    }
    fb::McapReader r(path);
    EXPECT_FALSE(r.ReadSummary());
    EXPECT_NE(r.summary_problem().find("does not end with the MCAP magic"), std::string::npos);
    // Strict: an error naming the record and an offset inside the file.
    try {
      r.Scan([](const auto&, const auto&) {});
      // Only a cut inside the summary leaves the data section whole.
      EXPECT_GE(cut, summary_start) << "a cut data section scanned without error";
    } catch (const fb::mcap::McapError& e) {
      EXPECT_LT(cut, summary_start);
      EXPECT_LE(e.offset(), cut);
      EXPECT_NE(std::string(e.what()).find(std::to_string(e.offset())), std::string::npos) << e.what();
    }
    // Tolerant: exactly the messages of the chunks that end before the cut, in order.
    std::size_t expected = 0;
    std::size_t complete = 0;
    for (const auto& ci : chunks)
      if (ci.chunk_start_offset + ci.chunk_length <= cut) ++complete;
    for (std::size_t k = 0; k < complete; ++k) {
      // messages per chunk: count by time range (log times are distinct and increasing)
      for (const auto& m : messages)
        if (m.log_time >= chunks[k].message_start_time && m.log_time <= chunks[k].message_end_time) ++expected;
    }
    const Scanned s = ScanTolerant(path);
    ASSERT_EQ(s.ids.size(), expected);
    for (std::size_t k = 0; k < s.ids.size(); ++k) EXPECT_EQ(s.ids[k].second, messages[k].log_time);
    EXPECT_EQ(s.result.chunks, complete);
    EXPECT_TRUE(s.result.truncation.has_value() || s.result.reached_data_end);
  }
}

TEST(McapFaults, EveryFlippedByteIsCaughtByACrcOrARecordCheck) {
  const std::string dir = ft::TempBagDir("flip");
  fb::McapWriterOptions o;
  o.chunk_size = 4 * 1024;
  o.compression = fb::Compression::kNone;
  ft::WriteBag(dir + "/whole.mcap", ft::MakeBagMessages(40), o);
  const auto bytes = ft::ReadBytes(dir + "/whole.mcap");
  std::mt19937 rng(11);
  int caught = 0, trailing_magic = 0;
  for (std::size_t pos = 0; pos < bytes.size(); pos += 1 + rng() % 29) {
    auto damaged = bytes;
    damaged[pos] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    const std::string path = dir + "/flip.mcap";
    ft::WriteBytes(path, damaged, damaged.size());
    try {
      fb::McapReader r(path);
      const bool summary = r.ReadSummary();
      r.Scan([](const auto&, const auto&) {});
      // Only the closing magic may be damaged without an error: the file then reads as
      // one without a summary (and ends without its footer being trusted).
      EXPECT_FALSE(summary) << "flip at " << pos << " went unnoticed";
      EXPECT_GE(pos, bytes.size() - 8) << "flip at " << pos << " went unnoticed";
      ++trailing_magic;
    } catch (const fb::mcap::McapError& e) {
      EXPECT_FALSE(e.record().empty());
      EXPECT_LE(e.offset(), bytes.size());
      ++caught;
    }
  }
  EXPECT_GT(caught, 500);
}

TEST(McapFaults, ACorruptChunkIsRefusedWithItsOffset) {
  const std::string dir = ft::TempBagDir("corrupt");
  fb::McapWriterOptions o;
  o.chunk_size = 8 * 1024;
  ft::WriteBag(dir + "/whole.mcap", ft::MakeBagMessages(100), o);
  auto bytes = ft::ReadBytes(dir + "/whole.mcap");
  std::uint64_t chunk_at = 0, chunk_len = 0;
  {
    fb::McapReader r(dir + "/whole.mcap");
    ASSERT_TRUE(r.ReadSummary());
    chunk_at = r.chunk_indexes()[1].chunk_start_offset;
    chunk_len = r.chunk_indexes()[1].chunk_length;
  }
  bytes[chunk_at + chunk_len - 10] ^= 0x40;  // inside the compressed records
  ft::WriteBytes(dir + "/bad.mcap", bytes, bytes.size());
  fb::McapReader r(dir + "/bad.mcap");
  // The summary (after the data) is intact: the damage shows when the chunk is read.
  ASSERT_TRUE(r.ReadSummary());
  try {
    r.Scan([](const auto&, const auto&) {}, true);
    FAIL() << "corrupt chunk read";
  } catch (const fb::mcap::McapError& e) {
    EXPECT_EQ(e.record(), "Chunk");
    EXPECT_EQ(e.offset(), chunk_at);
    EXPECT_NE(std::string(e.what()).find("offset " + std::to_string(chunk_at)), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.VerifyIndexes(), fb::mcap::McapError);
}

TEST(McapFaults, NotAnMcapFileIsRefusedByItsMagic) {
  const std::string path = ft::TempBagDir("foreign") + "/x.mcap";
  std::vector<std::uint8_t> text(100, 'x');
  ft::WriteBytes(path, text, text.size());
  try {
    fb::McapReader r(path);
    FAIL();
  } catch (const fb::mcap::McapError& e) {
    EXPECT_EQ(e.record(), "magic");
    EXPECT_EQ(e.offset(), 0u);
  }
  ft::WriteBytes(path, text, 3);
  EXPECT_THROW(fb::McapReader r(path), fb::mcap::McapError);
}

// A child process writes under a file size limit (ulimit -f: write() fails with EFBIG, as
// on a full disk); the writer must say so, and the file must read back whole and indexed.
TEST(McapFaults, AFullDiskStopsTheWriterWithAReadableFile) {
  const std::string dir = ft::TempBagDir("full");
  const std::string path = dir + "/full.mcap";
  const auto messages = ft::MakeBagMessages(3000);  // ~3 MB of payload
  const rlim_t limit = 300 * 1024;
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit rl{limit, limit};
    setrlimit(RLIMIT_FSIZE, &rl);
    fb::McapWriterOptions o;
    o.chunk_size = 32 * 1024;
    o.compression = fb::Compression::kNone;
    int code = 10;
    try {
      fb::McapWriter w(path, o);
      const auto ch = w.AddChannel(0, "/a", "cdr");
      for (const auto& m : messages) w.Write(ch, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
      code = 11;  // all written: the limit did not bite
    } catch (const fb::BagWriteError& e) {
      code = e.disk_full() && std::string(e.what()).find("full") != std::string::npos ? 0 : 12;
    } catch (...) {
      code = 13;
    }
    std::_Exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  fb::McapReader r(path);
  EXPECT_LE(r.file_size(), limit);
  // The failed chunk was cut off and the summary still fitted.
  ASSERT_TRUE(r.ReadSummary()) << r.summary_problem();
  EXPECT_NO_THROW(r.VerifyIndexes());
  std::size_t i = 0;
  const auto scan = r.Scan([&](const auto&, const fb::mcap::MessageView& m) {
    ASSERT_LT(i, messages.size());
    EXPECT_EQ(m.log_time, messages[i].log_time);
    EXPECT_EQ(m.size, messages[i].data.size());
    ++i;
  });
  EXPECT_TRUE(scan.reached_data_end);
  EXPECT_GT(i, 50u);
  EXPECT_LT(i, messages.size());
  EXPECT_EQ(r.statistics()->message_count, i);
}
