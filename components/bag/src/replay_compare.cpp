#include "footfall/bag/replay_compare.hpp"

#include <algorithm>

#include "footfall/bag/typed_cdr.hpp"

namespace footfall::bag {

namespace {

template <class T, class Clear>
RawSample Masked(const std::uint8_t* cdr, std::size_t size, Clear clear) {
  T msg;
  RawSample out;
  if (!FromCdr(cdr, size, &msg)) return RawSample(cdr, cdr + size);
  clear(&msg);
  if (!ToCdr(msg, &out)) return RawSample(cdr, cdr + size);
  return out;
}

}  // namespace

RawSample MaskWallClockFields(const std::string& dds_type, const std::uint8_t* cdr, std::size_t size) {
  using footfall::msg::FootstepPlan;
  using footfall::msg::TerrainMap;
  if (dds_type == runtime::MessageTraits<TerrainMap>::kDdsTypeName)
    return Masked<TerrainMap>(cdr, size, [](TerrainMap* m) { m->processing_time_us(0.0); });
  if (dds_type == runtime::MessageTraits<FootstepPlan>::kDdsTypeName)
    return Masked<FootstepPlan>(cdr, size, [](FootstepPlan* p) { p->planning_time_us(0.0); });
  return RawSample(cdr, cdr + size);
}

long FirstDifference(const RawSample& a, const RawSample& b) {
  const auto n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a[i] != b[i]) return static_cast<long>(i);
  return a.size() == b.size() ? -1 : static_cast<long>(n);
}

}  // namespace footfall::bag
