// A fixed-bin histogram of durations that a real-time thread can write without locks or
// allocation while another thread reads percentiles from it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace footfall::runtime {

class LatencyHistogram {
 public:
  /// 1 us bins up to 2 ms, then 100 us bins up to 100 ms; larger values land in the last bin.
  static constexpr int kFineBins = 2000;
  static constexpr int kCoarseBins = 980;
  static constexpr int kBins = kFineBins + kCoarseBins;

  void Record(std::int64_t ns);
  /// The value at quantile q in [0, 1], in microseconds (bin upper edge); 0 if empty.
  double QuantileUs(double q) const;
  double MaxUs() const { return static_cast<double>(max_ns_.load(std::memory_order_relaxed)) * 1e-3; }
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  void Reset();

 private:
  static int BinOf(std::int64_t ns);
  static double UpperEdgeUs(int bin);
  std::array<std::atomic<std::uint32_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::int64_t> max_ns_{0};
};

}  // namespace footfall::runtime
