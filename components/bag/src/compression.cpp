#include "footfall/bag/compression.hpp"

#include <fmt/format.h>

#include <stdexcept>

#if FOOTFALL_BAG_HAVE_ZSTD
#include <zstd.h>
#endif
#if FOOTFALL_BAG_HAVE_LZ4
#include <lz4frame.h>
#endif

namespace footfall::bag {

std::string CompressionName(Compression c) {
  switch (c) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    case Compression::kNone: break;
  }
  return "";
}

bool CompressionAvailable(Compression c) {
  switch (c) {
    case Compression::kNone: return true;
    case Compression::kZstd: return FOOTFALL_BAG_HAVE_ZSTD != 0;
    case Compression::kLz4: return FOOTFALL_BAG_HAVE_LZ4 != 0;
  }
  return false;
}

Compression DefaultCompression() {
  if (CompressionAvailable(Compression::kZstd)) return Compression::kZstd;
  if (CompressionAvailable(Compression::kLz4)) return Compression::kLz4;
  return Compression::kNone;
}

Compression ParseCompression(const std::string& name) {
  Compression c;
  if (name.empty() || name == "none") c = Compression::kNone;
  else if (name == "zstd") c = Compression::kZstd;
  else if (name == "lz4") c = Compression::kLz4;
  else
    throw std::invalid_argument(fmt::format("unknown compression '{}' (choices: none{}{})", name,
                                            CompressionAvailable(Compression::kZstd) ? ", zstd" : "",
                                            CompressionAvailable(Compression::kLz4) ? ", lz4" : ""));
  if (!CompressionAvailable(c))
    throw std::invalid_argument(fmt::format("compression '{}' is not in this build (its -dev package was missing "
                                            "when it was configured)", name));
  return c;
}

void Compress(Compression c, const std::uint8_t* data, std::size_t size, int level, std::vector<std::uint8_t>* out) {
  switch (c) {
    case Compression::kNone:
      out->assign(data, data + size);
      return;
    case Compression::kZstd: {
#if FOOTFALL_BAG_HAVE_ZSTD
      out->resize(ZSTD_compressBound(size));
      const std::size_t n = ZSTD_compress(out->data(), out->size(), data, size, level);
      if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
      out->resize(n);
      return;
#else
      break;
#endif
    }
    case Compression::kLz4: {
#if FOOTFALL_BAG_HAVE_LZ4
      (void)level;
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = size;  // lets a reader size its buffer up front
      out->resize(LZ4F_compressFrameBound(size, &prefs));
      const std::size_t n = LZ4F_compressFrame(out->data(), out->size(), data, size, &prefs);
      if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
      out->resize(n);
      return;
#else
      break;
#endif
    }
  }
  throw std::runtime_error("compression '" + CompressionName(c) + "' is not in this build");
}

void Decompress(const std::string& name, const std::uint8_t* data, std::size_t size, std::uint64_t uncompressed_size,
                std::vector<std::uint8_t>* out) {
  out->resize(static_cast<std::size_t>(uncompressed_size));
  if (name.empty()) {
    if (size != uncompressed_size)
      throw std::runtime_error(fmt::format("uncompressed records are {} bytes, the chunk says {}", size, uncompressed_size));
    out->assign(data, data + size);
    return;
  }
#if FOOTFALL_BAG_HAVE_ZSTD
  if (name == "zstd") {
    const std::size_t n = ZSTD_decompress(out->data(), out->size(), data, size);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    if (n != uncompressed_size)
      throw std::runtime_error(fmt::format("zstd gave {} bytes, the chunk says {}", n, uncompressed_size));
    return;
  }
#endif
#if FOOTFALL_BAG_HAVE_LZ4
  if (name == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) throw std::runtime_error("lz4: no context");
    std::size_t produced = 0, consumed = 0;
    std::size_t ret = 1;
    while (ret != 0 && consumed < size) {
      std::size_t dst = out->size() - produced;
      std::size_t src = size - consumed;
      ret = LZ4F_decompress(ctx, out->data() + produced, &dst, data + consumed, &src, nullptr);
      if (LZ4F_isError(ret)) {
        LZ4F_freeDecompressionContext(ctx);
        throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(ret));
      }
      produced += dst;
      consumed += src;
      if (dst == 0 && src == 0) break;  // no progress: output full or input exhausted
    }
    LZ4F_freeDecompressionContext(ctx);
    if (ret != 0) throw std::runtime_error("lz4: the frame ends early");
    if (produced != uncompressed_size)
      throw std::runtime_error(fmt::format("lz4 gave {} bytes, the chunk says {}", produced, uncompressed_size));
    return;
  }
#endif
  throw std::runtime_error("compression '" + name + "' is not supported by this build");
}

}  // namespace footfall::bag
