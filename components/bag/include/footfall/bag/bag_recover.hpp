// `footfall bag recover IN OUT`: rewrites a bag without a summary (its recorder killed, its
// disk full) or cut short into a complete file: every message of IN's complete records,
// same channels, schemas, timestamps and bytes, re-chunked, with indexes and a summary.
#pragma once

#include <cstdint>
#include <string>

#include "footfall/bag/mcap_writer.hpp"

namespace footfall::bag {

struct BagRecoverResult {
  std::uint64_t messages = 0;
  std::uint64_t channels = 0;
  std::uint64_t chunks_read = 0;
  std::string truncation;  ///< where IN's readable part ended ("" when IN was whole)
};

/// Throws McapError when IN is corrupt (a checksum or record is wrong, not just cut),
/// BagWriteError when OUT cannot be written, std::invalid_argument when IN and OUT are
/// the same file.
BagRecoverResult RecoverBag(const std::string& in, const std::string& out, McapWriterOptions options = {});

}  // namespace footfall::bag
