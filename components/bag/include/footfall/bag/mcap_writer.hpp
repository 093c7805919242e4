// Writes an MCAP file: magic and Header; Schema and Channel records straight into the data
// section when added (so every chunk after them can be read even if the file is cut);
// messages batched into Chunks (optionally compressed), each chunk followed by one Message
// Index per channel; at Close the Data End (with the data section's CRC), the summary
// (Schemas, Channels, Chunk Indexes, Statistics, grouped by opcode), one Summary Offset per
// group, the Footer (with the summary's CRC) and the closing magic.
//
// Durability: each chunk and its indexes go to the file in one write() call, and the writer
// remembers the end of the last complete group. When a write fails (a full disk, a file
// size limit), the file is cut back to that point, so it ends on a record boundary and
// everything written before is readable; Close still tries to add the summary, and if
// that fails too the file is left without one (`footfall bag recover` adds it).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/bag/compression.hpp"
#include "footfall/bag/mcap_records.hpp"

namespace footfall::bag {

/// Writing failed (open, write, disk full). `disk_full()` is true for ENOSPC and EFBIG.
class BagWriteError : public std::runtime_error {
 public:
  BagWriteError(const std::string& what, bool disk_full) : std::runtime_error(what), disk_full_(disk_full) {}
  bool disk_full() const { return disk_full_; }

 private:
  bool disk_full_;
};

struct McapWriterOptions {
  Compression compression = DefaultCompression();
  int zstd_level = 1;                    ///< 1 (fast) .. 19; recording favours speed
  std::size_t chunk_size = 1 << 20;      ///< bytes of uncompressed records before a chunk is closed
  std::string profile = "ros2";          ///< Header.profile
  std::string library = "footfall bag";  ///< Header.library
};

/// Counts of what was written, for `bag info`-style reports and benchmarks.
struct McapWriterStats {
  std::uint64_t messages = 0;             ///< in complete chunks on disk (not the open one)
  std::uint64_t message_bytes = 0;        ///< their payload bytes (the CDR samples)
  std::uint64_t chunks = 0;
  std::uint64_t uncompressed_chunk_bytes = 0;
  std::uint64_t compressed_chunk_bytes = 0;
  std::uint64_t file_bytes = 0;           ///< bytes in the file now
};

class McapWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and Header. Throws BagWriteError.
  McapWriter(const std::string& path, McapWriterOptions options = {});
  /// Close()s, swallowing errors (call Close yourself to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Adds a schema; returns its id (1, 2, ...). An identical (name, encoding, data) gets
  /// the id it had.
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Adds a channel on `schema_id` (0 = none, else an id AddSchema returned); returns its
  /// id. Throws std::invalid_argument for an unknown schema id or 65535 channels.
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  /// Adds one message to the open chunk (closing the chunk when it reaches chunk_size).
  /// Throws std::invalid_argument for an unknown channel, BagWriteError if writing failed.
  void Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  /// Writes the open chunk now, if it holds anything.
  void FlushChunk();
  /// Finishes the file (open chunk, Data End, summary, Footer, magic). Idempotent. Throws
  /// BagWriteError; after a failure the file still ends on a record boundary.
  void Close();

  const McapWriterStats& stats() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  void WriteOut(const std::vector<std::uint8_t>& bytes);  // appends to the file, updates the data CRC
  [[noreturn]] void Fail(const std::string& doing, int err);

  std::string path_;
  McapWriterOptions options_;
  int fd_ = -1;
  bool closed_ = false;
  bool failed_ = false;
  std::uint64_t offset_ = 0;    // bytes in the file
  std::uint32_t data_crc_ = 0;  // over every byte written so far (data section only until Data End)

  std::vector<mcap::Schema> schemas_;
  std::vector<mcap::Channel> channels_;
  std::vector<mcap::ChunkIndex> chunk_indexes_;
  mcap::Statistics statistics_;
  McapWriterStats stats_;

  // The open chunk: its records uncompressed, its time range and per-channel index.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::map<std::uint16_t, mcap::MessageIndex> chunk_index_;
  std::uint64_t chunk_message_bytes_ = 0;
  std::vector<std::uint8_t> scratch_, compressed_;
};

}  // namespace footfall::bag
