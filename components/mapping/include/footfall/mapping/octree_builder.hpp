// Stage 7 of Sec. IV: "the planes classified as traversable are ... converted into an
// octomap for the planner". One occupied leaf per traversable voxel, inserted with
// updateNode (no ray casting: insertPointCloud costs ~420 ms a frame) in lazy mode, inner
// nodes updated once at the end.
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

  /// Writes a .bt file (octovis opens it). Returns false if the file cannot be written.
  bool WriteFile(const std::string& path) const;

  const octomap::OcTree& tree() const { return *tree_; }

  /// Reads bytes written by Serialize into a new tree (for tests and tools).
  static std::unique_ptr<octomap::OcTree> Deserialize(const std::vector<std::int8_t>& data,
                                                      double resolution_m);

 private:
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace footfall::mapping
