#include "footfall/mapping/plane_segmenter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace footfall::mapping {

bool PlaneMoments::Fit(Eigen::Vector4d* plane) const {
  if (n < 3) return false;
  const Eigen::Vector3d c(sx / n, sy / n, sz / n);
  Eigen::Matrix3d cov;
  cov(0, 0) = sxx / n - c.x() * c.x();
  cov(0, 1) = cov(1, 0) = sxy / n - c.x() * c.y();
  cov(0, 2) = cov(2, 0) = sxz / n - c.x() * c.z();
  cov(1, 1) = syy / n - c.y() * c.y();
  cov(1, 2) = cov(2, 1) = syz / n - c.y() * c.z();
  cov(2, 2) = szz / n - c.z() * c.z();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  Eigen::Vector3d nrm = es.eigenvectors().col(0);  // smallest eigenvalue first
  if (!nrm.allFinite() || nrm.norm() < 0.5) return false;
  nrm.normalize();
  if (nrm.z() < 0) nrm = -nrm;
  *plane << nrm, -nrm.dot(c);
  return true;
}

std::uint64_t HorizontalPlaneSegmenter::NextRandom() {
  // splitmix64: tiny, fast, the same sequence on every platform.
  std::uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void HorizontalPlaneSegmenter::Run(const VoxelCloud& cloud, const MapperOptions& o,
                                   std::vector<PlaneSegment>* planes,
                                   std::vector<std::int16_t>* label) {
  rng_ = o.ransac_seed;
  planes->clear();
  const std::size_t n = cloud.points.size;
  label->assign(n, -1);
  const float* px = cloud.points.x.data();
  const float* py = cloud.points.y.data();
  const float* pz = cloud.points.z.data();
  const GridGeometry& g = cloud.grid;
  const double res = g.resolution;
  const int min_inliers = std::max(3, static_cast<int>(std::ceil(o.min_plane_area_m2 / (res * res))));
  const float thr = static_cast<float>(o.plane_distance_m);
  // Hypotheses are ranked with half the inlier distance: a plane tilted across two stones
  // of different heights fills a wide band but not a narrow one, a plane on one stone does.
  const float score_thr = 0.5f * thr;
  const double cos_axis = std::cos(o.plane_axis_angle_deg * M_PI / 180.0);
  const float cos_axis_f = static_cast<float>(cos_axis);
  const int radius = std::max(1, static_cast<int>(o.ransac_sample_radius_m / res));
  const int r2 = radius * radius;

  remaining_.resize(n);
  for (std::size_t i = 0; i < n; ++i) remaining_[i] = static_cast<std::int32_t>(i);
  // Hypotheses start only in "flat" columns, whose voxels span at most 2 plane_distance_m in
  // z: a wall or a stone's side fills its cells from bottom to top, so after the big planes
  // are gone the walls no longer swamp the draws (they still count as inliers).
  flat_.assign(n, 0);
  for (std::size_t c = 0; c + 1 < cloud.column_start.size(); ++c) {
    const std::int32_t b = cloud.column_start[c], e = cloud.column_start[c + 1];
    if (e <= b) continue;
    float lo = pz[b], hi = pz[b];
    for (std::int32_t i = b + 1; i < e; ++i) {
      lo = std::min(lo, pz[i]);
      hi = std::max(hi, pz[i]);
    }
    if (hi - lo <= 2.0f * thr)
      for (std::int32_t i = b; i < e; ++i) flat_[i] = 1;
  }
  seeds_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (flat_[i]) seeds_.push_back(static_cast<std::int32_t>(i));
  sx_.resize(o.ransac_score_samples);
  sy_.resize(o.ransac_score_samples);
  sz_.resize(o.ransac_score_samples);

  // Draws a voxel near voxel i1 that is still unlabelled, or -1.
  auto draw_near = [&](std::int32_t i1) -> std::int32_t {
    const int c1 = cloud.cell[i1];
    const int cx = c1 % g.width, cy = c1 / g.width;
    for (int attempt = 0; attempt < 12; ++attempt) {
      const int dx = static_cast<int>(Uniform(2 * radius + 1)) - radius;
      const int dy = static_cast<int>(Uniform(2 * radius + 1)) - radius;
      if (dx * dx + dy * dy > r2) continue;
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
      const int c = y * g.width + x;
      const std::int32_t b = cloud.column_start[c], e = cloud.column_start[c + 1];
      if (e <= b) continue;
      const std::int32_t j = b + static_cast<std::int32_t>(Uniform(static_cast<std::uint32_t>(e - b)));
      if (j != i1 && (*label)[j] < 0 && flat_[j]) return j;
    }
    return -1;
  };

  // A round that finds nothing acceptable (no level hypothesis, or one whose refit is not
  // level or too small) is retried with a fresh subset a few times before giving up.
  int failures = 0;
  constexpr int kMaxFailures = 4;
  while (static_cast<int>(planes->size()) < o.max_planes &&
         static_cast<int>(seeds_.size()) >= 3 && failures < kMaxFailures) {
    const std::uint32_t rem = static_cast<std::uint32_t>(seeds_.size());
    const int m = std::min<int>(o.ransac_score_samples, static_cast<int>(rem));
    for (int k = 0; k < m; ++k) {
      const std::int32_t i = seeds_[Uniform(rem)];
      sx_[k] = px[i];
      sy_[k] = py[i];
      sz_[k] = pz[i];
    }
    int best_score = 0;
    Eigen::Vector4f best(0, 0, 1, 0);
    for (int it = 0; it < o.ransac_iterations; ++it) {
      const std::int32_t i1 = seeds_[Uniform(rem)];
      const std::int32_t i2 = draw_near(i1);
      if (i2 < 0) continue;
      const std::int32_t i3 = draw_near(i1);
      if (i3 < 0 || i3 == i2) continue;
      const Eigen::Vector3f p1(px[i1], py[i1], pz[i1]);
      const Eigen::Vector3f p2(px[i2], py[i2], pz[i2]);
      const Eigen::Vector3f p3(px[i3], py[i3], pz[i3]);
      Eigen::Vector3f nrm = (p2 - p1).cross(p3 - p1);
      const float len = nrm.norm();
      if (!(len > 1e-8f)) continue;  // collinear
      nrm /= len;
      if (nrm.z() < 0) nrm = -nrm;
      if (nrm.z() < cos_axis_f) continue;  // not near-horizontal
      const float d = -nrm.dot(p1);
      const float a = nrm.x(), b = nrm.y(), c = nrm.z();
      int score = 0;
      for (int k = 0; k < m; ++k)
        score += std::fabs(a * sx_[k] + b * sy_[k] + c * sz_[k] + d) < score_thr;
      if (score > best_score) {
        best_score = score;
        best << a, b, c, d;
      }
    }
    if (best_score == 0) {
      ++failures;
      continue;
    }

    // Count on all remaining voxels, then refine by least squares on the inliers.
    Eigen::Vector4d plane = best.cast<double>();
    auto collect = [&](const Eigen::Vector4d& pl) {
      inliers_.clear();
      const float a = static_cast<float>(pl[0]), b = static_cast<float>(pl[1]);
      const float c = static_cast<float>(pl[2]), d = static_cast<float>(pl[3]);
      for (std::int32_t i : remaining_)
        if (std::fabs(a * px[i] + b * py[i] + c * pz[i] + d) < thr) inliers_.push_back(i);
    };
    collect(plane);
    for (int r = 0; r < std::max(1, o.plane_refinements) && static_cast<int>(inliers_.size()) >= 3; ++r) {
      PlaneMoments mom;
      for (std::int32_t i : inliers_) mom.Add(px[i], py[i], pz[i]);
      Eigen::Vector4d refit;
      if (!mom.Fit(&refit) || refit[2] < cos_axis) {  // not level: keep the last level plane
        collect(plane);
        break;
      }
      plane = refit;
      collect(plane);
    }
    if (static_cast<int>(inliers_.size()) < min_inliers) {
      ++failures;
      continue;
    }

    const std::int16_t id = static_cast<std::int16_t>(planes->size());
    for (std::int32_t i : inliers_) (*label)[i] = id;
    planes->push_back({plane, static_cast<int>(inliers_.size())});
    auto labelled = [&](std::int32_t i) { return (*label)[i] >= 0; };
    remaining_.erase(std::remove_if(remaining_.begin(), remaining_.end(), labelled), remaining_.end());
    seeds_.erase(std::remove_if(seeds_.begin(), seeds_.end(), labelled), seeds_.end());
  }
}

}  // namespace footfall::mapping
