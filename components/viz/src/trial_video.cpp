#include "footfall/viz/trial_video.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "footfall/viz/offscreen_gl.hpp"

namespace footfall::viz {
namespace {

constexpr int kMaxGeoms = 4000;  // the biped and terrain use well under 200; marks add one each

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Blue, orange and green, slightly see-through so the foot under a mark stays visible.
std::array<float, 4> MarkColour(FootMark::Kind kind) {
  switch (kind) {
    case FootMark::Kind::kPlanned: return {0.15f, 0.35f, 1.0f, 0.75f};
    case FootMark::Kind::kRevision: return {1.0f, 0.55f, 0.0f, 0.85f};
    case FootMark::Kind::kExecuted: return {0.1f, 0.75f, 0.25f, 0.6f};
  }
  return {1, 1, 1, 1};
}

}  // namespace

void VideoOptions::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("VideoOptions: " + what); };
  if (width < 16 || width > 4096 || width % 2) fail(fmt::format("width {} must be even, in [16, 4096]", width));
  if (height < 16 || height > 4096 || height % 2) fail(fmt::format("height {} must be even, in [16, 4096]", height));
  if (!(fps > 0 && fps <= 240)) fail(fmt::format("fps {} must be in (0, 240]", fps));
  if (fourccs.empty()) fail("fourccs is empty: name at least one encoder");
  for (const auto& f : fourccs)
    if (f.size() != 4) fail(fmt::format("fourcc '{}' must be exactly 4 characters", f));
  if (!(camera_distance_m > 0 && camera_distance_m <= 100)) fail(fmt::format("camera_distance_m {} must be in (0, 100]", camera_distance_m));
  if (!std::isfinite(camera_azimuth_deg)) fail("camera_azimuth_deg must be finite");
  if (!(camera_elevation_deg >= -89 && camera_elevation_deg <= 0))
    fail(fmt::format("camera_elevation_deg {} must be in [-89, 0]", camera_elevation_deg));
  if (!(follow_time_constant_s >= 0 && std::isfinite(follow_time_constant_s)))
    fail(fmt::format("follow_time_constant_s {} must be >= 0", follow_time_constant_s));
  if (!std::isfinite(aim_offset_z_m)) fail("aim_offset_z_m must be finite");
  if (shadow_size < 64 || shadow_size > 8192) fail(fmt::format("shadow_size {} must be in [64, 8192]", shadow_size));
  if (multisamples < 0 || multisamples > 16) fail(fmt::format("multisamples {} must be in [0, 16]", multisamples));
  if (!(sole_size_m.x() > 0 && sole_size_m.y() > 0)) fail("sole_size_m must be positive");
}

struct TrialVideo::Impl {
  mjModel* model = nullptr;
  mjData* data = nullptr;  // the newest frame's state, copied from the simulation's
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  cv::VideoWriter writer;
  std::vector<unsigned char> rgb;
  cv::Mat frame;  // the newest frame, BGR top-down, as encoded

  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

TrialVideo::TrialVideo(const std::string& path, const mjModel* model, const VideoOptions& options)
    : options_(options), path_(path) {
  options_.Validate();
  if (!model) throw std::invalid_argument("TrialVideo: model is null");
  gl_ = std::make_unique<OffscreenGl>();  // throws OffscreenGlUnavailable
  impl_ = std::make_unique<Impl>();
  mjv_defaultScene(&impl_->scene);
  mjr_defaultContext(&impl_->context);
  // A copy, so the offscreen buffer can be sized without touching the simulation's model.
  impl_->model = mj_copyModel(nullptr, model);
  if (!impl_->model) throw std::runtime_error("TrialVideo: mj_copyModel failed");
  impl_->data = mj_makeData(impl_->model);
  if (!impl_->data) throw std::runtime_error("TrialVideo: mj_makeData failed");
  impl_->model->vis.global.offwidth = options_.width;
  impl_->model->vis.global.offheight = options_.height;
  impl_->model->vis.quality.shadowsize = options_.shadow_size;
  impl_->model->vis.quality.offsamples = options_.multisamples;
  // Coarser tessellation than MuJoCo's defaults (28 slices, 16 stacks, 4 quads per plane
  // unit): in software the vertex work was a third of each frame, and at 640x480 the
  // capsules look as round.
  impl_->model->vis.quality.numslices = 14;
  impl_->model->vis.quality.numstacks = 8;
  impl_->model->vis.quality.numquads = 1;
  // The biped's MJCF keeps MuJoCo's dim default headlight; a video wants the scene lit.
  for (int i = 0; i < 3; ++i) {
    impl_->model->vis.headlight.ambient[i] = 0.35f;
    impl_->model->vis.headlight.diffuse[i] = 0.65f;
  }
  mjv_makeScene(impl_->model, &impl_->scene, kMaxGeoms);
  mjr_makeContext(impl_->model, &impl_->context, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN || impl_->context.offWidth < options_.width ||
      impl_->context.offHeight < options_.height)
    throw OffscreenGlUnavailable(fmt::format("TrialVideo: MuJoCo could not make a {}x{} offscreen buffer on {}", options_.width,
                                             options_.height, gl_->description()));
  impl_->scene.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  impl_->camera.type = mjCAMERA_FREE;
  impl_->camera.distance = options_.camera_distance_m;
  impl_->camera.azimuth = options_.camera_azimuth_deg;
  impl_->camera.elevation = options_.camera_elevation_deg;
  impl_->rgb.resize(static_cast<std::size_t>(options_.width) * options_.height * 3);

  std::string tried;
  for (const auto& f : options_.fourccs) {
    if (impl_->writer.open(path, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), options_.fps,
                           cv::Size(options_.width, options_.height))) {
      codec_ = f;
      break;
    }
    tried += (tried.empty() ? "" : ", ") + f;
  }
  if (codec_.empty())
    throw std::runtime_error(fmt::format("TrialVideo: OpenCV's VideoWriter cannot open '{}' with any of {} (is the "
                                         "directory writable, and OpenCV built with FFmpeg?)",
                                         path, tried));
}

TrialVideo::~TrialVideo() {
  Close();
  impl_.reset();  // the MuJoCo GL objects go before their context
  gl_.reset();
}

void TrialVideo::SetGeomRgba(const std::string& name, const std::array<float, 4>& rgba) {
  const int g = mj_name2id(impl_->model, mjOBJ_GEOM, name.c_str());
  if (g < 0) throw std::invalid_argument("TrialVideo::SetGeomRgba: the model has no geom '" + name + "'");
  for (int i = 0; i < 4; ++i) impl_->model->geom_rgba[4 * g + i] = rgba[i];
}

const std::string& TrialVideo::renderer() const { return gl_->description(); }

void TrialVideo::Render(const mjData* data, const std::vector<FootMark>& marks, const Caption& caption) {
  Impl& m = *impl_;
  for (int i = 0; i < 3; ++i) m.camera.lookat[i] = aim_[i];
  mj_copyData(m.data, m.model, data);
  mjv_updateScene(m.model, m.data, &m.option, nullptr, &m.camera, mjCAT_ALL, &m.scene);
  for (const auto& mark : marks) {
    if (m.scene.ngeom >= m.scene.maxgeom) break;  // a very long run: the newest marks go first
    const double c = std::cos(mark.yaw), s = std::sin(mark.yaw);
    const mjtNum size[3] = {0.5 * options_.sole_size_m.x(), 0.5 * options_.sole_size_m.y(), 0.002};
    // Stacked by kind: a revision over the plan it revises, what was executed over both;
    // all above the terrain's surface (no z-fighting).
    const int layer = mark.kind == FootMark::Kind::kPlanned ? 0 : mark.kind == FootMark::Kind::kRevision ? 1 : 2;
    const double lift = 0.004 + 0.002 * layer;
    const mjtNum pos[3] = {mark.sole.x(), mark.sole.y(), mark.sole.z() + lift};
    const mjtNum mat[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    const auto rgba = MarkColour(mark.kind);
    mjvGeom* g = &m.scene.geoms[m.scene.ngeom++];
    mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba.data());
    g->category = mjCAT_DECOR;
    g->emission = 0.6f;  // lit like the terrain they would be dark; they are labels, not objects
  }
  const mjrRect viewport{0, 0, options_.width, options_.height};
  mjr_render(viewport, &m.scene, &m.context);
  std::string names, values;
  for (const auto& [name, value] : caption.rows) {
    names += (names.empty() ? "" : "\n") + name;
    values += (values.empty() ? "" : "\n") + value;
  }
  if (!names.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, names.c_str(), values.c_str(), &m.context);
  if (!caption.footer.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, caption.footer.c_str(), nullptr, &m.context);
  mjr_readPixels(m.rgb.data(), nullptr, viewport, &m.context);
  // OpenGL's rows run bottom-up and RGB; the encoder wants top-down BGR.
  const cv::Mat gl(options_.height, options_.width, CV_8UC3, m.rgb.data());
  cv::Mat flipped;
  cv::flip(gl, flipped, 0);
  cv::cvtColor(flipped, m.frame, cv::COLOR_RGB2BGR);
}

void TrialVideo::Encode() {
  const auto t0 = std::chrono::steady_clock::now();
  impl_->writer.write(impl_->frame);
  ++frames_;
  encode_s_ += Seconds(t0);
}

void TrialVideo::AddFrame(const mjData* data, const Eigen::Vector3d& follow, const std::vector<FootMark>& marks, const Caption& caption) {
  if (closed_) throw std::logic_error("TrialVideo::AddFrame after Close()");
  if (!data) throw std::invalid_argument("TrialVideo::AddFrame: data is null");
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Vector3d target = follow + Eigen::Vector3d(0, 0, options_.aim_offset_z_m);
  if (frames_ == 0 || options_.follow_time_constant_s <= 0) {
    aim_ = target;
  } else {
    const double alpha = 1.0 - std::exp(-1.0 / (options_.fps * options_.follow_time_constant_s));
    aim_ += alpha * (target - aim_);
  }
  Render(data, marks, caption);
  Encode();
  seconds_ += Seconds(t0);
}

void TrialVideo::Hold(const mjData* data, const std::vector<FootMark>& marks, const Caption& caption, double seconds) {
  if (closed_) throw std::logic_error("TrialVideo::Hold after Close()");
  if (!data) throw std::invalid_argument("TrialVideo::Hold: data is null");
  if (!(seconds >= 0)) throw std::invalid_argument(fmt::format("TrialVideo::Hold: seconds {} must be >= 0", seconds));
  const auto t0 = std::chrono::steady_clock::now();
  Render(data, marks, caption);
  const int n = static_cast<int>(std::lround(seconds * options_.fps));
  for (int i = 0; i < n; ++i) Encode();
  seconds_ += Seconds(t0);
}

void TrialVideo::Close() {
  if (closed_) return;
  closed_ = true;
  if (impl_) impl_->writer.release();
}

}  // namespace footfall::viz
