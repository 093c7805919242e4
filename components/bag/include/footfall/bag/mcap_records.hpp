// The records of the MCAP format (https://mcap.dev/spec, major version 0), as plain
// structs, with their serialisation (Append*) and parsing (Parse*). Field names and order
// are the specification's. Integers are little-endian; strings, byte arrays and maps carry
// a uint32 byte length (the chunk's records and attachment data a uint64 one).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace footfall::bag::mcap {

/// The 8 bytes at both ends of every MCAP file: 0x89 "MCAP" '0' "\r\n".
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
/// Opcode (1) and content length (8) in front of every record.
inline constexpr std::size_t kRecordPrefix = 9;

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// "Chunk", "Message", ... or "opcode 0x42" for a private or unknown one.
std::string OpName(std::uint8_t op);

/// A malformed, truncated or corrupt file: what was wrong, in which record, at which offset.
class McapError : public std::runtime_error {
 public:
  McapError(const std::string& what, std::string record, std::uint64_t offset)
      : std::runtime_error(what), record_(std::move(record)), offset_(offset) {}
  const std::string& record() const { return record_; }  ///< "Chunk", "Footer", ...
  std::uint64_t offset() const { return offset_; }       ///< byte offset of that record in the file
 private:
  std::string record_;
  std::uint64_t offset_;
};

struct Header {
  std::string profile;  ///< "ros2": channels are CDR, schemas ros2msg or ros2idl
  std::string library;
};
struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};
struct Schema {
  std::uint16_t id = 0;  ///< never 0
  std::string name;      ///< "footfall/msg/FootstepPlan"
  std::string encoding;  ///< "ros2idl"
  std::string data;
};
struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;            ///< "/planning/footsteps"
  std::string message_encoding; ///< "cdr"
  std::map<std::string, std::string> metadata;
};
/// A message; `data` points into the buffer it was parsed from (valid while that lives).
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      ///< ns
  std::uint64_t publish_time = 0;  ///< ns
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;  ///< "", "zstd" or "lz4"
  // The records field (uint64 length + bytes) follows; see ParseChunk.
};
struct MessageIndex {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  ///< (log_time, offset in the uncompressed chunk)
};
struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;  ///< whole record, prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};
struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};
struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};
struct DataEnd {
  std::uint32_t data_section_crc = 0;
};

// ---- Serialisation: each appends the whole record (opcode, length, content) to `out`. ----
void AppendHeader(std::vector<std::uint8_t>& out, const Header& r);
void AppendFooter(std::vector<std::uint8_t>& out, const Footer& r);
void AppendSchema(std::vector<std::uint8_t>& out, const Schema& r);
void AppendChannel(std::vector<std::uint8_t>& out, const Channel& r);
void AppendMessage(std::vector<std::uint8_t>& out, const MessageView& r);
void AppendChunk(std::vector<std::uint8_t>& out, const ChunkHeader& r, const std::uint8_t* records,
                 std::size_t records_size);
void AppendMessageIndex(std::vector<std::uint8_t>& out, const MessageIndex& r);
void AppendChunkIndex(std::vector<std::uint8_t>& out, const ChunkIndex& r);
void AppendStatistics(std::vector<std::uint8_t>& out, const Statistics& r);
void AppendSummaryOffset(std::vector<std::uint8_t>& out, const SummaryOffset& r);
void AppendDataEnd(std::vector<std::uint8_t>& out, const DataEnd& r);

// ---- Parsing: `content` is the record's content (after the 9-byte prefix), `offset` the
// record's position in the file, for errors. Each throws McapError if the content is too
// short for its fields or a length inside it points past its end; bytes after the known
// fields are ignored, as the specification asks (records may grow new fields).
Header ParseHeader(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
Footer ParseFooter(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
Schema ParseSchema(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
Channel ParseChannel(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
MessageView ParseMessage(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
/// Also returns where the (possibly compressed) records are, inside `content`.
ChunkHeader ParseChunk(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset,
                       const std::uint8_t** records, std::uint64_t* records_size);
MessageIndex ParseMessageIndex(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
ChunkIndex ParseChunkIndex(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
Statistics ParseStatistics(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
SummaryOffset ParseSummaryOffset(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);
DataEnd ParseDataEnd(const std::uint8_t* content, std::uint64_t size, std::uint64_t offset);

}  // namespace footfall::bag::mcap
