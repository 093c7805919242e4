#include "footfall/mapping/step_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace footfall::mapping {

float StepEdgeDetector::Contrast(const GridGeometry& g, int x, int y, int dx, int dy, float band) const {
  const int w = g.width, hgt = g.height;
  // Cheapest first: a block with too few lines measured at all cannot pass below either.
  const std::vector<float>& levels = dx != 0 ? levels_x_ : levels_y_;
  for (int side = 0; side < 2; ++side) {
    const int wx = side == 0 ? x : x + depth_ * dx, wy = side == 0 ? y : y + depth_ * dy;
    if (wx < w && wy < hgt && levels[static_cast<std::size_t>(wy) * w + wx] < min_levels_ - 0.5f) return 0.0f;
  }
  // The height the link's blocks are compared around: the measured cell nearest the link
  // (far rows are sparser than the cells, and a region's outermost row is often filled by
  // the footprint splat or the gap closing, so the link's own cells may have none).
  float ref = std::numeric_limits<float>::quiet_NaN();
  for (int k = 0; k < depth_ && !std::isfinite(ref); ++k) {
    for (int jj = 0; jj <= 2 * half_ && !std::isfinite(ref); ++jj) {
      const int j = (jj + 1) / 2 * (jj % 2 == 1 ? -1 : 1);  // 0, -1, 1, -2, 2, ...
      for (int side = 0; side < 2 && !std::isfinite(ref); ++side) {
        const int sx = side == 0 ? x : x + dx, sy = side == 0 ? y : y + dy;
        const int step = side == 0 ? -1 : 1;
        const int cx = sx + step * k * dx + j * dy, cy = sy + step * k * dy + j * dx;
        if (cx < 0 || cy < 0 || cx >= w || cy >= hgt) continue;
        ref = height_[static_cast<std::size_t>(cy) * w + cx];
      }
    }
  }
  if (!std::isfinite(ref)) return 0.0f;
  // Block A: cells a, a - d, ... (away from b); block B: b, b + d, ...; each
  // 2 half_ + 1 wide across the link direction. Only cells within `band` of ref
  // count. Fast path: when the block's highest and lowest measured cells (sliding maximum
  // and minimum over the block's shape) are within the band, every cell is, and the sums
  // come from the integral images. Otherwise the block is summed cell by cell.
  const std::vector<float>& hi = dx != 0 ? max_x_ : max_y_;
  const std::vector<float>& lo = dx != 0 ? min_x_ : min_y_;
  double mean[2];
  for (int side = 0; side < 2; ++side) {
    // The block as a clipped rectangle [x0, x1] x [y0, y1].
    const int sx = side == 0 ? x : x + dx, sy = side == 0 ? y : y + dy;
    const int far_x = side == 0 ? sx - (depth_ - 1) * dx : sx + (depth_ - 1) * dx;
    const int far_y = side == 0 ? sy - (depth_ - 1) * dy : sy + (depth_ - 1) * dy;
    const int x0 = std::max(0, std::min(sx, far_x) - half_ * dy);
    const int x1 = std::min(w - 1, std::max(sx, far_x) + half_ * dy);
    const int y0 = std::max(0, std::min(sy, far_y) - half_ * dx);
    const int y1 = std::min(hgt - 1, std::max(sy, far_y) + half_ * dx);
    if (x0 > x1 || y0 > y1) return 0.0f;
    const std::size_t W = static_cast<std::size_t>(w) + 1;
    auto rect = [&](const std::vector<double>& I, int ax, int ay, int bx, int by) {
      return I[(by + 1) * W + bx + 1] - I[ay * W + bx + 1] - I[(by + 1) * W + ax] + I[ay * W + ax];
    };
    const double n = rect(count_, x0, y0, x1, y1), sum = rect(sum_, x0, y0, x1, y1);
    if (n < kMinBlockCells - 0.5) return 0.0f;
    // The sliding windows end at the block's far corner (anchored there).
    const int wx = side == 0 ? x : x + depth_ * dx, wy = side == 0 ? y : y + depth_ * dy;
    const bool window = wx < w && wy < hgt;
    const std::size_t wi = window ? static_cast<std::size_t>(wy) * w + wx : 0;
    if (window && std::fabs(hi[wi] - ref) < band && std::fabs(lo[wi] - ref) < band) {
      const double m = sum / n;
      // Every measured cell is on this surface; it must reach half the block's depth.
      if (levels[wi] < min_levels_ - 0.5f) return 0.0f;
      mean[side] = m;
      continue;
    }
    double fs = 0.0;  // double, as the integral images: both paths give the same mean
    int fn = 0, levels = 0;
    for (int k = 0; k < depth_; ++k) {
      const int lx = side == 0 ? sx - k * dx : sx + k * dx, ly = side == 0 ? sy - k * dy : sy + k * dy;
      bool any = false;
      for (int j = -half_; j <= half_; ++j) {
        const int cx = lx + j * dy, cy = ly + j * dx;
        if (cx < 0 || cy < 0 || cx >= w || cy >= hgt) continue;
        const float h = height_[static_cast<std::size_t>(cy) * w + cx];
        if (!std::isfinite(h) || std::fabs(h - ref) >= band) continue;  // no data, or another surface
        fs += h;
        ++fn;
        any = true;
      }
      levels += any;
    }
    if (fn < kMinBlockCells || levels < min_levels_) return 0.0f;
    mean[side] = fs / fn;
  }
  return static_cast<float>(std::abs(mean[0] - mean[1]));
}

int StepEdgeDetector::Run(const VoxelCloud& cloud, const std::vector<std::int16_t>& label,
                          const MapperOptions& o, std::vector<std::uint8_t>* step) {
  const GridGeometry& g = cloud.grid;
  const std::size_t nc = g.cells();
  step->assign(nc, 0);
  if (o.region_step_m <= 0.0 || g.width < 2 || g.height < 2) return 0;
  const float thr = static_cast<float>(o.plane_distance_m);
  // The blocks and the closing in cells, from their sizes in metres.
  const double res = g.resolution;
  depth_ = std::max(2, static_cast<int>(std::lround(kBlockDepthM / res)));
  half_ = std::max(1, static_cast<int>(std::lround(kBlockHalfWidthM / res)));
  min_levels_ = (depth_ + 1) / 2;
  closing_ = 2 * std::max(1, static_cast<int>(std::lround(kStepGapM / res))) + 1;
  // Top-surface height per cell. Voxels of a column are sorted by z (VoxelDownsampler).
  height_.assign(nc, std::numeric_limits<float>::quiet_NaN());
  const float* pz = cloud.points.z.data();
  for (std::size_t c = 0; c < nc; ++c) {
    const std::int32_t b = cloud.column_start[c], e = cloud.column_start[c + 1];
    float top = -std::numeric_limits<float>::infinity();
    for (std::int32_t i = e - 1; i >= b; --i)
      if (label[static_cast<std::size_t>(i)] >= 0) {
        top = pz[i];
        break;
      }
    // A column spanning more than two inlier distances holds a stone's side (seen where
    // it faces the camera): its top voxels would read low, so it has no height here.
    if (!std::isfinite(top) || pz[e - 1] - pz[b] > 2.0f * thr) continue;
    float s = 0.0f;
    int n = 0;
    for (std::int32_t i = e - 1; i >= b && pz[i] >= top - thr; --i)
      if (label[static_cast<std::size_t>(i)] >= 0) {
        s += pz[i];
        ++n;
      }
    height_[c] = s / static_cast<float>(n);
  }

  // Integral images of the measured heights (count, sum) for the blocks' sums.
  const int w = g.width, hgt = g.height;
  const std::size_t W = static_cast<std::size_t>(w) + 1;
  count_.assign(W * (hgt + 1), 0.0);
  sum_.assign(W * (hgt + 1), 0.0);
  for (int y = 0; y < hgt; ++y) {
    double rc = 0.0, rs = 0.0;
    for (int x = 0; x < w; ++x) {
      const float h = height_[static_cast<std::size_t>(y) * w + x];
      if (std::isfinite(h)) {
        rc += 1.0;
        rs += h;
      }
      const std::size_t i = (y + 1) * W + x + 1, up = y * W + x + 1;
      count_[i] = count_[up] + rc;
      sum_[i] = sum_[up] + rs;
    }
  }

  // Sliding maximum and minimum of the measured heights over the blocks' shapes (x-links:
  // depth_ along x, 2 half_ + 1 along y; y-links transposed), anchored at the far corner.
  {
    cv::Mat h(hgt, w, CV_32F, height_.data());
    cv::Mat for_max(hgt, w, CV_32F), for_min(hgt, w, CV_32F);
    for (int y = 0; y < hgt; ++y)
      for (int x = 0; x < w; ++x) {
        const float v = h.at<float>(y, x);
        for_max.at<float>(y, x) = std::isfinite(v) ? v : -std::numeric_limits<float>::infinity();
        for_min.at<float>(y, x) = std::isfinite(v) ? v : std::numeric_limits<float>::infinity();
      }
    max_x_.resize(nc);
    min_x_.resize(nc);
    max_y_.resize(nc);
    min_y_.resize(nc);
    const cv::Mat kx = cv::Mat::ones(2 * half_ + 1, depth_, CV_8U), ky = cv::Mat::ones(depth_, 2 * half_ + 1, CV_8U);
    cv::Mat mx(hgt, w, CV_32F, max_x_.data()), nx(hgt, w, CV_32F, min_x_.data());
    cv::Mat my(hgt, w, CV_32F, max_y_.data()), ny(hgt, w, CV_32F, min_y_.data());
    const float inf = std::numeric_limits<float>::infinity();
    cv::dilate(for_max, mx, kx, cv::Point(depth_ - 1, half_), 1, cv::BORDER_CONSTANT, cv::Scalar(-inf));
    cv::erode(for_min, nx, kx, cv::Point(depth_ - 1, half_), 1, cv::BORDER_CONSTANT, cv::Scalar(inf));
    cv::dilate(for_max, my, ky, cv::Point(half_, depth_ - 1), 1, cv::BORDER_CONSTANT, cv::Scalar(-inf));
    cv::erode(for_min, ny, ky, cv::Point(half_, depth_ - 1), 1, cv::BORDER_CONSTANT, cv::Scalar(inf));
    // Per block, how many of its depth_ lines across the link hold a measured cell.
    cv::Mat measured(hgt, w, CV_32F);
    for (int y = 0; y < hgt; ++y)
      for (int x = 0; x < w; ++x) measured.at<float>(y, x) = std::isfinite(h.at<float>(y, x)) ? 1.0f : 0.0f;
    levels_x_.resize(nc);
    levels_y_.resize(nc);
    cv::Mat lx(hgt, w, CV_32F, levels_x_.data()), ly(hgt, w, CV_32F, levels_y_.data()), line, any;
    cv::boxFilter(measured, line, CV_32F, cv::Size(1, 2 * half_ + 1), cv::Point(0, half_), false, cv::BORDER_CONSTANT);
    cv::threshold(line, any, 0.5, 1.0, cv::THRESH_BINARY);
    cv::boxFilter(any, lx, CV_32F, cv::Size(depth_, 1), cv::Point(depth_ - 1, 0), false, cv::BORDER_CONSTANT);
    cv::boxFilter(measured, line, CV_32F, cv::Size(2 * half_ + 1, 1), cv::Point(half_, 0), false, cv::BORDER_CONSTANT);
    cv::threshold(line, any, 0.5, 1.0, cv::THRESH_BINARY);
    cv::boxFilter(any, ly, CV_32F, cv::Size(1, depth_), cv::Point(0, depth_ - 1), false, cv::BORDER_CONSTANT);
  }

  // Contrast of every link; a step is at most what one plane's inlier band can hold.
  const float band = 2.0f * thr;
  contrast_x_.assign(nc, 0.0f);
  contrast_y_.assign(nc, 0.0f);
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * w + x;
      if (x + 1 < w) contrast_x_[c] = Contrast(g, x, y, 1, 0, band);
      if (y + 1 < hgt) contrast_y_[c] = Contrast(g, x, y, 0, 1, band);
    }

  // Step links: above the threshold, and above the links a block depth before and after it
  // by kSlopeMargin of it (a slope has the same contrast everywhere, a step only where it
  // is; at a tile's outer corner the step reads weaker, so not by all of it), a local maximum
  // across the joint, and a neighbour along the joint's line (within one cell of it) above
  // the threshold too.
  const float tau = static_cast<float>(o.region_step_m);
  raw_.assign(nc, 0);
  auto at = [&](const std::vector<float>& v, int x, int y) {
    return x < 0 || y < 0 || x >= w || y >= hgt ? 0.0f : v[static_cast<std::size_t>(y) * w + x];
  };
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      for (int dir = 0; dir < 2; ++dir) {
        const std::vector<float>& v = dir == 0 ? contrast_x_ : contrast_y_;
        const int dx = dir == 0 ? 1 : 0, dy = 1 - dx;  // along the link
        const float cval = at(v, x, y);
        if (!(cval > tau) || !(cval < band)) continue;
        const float around = std::max(at(v, x - depth_ * dx, y - depth_ * dy),
                                      at(v, x + depth_ * dx, y + depth_ * dy));
        if (!(cval - around > kSlopeMargin * tau)) continue;
        if (cval < at(v, x - dx, y - dy) || cval < at(v, x + dx, y + dy)) continue;
        bool line = false;
        for (int side : {-1, 1})
          for (int k = -1; k <= 1 && !line; ++k)
            line = at(v, x + side * dy + k * dx, y + side * dx + k * dy) > tau;
        if (!line) continue;
        raw_[static_cast<std::size_t>(y) * w + x] = 1;
        raw_[static_cast<std::size_t>(y + dy) * w + x + dx] = 1;
      }
    }
  // Close the joint lines' gaps: a k x k closing fills up to k - 1 missing links, and joins
  // a line whose maximum moved by a cell or two between rows, without widening it.
  cv::Mat in(hgt, w, CV_8U, raw_.data());
  cv::Mat out(hgt, w, CV_8U, step->data());
  if (kernel_.cols != closing_) kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(closing_, closing_));
  cv::morphologyEx(in, out, cv::MORPH_CLOSE, kernel_);
  // A joint is a line: pieces of step cells shorter than kMinStepLineM are noise (a hole in
  // one surface, which would only cost the planner footholds) and are dropped.
  const int ncomp = cv::connectedComponentsWithStats(out, labels_, comp_stats_, comp_centroids_, 8, CV_32S);
  const int min_line = static_cast<int>(std::lround(kMinStepLineM / res));
  keep_.assign(static_cast<std::size_t>(std::max(ncomp, 1)), 0);
  for (int k = 1; k < ncomp; ++k)
    keep_[k] = std::max(comp_stats_.at<int>(k, cv::CC_STAT_WIDTH), comp_stats_.at<int>(k, cv::CC_STAT_HEIGHT)) >= min_line;
  int n = 0;
  for (int y = 0; y < hgt; ++y) {
    const int* l = labels_.ptr<int>(y);
    std::uint8_t* row = step->data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      row[x] = l[x] > 0 && keep_[l[x]];
      n += row[x];
    }
  }
  return n;
}

}  // namespace footfall::mapping
