// MapperOptions::Validate names the field and its value.
#include "footfall/mapping/mapper_options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <type_traits>

namespace footfall::mapping {
namespace {

TEST(MapperOptions, DefaultsAndPresetAreValid) {
  EXPECT_EQ(MapperOptions{}.Validate(), "");
  EXPECT_EQ(MapperOptions::NarrowPath().Validate(), "");
  EXPECT_DOUBLE_EQ(MapperOptions{}.voxel_size_m, 0.01);
  EXPECT_DOUBLE_EQ(MapperOptions::NarrowPath().voxel_size_m, 0.005);
}

TEST(MapperOptions, EachBadFieldIsNamed) {
  const std::vector<std::pair<std::string, std::function<void(MapperOptions*)>>> cases = {
      {"min_depth_m = -1", [](MapperOptions* o) { o->min_depth_m = -1; }},
      {"max_depth_m = 0.1", [](MapperOptions* o) { o->max_depth_m = 0.1; }},
      {"roi.x_max = 0", [](MapperOptions* o) { o->roi.x_max = 0; }},
      {"roi.y_max = -0.5", [](MapperOptions* o) { o->roi.y_max = -0.5; }},
      {"roi.z_max = -2", [](MapperOptions* o) { o->roi.z_max = -2; }},
      {"voxel_size_m = 0.5", [](MapperOptions* o) { o->voxel_size_m = 0.5; }},
      {"plane_distance_m = 0", [](MapperOptions* o) { o->plane_distance_m = 0; }},
      {"plane_axis_angle_deg = 90", [](MapperOptions* o) { o->plane_axis_angle_deg = 90; }},
      {"ransac_iterations = 0", [](MapperOptions* o) { o->ransac_iterations = 0; }},
      {"ransac_score_samples = 4", [](MapperOptions* o) { o->ransac_score_samples = 4; }},
      {"ransac_sample_radius_m = 0.001", [](MapperOptions* o) { o->ransac_sample_radius_m = 0.001; }},
      {"max_planes = 0", [](MapperOptions* o) { o->max_planes = 0; }},
      {"min_plane_area_m2 = 0", [](MapperOptions* o) { o->min_plane_area_m2 = 0; }},
      {"region_gap_close_m = -0.1", [](MapperOptions* o) { o->region_gap_close_m = -0.1; }},
      {"min_region_area_m2 = -1", [](MapperOptions* o) { o->min_region_area_m2 = -1; }},
      {"max_region_tilt_deg = 0", [](MapperOptions* o) { o->max_region_tilt_deg = 0; }},
      {"floor_tolerance_m = 0", [](MapperOptions* o) { o->floor_tolerance_m = 0; }},
  };
  for (const auto& [words, spoil] : cases) {
    MapperOptions o;
    spoil(&o);
    const std::string why = o.Validate();
    EXPECT_NE(why.find("MapperOptions." + words), std::string::npos) << words << " -> " << why;
  }
}

TEST(MapperOptions, VisitOptionsNamesEveryField) {
  MapperOptions o;
  std::vector<std::string> names;
  int doubles = 0;
  VisitOptions(&o, [&](const char* name, auto& field) {
    names.push_back(name);
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, double>) {
      ++doubles;
      if (names.back() == "voxel_size_m") field = 0.005;
    }
  });
  EXPECT_EQ(names.size(), 30u);
  EXPECT_EQ(doubles, 21);
  EXPECT_DOUBLE_EQ(o.voxel_size_m, 0.005);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  FloorPolicy p = FloorPolicy::kSteppable;
  EXPECT_TRUE(ParseFloorPolicy("forbid_at_height", &p));
  EXPECT_EQ(p, FloorPolicy::kForbidAtHeight);
  EXPECT_FALSE(ParseFloorPolicy("forbidden", &p));
  EXPECT_STREQ(ToString(FloorPolicy::kForbidLowest), "forbid_lowest");
}

}  // namespace
}  // namespace footfall::mapping
