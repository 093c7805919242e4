#include "footfall/mapping/voxel_downsampler.hpp"

#include <algorithm>
#include <cmath>

namespace footfall::mapping {

GridGeometry GridForRegion(const RegionOfInterest& roi, double resolution) {
  GridGeometry g;
  g.origin_x = roi.x_min;
  g.origin_y = roi.y_min;
  g.resolution = resolution;
  // The 1e-9 keeps an exact multiple (2 m / 1 cm) from gaining a spurious extra cell.
  g.width = std::max(1, static_cast<int>(std::ceil((roi.x_max - roi.x_min) / resolution - 1e-9)));
  g.height = std::max(1, static_cast<int>(std::ceil((roi.y_max - roi.y_min) / resolution - 1e-9)));
  return g;
}

void VoxelDownsampler::Run(const PointSet& in, const RegionOfInterest& roi, double voxel_m,
                           VoxelCloud* out) {
  const GridGeometry g = GridForRegion(roi, voxel_m);
  out->grid = g;
  const std::size_t n = in.size;
  const std::size_t cells = g.cells();
  if (point_cell_.size() < n) {
    point_cell_.resize(n);
    order_.resize(n);
  }
  in_start_.assign(cells + 1, 0);
  out->column_start.assign(cells + 1, 0);
  out->points.Reserve(n);
  if (out->cell.size() < n) out->cell.resize(n);

  // Counting sort by x-y cell: count, prefix sum, scatter.
  const float inv = static_cast<float>(1.0 / voxel_m);
  const float ox = static_cast<float>(g.origin_x), oy = static_cast<float>(g.origin_y);
  const int wmax = g.width - 1, hmax = g.height - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = std::min(wmax, std::max(0, static_cast<int>((in.x[i] - ox) * inv)));
    const int iy = std::min(hmax, std::max(0, static_cast<int>((in.y[i] - oy) * inv)));
    const std::int32_t c = iy * g.width + ix;
    point_cell_[i] = c;
    ++in_start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) in_start_[c + 1] += in_start_[c];
  fill_.assign(in_start_.begin(), in_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[point_cell_[i]]++] = static_cast<std::int32_t>(i);

  // Inside each cell: bucket by z voxel, then one centroid per occupied voxel.
  const float z0 = static_cast<float>(roi.z_min);
  std::size_t nv = 0;
  float* vx = out->points.x.data();
  float* vy = out->points.y.data();
  float* vz = out->points.z.data();
  for (std::size_t c = 0; c < cells; ++c) {
    out->column_start[c] = static_cast<std::int32_t>(nv);
    const std::int32_t b = in_start_[c], e = in_start_[c + 1];
    const std::int32_t k = e - b;
    if (k == 0) continue;
    if (k == 1) {
      const std::int32_t i = order_[b];
      vx[nv] = in.x[i];
      vy[nv] = in.y[i];
      vz[nv] = in.z[i];
      out->cell[nv++] = static_cast<std::int32_t>(c);
      continue;
    }
    if (zbin_.size() < static_cast<std::size_t>(k)) {
      zbin_.resize(k);
      zorder_.resize(k);
    }
    for (std::int32_t j = 0; j < k; ++j) {
      zorder_[j] = order_[b + j];
      zbin_[j] = static_cast<std::int32_t>((in.z[zorder_[j]] - z0) * inv);
    }
    // Insertion sort by z bin: cells hold a few to a few dozen points.
    for (std::int32_t j = 1; j < k; ++j) {
      const std::int32_t kb = zbin_[j], ki = zorder_[j];
      std::int32_t m = j - 1;
      while (m >= 0 && zbin_[m] > kb) {
        zbin_[m + 1] = zbin_[m];
        zorder_[m + 1] = zorder_[m];
        --m;
      }
      zbin_[m + 1] = kb;
      zorder_[m + 1] = ki;
    }
    std::int32_t j = 0;
    while (j < k) {
      const std::int32_t bin = zbin_[j];
      float sx = 0.f, sy = 0.f, sz = 0.f;
      std::int32_t m = j;
      for (; m < k && zbin_[m] == bin; ++m) {
        const std::int32_t i = zorder_[m];
        sx += in.x[i];
        sy += in.y[i];
        sz += in.z[i];
      }
      const float w = 1.0f / static_cast<float>(m - j);
      vx[nv] = sx * w;
      vy[nv] = sy * w;
      vz[nv] = sz * w;
      out->cell[nv++] = static_cast<std::int32_t>(c);
      j = m;
    }
  }
  out->column_start[cells] = static_cast<std::int32_t>(nv);
  out->points.size = nv;
}

}  // namespace footfall::mapping
