// The `vio` component (vision host): the pelvis pose and the depth camera's pose at
// 200 Hz with the noise and drift of a T265-like VIO (VioModel), in its own odometry
// frame. Both come from one estimate (the camera is rigid on the torso), so the mapper
// and planner can relate camera frames to the robot's base. A WorldState with an invalid
// pose, or stamped before the previous one, is refused: logged (rate limited) and counted
// on /diagnostics as rejected.world_state with its reason; the counter `poses` counts
// estimates published.
#include <fmt/format.h>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/sim/vio_model.hpp"
#include "world_boxes.hpp"

namespace footfall::sim {

namespace mc = footfall::msg_conversion;
using runtime::QosProfile;

class VioComponent : public runtime::Component {
 public:
  explicit VioComponent(const runtime::ComponentOptions& options) : Component(options) {
    VioOptions v;
    v.rate_hz = declare_parameter<double>("rate_hz", 200.0, {"pose rate", 1.0, 1000.0});
    v.position_noise_m = declare_parameter<double>("position_noise_m", 0.001, {"white noise sd, m", 0.0, 0.1});
    v.orientation_noise_rad = declare_parameter<double>("orientation_noise_rad", 0.001, {"white noise sd, rad", 0.0, 0.1});
    v.position_random_walk = declare_parameter<double>("position_random_walk", 0.002, {"drift, m/sqrt(s)", 0.0, 1.0});
    v.yaw_random_walk = declare_parameter<double>("yaw_random_walk", 0.001, {"drift, rad/sqrt(s)", 0.0, 1.0});
    v.seed = static_cast<std::uint64_t>(declare_parameter<int>("seed", 1, {"noise seed", 0, 2e9}));
    vio_options_ = v;
    vio_ = std::make_unique<VioModel>(v);
    diagnostics();  // on /diagnostics from the start
    pelvis_pub_ = create_publisher<geometry_msgs::msg::PoseStamped>("/vio/pose", QosProfile::BestEffort(10), 8);
    camera_pub_ = create_publisher<geometry_msgs::msg::PoseStamped>("/vio/camera_pose", QosProfile::BestEffort(10), 8);
    world_sub_ = create_subscription<footfall::msg::WorldState>(
        "/sim/world", QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::WorldState>& w) { OnWorld(w); });
    timer_ = create_timer(1.0 / v.rate_hz, [this] { Sample(); });
    // A restarted simulator: a new run, so a fresh estimate (a T265 restarted with the robot).
    reset_ = on_clock_reset([this](runtime::Time, runtime::Time) {
      world_.reset();
      last_t_ = -1.0;
      vio_ = std::make_unique<VioModel>(vio_options_);
      diagnostics().Count("clock_resets");
    });
  }

 private:
  void OnWorld(const std::shared_ptr<const footfall::msg::WorldState>& w) {
    if (!mc::IsValid(w->pelvis()) || !mc::IsValid(w->camera())) {
      Refuse(!mc::IsValid(w->pelvis()) ? "WorldState with an invalid pelvis or camera pose refused: pelvis"
                                       : "WorldState with an invalid pelvis or camera pose refused: camera");
      return;
    }
    // Time going backwards is a refusal, not "nothing new": the previous world stays.
    if (world_ && mc::FromTimeMsg(w->header().stamp()) < mc::FromTimeMsg(world_->header().stamp())) {
      Refuse(fmt::format("WorldState stamped {:.3f} s, before the previous one at {:.3f} s, refused",
                         mc::FromTimeMsg(w->header().stamp()), mc::FromTimeMsg(world_->header().stamp())));
      return;
    }
    world_ = w;
  }

  void Sample() {
    if (!world_) return;
    const double t = mc::FromTimeMsg(world_->header().stamp());
    if (t <= last_t_) return;  // nothing new: a VIO does not repeat old poses as new ones
    last_t_ = t;
    const Eigen::Isometry3d pelvis = mc::FromMsg(world_->pelvis());
    const Eigen::Isometry3d pelvis_T_camera = pelvis.inverse() * mc::FromMsg(world_->camera());
    const Eigen::Isometry3d est = vio_->Update(t, pelvis);
    Publish(pelvis_pub_, est, t, "pelvis");
    Publish(camera_pub_, est * pelvis_T_camera, t, "camera_depth_optical");
    diagnostics().Count("poses");
  }

  // Counts the refusal on /diagnostics; logs the 1st, 101st, ...
  void Refuse(const std::string& reason) {
    const std::uint64_t n = diagnostics().Reject("world_state", reason);
    if (n % 100 == 1) logger()->warn("{} ({} so far)", reason, n);
  }

  void Publish(const std::shared_ptr<runtime::Publisher<geometry_msgs::msg::PoseStamped>>& pub,
               const Eigen::Isometry3d& pose, double t, const char* child) {
    (void)child;
    auto m = pub->Borrow();
    m->header().stamp(mc::ToTimeMsg(t));
    m->header().frame_id("vio_odom");
    m->pose(mc::ToPoseMsg(pose));
    pub->Publish(std::move(m));
  }

  VioOptions vio_options_;
  std::unique_ptr<VioModel> vio_;
  std::shared_ptr<const footfall::msg::WorldState> world_;
  double last_t_ = -1.0;
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::PoseStamped>> pelvis_pub_, camera_pub_;
  std::shared_ptr<runtime::Subscription<footfall::msg::WorldState>> world_sub_;
  std::unique_ptr<runtime::Timer> timer_;
  std::unique_ptr<ClockResetHandle> reset_;  // last: unregistered before the state goes
};

}  // namespace footfall::sim

FOOTFALL_REGISTER_COMPONENT(footfall::sim::VioComponent)
