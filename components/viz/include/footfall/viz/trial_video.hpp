// A video of a simulated trial, rendered by MuJoCo's own renderer offscreen (OffscreenGl)
// and encoded by OpenCV's VideoWriter: the scene as MuJoCo draws it, the footsteps a
// caller marks (planned, revised, executed) drawn as flat soles in the scene, a camera that
// follows a point the caller gives (the pelvis), and a caption (time, step, outcome).
//
// Frame k shows simulated time k / fps or the first state after it: call Due(t) after each
// simulation step and AddFrame when it is true. The simulation is only read, never
// changed, so a run with a video is the same run as without.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace footfall::viz {

/// One footstep drawn in the scene: a thin box the size of the sole, a little above it.
struct FootMark {
  enum class Kind { kPlanned, kRevision, kExecuted };
  Eigen::Vector3d sole = Eigen::Vector3d::Zero();  ///< sole centre, world, m
  double yaw = 0.0;                                ///< rad
  Kind kind = Kind::kPlanned;
};

/// The caption: `rows` in two columns at the top left (name, value), `footer` at the
/// bottom left.
struct Caption {
  std::vector<std::pair<std::string, std::string>> rows;
  std::string footer;
};

struct VideoOptions {
  int width = 640;             ///< pixels, 16..4096, even (the encoders want it)
  int height = 480;            ///< pixels, 16..4096, even
  double fps = 30.0;           ///< frames per simulated second, (0, 240]
  /// The encoder, tried in order until one opens, each exactly 4 characters: MPEG-4 part 2
  /// ("mp4v", FFmpeg's own encoder: cheap, plays in VLC and mpv), else H.264 ("avc1",
  /// libx264 in Debian's FFmpeg: plays in browsers too, but its threads took a fifth of
  /// the CPU the video used).
  std::vector<std::string> fourccs = {"mp4v", "avc1"};
  double camera_distance_m = 3.6;       ///< from the followed point, (0, 100]
  /// MuJoCo's free-camera azimuth: the camera looks along (cos a, sin a); 70 looks mostly
  /// along +y, a little ahead, so a robot walking +x crosses the frame left to right.
  double camera_azimuth_deg = 70.0;
  double camera_elevation_deg = -25.0;  ///< below the horizon: negative, [-89, 0]
  /// The camera's aim follows the given point through a first-order low-pass of this time
  /// constant, so it does not sway with every step. s, >= 0 (0: rigidly).
  double follow_time_constant_s = 0.4;
  double aim_offset_z_m = -0.2;  ///< added to the followed point's height (pelvis to mid-thigh), m
  Eigen::Vector2d sole_size_m{0.22, 0.12};  ///< footstep marks, length x width, m (> 0)
  bool shadows = true;     ///< MuJoCo's shadow pass
  int shadow_size = 1024;  ///< shadow map side, pixels, [64, 8192] (MuJoCo's default 4096 is slow in software)
  /// Anti-aliasing samples per pixel, [0, 16]. Off: in software (llvmpipe) 4 samples made
  /// each frame 2.5x slower (17 -> 43 ms), which would break the 2x budget on a trial.
  int multisamples = 0;

  /// @throws std::invalid_argument naming the field and its limits.
  void Validate() const;
};

class OffscreenGl;

class TrialVideo {
 public:
  /// Opens `path` (.mp4) for writing and readies the renderer for `model` (copied: the
  /// offscreen buffer size lives in the model). The GL context is made current on this
  /// thread; every other call must come from this thread.
  /// @throws OffscreenGlUnavailable (no offscreen GL), std::invalid_argument (options),
  /// std::runtime_error (no encoder opens the file; the message lists those tried).
  TrialVideo(const std::string& path, const mjModel* model, const VideoOptions& options = {});
  ~TrialVideo();
  TrialVideo(const TrialVideo&) = delete;
  TrialVideo& operator=(const TrialVideo&) = delete;

  /// Draws geom `name` in this colour in the video only (forbidden ground darker than
  /// the stones, say). @throws std::invalid_argument for a name the model does not have.
  void SetGeomRgba(const std::string& name, const std::array<float, 4>& rgba);

  /// True when simulated time `t` has reached the next frame's time.
  bool Due(double t) const { return t + 1e-9 >= frames_ / options_.fps; }
  /// Renders `data` (copied first: MuJoCo's scene update takes a non-const mjData, and the
  /// simulation's must stay untouched), aimed at `follow`, with `marks` and `caption`, and
  /// appends the frame.
  void AddFrame(const mjData* data, const Eigen::Vector3d& follow, const std::vector<FootMark>& marks, const Caption& caption);
  /// Appends the last frame again, re-captioned, for `seconds` (the verdict, held).
  void Hold(const mjData* data, const std::vector<FootMark>& marks, const Caption& caption, double seconds);
  /// Finishes the file (also done by the destructor). Further frames are refused.
  void Close();

  int frames() const { return frames_; }
  const std::string& codec() const { return codec_; }       ///< the fourcc that opened
  const std::string& renderer() const;                      ///< the GL context's description
  /// Wall time spent on the video, s (its overhead on the run): all of it, and the part
  /// in encoding.
  double seconds() const { return seconds_; }
  double encode_seconds() const { return encode_s_; }

 private:
  void Render(const mjData* data, const std::vector<FootMark>& marks, const Caption& caption);
  void Encode();

  VideoOptions options_;
  std::unique_ptr<OffscreenGl> gl_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, codec_;
  Eigen::Vector3d aim_ = Eigen::Vector3d::Zero();
  int frames_ = 0;
  double seconds_ = 0.0, encode_s_ = 0.0;
  bool closed_ = false;
};

}  // namespace footfall::viz
