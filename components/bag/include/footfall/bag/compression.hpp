// Chunk compression with the formats MCAP names: "zstd" (a zstd frame) and "lz4" (an LZ4
// frame), each only when the build found its Debian library (libzstd-dev, liblz4-dev).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace footfall::bag {

enum class Compression { kNone, kZstd, kLz4 };

/// "" / "zstd" / "lz4", the names the Chunk record's compression field holds.
std::string CompressionName(Compression c);
/// Parses "none" (or ""), "zstd", "lz4"; throws std::invalid_argument naming the value and
/// the choices this build has.
Compression ParseCompression(const std::string& name);
/// Whether this build can write and read `c`.
bool CompressionAvailable(Compression c);
/// The best format this build has: zstd, else lz4, else none.
Compression DefaultCompression();

/// Compresses `size` bytes into `out` (replacing its contents). `level` is zstd's level
/// (ignored by lz4). Throws std::runtime_error if the library fails.
void Compress(Compression c, const std::uint8_t* data, std::size_t size, int level, std::vector<std::uint8_t>* out);

/// Decompresses the records of a chunk compressed with `name` into `out`, which must come
/// out exactly `uncompressed_size` bytes long. Throws std::runtime_error with the library's
/// reason on an unknown format, corrupt input or a size mismatch.
void Decompress(const std::string& name, const std::uint8_t* data, std::size_t size, std::uint64_t uncompressed_size,
                std::vector<std::uint8_t>* out);

}  // namespace footfall::bag
