// An OpenGL context with no window and no display, for MuJoCo's renderer on a headless
// machine (a CI runner, a robot's computer over ssh): EGL on Mesa's surfaceless platform,
// software-rendered (llvmpipe) where there is no GPU. MuJoCo renders into its own
// offscreen framebuffer, so the context needs no surface at all.
//
// Debian's libmujoco 2.2.2 links no GL library; its loader (glad) finds the GL entry
// points through whichever of libGL, libEGL or libOSMesa is loaded, so a current EGL
// context is all it needs.
#pragma once

#include <stdexcept>
#include <string>

namespace footfall::viz {

/// No offscreen OpenGL on this machine (no EGL display, no desktop-GL config...): the
/// message says which step failed and with which EGL error.
class OffscreenGlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OffscreenGl {
 public:
  /// Creates a desktop OpenGL (compatibility profile, which MuJoCo's fixed-function
  /// renderer needs) context and makes it current on this thread.
  /// @throws OffscreenGlUnavailable naming the failed step and its EGL error code.
  OffscreenGl();
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  /// "Mesa Project, OpenGL 4.5 (Compatibility Profile) Mesa 22.3.6 (llvmpipe ...)".
  const std::string& description() const { return description_; }

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace footfall::viz
