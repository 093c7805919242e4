#include "footfall/runtime/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::runtime {

int LatencyHistogram::BinOf(std::int64_t ns) {
  if (ns < 0) ns = 0;
  const std::int64_t us = ns / 1000;
  if (us < kFineBins) return static_cast<int>(us);
  const std::int64_t coarse = (us - kFineBins) / 100;
  return static_cast<int>(std::min<std::int64_t>(kFineBins + coarse, kBins - 1));
}

double LatencyHistogram::UpperEdgeUs(int bin) {
  if (bin < kFineBins) return bin + 1.0;
  return kFineBins + (bin - kFineBins + 1) * 100.0;
}

void LatencyHistogram::Record(std::int64_t ns) {
  bins_[static_cast<std::size_t>(BinOf(ns))].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
  std::int64_t prev = max_ns_.load(std::memory_order_relaxed);
  while (ns > prev && !max_ns_.compare_exchange_weak(prev, ns, std::memory_order_relaxed)) {
  }
}

double LatencyHistogram::QuantileUs(double q) const {
  std::uint64_t total = 0;
  for (const auto& b : bins_) total += b.load(std::memory_order_relaxed);
  if (total == 0) return 0.0;
  const auto target = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * total));
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
    if (seen >= std::max<std::uint64_t>(target, 1)) return UpperEdgeUs(i);
  }
  return UpperEdgeUs(kBins - 1);
}

void LatencyHistogram::Reset() {
  for (auto& b : bins_) b.store(0, std::memory_order_relaxed);
  count_.store(0);
  max_ns_.store(0);
}

}  // namespace footfall::runtime
