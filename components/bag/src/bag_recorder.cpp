#include "footfall/bag/bag_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "footfall/bag/ros2_conventions.hpp"

namespace footfall::bag {

BagRecorder::BagRecorder(const std::string& path, BagRecorderOptions options)
    : options_(std::move(options)), schema_(runtime::IdlSchema::BuiltIn()) {
  if (!(options_.flush_period_s > 0)) throw std::invalid_argument("bag record: flush period must be > 0 s");
  if (!(options_.discovery_period_s > 0)) throw std::invalid_argument("bag record: discovery period must be > 0 s");
  if (options_.reader_depth < 1) throw std::invalid_argument("bag record: reader depth must be >= 1");
  for (const auto& t : options_.topics)
    if (t.empty() || t[0] != '/') throw std::invalid_argument("bag record: topic '" + t + "' must start with '/'");
  writer_ = std::make_unique<McapWriter>(path, options_.writer);
  runtime::DdsOptions dds = options_.dds;
  dds.participant_name = "footfall_bag_recorder";
  participant_ = std::make_unique<runtime::DdsParticipant>(dds);
  inspector_ = std::make_unique<runtime::DdsInspector>(options_.dds);
  write_thread_ = std::thread([this] { WriteLoop(); });
  discover_thread_ = std::thread([this] { DiscoverLoop(); });
}

BagRecorder::~BagRecorder() { Stop(); }

bool BagRecorder::Wanted(const std::string& ros_topic) const {
  if (std::find(options_.exclude.begin(), options_.exclude.end(), ros_topic) != options_.exclude.end()) return false;
  return options_.topics.empty() ||
         std::find(options_.topics.begin(), options_.topics.end(), ros_topic) != options_.topics.end();
}

void BagRecorder::SetFailed(const std::string& error) {
  if (!failed_.exchange(true)) error_ = error;
  queue_cv_.notify_all();
}

void BagRecorder::DiscoverLoop() {
  while (!stop_ && !failed_) {
    for (const auto& t : inspector_->Topics()) {
      if (t.writers == 0 || t.ros_name.empty() || t.ros_name[0] != '/' || !Wanted(t.ros_name)) continue;
      {
        std::lock_guard<std::mutex> lock(topics_mutex_);
        if (recorded_.count(t.ros_name)) continue;
        if (std::find_if(skipped_.begin(), skipped_.end(), [&](const std::string& s) {
              return s.rfind(t.ros_name + ":", 0) == 0;
            }) != skipped_.end())
          continue;
      }
      Subscribe(t);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.discovery_period_s));
  }
}

void BagRecorder::Subscribe(const runtime::DiscoveredTopic& t) {
  // The reader asks for what every publisher offers: reliable only if all are (a reliable
  // reader does not match a best-effort writer), transient-local likewise, so latched
  // samples published before the recorder started are recorded too.
  std::vector<OfferedQos> offered;
  bool all_reliable = true, all_transient = true;
  for (const auto& e : t.endpoints) {
    if (!e.writer) continue;
    offered.push_back({e.reliable, e.transient_local, options_.reader_depth});
    all_reliable = all_reliable && e.reliable;
    all_transient = all_transient && e.transient_local;
  }
  std::uint16_t schema_id = 0;
  std::string note;
  {
    std::lock_guard<std::mutex> lock(writer_mutex_);
    if (failed_) return;
    try {
      try {
        schema_id = writer_->AddSchema(RosTypeName(t.type_name), "ros2idl", Ros2IdlSchema(schema_, t.type_name));
      } catch (const runtime::IdlError& e) {
        note = fmt::format("{}: type '{}' has no IDL here ({}); recorded without a schema", t.ros_name, t.type_name,
                           e.what());
      }
      const std::uint16_t channel = writer_->AddChannel(schema_id, t.ros_name, "cdr",
                                                        {{"offered_qos_profiles", OfferedQosYaml(offered)}});
      runtime::QosProfile qos;
      qos.reliability = all_reliable ? runtime::Reliability::kReliable : runtime::Reliability::kBestEffort;
      qos.durability =
          all_reliable && all_transient ? runtime::Durability::kTransientLocal : runtime::Durability::kVolatile;
      qos.depth = options_.reader_depth;
      Recorded rec;
      rec.channel = channel;
      rec.reader = participant_->CreateReader(
          t.ros_name, t.type_name, RawTypeFactory(t.type_name), qos, [] { return std::make_shared<RawSample>(); },
          [this, channel](std::shared_ptr<void> sample, const runtime::MessageInfo& info) {
            auto raw = std::static_pointer_cast<RawSample>(sample);
            if (failed_ || stop_) {
              dropped_.fetch_add(1);
              return;
            }
            std::lock_guard<std::mutex> qlock(queue_mutex_);
            if (queue_bytes_ + raw->size() > options_.max_queue_bytes) {
              dropped_.fetch_add(1);
              return;
            }
            queue_bytes_ += raw->size();
            queue_.push_back({channel, static_cast<std::uint64_t>(info.reception_timestamp_ns),
                              static_cast<std::uint64_t>(info.source_timestamp_ns), std::move(raw)});
            queue_cv_.notify_one();
          });
      std::lock_guard<std::mutex> tlock(topics_mutex_);
      recorded_[t.ros_name] = std::move(rec);
      if (!note.empty()) skipped_.push_back(note);
    } catch (const BagWriteError& e) {
      SetFailed(e.what());
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> tlock(topics_mutex_);
      skipped_.push_back(fmt::format("{}: {}", t.ros_name, e.what()));
    }
  }
}

void BagRecorder::WriteLoop() {
  std::vector<Pending> batch;
  auto last_flush = std::chrono::steady_clock::now();
  const auto flush_period = std::chrono::duration<double>(options_.flush_period_s);
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_cv_.wait_for(lock, std::chrono::milliseconds(50), [&] { return !queue_.empty() || stop_; });
      batch.swap(queue_);
      queue_bytes_ = 0;
    }
    if (failed_) {
      dropped_.fetch_add(batch.size());
      batch.clear();
      if (stop_) return;
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(writer_mutex_);
      try {
        for (const auto& p : batch) {
          writer_->Write(p.channel, sequence_[p.channel]++, p.log_time, p.publish_time, p.sample->data(),
                         p.sample->size());
        }
        if (std::chrono::steady_clock::now() - last_flush >= flush_period) {
          writer_->FlushChunk();
          last_flush = std::chrono::steady_clock::now();
        }
      } catch (const BagWriteError& e) {
        SetFailed(e.what());
      }
    }
    batch.clear();
    if (stop_) {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      if (queue_.empty()) return;
    }
  }
}

BagRecorderStatus BagRecorder::status() const {
  BagRecorderStatus s;
  {
    std::lock_guard<std::mutex> lock(writer_mutex_);
    s.messages = writer_->stats().messages;
    s.bytes = writer_->stats().message_bytes;
    s.error = error_;
  }
  s.dropped = dropped_.load();
  s.failed = failed_.load();
  std::lock_guard<std::mutex> lock(topics_mutex_);
  for (const auto& [name, r] : recorded_) s.topics.push_back(name);
  s.skipped = skipped_;
  return s;
}

BagRecorderStatus BagRecorder::Stop() {
  if (stopped_) return final_;
  stopped_ = true;
  stop_ = true;
  if (discover_thread_.joinable()) discover_thread_.join();
  {
    // No more samples: readers go before the queue is drained for the last time.
    std::lock_guard<std::mutex> lock(topics_mutex_);
    for (auto& [name, r] : recorded_) r.reader.reset();
  }
  queue_cv_.notify_all();
  if (write_thread_.joinable()) write_thread_.join();
  {
    std::lock_guard<std::mutex> lock(writer_mutex_);
    try {
      writer_->Close();
    } catch (const BagWriteError& e) {
      if (!failed_.exchange(true)) error_ = e.what();
    }
  }
  inspector_.reset();
  final_ = status();
  participant_.reset();
  return final_;
}

}  // namespace footfall::bag

