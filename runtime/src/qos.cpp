#include "footfall/runtime/qos.hpp"

#include <fmt/format.h>

namespace footfall::runtime {

std::string QosProfile::Validate() const {
  if (depth < 1) return fmt::format("depth must be >= 1, got {}", depth);
  if (!(deadline_s >= 0.0)) return fmt::format("deadline_s must be >= 0, got {}", deadline_s);
  if (!(liveliness_lease_s >= 0.0))
    return fmt::format("liveliness_lease_s must be >= 0, got {}", liveliness_lease_s);
  return "";
}

std::string QosProfile::ToString() const {
  return fmt::format("{}, {}, keep_last {}{}{}{}",
                     reliability == Reliability::kReliable ? "reliable" : "best_effort",
                     durability == Durability::kVolatile ? "volatile" : "transient_local", depth,
                     deadline_s > 0 ? fmt::format(", deadline {} s", deadline_s) : "",
                     liveliness_lease_s > 0 ? fmt::format(", lease {} s", liveliness_lease_s) : "",
                     cross_process ? "" : ", intra-process only");
}

}  // namespace footfall::runtime
