#include "footfall/planning/footstep_tree.hpp"

#include <algorithm>
#include <limits>

namespace footfall::planning {

FootstepTree::FootstepTree(int capacity, int max_depth_capacity, Selection selection)
    : nodes_(static_cast<std::size_t>(std::max(1, capacity))),
      selection_(selection),
      expandable_(static_cast<std::size_t>(std::max(1, capacity))),
      by_depth_(static_cast<std::size_t>(std::max(1, max_depth_capacity)),
                std::vector<int>(static_cast<std::size_t>(std::max(1, capacity)))),
      num_by_depth_(static_cast<std::size_t>(std::max(1, max_depth_capacity)), 0),
      levels_(static_cast<std::size_t>(std::max(1, max_depth_capacity)), 0) {}

void FootstepTree::Reset(const Footstep& root, int max_depth) {
  nodes_[0] = Node{};
  nodes_[0].step = root;
  nodes_[0].heading = Heading::Of(root.yaw);
  size_ = 1;
  deepest_ = 0;
  max_depth_ = std::min(max_depth, static_cast<int>(by_depth_.size()));
  num_expandable_ = 0;
  std::fill(num_by_depth_.begin(), num_by_depth_.end(), 0);
  num_levels_ = 0;
  if (max_depth_ > 0) {
    expandable_[num_expandable_++] = 0;
    by_depth_[0][0] = 0;
    num_by_depth_[0] = 1;
    levels_[num_levels_++] = 0;
  }
}

int FootstepTree::RandomSupportFootstep(Rng& rng) const {
  if (selection_ == Selection::kUniformNode) {
    return expandable_[static_cast<std::size_t>(rng.Index(num_expandable_))];
  }
  const int d = levels_[static_cast<std::size_t>(rng.Index(num_levels_))];
  const std::size_t du = static_cast<std::size_t>(d);
  return by_depth_[du][static_cast<std::size_t>(rng.Index(num_by_depth_[du]))];
}

int FootstepTree::Insert(int parent, const Footstep& step, double yaw_cost, double forward) {
  return Insert(parent, step, Heading::Of(step.yaw), yaw_cost, forward);
}

int FootstepTree::Insert(int parent, const Footstep& step, const Heading& heading,
                         double yaw_cost, double forward) {
  if (full()) return -1;
  const int i = size_++;
  const Node& p = nodes_[static_cast<std::size_t>(parent)];
  Node& n = nodes_[static_cast<std::size_t>(i)];
  n.step = step;
  n.heading = heading;
  n.parent = parent;
  n.depth = p.depth + 1;
  n.safety_sum = p.safety_sum + step.safety;
  n.yaw_cost_sum = p.yaw_cost_sum + yaw_cost;
  n.forward_sum = p.forward_sum + forward;
  n.objective = 0.0;
  if (n.depth < max_depth_) {
    expandable_[static_cast<std::size_t>(num_expandable_++)] = i;
    const std::size_t du = static_cast<std::size_t>(n.depth);
    if (num_by_depth_[du] == 0) levels_[static_cast<std::size_t>(num_levels_++)] = n.depth;
    by_depth_[du][static_cast<std::size_t>(num_by_depth_[du]++)] = i;
  }
  deepest_ = std::max(deepest_, n.depth);
  return i;
}

void FootstepTree::FootstepPathCandidates(std::vector<int>* out) const {
  out->clear();
  if (deepest_ == 0) return;
  for (int i = 1; i < size_; ++i) {
    if (nodes_[static_cast<std::size_t>(i)].depth == deepest_) out->push_back(i);
  }
}

int FootstepTree::BestFootstepPath(const std::vector<int>& candidates) const {
  int best = 0;
  double best_j = -std::numeric_limits<double>::infinity();
  for (int i : candidates) {
    const double j = nodes_[static_cast<std::size_t>(i)].objective;
    if (j > best_j) {
      best_j = j;
      best = i;
    }
  }
  return best;
}

int FootstepTree::ExtractPath(int last, Footstep* out, int max_out) const {
  const int n = std::min(nodes_[static_cast<std::size_t>(last)].depth, max_out);
  int i = last;
  // Walk up past the steps that do not fit, then fill from the back.
  for (int d = nodes_[static_cast<std::size_t>(last)].depth; d > n; --d) {
    i = nodes_[static_cast<std::size_t>(i)].parent;
  }
  for (int k = n - 1; k >= 0; --k) {
    out[k] = nodes_[static_cast<std::size_t>(i)].step;
    i = nodes_[static_cast<std::size_t>(i)].parent;
  }
  return n;
}

}  // namespace footfall::planning
