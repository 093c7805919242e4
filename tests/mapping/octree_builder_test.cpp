// OctreeBuilder: Encode writes exactly the bytes of OctoMap's own Build + writeBinaryData.
#include "footfall/mapping/octree_builder.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>

namespace footfall::mapping {
namespace {

PointSet RandomPoints(int n, double lo, double hi, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  PointSet p;
  p.Reserve(n);
  for (int i = 0; i < n; ++i) {
    p.x[i] = static_cast<float>(u(rng));
    p.y[i] = static_cast<float>(u(rng));
    p.z[i] = static_cast<float>(0.1 * u(rng));
  }
  p.size = n;
  return p;
}

TEST(OctreeBuilder, EncodeMatchesOctomapByteForByte) {
  for (double res : {0.01, 0.005, 0.03}) {
    for (int n : {1, 2, 50, 5000}) {
      PointSet pts = RandomPoints(n, -1.3, 2.1, static_cast<std::uint32_t>(n));
      if (n >= 2) {  // a duplicate leaf
        pts.x[1] = pts.x[0];
        pts.y[1] = pts.y[0];
        pts.z[1] = pts.z[0];
      }
      OctreeBuilder a, b;
      std::vector<std::int8_t> expected, got;
      a.Build(pts, res);
      a.Serialize(&expected);
      b.Encode(pts, res, &got);
      ASSERT_FALSE(expected.empty());
      EXPECT_EQ(got, expected) << "res " << res << " n " << n;
      auto back = OctreeBuilder::Deserialize(got, res);
      EXPECT_EQ(back->getNumLeafNodes(), a.tree().getNumLeafNodes());
    }
  }
}

TEST(OctreeBuilder, EmptyTreeHasNoBytes) {
  OctreeBuilder b;
  std::vector<std::int8_t> bytes{1, 2, 3};
  b.Encode(PointSet{}, 0.01, &bytes);
  EXPECT_TRUE(bytes.empty());
  b.Build(PointSet{}, 0.01);
  b.Serialize(&bytes);
  EXPECT_TRUE(bytes.empty());
  EXPECT_EQ(OctreeBuilder::Deserialize(bytes, 0.01)->size(), 0u);
}

}  // namespace
}  // namespace footfall::mapping
