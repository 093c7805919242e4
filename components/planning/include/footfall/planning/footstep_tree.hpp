// The footstep tree T of Algorithm 1 (paper Sec. V, Fig. 3b): nodes are footsteps, each
// linked to the support footstep it was sampled from; every root-to-node chain is a
// footstep path. Preallocated: Reset() and Insert() never allocate.
#pragma once

#include <vector>

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/random.hpp"

namespace footfall::planning {

class FootstepTree {
 public:
  struct Node {
    Footstep step;
    Heading heading;         ///< cos and sin of step.yaw
    int parent = -1;         ///< index of the support footstep, -1 for the root
    int depth = 0;           ///< steps from the root (root = 0)
    double safety_sum = 0;   ///< f_safety of the path root..this (Eq. 2, normalised terms)
    double yaw_cost_sum = 0; ///< sum of |yaw - commanded heading| along the path, rad
    double forward_sum = 0;  ///< sum of the steps' saturated advances (forward bias)
    double objective = 0;    ///< J of the path root..this (set by the planner)
  };

  /// How RandomSupportFootstep draws q_sup.
  enum class Selection {
    kUniformNode,   ///< every expandable node equally likely (the paper's "random")
    kUniformDepth,  ///< a depth level uniformly among those with expandable nodes, then a
                    ///< node uniformly in it (Footfall: shallow levels keep being widened
                    ///< while the tree is stuck, so dead-end first steps do not starve it)
  };

  /// Room for `capacity` nodes (root included), >= 1, and paths up to `max_depth_capacity`.
  FootstepTree(int capacity, int max_depth_capacity, Selection selection = Selection::kUniformDepth);

  /// T <- {q_init} (Algorithm 1, line 1); nodes at `max_depth` are not expanded further.
  void Reset(const Footstep& root, int max_depth);

  /// Algorithm 1, line 3: RandomSupportFootstep(T), a node that can still take a step
  /// (depth < max_depth), drawn as `selection` says. Returns its index.
  int RandomSupportFootstep(Rng& rng) const;

  /// Algorithm 1, lines 6-7: connect q_sup (index `parent`) with q_rand and insert q_rand.
  /// Returns the new node's index (for the caller to set its objective), or -1 when full.
  int Insert(int parent, const Footstep& step, double yaw_cost, double forward);
  /// The same with the step's heading given.
  int Insert(int parent, const Footstep& step, const Heading& heading, double yaw_cost,
             double forward);

  /// Algorithm 1, line 10: P <- FootstepPathCandidates(T), the paths with the most steps
  /// (the first criterion of the ordering: more steps first); fills `out` with the index
  /// of each candidate's last footstep. `out` keeps its capacity (no allocation once it
  /// has reached the tree's).
  void FootstepPathCandidates(std::vector<int>* out) const;

  /// Algorithm 1, line 11 and Eq. 1: p* = argmax over P of the objective (f_safety plus the
  /// forward bias). Returns the last node of p*, or 0 (the root) when P is empty. Ties go
  /// to the earlier node, so the answer is deterministic.
  int BestFootstepPath(const std::vector<int>& candidates) const;

  /// Writes the path root..last (root excluded) in walking order; returns its length.
  int ExtractPath(int last, Footstep* out, int max_out) const;

  Node& node(int i) { return nodes_[static_cast<std::size_t>(i)]; }
  const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(nodes_.size()); }
  bool full() const { return size_ >= capacity(); }
  int max_depth() const { return max_depth_; }
  int deepest() const { return deepest_; }

 private:
  std::vector<Node> nodes_;
  Selection selection_;
  std::vector<int> expandable_;  ///< indices of nodes with depth < max_depth_
  int num_expandable_ = 0;
  std::vector<std::vector<int>> by_depth_;  ///< expandable node indices per depth
  std::vector<int> num_by_depth_;
  std::vector<int> levels_;                 ///< depths with expandable nodes
  int num_levels_ = 0;
  int size_ = 0;
  int max_depth_ = 1;
  int deepest_ = 0;
};

}  // namespace footfall::planning
