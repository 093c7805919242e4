// Stage 7 of Sec. IV: "the planes classified as traversable are ... converted into an
// octomap for the planner". One occupied leaf per traversable voxel.
//
// Two ways to the same bytes:
//  - Build + Serialize: an octomap::OcTree with updateNode per point (no ray casting:
//    insertPointCloud costs ~420 ms a frame) in lazy mode, inner nodes updated once, then
//    writeBinaryData. OctoMap allocates every node, which makes this the slowest stage.
//  - Encode: the same stream written straight from the points' keys. A lazily built tree
//    of occupied leaves is unpruned, so its stream depends only on the set of leaf keys:
//    sorted in Morton order (child index = x bit + 2 y bit + 4 z bit, root level first)
//    they are the tree's depth-first order, and each inner node is two bytes of 2-bit
//    child codes (11 inner, 01 occupied leaf). Tests check the bytes are identical.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/mapping/point_set.hpp"

namespace octomap {
class OcTree;
}

namespace footfall::mapping {

class OctreeBuilder {
 public:
  OctreeBuilder();
  ~OctreeBuilder();
  OctreeBuilder(const OctreeBuilder&) = delete;
  OctreeBuilder& operator=(const OctreeBuilder&) = delete;

  /// Clears the tree, sets its resolution and marks each point's leaf occupied.
  void Build(const PointSet& points, double resolution_m);

  /// The tree's writeBinaryData stream (what octomap_msgs::binaryMapToMsg puts in
  /// Octomap.data; read back with OcTree(resolution).readBinaryData). Reuses `out`'s memory.
  void Serialize(std::vector<std::int8_t>* out) const;

  /// The bytes Build + Serialize would give for `points`, without building the tree.
  void Encode(const PointSet& points, double resolution_m, std::vector<std::int8_t>* out);

  /// Writes a .bt file (octovis opens it). Returns false if the file cannot be written.
  bool WriteFile(const std::string& path) const;

  const octomap::OcTree& tree() const { return *tree_; }

  /// Reads bytes written by Serialize into a new tree (for tests and tools).
  static std::unique_ptr<octomap::OcTree> Deserialize(const std::vector<std::int8_t>& data,
                                                      double resolution_m);

 private:
  void EncodeNode(std::size_t begin, std::size_t end, int level, std::vector<std::int8_t>* out) const;

  std::unique_ptr<octomap::OcTree> tree_;
  std::vector<std::uint64_t> codes_, scratch_;
};

}  // namespace footfall::mapping
