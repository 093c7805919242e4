// The test points of a footstep (paper Sec. V, Fig. 3c, Eq. 2): offsets from the sole
// centre in the foot's frame, and their RBF weights, computed once at construction.
#pragma once

#include <vector>

#include "footfall/planning/planner_options.hpp"

namespace footfall::planning {

class TestPoints {
 public:
  struct Point {
    double x = 0.0, y = 0.0;  ///< offset in the foot frame, m
    double weight = 0.0;      ///< w_k, normalised so a foot's weights sum to 1
  };

  TestPoints(const FootGeometry& foot, const TestPointOptions& options);

  /// Points spanning the sole (ValidityTest): every one must be on steppable terrain.
  const std::vector<Point>& validity() const { return validity_; }
  /// Points spanning the sole grown by score_margin (SafetyScore), weights w_k of Eq. 2:
  /// w_k = exp(-|x_k|^2 / (2 sigma^2)) / sum_j exp(-|x_j|^2 / (2 sigma^2)).
  const std::vector<Point>& score() const { return score_; }

 private:
  std::vector<Point> validity_;
  std::vector<Point> score_;
};

}  // namespace footfall::planning
