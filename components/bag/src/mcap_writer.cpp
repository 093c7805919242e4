#include "footfall/bag/mcap_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "footfall/bag/crc32.hpp"

namespace footfall::bag {

using namespace mcap;

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (!CompressionAvailable(options_.compression))
    throw std::invalid_argument("compression '" + CompressionName(options_.compression) + "' is not in this build");
  if (options_.chunk_size == 0) throw std::invalid_argument("chunk_size must be positive");
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw BagWriteError(fmt::format("cannot create '{}': {}", path, std::strerror(errno)), errno == ENOSPC);
  std::vector<std::uint8_t> head(std::begin(kMagic), std::end(kMagic));
  AppendHeader(head, Header{options_.profile, options_.library});
  WriteOut(head);
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const std::exception&) {
    // The file still ends on a record boundary; the caller chose not to hear why.
  }
  if (fd_ >= 0) ::close(fd_);
}

void McapWriter::Fail(const std::string& doing, int err) {
  failed_ = true;
  // Cut a partly written group off, so the file ends where the last complete one ended.
  if (fd_ >= 0 && ::ftruncate(fd_, static_cast<off_t>(offset_)) == 0) ::lseek(fd_, static_cast<off_t>(offset_), SEEK_SET);
  const bool full = err == ENOSPC || err == EFBIG || err == EDQUOT;
  throw BagWriteError(fmt::format("{} '{}' at offset {}: {}{}", doing, path_, offset_, std::strerror(err),
                                  full ? " (the disk or the file size limit is full; the file keeps everything up "
                                         "to that offset)"
                                       : ""),
                      full);
}

void McapWriter::WriteOut(const std::vector<std::uint8_t>& bytes) {
  if (failed_) throw BagWriteError(fmt::format("'{}': an earlier write failed; nothing more is written", path_), true);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail("cannot write", errno);
    }
    if (n == 0) Fail("cannot write", ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  data_crc_ = Crc32Update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
  stats_.file_bytes = offset_;
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  for (const auto& s : schemas_)
    if (s.name == name && s.encoding == encoding && s.data == data) return s.id;
  if (schemas_.size() >= 65535) throw std::invalid_argument("more than 65535 schemas");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  std::vector<std::uint8_t> rec;
  AppendSchema(rec, s);
  WriteOut(rec);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size())
    throw std::invalid_argument(fmt::format("channel '{}': no schema with id {}", topic, schema_id));
  if (channels_.size() >= 65535) throw std::invalid_argument("more than 65535 channels");
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  std::vector<std::uint8_t> rec;
  AppendChannel(rec, c);
  WriteOut(rec);
  channels_.push_back(std::move(c));
  return channels_.back().id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                       std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument(fmt::format("message for channel {}, which was never added", channel_id));
  if (closed_) throw std::logic_error("McapWriter::Write after Close");
  if (chunk_index_.empty() || log_time < chunk_start_time_) chunk_start_time_ = log_time;
  if (chunk_index_.empty() || log_time > chunk_end_time_) chunk_end_time_ = log_time;
  auto& index = chunk_index_[channel_id];
  index.channel_id = channel_id;
  index.records.emplace_back(log_time, chunk_.size());
  AppendMessage(chunk_, MessageView{channel_id, sequence, log_time, publish_time, data, size});

  chunk_message_bytes_ += size;
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  ChunkIndex ci;
  ci.message_start_time = chunk_start_time_;
  ci.message_end_time = chunk_end_time_;
  ci.chunk_start_offset = offset_;
  ci.compression = CompressionName(options_.compression);
  ci.uncompressed_size = chunk_.size();

  ChunkHeader ch{chunk_start_time_, chunk_end_time_, chunk_.size(), Crc32(chunk_.data(), chunk_.size()),
                 ci.compression};
  scratch_.clear();
  if (options_.compression == Compression::kNone) {
    AppendChunk(scratch_, ch, chunk_.data(), chunk_.size());
    ci.compressed_size = chunk_.size();
  } else {
    Compress(options_.compression, chunk_.data(), chunk_.size(), options_.zstd_level, &compressed_);
    AppendChunk(scratch_, ch, compressed_.data(), compressed_.size());
    ci.compressed_size = compressed_.size();
  }
  ci.chunk_length = scratch_.size();
  // One Message Index per channel, in channel id order, entries in log_time order (a
  // reader merging channels relies on it; arrival order can differ by a few ns).
  for (auto& [id, index] : chunk_index_) {
    std::stable_sort(index.records.begin(), index.records.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    ci.message_index_offsets[id] = offset_ + scratch_.size();
    AppendMessageIndex(scratch_, index);
  }
  ci.message_index_length = offset_ + scratch_.size() - ci.message_index_offsets.begin()->second;
  WriteOut(scratch_);

  // Counted once on disk: the statistics describe the file, not what was handed in.
  for (const auto& [id, index] : chunk_index_) {
    statistics_.message_count += index.records.size();
    stats_.messages += index.records.size();
    statistics_.channel_message_counts[id] += index.records.size();
  }
  if (statistics_.chunk_count == 0 || ci.message_start_time < statistics_.message_start_time)
    statistics_.message_start_time = ci.message_start_time;
  statistics_.message_end_time = std::max(statistics_.message_end_time, ci.message_end_time);
  stats_.message_bytes += chunk_message_bytes_;
  chunk_message_bytes_ = 0;
  ++stats_.chunks;
  stats_.uncompressed_chunk_bytes += ci.uncompressed_size;
  stats_.compressed_chunk_bytes += ci.compressed_size;
  ++statistics_.chunk_count;
  chunk_index_.clear();
  chunk_.clear();
  chunk_indexes_.push_back(std::move(ci));
}

void McapWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (failed_) {
    // The failed write was cut off; what is on disk is complete. The summary is small and
    // the cut freed room, so try to finish the file (once) without the lost chunk.
    failed_ = false;
    chunk_.clear();
    chunk_index_.clear();
    chunk_message_bytes_ = 0;
  } else {
    FlushChunk();
  }
  std::vector<std::uint8_t> tail;
  AppendDataEnd(tail, DataEnd{data_crc_});
  const std::uint64_t summary_start = offset_ + tail.size();

  // The summary, grouped by opcode, and one Summary Offset per group.
  std::vector<std::uint8_t> summary;
  std::vector<SummaryOffset> groups;
  auto group = [&](std::uint8_t op, auto&& append_all) {
    const std::size_t begin = summary.size();
    append_all();
    if (summary.size() > begin) groups.push_back({op, summary_start + begin, summary.size() - begin});
  };
  group(kSchema, [&] { for (const auto& s : schemas_) AppendSchema(summary, s); });
  group(kChannel, [&] { for (const auto& c : channels_) AppendChannel(summary, c); });
  group(kChunkIndex, [&] { for (const auto& ci : chunk_indexes_) AppendChunkIndex(summary, ci); });
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(kStatistics, [&] { AppendStatistics(summary, statistics_); });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) AppendSummaryOffset(summary, g);

  // Footer: its summary_crc covers the summary up to and including summary_offset_start.
  std::vector<std::uint8_t> footer;
  AppendFooter(footer, Footer{summary_start, summary_offset_start, 0});
  std::uint32_t crc = Crc32(summary.data(), summary.size());
  crc = Crc32Update(crc, footer.data(), footer.size() - 4);
  footer.resize(footer.size() - 4);
  for (int i = 0; i < 4; ++i) footer.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));

  tail.insert(tail.end(), summary.begin(), summary.end());
  tail.insert(tail.end(), footer.begin(), footer.end());
  tail.insert(tail.end(), std::begin(kMagic), std::end(kMagic));
  WriteOut(tail);
  if (::fsync(fd_) != 0 && errno != EINVAL) Fail("cannot sync", errno);
}

}  // namespace footfall::bag
