#include "footfall/bag/mcap_records.hpp"

#include <fmt/format.h>

#include <cstring>

namespace footfall::bag::mcap {

namespace {

// Appends little-endian fields to a record's content.
class Out {
 public:
  explicit Out(std::vector<std::uint8_t>& out) : out_(out) {}
  void U8(std::uint8_t v) { out_.push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void Raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  void String(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    Raw(s.data(), s.size());
  }
  // Reserves a length field of `bytes` bytes; Patch fills in the bytes written since.
  std::size_t Reserve(int bytes) {
    const std::size_t at = out_.size();
    out_.resize(at + static_cast<std::size_t>(bytes));
    return at;
  }
  void Patch(std::size_t at, int bytes) {
    const std::uint64_t n = out_.size() - at - static_cast<std::size_t>(bytes);
    for (int i = 0; i < bytes; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
  }

 private:
  void Le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

// Opens a record: opcode and a length patched by Close.
class RecordOut : public Out {
 public:
  RecordOut(std::vector<std::uint8_t>& out, Op op) : Out(out) {
    U8(op);
    length_at_ = Reserve(8);
  }
  ~RecordOut() { Patch(length_at_, 8); }

 private:
  std::size_t length_at_;
};

// Reads the fields of one record's content; every read is bounds-checked and a failure
// names the record, the field and the record's offset in the file.
class In {
 public:
  In(const std::uint8_t* p, std::uint64_t size, Op op, std::uint64_t offset)
      : p_(p), size_(size), op_(op), offset_(offset) {}
  std::uint8_t U8(const char* field) { return static_cast<std::uint8_t>(Le(1, field)); }
  std::uint16_t U16(const char* field) { return static_cast<std::uint16_t>(Le(2, field)); }
  std::uint32_t U32(const char* field) { return static_cast<std::uint32_t>(Le(4, field)); }
  std::uint64_t U64(const char* field) { return Le(8, field); }
  std::string String(const char* field) {
    const std::uint32_t n = U32(field);
    Need(n, field);
    std::string s(reinterpret_cast<const char*>(p_ + pos_), n);
    pos_ += n;
    return s;
  }
  // A uint32-length-prefixed region, returned as a nested reader.
  In Sub(const char* field) {
    const std::uint32_t n = U32(field);
    Need(n, field);
    In sub(p_ + pos_, n, op_, offset_);
    pos_ += n;
    return sub;
  }
  const std::uint8_t* Take(std::uint64_t n, const char* field) {
    Need(n, field);
    const std::uint8_t* at = p_ + pos_;
    pos_ += n;
    return at;
  }
  bool AtEnd() const { return pos_ >= size_; }
  std::uint64_t Left() const { return size_ - pos_; }

 private:
  void Need(std::uint64_t n, const char* field) const {
    if (n > size_ - pos_)
      throw McapError(fmt::format("{} record at offset {}: field '{}' needs {} bytes, {} left in the record",
                                  OpName(op_), offset_, field, n, size_ - pos_),
                      OpName(op_), offset_);
  }
  std::uint64_t Le(int n, const char* field) {
    Need(static_cast<std::uint64_t>(n), field);
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p_[pos_ + static_cast<std::uint64_t>(i)]) << (8 * i);
    pos_ += static_cast<std::uint64_t>(n);
    return v;
  }
  const std::uint8_t* p_;
  std::uint64_t size_;
  std::uint64_t pos_ = 0;
  Op op_;
  std::uint64_t offset_;
};

std::map<std::uint16_t, std::uint64_t> ReadU16U64Map(In& in, const char* field) {
  In m = in.Sub(field);
  std::map<std::uint16_t, std::uint64_t> out;
  while (!m.AtEnd()) {
    const std::uint16_t k = m.U16(field);
    out[k] = m.U64(field);
  }
  return out;
}

void WriteU16U64Map(Out& o, const std::map<std::uint16_t, std::uint64_t>& m) {
  o.U32(static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    o.U16(k);
    o.U64(v);
  }
}

}  // namespace

std::string OpName(std::uint8_t op) {
  switch (op) {
    case kHeader: return "Header";
    case kFooter: return "Footer";
    case kSchema: return "Schema";
    case kChannel: return "Channel";
    case kMessage: return "Message";
    case kChunk: return "Chunk";
    case kMessageIndex: return "MessageIndex";
    case kChunkIndex: return "ChunkIndex";
    case kAttachment: return "Attachment";
    case kAttachmentIndex: return "AttachmentIndex";
    case kStatistics: return "Statistics";
    case kMetadata: return "Metadata";
    case kMetadataIndex: return "MetadataIndex";
    case kSummaryOffset: return "SummaryOffset";
    case kDataEnd: return "DataEnd";
    default: return fmt::format("opcode 0x{:02x}", op);
  }
}

void AppendHeader(std::vector<std::uint8_t>& out, const Header& r) {
  RecordOut o(out, kHeader);
  o.String(r.profile);
  o.String(r.library);
}

void AppendFooter(std::vector<std::uint8_t>& out, const Footer& r) {
  RecordOut o(out, kFooter);
  o.U64(r.summary_start);
  o.U64(r.summary_offset_start);
  o.U32(r.summary_crc);
}

void AppendSchema(std::vector<std::uint8_t>& out, const Schema& r) {
  RecordOut o(out, kSchema);
  o.U16(r.id);
  o.String(r.name);
  o.String(r.encoding);
  o.String(r.data);  // uint32-length-prefixed bytes: the same layout as a string
}

void AppendChannel(std::vector<std::uint8_t>& out, const Channel& r) {
  RecordOut o(out, kChannel);
  o.U16(r.id);
  o.U16(r.schema_id);
  o.String(r.topic);
  o.String(r.message_encoding);
  const std::size_t at = o.Reserve(4);
  for (const auto& [k, v] : r.metadata) {
    o.String(k);
    o.String(v);
  }
  o.Patch(at, 4);
}

void AppendMessage(std::vector<std::uint8_t>& out, const MessageView& r) {
  RecordOut o(out, kMessage);
  o.U16(r.channel_id);
  o.U32(r.sequence);
  o.U64(r.log_time);
  o.U64(r.publish_time);
  o.Raw(r.data, r.size);
}

void AppendChunk(std::vector<std::uint8_t>& out, const ChunkHeader& r, const std::uint8_t* records,
                 std::size_t records_size) {
  RecordOut o(out, kChunk);
  o.U64(r.message_start_time);
  o.U64(r.message_end_time);
  o.U64(r.uncompressed_size);
  o.U32(r.uncompressed_crc);
  o.String(r.compression);
  o.U64(records_size);
  o.Raw(records, records_size);
}

void AppendMessageIndex(std::vector<std::uint8_t>& out, const MessageIndex& r) {
  RecordOut o(out, kMessageIndex);
  o.U16(r.channel_id);
  o.U32(static_cast<std::uint32_t>(r.records.size() * 16));
  for (const auto& [t, off] : r.records) {
    o.U64(t);
    o.U64(off);
  }
}

void AppendChunkIndex(std::vector<std::uint8_t>& out, const ChunkIndex& r) {
  RecordOut o(out, kChunkIndex);
  o.U64(r.message_start_time);
  o.U64(r.message_end_time);
  o.U64(r.chunk_start_offset);
  o.U64(r.chunk_length);
  WriteU16U64Map(o, r.message_index_offsets);
  o.U64(r.message_index_length);
  o.String(r.compression);
  o.U64(r.compressed_size);
  o.U64(r.uncompressed_size);
}

void AppendStatistics(std::vector<std::uint8_t>& out, const Statistics& r) {
  RecordOut o(out, kStatistics);
  o.U64(r.message_count);
  o.U16(r.schema_count);
  o.U32(r.channel_count);
  o.U32(r.attachment_count);
  o.U32(r.metadata_count);
  o.U32(r.chunk_count);
  o.U64(r.message_start_time);
  o.U64(r.message_end_time);
  WriteU16U64Map(o, r.channel_message_counts);
}

void AppendSummaryOffset(std::vector<std::uint8_t>& out, const SummaryOffset& r) {
  RecordOut o(out, kSummaryOffset);
  o.U8(r.group_opcode);
  o.U64(r.group_start);
  o.U64(r.group_length);
}

void AppendDataEnd(std::vector<std::uint8_t>& out, const DataEnd& r) {
  RecordOut o(out, kDataEnd);
  o.U32(r.data_section_crc);
}

Header ParseHeader(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kHeader, offset);
  Header r;
  r.profile = in.String("profile");
  r.library = in.String("library");
  return r;
}

Footer ParseFooter(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kFooter, offset);
  Footer r;
  r.summary_start = in.U64("summary_start");
  r.summary_offset_start = in.U64("summary_offset_start");
  r.summary_crc = in.U32("summary_crc");
  return r;
}

Schema ParseSchema(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kSchema, offset);
  Schema r;
  r.id = in.U16("id");
  r.name = in.String("name");
  r.encoding = in.String("encoding");
  r.data = in.String("data");
  return r;
}

Channel ParseChannel(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kChannel, offset);
  Channel r;
  r.id = in.U16("id");
  r.schema_id = in.U16("schema_id");
  r.topic = in.String("topic");
  r.message_encoding = in.String("message_encoding");
  In m = in.Sub("metadata");
  while (!m.AtEnd()) {
    std::string k = m.String("metadata key");
    r.metadata[k] = m.String("metadata value");
  }
  return r;
}

MessageView ParseMessage(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kMessage, offset);
  MessageView r;
  r.channel_id = in.U16("channel_id");
  r.sequence = in.U32("sequence");
  r.log_time = in.U64("log_time");
  r.publish_time = in.U64("publish_time");
  r.size = static_cast<std::size_t>(in.Left());
  r.data = in.Take(r.size, "data");
  return r;
}

ChunkHeader ParseChunk(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset, const std::uint8_t** records,
                       std::uint64_t* records_size) {
  In in(c, size, kChunk, offset);
  ChunkHeader r;
  r.message_start_time = in.U64("message_start_time");
  r.message_end_time = in.U64("message_end_time");
  r.uncompressed_size = in.U64("uncompressed_size");
  r.uncompressed_crc = in.U32("uncompressed_crc");
  r.compression = in.String("compression");
  *records_size = in.U64("records length");
  *records = in.Take(*records_size, "records");
  return r;
}

MessageIndex ParseMessageIndex(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kMessageIndex, offset);
  MessageIndex r;
  r.channel_id = in.U16("channel_id");
  In a = in.Sub("records");
  while (!a.AtEnd()) {
    const std::uint64_t t = a.U64("records log_time");
    r.records.emplace_back(t, a.U64("records offset"));
  }
  return r;
}

ChunkIndex ParseChunkIndex(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kChunkIndex, offset);
  ChunkIndex r;
  r.message_start_time = in.U64("message_start_time");
  r.message_end_time = in.U64("message_end_time");
  r.chunk_start_offset = in.U64("chunk_start_offset");
  r.chunk_length = in.U64("chunk_length");
  r.message_index_offsets = ReadU16U64Map(in, "message_index_offsets");
  r.message_index_length = in.U64("message_index_length");
  r.compression = in.String("compression");
  r.compressed_size = in.U64("compressed_size");
  r.uncompressed_size = in.U64("uncompressed_size");
  return r;
}

Statistics ParseStatistics(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kStatistics, offset);
  Statistics r;
  r.message_count = in.U64("message_count");
  r.schema_count = in.U16("schema_count");
  r.channel_count = in.U32("channel_count");
  r.attachment_count = in.U32("attachment_count");
  r.metadata_count = in.U32("metadata_count");
  r.chunk_count = in.U32("chunk_count");
  r.message_start_time = in.U64("message_start_time");
  r.message_end_time = in.U64("message_end_time");
  r.channel_message_counts = ReadU16U64Map(in, "channel_message_counts");
  return r;
}

SummaryOffset ParseSummaryOffset(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kSummaryOffset, offset);
  SummaryOffset r;
  r.group_opcode = in.U8("group_opcode");
  r.group_start = in.U64("group_start");
  r.group_length = in.U64("group_length");
  return r;
}

DataEnd ParseDataEnd(const std::uint8_t* c, std::uint64_t size, std::uint64_t offset) {
  In in(c, size, kDataEnd, offset);
  return DataEnd{in.U32("data_section_crc")};
}

}  // namespace footfall::bag::mcap
