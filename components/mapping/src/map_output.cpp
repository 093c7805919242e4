#include "footfall/mapping/map_output.hpp"

#include <algorithm>
#include <chrono>

namespace footfall::mapping {

double MapperNowUs() {
  using namespace std::chrono;
  return duration<double, std::micro>(steady_clock::now().time_since_epoch()).count();
}

void FinishSteppableMap(const PointSet& traversable, const MapperOptions& o, double t_start_us, OctreeBuilder* octree,
                        TerrainMap* out) {
  const double t = MapperNowUs();
  if (o.build_octree)
    octree->Encode(traversable, o.voxel_size_m, &out->octomap_data);
  else
    out->octomap_data.clear();
  out->times.octree_us = MapperNowUs() - t;
  if (o.keep_traversable_points) {
    PointSet& tp = out->traversable_points;
    tp.Reserve(traversable.size);
    std::copy_n(traversable.x.begin(), traversable.size, tp.x.begin());
    std::copy_n(traversable.y.begin(), traversable.size, tp.y.begin());
    std::copy_n(traversable.z.begin(), traversable.size, tp.z.begin());
    tp.size = traversable.size;
  }
  out->status = MapStatus::kOk;
  out->empty_reason.clear();
  out->geometry.empty = false;
  out->times.total_us = MapperNowUs() - t_start_us;
}

}  // namespace footfall::mapping
