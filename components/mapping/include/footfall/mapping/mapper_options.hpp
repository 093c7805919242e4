// Every tunable of the terrain mapper (paper Sec. IV) in one place, with its default and
// unit. The adapter fills this from the launch config; Validate() names the bad field.
#pragma once

#include <cstdint>
#include <string>

namespace footfall::mapping {

/// The box of the levelled base frame (x forward, y left, z up) the map covers, m.
/// Paper Sec. IV: "a 1 meter wide and 2 meter long horizontal box" ahead of the robot.
struct RegionOfInterest {
  double x_min = 0.0;   ///< m, near edge ahead of the base origin
  double x_max = 2.0;   ///< m, far edge (x_max - x_min = 2 m long)
  double y_min = -0.5;  ///< m, right edge (y_max - y_min = 1 m wide)
  double y_max = 0.5;   ///< m, left edge
  double z_min = -1.0;  ///< m, below this a point is dropped (holes, noise)
  double z_max = 1.0;   ///< m, above this a point is dropped (ceilings, people)
};

/// What to do with the floor when the scenario forbids stepping on it.
enum class FloorPolicy {
  kSteppable,       ///< the floor is a region like any other (default)
  kForbidLowest,    ///< the lowest segmented plane with >= floor_min_area_m2 is not steppable
  kForbidAtHeight,  ///< every region within floor_tolerance_m of floor_z_m is not steppable
};

struct MapperOptions {
  // --- Depth to points -----------------------------------------------------------------
  double min_depth_m = 0.25;  ///< z-depth below this is invalid, m (camera's near limit)
  double max_depth_m = 3.0;   ///< z-depth above this is invalid, m

  // --- Crop (Sec. IV: region of interest) ----------------------------------------------
  RegionOfInterest roi;

  // --- Voxel downsample; also the grid and octree resolution ---------------------------
  /// Voxel edge, m. Paper: 1 cm by default, 0.5 cm for the narrow path. The TerrainGrid
  /// cells and the OcTree leaves use the same size. In [0.002, 0.1].
  double voxel_size_m = 0.01;

  // --- RANSAC segmentation of near-horizontal planes (Sec. IV) -------------------------
  /// Point-to-plane inlier distance, m. 1.5 cm with 5 mm depth noise: 1 cm finds "ghost"
  /// layers 13 mm above and below the floor (DEPENDENCY-NOTES).
  double plane_distance_m = 0.015;
  /// A hypothesis whose normal is farther than this from the levelled z axis is rejected,
  /// deg (pcl::SACMODEL_PERPENDICULAR_PLANE's eps_angle). 10 deg fits tilted planes across
  /// stones of different heights.
  double plane_axis_angle_deg = 3.0;
  int ransac_iterations = 120;  ///< hypotheses per extracted plane, >= 1
  int ransac_score_samples = 768;  ///< points each hypothesis is scored on, >= 16
  /// The second and third sample points are drawn within this x-y radius of the first, m,
  /// so that small stones get hypotheses too (a global draw rarely hits one stone 3 times).
  double ransac_sample_radius_m = 0.12;
  int max_planes = 16;          ///< planes extracted one after another, >= 1
  /// A plane with fewer inliers than this area's worth of voxels ends the extraction, m^2.
  double min_plane_area_m2 = 0.004;
  int plane_refinements = 2;    ///< least-squares refits of each plane on its inliers, >= 0
  std::uint64_t ransac_seed = 1;  ///< the same seed and frame give the same map

  // --- Region split (one region per stone) ---------------------------------------------
  /// Gaps up to this wide inside one plane's cells are closed before connected components,
  /// m (far rows are sparser than one cell). 0 = no closing. Stones closer than this merge.
  double region_gap_close_m = 0.02;
  /// Footfall (not in the paper): neighbouring cells whose measured top heights differ by
  /// more than this, and by less than 2 plane_distance_m (what one plane can hold), are a
  /// step: the cells beside it are taken out of every plane's mask before the connected
  /// components, so surfaces that touch 1 to 3 cm apart in height become separate regions
  /// (step_edges.hpp), m. 0 = off (components per plane alone). In [0, plane_distance_m].
  /// 6 mm, not the 5 mm the touching tiles were tuned on: at 5 mm moving_stone's seed 1
  /// (the CI scenario) missed its moved stone; 8 mm leaves 1 cm joints uncut
  /// (docs/mapping.md, the table of both).
  double region_step_m = 0.006;
  /// Each voxel also marks the cells within half its pixel footprint (range / fx), so the
  /// edges of sparse far rows are not pulled in to the last sample's cell. Matters at
  /// 0.5 cm, where the far pixels are 6 to 8 mm apart.
  bool splat_sample_footprint = true;
  double min_region_area_m2 = 0.01;  ///< smaller regions are dropped, m^2
  /// A region whose deepest cell is nearer its edge than this is dropped, m: wall and stone
  /// side strips are 1 to 3 cells wide.
  double min_region_inradius_m = 0.02;
  /// Planes outside this angle of the floor normal (the levelled z axis) are dropped, deg
  /// (Sec. IV: walls, stone sides). Tested on each region's own least-squares plane.
  double max_region_tilt_deg = 10.0;

  // --- Floor ---------------------------------------------------------------------------
  FloorPolicy floor_policy = FloorPolicy::kSteppable;
  double floor_z_m = 0.0;           ///< floor height in the levelled base frame, m (kForbidAtHeight)
  double floor_tolerance_m = 0.03;  ///< |region height - floor_z_m| below this is floor, m
  double floor_min_area_m2 = 0.05;  ///< kForbidLowest: the lowest plane must be this large, m^2

  // --- Outputs ---------------------------------------------------------------------------
  bool build_octree = true;      ///< write the OcTree's binary stream (TerrainMap::octomap_data)
  bool keep_traversable_points = true;  ///< copy the traversable voxels out (PointCloud2)

  /// "" when every field is valid, else a message naming the first bad field and its value.
  std::string Validate() const;

  /// The narrow-path preset (Sec. VII-C): 0.5 cm voxels over a reduced region, 1.4 m long
  /// and 0.6 m wide, so the frame still fits the time budget.
  static MapperOptions NarrowPath();
};

/// "steppable", "forbid_lowest", "forbid_at_height".
const char* ToString(FloorPolicy p);
/// Parses ToString's names; false (and *p unchanged) for anything else.
bool ParseFloorPolicy(const std::string& name, FloorPolicy* p);

/// Calls f(name, field) for every field of `o` (names as in docs/mapping.md, "roi.x_min"),
/// with field a double&, int&, bool&, std::uint64_t& or FloorPolicy&, so an adapter can
/// declare one parameter per field and reject keys that match none.
template <class F>
void VisitOptions(MapperOptions* o, F&& f) {
  f("min_depth_m", o->min_depth_m);
  f("max_depth_m", o->max_depth_m);
  f("roi.x_min", o->roi.x_min);
  f("roi.x_max", o->roi.x_max);
  f("roi.y_min", o->roi.y_min);
  f("roi.y_max", o->roi.y_max);
  f("roi.z_min", o->roi.z_min);
  f("roi.z_max", o->roi.z_max);
  f("voxel_size_m", o->voxel_size_m);
  f("plane_distance_m", o->plane_distance_m);
  f("plane_axis_angle_deg", o->plane_axis_angle_deg);
  f("ransac_iterations", o->ransac_iterations);
  f("ransac_score_samples", o->ransac_score_samples);
  f("ransac_sample_radius_m", o->ransac_sample_radius_m);
  f("max_planes", o->max_planes);
  f("min_plane_area_m2", o->min_plane_area_m2);
  f("plane_refinements", o->plane_refinements);
  f("ransac_seed", o->ransac_seed);
  f("region_gap_close_m", o->region_gap_close_m);
  f("region_step_m", o->region_step_m);
  f("splat_sample_footprint", o->splat_sample_footprint);
  f("min_region_area_m2", o->min_region_area_m2);
  f("min_region_inradius_m", o->min_region_inradius_m);
  f("max_region_tilt_deg", o->max_region_tilt_deg);
  f("floor_policy", o->floor_policy);
  f("floor_z_m", o->floor_z_m);
  f("floor_tolerance_m", o->floor_tolerance_m);
  f("floor_min_area_m2", o->floor_min_area_m2);
  f("build_octree", o->build_octree);
  f("keep_traversable_points", o->keep_traversable_points);
}

}  // namespace footfall::mapping
