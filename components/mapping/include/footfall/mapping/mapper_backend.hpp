// The interface both terrain-mapper backends implement, so the adapter (and a user's own
// program) can hold either: `native` (TerrainMapper, this library's own stages) and `pcl`
// (PclTerrainMapper in footfall_mapping_pcl: pcl::CropBox, pcl::VoxelGrid,
// pcl::SACSegmentation, pcl::EuclideanClusterExtraction). Both fill the same TerrainMap.
// No PCL type appears here: components that hold a backend do not compile PCL.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "footfall/mapping/depth_frame.hpp"
#include "footfall/mapping/mapper_options.hpp"
#include "footfall/mapping/point_set.hpp"

namespace octomap {
class OcTree;
}

namespace footfall::mapping {

struct TerrainMap;

/// Which implementation of the Sec. IV pipeline a mapper runs.
enum class MapperBackendKind {
  kNative,  ///< TerrainMapper: the fast stages of this library (default)
  kPcl,     ///< PclTerrainMapper: PCL's own stages, the reference path
};
/// "native", "pcl".
const char* ToString(MapperBackendKind kind);
/// Parses ToString's names; false (and *kind unchanged) for anything else.
bool ParseMapperBackend(const std::string& name, MapperBackendKind* kind);

class MapperBackend {
 public:
  virtual ~MapperBackend() = default;

  /// @throws std::invalid_argument naming the field when options.Validate() fails; the
  /// mapper keeps its old options then.
  virtual void SetOptions(const MapperOptions& options) = 0;
  virtual const MapperOptions& options() const = 0;
  virtual MapperBackendKind kind() const = 0;

  /// Maps one frame. `base_T_optical` is the camera's optical frame (z forward, x right,
  /// y down) in the levelled base frame at frame.stamp_s (see pose_interpolation.hpp).
  /// Never throws on bad data: a bad frame or pose gives an empty map with a reason, never
  /// the previous frame's map. Reuse `out` across frames to reuse its memory.
  virtual void Process(const DepthFrame& frame, const Eigen::Isometry3d& base_T_optical,
                       TerrainMap* out) = 0;

  /// The last frame's points in the levelled base frame, before the crop (stage 1's
  /// output: what a PCL filter of the user's would start from). Empty after a bad frame.
  virtual const PointSet& last_cloud() const = 0;

  /// The last frame's OcTree (empty after a bad frame), built on first call after a frame.
  virtual const octomap::OcTree& octree() const = 0;
  /// Writes the last frame's OcTree as a .bt file; false if it cannot be written.
  virtual bool WriteOctreeFile(const std::string& path) const = 0;
};

/// "" when `base_T_optical` is finite and a rotation, else why not (shared by both
/// backends, so an empty map says the same thing whichever ran).
std::string CheckCameraPose(const Eigen::Isometry3d& base_T_optical);

}  // namespace footfall::mapping
