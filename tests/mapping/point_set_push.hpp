// Tests' way of building a PointSet one point at a time (the mapper fills it in bulk).
#pragma once

#include "footfall/mapping/point_set.hpp"

namespace footfall::mapping {

inline void Push(PointSet* p, double x, double y, double z) {
  p->Reserve(p->size + 1);
  p->x[p->size] = static_cast<float>(x);
  p->y[p->size] = static_cast<float>(y);
  p->z[p->size] = static_cast<float>(z);
  ++p->size;
}

}  // namespace footfall::mapping
