#include "footfall/planning/test_points.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::planning {
namespace {

// n evenly spaced values spanning [-half, half] (n = 1: the centre).
double Spread(int i, int n, double half) {
  return n == 1 ? 0.0 : -half + 2.0 * half * static_cast<double>(i) / (n - 1);
}

}  // namespace

TestPoints::TestPoints(const FootGeometry& foot, const TestPointOptions& o) {
  const double hl = 0.5 * foot.length, hw = 0.5 * foot.width;
  // Validity points: corners first, so most invalid samples fail on the first lookups.
  for (int iy = 0; iy < o.validity_ny; ++iy) {
    for (int ix = 0; ix < o.validity_nx; ++ix) {
      validity_.push_back({Spread(ix, o.validity_nx, hl), Spread(iy, o.validity_ny, hw), 0.0});
    }
  }
  std::stable_partition(validity_.begin(), validity_.end(), [&](const Point& p) {
    return std::abs(std::abs(p.x) - hl) < 1e-12 && std::abs(std::abs(p.y) - hw) < 1e-12;
  });
  for (Point& p : validity_) p.weight = 1.0 / static_cast<double>(validity_.size());

  // Safety points (Fig. 3c): a grid over the sole grown by the margin; RBF weights.
  const double sl = hl + o.score_margin, sw = hw + o.score_margin;
  double total = 0.0;
  for (int iy = 0; iy < o.score_ny; ++iy) {
    for (int ix = 0; ix < o.score_nx; ++ix) {
      Point p{Spread(ix, o.score_nx, sl), Spread(iy, o.score_ny, sw), 0.0};
      p.weight = std::exp(-(p.x * p.x + p.y * p.y) / (2.0 * o.rbf_sigma * o.rbf_sigma));
      total += p.weight;
      score_.push_back(p);
    }
  }
  for (Point& p : score_) p.weight /= total;
}

}  // namespace footfall::planning
