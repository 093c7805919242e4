// The planner's random numbers: SplitMix64 (Steele, Lea, Flood, 2014), tiny and fast, with
// the same sequence on every platform (std::uniform_real_distribution is not specified
// bit for bit), so a seed gives the same plan everywhere.
#pragma once

#include <cstdint>

namespace footfall::planning {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : state_(seed) {}
  void Seed(std::uint64_t seed) { state_ = seed; }

  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0.
  int Index(int n) {
    return static_cast<int>((static_cast<unsigned __int128>(Next()) * static_cast<unsigned>(n)) >> 64);
  }

 private:
  std::uint64_t state_;
};

}  // namespace footfall::planning
