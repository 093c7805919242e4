#include "footfall/sim/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void Reject(const std::string& field, double value, const std::string& why) {
  std::ostringstream os;
  os << "DepthCameraModel." << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

// splitmix64: a fast, well-mixed 64-bit generator; one call per noisy pixel.
inline std::uint64_t NextRandom(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A standard normal approximated by the Irwin-Hall sum of four 16-bit uniforms from one
// 64-bit draw (unit variance, tails cut at 3.46 sigma). std::normal_distribution costs
// about 20 ns a sample, which alone would take the whole 5 ms budget of a frame.
inline double StandardNormal(std::uint64_t* state) {
  const std::uint64_t r = NextRandom(state);
  const double sum = static_cast<double>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) +
                                         ((r >> 32) & 0xFFFF) + (r >> 48));
  // Each uniform has mean 32767.5 and variance 65536^2 / 12; the sum's sd is 65536 / sqrt(3).
  constexpr double kMean = 4.0 * 32767.5;
  constexpr double kInvSd = 1.7320508075688772 / 65536.0;
  return (sum - kMean) * kInvSd;
}

}  // namespace

void DepthCameraModel::Validate() const {
  if (width <= 0) Reject("width", width, "must be > 0");
  if (height <= 0) Reject("height", height, "must be > 0");
  if (fx < 0 || !std::isfinite(fx)) Reject("fx", fx, "must be >= 0 (0 = from fov_deg)");
  if (fy < 0 || !std::isfinite(fy)) Reject("fy", fy, "must be >= 0 (0 = from fov_deg)");
  if (!std::isfinite(cx)) Reject("cx", cx, "must be finite");
  if (!std::isfinite(cy)) Reject("cy", cy, "must be finite");
  if ((fx == 0 || fy == 0) && !(fov_deg > 0 && fov_deg < 180))
    Reject("fov_deg", fov_deg, "must be in (0, 180) when fx or fy is 0");
  if (!(min_range_m >= 0)) Reject("min_range_m", min_range_m, "must be >= 0");
  if (!(max_range_m > min_range_m) || !std::isfinite(max_range_m))
    Reject("max_range_m", max_range_m, "must be finite and > min_range_m");
  if (!(noise_stddev_m >= 0) || !std::isfinite(noise_stddev_m))
    Reject("noise_stddev_m", noise_stddev_m, "must be finite and >= 0");
  if (!(noise_growth_per_m >= 0) || !std::isfinite(noise_growth_per_m))
    Reject("noise_growth_per_m", noise_growth_per_m, "must be finite and >= 0");
  if (!(grazing_dropout_deg > 0 && grazing_dropout_deg <= 90))
    Reject("grazing_dropout_deg", grazing_dropout_deg, "must be in (0, 90]");
}

DepthCamera::DepthCamera(const DepthCameraModel& model) : model_(model) {
  model_.Validate();
  const double half_tan = std::tan(model_.fov_deg * kPi / 360.0);
  if (model_.fx == 0) model_.fx = 0.5 * model_.width / half_tan;
  if (model_.fy == 0) model_.fy = 0.5 * model_.height / half_tan;
  if (model_.cx == 0) model_.cx = 0.5 * (model_.width - 1);
  if (model_.cy == 0) model_.cy = 0.5 * (model_.height - 1);
  ray_x_.resize(model_.width);
  ray_y_.resize(model_.height);
  for (int u = 0; u < model_.width; ++u) ray_x_[u] = (u - model_.cx) / model_.fx;
  for (int v = 0; v < model_.height; ++v) ray_y_[v] = (v - model_.cy) / model_.fy;
  cos_incidence_.resize(static_cast<std::size_t>(model_.width) * model_.height);
  Reseed(model_.seed);
}

void DepthCamera::Reseed(std::uint64_t seed) { rng_state_ = seed * 0xD1B54A32D192ED03ull + 1; }

void DepthCamera::Render(const std::vector<Box>& boxes, const Eigen::Isometry3d& world_T_optical,
                         std::vector<float>* depth_m) {
  Cast(boxes, world_T_optical, depth_m);
  AddNoise(depth_m);
}

void DepthCamera::RenderNoiseless(const std::vector<Box>& boxes,
                                  const Eigen::Isometry3d& world_T_optical,
                                  std::vector<float>* depth_m) {
  Cast(boxes, world_T_optical, depth_m);
}

// For a pixel ray d = (x, y, 1) in the optical frame (unnormalised, so the ray parameter t
// IS the z-depth), the box's slab test runs in the box's own frame: o_b = R^T (0 - p),
// d_b = R^T d. Along a row d_b is affine in x, so it costs three multiply-adds a pixel.
void DepthCamera::Cast(const std::vector<Box>& boxes, const Eigen::Isometry3d& world_T_optical,
                       std::vector<float>* depth_m) {
  const int w = model_.width, h = model_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const float kInf = std::numeric_limits<float>::infinity();
  depth_m->assign(n, kInf);
  float* depth = depth_m->data();
  float* cosines = cos_incidence_.data();

  const Eigen::Isometry3d optical_T_world = world_T_optical.inverse();
  const double cos_limit = std::cos(model_.grazing_dropout_deg * kPi / 180.0);
  last_boxes_cast_ = 0;

  for (const Box& box : boxes) {
    const Eigen::Isometry3d optical_T_box = optical_T_world * box.pose;
    const Eigen::Matrix3d R = optical_T_box.linear();
    const Eigen::Vector3d p = optical_T_box.translation();
    const Eigen::Vector3d half = 0.5 * box.size;
    const Eigen::Matrix3d Rt = R.transpose();
    const Eigen::Vector3d o = -(Rt * p);  // camera centre in the box frame

    // Cull by range: the box's nearest point is beyond what the sensor returns.
    const Eigen::Vector3d nearest = o.cwiseMax(-half).cwiseMin(half);
    if ((o - nearest).norm() > model_.max_range_m) continue;

    // Cull by image rectangle: project the corners when all lie in front of the camera;
    // a box reaching behind the camera (the floor) keeps the whole image.
    int u0 = 0, u1 = w - 1, v0 = 0, v1 = h - 1;
    bool all_front = true, all_behind = true;
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner =
          p + R * Eigen::Vector3d((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                  (c & 4) ? half.z() : -half.z());
      if (corner.z() > 1e-6) {
        all_behind = false;
        const double u = model_.cx + model_.fx * corner.x() / corner.z();
        const double v = model_.cy + model_.fy * corner.y() / corner.z();
        umin = std::min(umin, u), umax = std::max(umax, u);
        vmin = std::min(vmin, v), vmax = std::max(vmax, v);
      } else {
        all_front = false;
      }
    }
    if (all_behind) continue;
    if (all_front) {
      // A pixel centre inside the projected hull lies within [umin, umax]; widen by one.
      u0 = std::max(0, static_cast<int>(std::floor(umin)) - 1);
      u1 = std::min(w - 1, static_cast<int>(std::ceil(umax)) + 1);
      v0 = std::max(0, static_cast<int>(std::floor(vmin)) - 1);
      v1 = std::min(h - 1, static_cast<int>(std::ceil(vmax)) + 1);
      if (u0 > u1 || v0 > v1) continue;
    }
    ++last_boxes_cast_;

    const double hx = half.x(), hy = half.y(), hz = half.z();
    const double ox = o.x(), oy = o.y(), oz = o.z();
    const double sx = Rt(0, 0), sy = Rt(1, 0), sz = Rt(2, 0);  // d_b per unit x
    for (int v = v0; v <= v1; ++v) {
      const double ry = ray_y_[v];
      const double bx = Rt(0, 1) * ry + Rt(0, 2);
      const double by = Rt(1, 1) * ry + Rt(1, 2);
      const double bz = Rt(2, 1) * ry + Rt(2, 2);
      float* drow = depth + static_cast<std::size_t>(v) * w;
      float* crow = cosines + static_cast<std::size_t>(v) * w;
      for (int u = u0; u <= u1; ++u) {
        const double rx = ray_x_[u];
        const double dx = bx + sx * rx, dy = by + sy * rx, dz = bz + sz * rx;
        const double ix = 1.0 / dx, iy = 1.0 / dy, iz = 1.0 / dz;
        const double ax = (-hx - ox) * ix, bx2 = (hx - ox) * ix;
        const double ay = (-hy - oy) * iy, by2 = (hy - oy) * iy;
        const double az = (-hz - oz) * iz, bz2 = (hz - oz) * iz;
        const double nx = std::min(ax, bx2), fx = std::max(ax, bx2);
        const double ny = std::min(ay, by2), fy = std::max(ay, by2);
        const double nz = std::min(az, bz2), fz = std::max(az, bz2);
        const double t_near = std::max(nx, std::max(ny, nz));
        const double t_far = std::min(fx, std::min(fy, fz));
        if (!(t_near <= t_far) || t_far <= 0.0) continue;
        // Camera inside the box: it sees nothing (depth 0 fails the range check).
        const double t = std::max(t_near, 0.0);
        if (t >= drow[u]) continue;
        drow[u] = static_cast<float>(t);
        // The entering face's normal is the axis whose slab was entered last.
        const double dn = (t_near == nx) ? dx : (t_near == ny) ? dy : dz;
        crow[u] = static_cast<float>(std::abs(dn) /
                                     std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
  }

  // Sensor limits on the noiseless depth: range (Euclidean ray length) and grazing angle.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double rmin2 = model_.min_range_m * model_.min_range_m;
  const double rmax2 = model_.max_range_m * model_.max_range_m;
  for (int v = 0; v < h; ++v) {
    const double ry2 = ray_y_[v] * ray_y_[v] + 1.0;
    float* drow = depth + static_cast<std::size_t>(v) * w;
    const float* crow = cosines + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const double z = drow[u];
      if (z == kInf) {
        drow[u] = nan;
        continue;
      }
      const double r2 = z * z * (ray_x_[u] * ray_x_[u] + ry2);
      if (r2 < rmin2 || r2 > rmax2 || crow[u] < cos_limit) drow[u] = nan;
    }
  }
}

void DepthCamera::AddNoise(std::vector<float>* depth_m) {
  if (model_.noise_stddev_m == 0 && model_.noise_growth_per_m == 0) return;
  for (float& z : *depth_m) {
    if (std::isnan(z)) continue;
    const double sigma = model_.noise_stddev_m + model_.noise_growth_per_m * z;
    z = static_cast<float>(z + sigma * StandardNormal(&rng_state_));
  }
}

void ToMillimetres16(const std::vector<float>& depth_m, std::vector<std::uint16_t>* depth_mm) {
  depth_mm->resize(depth_m.size());
  for (std::size_t i = 0; i < depth_m.size(); ++i) {
    const float z = depth_m[i];
    (*depth_mm)[i] = std::isnan(z) || z <= 0 ? 0
                                             : static_cast<std::uint16_t>(
                                                   std::min(65535.0f, std::round(z * 1000.0f)));
  }
}

}  // namespace footfall::sim
