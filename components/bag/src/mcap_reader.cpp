#include "footfall/bag/mcap_reader.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "footfall/bag/compression.hpp"
#include "footfall/bag/crc32.hpp"

namespace footfall::bag {

using namespace mcap;

namespace {

// A chunk may not claim more than this uncompressed: a corrupt size field must give an
// error, not an allocation of exabytes.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{4} << 30;
// Footer record (9 + 20 bytes) and the closing magic.
constexpr std::uint64_t kFooterRecord = kRecordPrefix + 20;

std::uint64_t Le64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw std::runtime_error(fmt::format("cannot stat '{}': {}", path, std::strerror(errno)));
  size_ = static_cast<std::uint64_t>(st.st_size);
  if (size_ < sizeof(kMagic))
    throw McapError(fmt::format("'{}' is {} bytes, shorter than MCAP's 8-byte magic", path, size_), "magic", 0);
  void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
  if (m == MAP_FAILED) throw std::runtime_error(fmt::format("cannot map '{}': {}", path, std::strerror(errno)));
  data_ = static_cast<const std::uint8_t*>(m);
  if (std::memcmp(data_, kMagic, sizeof(kMagic)) != 0)
    throw McapError(fmt::format("'{}' does not start with the MCAP magic (0x89 MCAP0 \\r\\n): not an MCAP file", path),
                    "magic", 0);
  std::string why;
  auto h = RecordAt(data_, size_, sizeof(kMagic), &why);
  if (!h) throw McapError(fmt::format("'{}': {}", path, why), "Header", sizeof(kMagic));
  if (h->op != kHeader)
    throw McapError(fmt::format("'{}': the first record at offset 8 is a {}, not the Header", path, OpName(h->op)),
                    OpName(h->op), sizeof(kMagic));
  header_ = ParseHeader(h->content, h->length, h->offset);
  data_start_ = h->offset + kRecordPrefix + h->length;
}

McapReader::~McapReader() {
  if (data_) ::munmap(const_cast<std::uint8_t*>(data_), size_);
  if (fd_ >= 0) ::close(fd_);
}

std::optional<McapReader::Record> McapReader::RecordAt(const std::uint8_t* base, std::uint64_t end,
                                                       std::uint64_t offset, std::string* why) const {
  if (end - offset < kRecordPrefix) {
    *why = fmt::format("the record at offset {} is cut: {} bytes left, its opcode and length need 9", offset,
                       end - offset);
    return std::nullopt;
  }
  Record r{base[offset], offset, base + offset + kRecordPrefix, Le64(base + offset + 1)};
  if (r.length > end - offset - kRecordPrefix) {
    *why = fmt::format("the {} record at offset {} is cut: it says {} bytes, {} are left", OpName(r.op), offset,
                       r.length, end - offset - kRecordPrefix);
    return std::nullopt;
  }
  return r;
}

bool McapReader::ReadSummary() {
  have_summary_ = false;
  const std::uint64_t min = sizeof(kMagic) * 2 + kFooterRecord;
  if (size_ < min || std::memcmp(data_ + size_ - sizeof(kMagic), kMagic, sizeof(kMagic)) != 0) {
    summary_problem_ = fmt::format("'{}' does not end with the MCAP magic: the file is cut short (its recorder was "
                                   "killed, or the copy is incomplete); no footer, no summary",
                                   path_);
    return false;
  }
  const std::uint64_t footer_at = size_ - sizeof(kMagic) - kFooterRecord;
  if (data_[footer_at] != kFooter || Le64(data_ + footer_at + 1) != 20)
    throw McapError(fmt::format("'{}': no Footer record at offset {} before the closing magic", path_, footer_at),
                    "Footer", footer_at);
  const Footer f = ParseFooter(data_ + footer_at + kRecordPrefix, 20, footer_at);
  if (f.summary_start == 0) {
    summary_problem_ = "the file has a footer but no summary section";
    return false;
  }
  if (f.summary_start < data_start_ || f.summary_start > footer_at ||
      (f.summary_offset_start != 0 && (f.summary_offset_start < f.summary_start || f.summary_offset_start > footer_at)))
    throw McapError(fmt::format("'{}': the Footer at offset {} points outside the file (summary_start {}, "
                                "summary_offset_start {})",
                                path_, footer_at, f.summary_start, f.summary_offset_start),
                    "Footer", footer_at);
  if (f.summary_crc != 0) {
    // From the summary's start through the footer's summary_offset_start field.
    const std::uint32_t crc = Crc32(data_ + f.summary_start, footer_at + kRecordPrefix + 16 - f.summary_start);
    if (crc != f.summary_crc)
      throw McapError(fmt::format("'{}': the summary (offsets {}..{}) fails its CRC: 0x{:08x} computed, the Footer "
                                  "says 0x{:08x}",
                                  path_, f.summary_start, footer_at, crc, f.summary_crc),
                      "Footer", footer_at);
  }
  const std::uint64_t end = f.summary_offset_start != 0 ? f.summary_offset_start : footer_at;
  std::uint64_t at = f.summary_start;
  std::string why;
  while (at < end) {
    auto r = RecordAt(data_, end, at, &why);
    if (!r) throw McapError(fmt::format("'{}' summary: {}", path_, why), "summary", at);
    switch (r->op) {
      case kSchema: AddSchema(ParseSchema(r->content, r->length, at), at); break;
      case kChannel: AddChannel(ParseChannel(r->content, r->length, at), at); break;
      case kChunkIndex: chunk_indexes_.push_back(ParseChunkIndex(r->content, r->length, at)); break;
      case kStatistics: statistics_ = ParseStatistics(r->content, r->length, at); break;
      default: break;  // attachment and metadata indexes, private records: not used here
    }
    at += kRecordPrefix + r->length;
  }
  have_summary_ = true;
  summary_problem_.clear();
  return true;
}

void McapReader::AddSchema(const Schema& s, std::uint64_t offset) {
  if (s.id == 0) return;  // invalid by the specification; readers ignore it
  auto [it, added] = schemas_.emplace(s.id, s);
  if (!added && (it->second.name != s.name || it->second.encoding != s.encoding || it->second.data != s.data))
    throw McapError(fmt::format("'{}': the Schema at offset {} reuses id {} for a different schema ('{}', was '{}')",
                                path_, offset, s.id, s.name, it->second.name),
                    "Schema", offset);
}

void McapReader::AddChannel(const Channel& c, std::uint64_t offset) {
  if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0)
    throw McapError(fmt::format("'{}': the Channel '{}' at offset {} names schema {}, not defined before it", path_,
                                c.topic, offset, c.schema_id),
                    "Channel", offset);
  auto [it, added] = channels_.emplace(c.id, c);
  if (!added && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                 it->second.message_encoding != c.message_encoding))
    throw McapError(fmt::format("'{}': the Channel at offset {} reuses id {} for '{}' (was '{}')", path_, offset, c.id,
                                c.topic, it->second.topic),
                    "Channel", offset);
}

void McapReader::ChunkRecords(const Record& r, ChunkHeader* header, std::vector<std::uint8_t>* out) const {
  const std::uint8_t* records = nullptr;
  std::uint64_t records_size = 0;
  *header = ParseChunk(r.content, r.length, r.offset, &records, &records_size);
  if (header->uncompressed_size > kMaxChunkBytes)
    throw McapError(fmt::format("'{}': the Chunk at offset {} claims {} uncompressed bytes (more than {})", path_,
                                r.offset, header->uncompressed_size, kMaxChunkBytes),
                    "Chunk", r.offset);
  try {
    Decompress(header->compression, records, static_cast<std::size_t>(records_size), header->uncompressed_size, out);
  } catch (const std::runtime_error& e) {
    throw McapError(fmt::format("'{}': the Chunk at offset {} ({}) cannot be decompressed: {}", path_, r.offset,
                                header->compression.empty() ? "uncompressed" : header->compression, e.what()),
                    "Chunk", r.offset);
  }
  if (header->uncompressed_crc != 0) {
    const std::uint32_t crc = Crc32(out->data(), out->size());
    if (crc != header->uncompressed_crc)
      throw McapError(fmt::format("'{}': the Chunk at offset {} fails its CRC: 0x{:08x} computed, the chunk says "
                                  "0x{:08x} (the file is corrupt)",
                                  path_, r.offset, crc, header->uncompressed_crc),
                      "Chunk", r.offset);
  }
}

McapScanResult McapReader::Scan(const std::function<void(const Channel&, const MessageView&)>& on_message,
                                bool tolerate_truncation, const std::function<bool(const Channel&)>& want) {
  McapScanResult result;
  std::map<std::uint64_t, const ChunkIndex*> index_at;
  if (have_summary_ && want)
    for (const auto& ci : chunk_indexes_) index_at[ci.chunk_start_offset] = &ci;
  std::map<std::uint16_t, bool> wanted;  // by channel id, decided once
  auto deliver = [&](const MessageView& m, const std::string& where, std::uint64_t offset) {
    auto ch = channels_.find(m.channel_id);
    if (ch == channels_.end())
      throw McapError(fmt::format("'{}': the Message {} names channel {}, not defined before it", path_, where,
                                  m.channel_id),
                      "Message", offset);
    auto w = wanted.find(m.channel_id);
    if (w == wanted.end()) w = wanted.emplace(m.channel_id, !want || want(ch->second)).first;
    if (!w->second) return;
    ++result.messages;
    on_message(ch->second, m);
  };

  std::vector<std::uint8_t> records;
  std::uint64_t at = data_start_;
  std::string why;
  result.readable_end = at;
  while (at < size_) {
    auto r = RecordAt(data_, size_, at, &why);
    if (!r) {
      McapError e(fmt::format("'{}': {}", path_, why), at + 1 <= size_ ? OpName(data_[at]) : "record", at);
      if (!tolerate_truncation) throw e;
      result.truncation = e;
      return result;
    }
    if (r->op == 0)
      throw McapError(fmt::format("'{}': a record at offset {} has opcode 0, which MCAP never uses (the file is corrupt)",
                                  path_, at),
                      "opcode 0x00", at);
    switch (r->op) {
      case kSchema: AddSchema(ParseSchema(r->content, r->length, at), at); break;
      case kChannel: AddChannel(ParseChannel(r->content, r->length, at), at); break;
      case kMessage: deliver(ParseMessage(r->content, r->length, at), fmt::format("at offset {}", at), at); break;
      case kChunk: {
        if (!index_at.empty()) {
          auto ci = index_at.find(at);
          bool any = ci == index_at.end();
          if (!any)
            for (const auto& [id, off] : ci->second->message_index_offsets) {
              auto ch = channels_.find(id);
              any = any || ch == channels_.end() || want(ch->second);
            }
          if (!any) break;  // none of the wanted channels in this chunk
        }
        ChunkHeader header;
        ChunkRecords(*r, &header, &records);
        std::uint64_t in = 0;
        while (in < records.size()) {
          auto inner = RecordAt(records.data(), records.size(), in, &why);
          if (!inner)
            throw McapError(fmt::format("'{}': inside the Chunk at offset {}: {} (the chunk passed its CRC, so its "
                                        "writer wrote it wrong)",
                                        path_, at, why),
                            "Chunk", at);
          const std::string where = fmt::format("at offset {} of the Chunk at offset {}", in, at);
          switch (inner->op) {
            case kSchema: AddSchema(ParseSchema(inner->content, inner->length, at), at); break;
            case kChannel: AddChannel(ParseChannel(inner->content, inner->length, at), at); break;
            case kMessage: deliver(ParseMessage(inner->content, inner->length, at), where, at); break;
            default: break;  // private records may appear in chunks
          }
          in += kRecordPrefix + inner->length;
        }
        ++result.chunks;
        ++result.chunk_compression[header.compression];
        result.uncompressed_bytes += header.uncompressed_size;
        result.compressed_bytes += r->length - (8 + 8 + 8 + 4 + 4 + header.compression.size() + 8);
        break;
      }
      case kDataEnd: {
        const DataEnd d = ParseDataEnd(r->content, r->length, at);
        if (d.data_section_crc != 0) {
          const std::uint32_t crc = Crc32(data_, at);
          if (crc != d.data_section_crc)
            throw McapError(fmt::format("'{}': the data section (offsets 0..{}) fails its CRC: 0x{:08x} computed, the "
                                        "DataEnd says 0x{:08x} (the file is corrupt)",
                                        path_, at, crc, d.data_section_crc),
                            "DataEnd", at);
        }
        result.reached_data_end = true;
        result.readable_end = at + kRecordPrefix + r->length;
        return result;
      }
      case kHeader:
      case kFooter:
        throw McapError(fmt::format("'{}': a {} record at offset {} inside the data section", path_, OpName(r->op), at),
                        OpName(r->op), at);
      default: break;  // message indexes (used by VerifyIndexes), attachments, metadata, private records
    }
    at += kRecordPrefix + r->length;
    result.readable_end = at;
  }
  // No Data End: the file stops on a record boundary (cut back after a failed write, or a
  // kill between two writes).
  McapError e(fmt::format("'{}' ends at offset {} without a DataEnd record", path_, at), "DataEnd", at);
  if (!tolerate_truncation) throw e;
  result.truncation = e;
  return result;
}

void McapReader::VerifyIndexes() const {
  if (!have_summary_) throw std::logic_error("McapReader::VerifyIndexes needs ReadSummary() first");
  std::string why;
  std::vector<std::uint8_t> records;
  for (const auto& ci : chunk_indexes_) {
    const std::string name = fmt::format("'{}': the ChunkIndex for offset {}", path_, ci.chunk_start_offset);
    auto r = ci.chunk_start_offset < size_ ? RecordAt(data_, size_, ci.chunk_start_offset, &why) : std::nullopt;
    if (!r || r->op != kChunk)
      throw McapError(name + " does not point at a Chunk record", "ChunkIndex", ci.chunk_start_offset);
    ChunkHeader h;
    ChunkRecords(*r, &h, &records);
    const std::uint64_t length = kRecordPrefix + r->length;
    const std::uint64_t compressed = r->length - (8 + 8 + 8 + 4 + 4 + h.compression.size() + 8);
    if (length != ci.chunk_length || h.compression != ci.compression || compressed != ci.compressed_size ||
        h.uncompressed_size != ci.uncompressed_size || h.message_start_time != ci.message_start_time ||
        h.message_end_time != ci.message_end_time)
      throw McapError(name + " disagrees with the chunk (length, compression, sizes or time range)", "ChunkIndex",
                      ci.chunk_start_offset);
    std::uint64_t index_bytes = 0;
    for (const auto& [channel, offset] : ci.message_index_offsets) {
      auto mr = offset < size_ ? RecordAt(data_, size_, offset, &why) : std::nullopt;
      if (!mr || mr->op != kMessageIndex)
        throw McapError(fmt::format("{}: no MessageIndex at offset {} for channel {}", name, offset, channel),
                        "MessageIndex", offset);
      const MessageIndex mi = ParseMessageIndex(mr->content, mr->length, offset);
      index_bytes += kRecordPrefix + mr->length;
      if (mi.channel_id != channel)
        throw McapError(fmt::format("{}: the MessageIndex at offset {} is for channel {}, not {}", name, offset,
                                    mi.channel_id, channel),
                        "MessageIndex", offset);
      for (const auto& [log_time, in] : mi.records) {
        auto m = in < records.size() ? RecordAt(records.data(), records.size(), in, &why) : std::nullopt;
        if (!m || m->op != kMessage)
          throw McapError(fmt::format("{}: MessageIndex entry at chunk offset {} is not a Message", name, in),
                          "MessageIndex", offset);
        const MessageView v = ParseMessage(m->content, m->length, ci.chunk_start_offset);
        if (v.channel_id != channel || v.log_time != log_time)
          throw McapError(fmt::format("{}: MessageIndex entry at chunk offset {} says channel {} time {}, the message "
                                      "has channel {} time {}",
                                      name, in, channel, log_time, v.channel_id, v.log_time),
                          "MessageIndex", offset);
      }
    }
    if (index_bytes != ci.message_index_length)
      throw McapError(fmt::format("{}: message_index_length {} but the indexes take {} bytes", name,
                                  ci.message_index_length, index_bytes),
                      "ChunkIndex", ci.chunk_start_offset);
  }
}

}  // namespace footfall::bag
