// FootstepTree: the tree T of Algorithm 1 and its path selection (Eq. 1).
#include "footfall/planning/footstep_tree.hpp"

#include <gtest/gtest.h>

namespace footfall::planning {
namespace {

Footstep At(double x, Side side) {
  Footstep q;
  q.x = x;
  q.side = side;
  return q;
}

TEST(FootstepTree, CandidatesAreTheDeepestPathsAndTheBestHasTheHighestObjective) {
  FootstepTree t(16, 8);
  t.Reset(At(0, Side::kRight), 3);
  const int a = t.Insert(0, At(1, Side::kLeft), 0.0, 0.0);
  const int b = t.Insert(0, At(2, Side::kLeft), 0.0, 0.0);
  const int a1 = t.Insert(a, At(3, Side::kRight), 0.0, 0.0);
  const int b1 = t.Insert(b, At(4, Side::kRight), 0.0, 0.0);
  t.node(a1).objective = 1.0;
  t.node(b1).objective = 2.0;
  t.node(a).objective = 50.0;  // shorter: more steps come first whatever its score
  std::vector<int> p;
  t.FootstepPathCandidates(&p);
  EXPECT_EQ(p, (std::vector<int>{a1, b1}));
  EXPECT_EQ(t.BestFootstepPath(p), b1);
  Footstep path[8];
  ASSERT_EQ(t.ExtractPath(b1, path, 8), 2);
  EXPECT_EQ(path[0].x, 2);
  EXPECT_EQ(path[1].x, 4);
  ASSERT_EQ(t.ExtractPath(b1, path, 1), 1);  // truncated to the first steps
  EXPECT_EQ(path[0].x, 2);
  EXPECT_EQ(t.node(b1).depth, 2);
}

TEST(FootstepTree, SupportSelectionNeverPicksANodeAtMaxDepth) {
  for (auto sel : {FootstepTree::Selection::kUniformNode, FootstepTree::Selection::kUniformDepth}) {
    FootstepTree t(64, 8, sel);
    t.Reset(At(0, Side::kRight), 2);
    Rng rng(5);
    for (int i = 0; i < 40; ++i) {
      const int sup = t.RandomSupportFootstep(rng);
      ASSERT_LT(t.node(sup).depth, 2);
      t.Insert(sup, At(i, Other(t.node(sup).step.side)), 0.0, 0.0);
    }
    EXPECT_EQ(t.deepest(), 2);
  }
}

TEST(FootstepTree, DepthBalancedSelectionKeepsWideningTheRoot) {
  // A chain root -> 1 -> 2 -> ... : uniform-by-node picks the root 1/n of the time,
  // uniform-by-depth 1/levels.
  FootstepTree t(64, 8, FootstepTree::Selection::kUniformDepth);
  t.Reset(At(0, Side::kRight), 8);
  int last = 0;
  for (int i = 0; i < 3; ++i) last = t.Insert(last, At(i + 1, Side::kLeft), 0.0, 0.0);
  for (int i = 0; i < 20; ++i) t.Insert(last, At(9, Side::kLeft), 0.0, 0.0);  // 20 at depth 4
  Rng rng(1);
  int root = 0;
  for (int i = 0; i < 5000; ++i) root += t.RandomSupportFootstep(rng) == 0;
  EXPECT_NEAR(root / 5000.0, 1.0 / 5.0, 0.03);
}

TEST(FootstepTree, InsertStopsWhenFull) {
  FootstepTree t(3, 8);
  t.Reset(At(0, Side::kRight), 4);
  EXPECT_GE(t.Insert(0, At(1, Side::kLeft), 0.0, 0.0), 0);
  EXPECT_GE(t.Insert(0, At(1, Side::kLeft), 0.0, 0.0), 0);
  EXPECT_TRUE(t.full());
  EXPECT_EQ(t.Insert(0, At(1, Side::kLeft), 0.0, 0.0), -1);
  t.Reset(At(0, Side::kRight), 4);
  EXPECT_EQ(t.size(), 1);
}

}  // namespace
}  // namespace footfall::planning
