// CRC-32 (ISO-HDLC: reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), the
// checksum MCAP uses for chunks, the data section, the summary and attachments.
#pragma once

#include <cstddef>
#include <cstdint>

namespace footfall::bag {

/// Continues a CRC over `size` more bytes: Crc32Update(Crc32Update(0, a), b) == CRC of a+b.
/// Start with crc = 0.
std::uint32_t Crc32Update(std::uint32_t crc, const void* data, std::size_t size);

inline std::uint32_t Crc32(const void* data, std::size_t size) { return Crc32Update(0, data, size); }

}  // namespace footfall::bag
