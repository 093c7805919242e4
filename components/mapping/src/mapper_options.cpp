#include "footfall/mapping/mapper_options.hpp"

#include <cmath>
#include <sstream>

namespace footfall::mapping {
namespace {

// Builds "MapperOptions.<field> = <value>: <rule>".
template <class T>
std::string Bad(const char* field, T value, const char* rule) {
  std::ostringstream s;
  s << "MapperOptions." << field << " = " << value << ": " << rule;
  return s.str();
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

std::string MapperOptions::Validate() const {
  if (!Finite(min_depth_m) || min_depth_m < 0.0)
    return Bad("min_depth_m", min_depth_m, "must be finite and >= 0");
  if (!Finite(max_depth_m) || max_depth_m <= min_depth_m)
    return Bad("max_depth_m", max_depth_m, "must be finite and > min_depth_m");
  const RegionOfInterest& r = roi;
  if (!Finite(r.x_min)) return Bad("roi.x_min", r.x_min, "must be finite");
  if (!Finite(r.x_max) || r.x_max <= r.x_min) return Bad("roi.x_max", r.x_max, "must be > roi.x_min");
  if (!Finite(r.y_min)) return Bad("roi.y_min", r.y_min, "must be finite");
  if (!Finite(r.y_max) || r.y_max <= r.y_min) return Bad("roi.y_max", r.y_max, "must be > roi.y_min");
  if (!Finite(r.z_min)) return Bad("roi.z_min", r.z_min, "must be finite");
  if (!Finite(r.z_max) || r.z_max <= r.z_min) return Bad("roi.z_max", r.z_max, "must be > roi.z_min");
  if (!(voxel_size_m >= 0.002 && voxel_size_m <= 0.1))
    return Bad("voxel_size_m", voxel_size_m, "must be in [0.002, 0.1] m");
  const double cells_x = (r.x_max - r.x_min) / voxel_size_m;
  const double cells_y = (r.y_max - r.y_min) / voxel_size_m;
  if (cells_x * cells_y > 4.0e6)
    return Bad("voxel_size_m", voxel_size_m, "gives more than 4e6 grid cells over roi");
  if ((r.z_max - r.z_min) / voxel_size_m > 30000.0)
    return Bad("roi.z_max", r.z_max, "spans more than 30000 voxels above roi.z_min");
  if (!(plane_distance_m > 0.0 && plane_distance_m < 0.5))
    return Bad("plane_distance_m", plane_distance_m, "must be in (0, 0.5) m");
  if (!(plane_axis_angle_deg > 0.0 && plane_axis_angle_deg < 90.0))
    return Bad("plane_axis_angle_deg", plane_axis_angle_deg, "must be in (0, 90) deg");
  if (ransac_iterations < 1) return Bad("ransac_iterations", ransac_iterations, "must be >= 1");
  if (ransac_score_samples < 16)
    return Bad("ransac_score_samples", ransac_score_samples, "must be >= 16");
  if (!(ransac_sample_radius_m >= voxel_size_m && Finite(ransac_sample_radius_m)))
    return Bad("ransac_sample_radius_m", ransac_sample_radius_m, "must be >= voxel_size_m");
  if (max_planes < 1 || max_planes > 1000) return Bad("max_planes", max_planes, "must be in [1, 1000]");
  if (!(min_plane_area_m2 > 0.0) || !Finite(min_plane_area_m2))
    return Bad("min_plane_area_m2", min_plane_area_m2, "must be > 0");
  if (plane_refinements < 0 || plane_refinements > 20)
    return Bad("plane_refinements", plane_refinements, "must be in [0, 20]");
  if (!(region_gap_close_m >= 0.0 && region_gap_close_m <= 0.2))
    return Bad("region_gap_close_m", region_gap_close_m, "must be in [0, 0.2] m");
  if (!(region_step_m >= 0.0 && region_step_m <= plane_distance_m))
    return Bad("region_step_m", region_step_m, "must be in [0, plane_distance_m] m");
  if (!(min_region_area_m2 >= 0.0) || !Finite(min_region_area_m2))
    return Bad("min_region_area_m2", min_region_area_m2, "must be >= 0");
  if (!(min_region_inradius_m >= 0.0) || !Finite(min_region_inradius_m))
    return Bad("min_region_inradius_m", min_region_inradius_m, "must be >= 0");
  if (!(max_region_tilt_deg > 0.0 && max_region_tilt_deg < 90.0))
    return Bad("max_region_tilt_deg", max_region_tilt_deg, "must be in (0, 90) deg");
  if (!Finite(floor_z_m)) return Bad("floor_z_m", floor_z_m, "must be finite");
  if (!(floor_tolerance_m > 0.0) || !Finite(floor_tolerance_m))
    return Bad("floor_tolerance_m", floor_tolerance_m, "must be > 0");
  if (!(floor_min_area_m2 >= 0.0) || !Finite(floor_min_area_m2))
    return Bad("floor_min_area_m2", floor_min_area_m2, "must be >= 0");
  if (floor_policy != FloorPolicy::kSteppable && floor_policy != FloorPolicy::kForbidLowest &&
      floor_policy != FloorPolicy::kForbidAtHeight)
    return Bad("floor_policy", static_cast<int>(floor_policy), "unknown value");
  return "";
}

const char* ToString(FloorPolicy p) {
  switch (p) {
    case FloorPolicy::kSteppable: return "steppable";
    case FloorPolicy::kForbidLowest: return "forbid_lowest";
    case FloorPolicy::kForbidAtHeight: return "forbid_at_height";
  }
  return "unknown";
}

bool ParseFloorPolicy(const std::string& name, FloorPolicy* p) {
  for (FloorPolicy q : {FloorPolicy::kSteppable, FloorPolicy::kForbidLowest, FloorPolicy::kForbidAtHeight}) {
    if (name == ToString(q)) {
      *p = q;
      return true;
    }
  }
  return false;
}

MapperOptions MapperOptions::NarrowPath() {
  MapperOptions o;
  o.voxel_size_m = 0.005;
  o.roi.x_min = 0.1;
  o.roi.x_max = 1.5;
  o.roi.y_min = -0.3;
  o.roi.y_max = 0.3;
  return o;
}

}  // namespace footfall::mapping
