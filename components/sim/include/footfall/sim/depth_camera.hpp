// A ray-cast depth camera standing in for the Kinect Azure of the paper (Sec. III, VII:
// WFOV, 2x2 binned, 512 x 512, 30 Hz): z-depth of the nearest terrain box along each
// pixel's ray, with range noise, no return at grazing incidence, and range limits.
//
// Rays are cast against the boxes directly (slab method) rather than through MuJoCo's
// mj_ray: per frame each box is moved once into the camera's coordinates, culled by range
// and by its projected rectangle, and only the pixels inside that rectangle test it.
// See docs/sim.md for the math and measured times.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace footfall::sim {

/// An axis-aligned box in its own frame, placed in the world by `pose`.
struct Box {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< centre, world frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< full extents, m, each > 0
  bool forbidden = false;  ///< touching it is a misstep (the floor when the scenario says so)
};

/// Intrinsics and sensor imperfections. Defaults: Kinect Azure WFOV 2x2 binned.
struct DepthCameraModel {
  int width = 512;   ///< pixels, > 0
  int height = 512;  ///< pixels, > 0
  /// Pinhole intrinsics, pixels; 0 = derive from fov_deg: f = (n / 2) / tan(fov / 2) and
  /// c = (n - 1) / 2, so pixel (u, v)'s centre looks along ((u - cx) / fx, (v - cy) / fy, 1).
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double fov_deg = 120.0;     ///< horizontal and vertical field of view, deg, in (0, 180)
  double min_range_m = 0.25;  ///< no return nearer than this (Euclidean ray length), m
  double max_range_m = 2.88;  ///< no return farther than this (Euclidean ray length), m
  /// Depth noise, m, one standard deviation at zero range. sigma(z) = noise_stddev_m +
  /// noise_growth_per_m * z; the noise is added to z. 0 = noiseless.
  double noise_stddev_m = 0.005;
  double noise_growth_per_m = 0.0;  ///< m of sigma per m of depth, >= 0 (0: constant sigma)
  /// No return when the ray meets the surface farther than this from its normal, deg, in
  /// (0, 90]; 90 disables the dropout.
  double grazing_dropout_deg = 80.0;
  std::uint64_t seed = 1;  ///< noise seed; the same seed and inputs give the same frames

  /// Throws std::invalid_argument naming the offending field and its value.
  void Validate() const;
};

/// The ray caster. Allocates at construction only; Render never allocates once the output
/// vector has its size (the first call sizes it).
class DepthCamera {
 public:
  /// @throws std::invalid_argument if model.Validate() fails.
  explicit DepthCamera(const DepthCameraModel& model);

  /// The model with fx, fy, cx, cy filled in.
  const DepthCameraModel& model() const { return model_; }

  /// Renders one frame: z-depth along the optical axis in metres, row-major
  /// (index v * width + u), NaN = no return. `world_T_optical` is the optical frame
  /// (z forward, x right, y down) in the world. Each call draws fresh noise.
  void Render(const std::vector<Box>& boxes, const Eigen::Isometry3d& world_T_optical,
              std::vector<float>* depth_m);

  /// As Render without noise (range limits and grazing dropouts still apply).
  void RenderNoiseless(const std::vector<Box>& boxes, const Eigen::Isometry3d& world_T_optical,
                       std::vector<float>* depth_m);

  /// The point, in the optical frame, that pixel (u, v) with z-depth z stands for.
  Eigen::Vector3d Unproject(double u, double v, double z) const {
    return {(u - model_.cx) / model_.fx * z, (v - model_.cy) / model_.fy * z, z};
  }

  /// Restarts the noise sequence from `seed`.
  void Reseed(std::uint64_t seed);

  /// Boxes that survived culling in the last frame (for tests and benchmarks).
  int last_boxes_cast() const { return last_boxes_cast_; }

 private:
  void Cast(const std::vector<Box>& boxes, const Eigen::Isometry3d& world_T_optical,
            std::vector<float>* depth_m);
  void AddNoise(std::vector<float>* depth_m);

  DepthCameraModel model_;
  std::vector<double> ray_x_;     // (u - cx) / fx per column
  std::vector<double> ray_y_;     // (v - cy) / fy per row
  std::vector<float> cos_incidence_;  // of the nearest hit per pixel
  std::uint64_t rng_state_ = 0;
  int last_boxes_cast_ = 0;
};

/// The robot's foot as a Box (0.22 x 0.12 x 0.03 m, its centre 0.015 m above the sole
/// centre), from WorldState's sole pose: add it to the boxes to render when the camera
/// should see the robot's own feet (a Kinect on the head does). Not a terrain box.
inline Box FootBox(const std::string& name, const Eigen::Isometry3d& world_T_sole) {
  Box b;
  b.name = name;
  b.pose = world_T_sole * Eigen::Translation3d(0.0, 0.0, 0.015);
  b.size = Eigen::Vector3d(0.22, 0.12, 0.03);
  return b;
}

/// A depth image in metres (NaN = no return) as 16UC1 millimetres, the Kinect's own
/// format: rounded to the nearest mm, 0 = no return, clamped to 65535. Allocates only to
/// size the output.
void ToMillimetres16(const std::vector<float>& depth_m, std::vector<std::uint16_t>* depth_mm);

}  // namespace footfall::sim
