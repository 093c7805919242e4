// The `depth_camera` component (vision host): a Kinect Azure-like depth image ray cast
// against the terrain as WorldState reports it, from the head camera's pose, at 30 Hz on
// the component's clock. Publishes sensor_msgs/Image (32FC1 metres, NaN = no return, or
// 16UC1 millimetres, 0 = no return) and a latched CameraInfo. A stale or malformed
// WorldState gives no frame; each refusal is logged (rate limited) and counted on
// /diagnostics as rejected.world_state with its reason; the counter `frames` counts images.
#include <fmt/format.h>

#include <cstring>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/sim/depth_camera.hpp"
#include "world_boxes.hpp"

namespace footfall::sim {

namespace mc = footfall::msg_conversion;
using runtime::QosProfile;

class DepthCameraComponent : public runtime::Component {
 public:
  explicit DepthCameraComponent(const runtime::ComponentOptions& options) : Component(options) {
    DepthCameraModel m;
    m.width = declare_parameter<int>("width", 512, {"pixels", 8, 4096});
    m.height = declare_parameter<int>("height", 512, {"pixels", 8, 4096});
    m.fov_deg = declare_parameter<double>("fov_deg", 120.0, {"horizontal and vertical field of view", 10.0, 170.0});
    m.min_range_m = declare_parameter<double>("min_range_m", 0.25, {"nearest return, m", 0.01, 10.0});
    m.max_range_m = declare_parameter<double>("max_range_m", 2.88, {"farthest return, m", 0.1, 20.0});
    m.noise_stddev_m = declare_parameter<double>("noise_stddev_m", 0.005, {"depth noise sd, m", 0.0, 0.1});
    m.grazing_dropout_deg = declare_parameter<double>("grazing_dropout_deg", 80.0, {"no return beyond this incidence", 1.0, 90.0});
    m.seed = static_cast<std::uint64_t>(declare_parameter<int>("seed", 1, {"noise seed", 0, 2e9}));
    const double rate = declare_parameter<double>("rate_hz", 30.0, {"frame rate", 0.1, 120.0});
    encoding_ = declare_parameter<std::string>("encoding", "32FC1", {"image encoding", {}, {}, {"32FC1", "16UC1"}});
    max_world_age_s_ = declare_parameter<double>("max_world_age_s", 0.1, {"older WorldState is stale, s", 0.001, 10.0});
    camera_ = std::make_unique<DepthCamera>(m);
    diagnostics();  // on /diagnostics from the start

    image_pub_ = create_publisher<sensor_msgs::msg::Image>("/camera/depth/image_raw", QosProfile::BestEffort(2), 4);
    info_pub_ = create_publisher<sensor_msgs::msg::CameraInfo>("/camera/depth/camera_info", QosProfile::Latched());
    world_sub_ = create_subscription<footfall::msg::WorldState>(
        "/sim/world", QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::WorldState>& w) { world_ = w; });
    timer_ = create_timer(1.0 / rate, [this] { Capture(); });
    // A restarted simulator: the world seen last belongs to the old run (its stamp is in
    // the new run's future), so no frame is taken from it.
    reset_ = on_clock_reset([this](runtime::Time, runtime::Time) { world_.reset(); });
    PublishInfo();
  }

  std::uint64_t frames() const { return frames_; }

 private:
  void PublishInfo() {
    const auto& m = camera_->model();
    auto info = std::make_shared<sensor_msgs::msg::CameraInfo>();
    info->header().frame_id("camera_depth_optical");
    info->width(static_cast<std::uint32_t>(m.width));
    info->height(static_cast<std::uint32_t>(m.height));
    info->distortion_model("plumb_bob");
    info->d(std::vector<double>(5, 0.0));
    info->k({m.fx, 0, m.cx, 0, m.fy, m.cy, 0, 0, 1});
    info->r({1, 0, 0, 0, 1, 0, 0, 0, 1});
    info->p({m.fx, 0, m.cx, 0, 0, m.fy, m.cy, 0, 0, 0, 1, 0});
    info_pub_->Publish(std::shared_ptr<const sensor_msgs::msg::CameraInfo>(std::move(info)));
  }

  void Capture() {
    if (!world_) return;  // nothing to see yet
    const double stamp = mc::FromTimeMsg(world_->header().stamp());
    if (now().seconds() - stamp > max_world_age_s_) {
      Refuse(fmt::format("WorldState is {:.3f} s old: no frame (max_world_age_s {})", now().seconds() - stamp,
                         max_world_age_s_));
      return;
    }
    if (const std::string why = BoxesFromWorld(*world_, &boxes_); !why.empty()) {
      Refuse("WorldState refused: " + why);
      return;
    }
    if (!mc::IsValid(world_->camera())) {
      Refuse("WorldState refused: invalid camera pose");
      return;
    }
    camera_->Render(boxes_, mc::FromMsg(world_->camera()), &depth_);
    const auto& m = camera_->model();
    auto img = image_pub_->Borrow();
    img->header().stamp(world_->header().stamp());  // the pose the frame was taken from
    img->header().frame_id("camera_depth_optical");
    img->width(static_cast<std::uint32_t>(m.width));
    img->height(static_cast<std::uint32_t>(m.height));
    img->encoding(encoding_);
    img->is_bigendian(0);
    if (encoding_ == "32FC1") {
      img->step(static_cast<std::uint32_t>(m.width * 4));
      img->data().resize(depth_.size() * 4);
      std::memcpy(img->data().data(), depth_.data(), depth_.size() * 4);
    } else {
      ToMillimetres16(depth_, &mm_);
      img->step(static_cast<std::uint32_t>(m.width * 2));
      img->data().resize(mm_.size() * 2);
      std::memcpy(img->data().data(), mm_.data(), mm_.size() * 2);
    }
    image_pub_->Publish(std::move(img));
    ++frames_;
    diagnostics().Count("frames");
  }

  // Counts the refusal on /diagnostics; logs the 1st, 31st, ... (one a second at 30 Hz).
  void Refuse(const std::string& reason) {
    const std::uint64_t n = diagnostics().Reject("world_state", reason);
    if (n % 30 == 1) logger()->warn("{} ({} so far)", reason, n);
  }

  std::unique_ptr<DepthCamera> camera_;
  std::string encoding_;
  double max_world_age_s_ = 0.1;
  std::shared_ptr<const footfall::msg::WorldState> world_;
  std::vector<Box> boxes_;
  std::vector<float> depth_;
  std::vector<std::uint16_t> mm_;
  std::uint64_t frames_ = 0;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> image_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::WorldState>> world_sub_;
  std::unique_ptr<runtime::Timer> timer_;
  std::unique_ptr<ClockResetHandle> reset_;  // last: unregistered before the state goes
};

}  // namespace footfall::sim

FOOTFALL_REGISTER_COMPONENT(footfall::sim::DepthCameraComponent)
