// Reads an MCAP file written by any conforming writer: the leading magic and Header; the
// summary through the Footer when the file has one (Schemas, Channels, Chunk Indexes,
// Statistics, checked against the summary CRC); and the data section record by record
// (chunks decompressed and checked against their CRC, the data section against the Data
// End's CRC).
//
// Every problem is an McapError naming the record and its offset. A file that simply ends
// early (a recorder killed mid-write) can be read up to its last complete record: Scan
// with tolerate_truncation returns what it read and the truncation as a value, while a
// checksum mismatch or a malformed record is always thrown.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "footfall/bag/mcap_records.hpp"

namespace footfall::bag {

struct McapScanResult {
  std::uint64_t messages = 0;        ///< messages delivered
  std::uint64_t chunks = 0;          ///< complete chunks read (skipped ones not counted)
  std::map<std::string, std::uint64_t> chunk_compression;  ///< chunks read by compression ("" = none)
  std::uint64_t compressed_bytes = 0;    ///< records fields of the chunks read, as stored
  std::uint64_t uncompressed_bytes = 0;  ///< the same, uncompressed
  bool reached_data_end = false;     ///< the Data End record was read (and its CRC matched)
  /// The file ended inside a record (only with tolerate_truncation): what and where.
  std::optional<mcap::McapError> truncation;
  /// Where the last complete record of the data section ends: the file's readable part.
  std::uint64_t readable_end = 0;
};

class McapReader {
 public:
  /// Maps `path` and checks the leading magic and the Header. Throws McapError (a short
  /// or foreign file) or std::runtime_error (cannot open).
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  /// Reads the Footer and the summary it points to. Returns false, with the reason in
  /// summary_problem(), when the file has no footer (no closing magic: cut, or its writer
  /// killed) or a footer without a summary. Throws McapError when the footer or summary is
  /// there but malformed, or fails its CRC.
  bool ReadSummary();
  const std::string& summary_problem() const { return summary_problem_; }

  /// Calls `on_message` for every message of the data section in file order (chunks in
  /// order, messages in each chunk in order), skipping channels `want` refuses. Schemas
  /// and Channels met on the way are added to schemas()/channels(). With a summary read,
  /// chunks holding none of the wanted channels are skipped by their Chunk Index.
  /// Throws McapError on corruption, and on truncation unless `tolerate_truncation`.
  McapScanResult Scan(const std::function<void(const mcap::Channel&, const mcap::MessageView&)>& on_message,
                      bool tolerate_truncation = false,
                      const std::function<bool(const mcap::Channel&)>& want = nullptr);

  /// Checks every Chunk Index against its chunk (offset, length, compression, sizes, time
  /// range) and every Message Index entry against the message it points to (channel, log
  /// time). Needs ReadSummary() == true. Throws McapError on the first mismatch.
  void VerifyIndexes() const;

  const mcap::Header& header() const { return header_; }
  const std::map<std::uint16_t, mcap::Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, mcap::Channel>& channels() const { return channels_; }
  const std::vector<mcap::ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::optional<mcap::Statistics>& statistics() const { return statistics_; }
  std::uint64_t file_size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  struct Record {
    std::uint8_t op;
    std::uint64_t offset;          // of the opcode
    const std::uint8_t* content;
    std::uint64_t length;          // of the content
  };
  /// The record at `offset` within [0, end) of `base`; nullopt (with *why) if it runs past end.
  std::optional<Record> RecordAt(const std::uint8_t* base, std::uint64_t end, std::uint64_t offset,
                                 std::string* why) const;
  /// Decompresses and CRC-checks the chunk record `r` into `out`.
  void ChunkRecords(const Record& r, mcap::ChunkHeader* header, std::vector<std::uint8_t>* out) const;
  void AddSchema(const mcap::Schema& s, std::uint64_t offset);
  void AddChannel(const mcap::Channel& c, std::uint64_t offset);

  std::string path_;
  int fd_ = -1;
  const std::uint8_t* data_ = nullptr;
  std::uint64_t size_ = 0;
  mcap::Header header_;
  std::uint64_t data_start_ = 0;  // first record after the Header
  std::string summary_problem_ = "the summary was not read";
  bool have_summary_ = false;
  std::map<std::uint16_t, mcap::Schema> schemas_;
  std::map<std::uint16_t, mcap::Channel> channels_;
  std::vector<mcap::ChunkIndex> chunk_indexes_;
  std::optional<mcap::Statistics> statistics_;
};

}  // namespace footfall::bag
