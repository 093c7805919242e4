#include "footfall/mapping/region_splitter.hpp"

#include "mat_over.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace footfall::mapping {

void MarkSampleFootprint(const GridGeometry& g, float px, float py, float pz,
                         const SampleFootprint& footprint, int rx, int ry, cv::Mat* mask) {
  if (footprint.inv_focal_px <= 0.0f) return;
  const float h = 0.5f * footprint.inv_focal_px * (Eigen::Vector3f(px, py, pz) - footprint.camera).norm();
  if (!(h > 0.0f)) return;
  // Cells whose centres are within h of the voxel in x and y (at most one ring here:
  // h stays below one cell for the camera and resolutions in use).
  const float inv_res = static_cast<float>(1.0 / g.resolution);
  const float fx = (px - static_cast<float>(g.origin_x)) * inv_res - 0.5f;  // in cell units
  const float fy = (py - static_cast<float>(g.origin_y)) * inv_res - 0.5f;
  const float hc = std::min(h * inv_res, 1.5f);
  const int ix0 = std::max(0, static_cast<int>(std::ceil(fx - hc)) - rx);
  const int ix1 = std::min(mask->cols - 1, static_cast<int>(std::floor(fx + hc)) - rx);
  const int iy0 = std::max(0, static_cast<int>(std::ceil(fy - hc)) - ry);
  const int iy1 = std::min(mask->rows - 1, static_cast<int>(std::floor(fy + hc)) - ry);
  for (int yy = iy0; yy <= iy1; ++yy)
    for (int xx = ix0; xx <= ix1; ++xx) mask->at<std::uint8_t>(yy, xx) = 1;
}

int GapClosingKernelSize(const MapperOptions& o) {
  // A k x k closing fills gaps of up to k - 1 cells (k odd).
  const int gap_cells = static_cast<int>(std::round(o.region_gap_close_m / o.voxel_size_m));
  return gap_cells > 0 ? (gap_cells + 1) | 1 : 1;
}

void RegionSplitter::Run(const VoxelCloud& cloud, const std::vector<PlaneSegment>& planes,
                         const std::vector<std::int16_t>& label,
                         const SampleFootprint& footprint, const MapperOptions& o,
                         std::vector<RegionCandidate>* out, RegionSplitStats* stats) {
  *stats = RegionSplitStats{};
  const GridGeometry& g = cloud.grid;
  const double res = g.resolution;
  const std::size_t np = planes.size();
  if (plane_voxels_.size() < np) plane_voxels_.resize(np);
  bbox_.assign(np, cv::Rect());
  x0_.assign(np, g.width);
  y0_.assign(np, g.height);
  x1_.assign(np, -1);
  y1_.assign(np, -1);
  std::vector<int>&x0 = x0_, &y0 = y0_, &x1 = x1_, &y1 = y1_;
  for (std::size_t p = 0; p < np; ++p) plane_voxels_[p].clear();
  for (std::size_t i = 0; i < cloud.points.size; ++i) {
    const int l = label[i];
    if (l < 0) continue;
    plane_voxels_[l].push_back(static_cast<std::int32_t>(i));
    const int c = cloud.cell[i], cx = c % g.width, cy = c / g.width;
    x0[l] = std::min(x0[l], cx);
    x1[l] = std::max(x1[l], cx);
    y0[l] = std::min(y0[l], cy);
    y1[l] = std::max(y1[l], cy);
  }
  stats->step_cells = steps_.Run(cloud, label, o, &step_cells_);
  const int k = GapClosingKernelSize(o);
  if (k != kernel_size_) {
    kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
    kernel_size_ = k;
  }
  const int pad = k / 2 + 2;  // + 1 for the footprint ring
  const double min_cells = o.min_region_area_m2 / (res * res);
  const double cos_tilt = std::cos(o.max_region_tilt_deg * M_PI / 180.0);

  std::size_t n = 0;  // candidates written
  for (std::size_t p = 0; p < np; ++p) {
    if (x1[p] < 0) continue;
    const int rx = std::max(0, x0[p] - pad), ry = std::max(0, y0[p] - pad);
    const int rw = std::min(g.width, x1[p] + pad + 1) - rx;
    const int rh = std::min(g.height, y1[p] + pad + 1) - ry;
    mask_ = MatOver(&mask_mem_, rh, rw, CV_8U);
    closed_ = MatOver(&closed_mem_, rh, rw, CV_8U);
    labels_ = MatOver(&labels_mem_, rh, rw, CV_32S);
    mask_.setTo(0);
    for (std::int32_t i : plane_voxels_[p]) {
      const int c = cloud.cell[i];
      const int cx = c % g.width - rx, cy = c / g.width - ry;
      mask_.at<std::uint8_t>(cy, cx) = 1;
      MarkSampleFootprint(g, cloud.points.x[i], cloud.points.y[i], cloud.points.z[i], footprint, rx, ry,
                          &mask_);
    }
    cv::Mat* bin = &mask_;
    if (k > 1) {
      cv::morphologyEx(mask_, closed_, cv::MORPH_CLOSE, kernel_);
      bin = &closed_;
    }
    if (stats->step_cells > 0) {
      // Surfaces a few centimetres apart that this plane holds together part at the step.
      cv::Mat& m = *bin;
      for (int r = 0; r < rh; ++r) {
        std::uint8_t* row = m.ptr<std::uint8_t>(r);
        const std::uint8_t* st = step_cells_.data() + static_cast<std::size_t>(ry + r) * g.width + rx;
        for (int c = 0; c < rw; ++c)
          if (st[c]) row[c] = 0;
      }
    }
    const int ncomp = cv::connectedComponentsWithStats(*bin, labels_, comp_stats_, comp_centroids_,
                                                       8, CV_32S);
    stats->components += ncomp - 1;
    comp_to_cand_.assign(static_cast<std::size_t>(ncomp), -1);
    const std::size_t first = n;
    for (int comp = 1; comp < ncomp; ++comp) {
      if (comp_stats_.at<int>(comp, cv::CC_STAT_AREA) < min_cells) {
        ++stats->too_small;
        continue;
      }
      if (out->size() <= n) out->emplace_back();
      RegionCandidate& rc = (*out)[n];
      rc.plane = static_cast<int>(p);
      rc.cells.clear();
      rc.voxels = 0;
      comp_to_cand_[comp] = static_cast<int>(n++);
    }
    if (n == first) continue;
    for (int r = 0; r < rh; ++r) {
      const int* lr = labels_.ptr<int>(r);
      for (int c = 0; c < rw; ++c) {
        const int cand = lr[c] > 0 ? comp_to_cand_[lr[c]] : -1;
        if (cand >= 0) (*out)[cand].cells.push_back((ry + r) * g.width + rx + c);
      }
    }
    // Each piece gets its own plane: two stones at nearly one height share a RANSAC plane
    // but not a height, and a wall strip's own fit is vertical.
    moments_.assign(n - first, PlaneMoments{});
    for (std::int32_t i : plane_voxels_[p]) {
      const int c = cloud.cell[i];
      const int cand = comp_to_cand_[labels_.at<int>(c / g.width - ry, c % g.width - rx)];
      if (cand >= 0) moments_[cand - first].Add(cloud.points.x[i], cloud.points.y[i], cloud.points.z[i]);
    }
    std::size_t w = first;
    for (std::size_t j = first; j < n; ++j) {
      RegionCandidate& rc = (*out)[j];
      Eigen::Vector4d pl;
      if (!moments_[j - first].Fit(&pl) || pl[2] < cos_tilt) {
        ++stats->too_tilted;
        continue;
      }
      rc.plane_coeffs = pl;
      rc.moments = moments_[j - first];
      rc.voxels = static_cast<int>(moments_[j - first].n);
      if (w != j) std::swap((*out)[w], rc);
      ++w;
    }
    n = w;
  }
  out->resize(n);
  MergeTouching(g, o, out, stats);
}

void RegionSplitter::MergeTouching(const GridGeometry& g, const MapperOptions& o,
                                   std::vector<RegionCandidate>* cands, RegionSplitStats* stats) {
  const std::size_t n = cands->size();
  if (n < 2) return;
  parent_.resize(n);
  for (std::size_t k = 0; k < n; ++k) parent_[k] = static_cast<std::int32_t>(k);
  auto find = [&](std::int32_t k) {
    while (parent_[k] != k) k = parent_[k] = parent_[parent_[k]];
    return k;
  };
  const double cos_axis = std::cos(o.plane_axis_angle_deg * M_PI / 180.0);
  auto agree = [&](const RegionCandidate& a, const RegionCandidate& b) {
    if (a.plane_coeffs.head<3>().dot(b.plane_coeffs.head<3>()) < cos_axis) return false;
    const PlaneMoments* m[2] = {&a.moments, &b.moments};
    for (const PlaneMoments* mm : m) {
      const double x = mm->sx / mm->n, y = mm->sy / mm->n;
      const double ha = -(a.plane_coeffs[0] * x + a.plane_coeffs[1] * y + a.plane_coeffs[3]) / a.plane_coeffs[2];
      const double hb = -(b.plane_coeffs[0] * x + b.plane_coeffs[1] * y + b.plane_coeffs[3]) / b.plane_coeffs[2];
      if (std::abs(ha - hb) > o.plane_distance_m) return false;
    }
    return true;
  };
  auto unite = [&](std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b || !agree((*cands)[a], (*cands)[b])) return;
    // Join and let the root carry the combined fit for later comparisons.
    RegionCandidate& ra = (*cands)[a];
    const RegionCandidate& rb = (*cands)[b];
    PlaneMoments& m = ra.moments;
    const PlaneMoments& q = rb.moments;
    m.n += q.n; m.sx += q.sx; m.sy += q.sy; m.sz += q.sz;
    m.sxx += q.sxx; m.sxy += q.sxy; m.sxz += q.sxz; m.syy += q.syy; m.syz += q.syz; m.szz += q.szz;
    Eigen::Vector4d pl;
    if (m.Fit(&pl)) ra.plane_coeffs = pl;
    parent_[b] = a;
    ++stats->merged;
  };
  // Touching = sharing a cell or 4-neighbouring cells.
  owner_.assign(g.cells(), -1);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::int32_t c : (*cands)[k].cells) {
      if (owner_[c] < 0)
        owner_[c] = static_cast<std::int32_t>(k);
      else if (owner_[c] != static_cast<std::int32_t>(k))
        unite(owner_[c], static_cast<std::int32_t>(k));
    }
  }
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const std::int32_t a = owner_[y * g.width + x];
      if (a < 0) continue;
      if (x + 1 < g.width) {
        const std::int32_t b = owner_[y * g.width + x + 1];
        if (b >= 0 && b != a) unite(a, b);
      }
      if (y + 1 < g.height) {
        const std::int32_t b = owner_[(y + 1) * g.width + x];
        if (b >= 0 && b != a) unite(a, b);
      }
    }
  }
  if (stats->merged == 0) return;
  // Rebuild: one candidate per root, cells deduplicated.
  stamp_.assign(g.cells(), -1);
  merged_.clear();
  slot_.assign(n, -1);
  std::vector<std::int32_t>& slot = slot_;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t r = find(static_cast<std::int32_t>(k));
    if (slot[r] < 0) {
      slot[r] = static_cast<std::int32_t>(merged_.size());
      merged_.emplace_back();
      RegionCandidate& m = merged_.back();
      const RegionCandidate& root = (*cands)[r];
      m.plane = root.plane;
      m.plane_coeffs = root.plane_coeffs;
      m.moments = root.moments;
      m.voxels = static_cast<int>(root.moments.n);
    }
    RegionCandidate& m = merged_[slot[r]];
    for (std::int32_t c : (*cands)[k].cells) {
      if (stamp_[c] == slot[r]) continue;
      stamp_[c] = slot[r];
      m.cells.push_back(c);
    }
  }
  cands->swap(merged_);
}

}  // namespace footfall::mapping
