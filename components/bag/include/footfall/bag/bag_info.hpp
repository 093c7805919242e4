// What `footfall bag info` prints: channels with their types and counts, time span,
// chunks and compression. From the summary when the file has one (no chunk is read); from
// a scan of the readable part when it has none (a killed recorder's file).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace footfall::bag {

struct BagChannelInfo {
  std::uint16_t id = 0;
  std::string topic;
  std::string type;      ///< schema name ("footfall/msg/FootstepPlan"), "" without a schema
  std::string schema_encoding;
  std::string message_encoding;
  std::uint64_t messages = 0;
  /// A lock-step recording's publishing component (channel metadata footfall_publisher;
  /// "" for the lock-step driver); nullopt in a bag that does not say.
  std::optional<std::string> publisher;
};

struct BagInfo {
  std::string path;
  std::uint64_t file_bytes = 0;
  std::string profile, library;
  bool from_summary = false;          ///< false: counted by scanning (no summary)
  std::string summary_problem;        ///< why there is no summary
  std::string truncation;             ///< where the readable part ends, when the file is cut
  std::uint64_t messages = 0;
  std::uint64_t start_ns = 0, end_ns = 0;  ///< log times of the first and last message
  std::uint64_t chunks = 0;
  std::map<std::string, std::uint64_t> chunk_compression;  ///< chunks by compression ("" = none)
  std::uint64_t compressed_bytes = 0, uncompressed_bytes = 0;
  std::vector<BagChannelInfo> channels;
};

/// Reads `path`'s info. Throws McapError for a malformed or corrupt file (naming the
/// record and offset); a file cut short is not an error (truncation says where).
BagInfo ReadBagInfo(const std::string& path);

/// The text `footfall bag info` prints.
std::string FormatBagInfo(const BagInfo& info);

}  // namespace footfall::bag
