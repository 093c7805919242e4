// Time points and durations: integer nanoseconds, so simulated time is exact and
// lock-step runs are reproducible to the bit.
#pragma once

#include <cstdint>

namespace footfall::runtime {

/// A point in time on some clock (wall or simulated), nanoseconds since that clock's epoch.
struct Time {
  std::int64_t ns = 0;

  static constexpr Time FromSeconds(double s) { return Time{static_cast<std::int64_t>(s * 1e9)}; }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }
  friend constexpr bool operator<(Time a, Time b) { return a.ns < b.ns; }
  friend constexpr bool operator<=(Time a, Time b) { return a.ns <= b.ns; }
  friend constexpr bool operator>(Time a, Time b) { return a.ns > b.ns; }
  friend constexpr bool operator>=(Time a, Time b) { return a.ns >= b.ns; }
  friend constexpr bool operator==(Time a, Time b) { return a.ns == b.ns; }
  friend constexpr bool operator!=(Time a, Time b) { return a.ns != b.ns; }
};

/// Nanosecond helpers.
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::int64_t SecondsToNs(double s) { return static_cast<std::int64_t>(s * 1e9); }

}  // namespace footfall::runtime
