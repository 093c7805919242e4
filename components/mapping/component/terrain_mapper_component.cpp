// The `terrain_mapper` component (vision host, paper Sec. IV): every depth frame, with
// the VIO poses at its stamp, becomes a fresh TerrainMap in the levelled base frame (no
// global map, so a moved stone moves in the next map). Frames without a pose within the
// tolerance are dropped; bad frames (wrong frame_id, stale, undecodable) give an empty map
// flagged as such. Every refusal is logged (rate limited) and counted on /diagnostics with
// its reason: rejected.camera_info, rejected.vio_pose, rejected.vio_camera_pose,
// rejected.image (answered with an empty map), rejected.image_dropped (no map: no CameraInfo
// or VIO pose for it); counters maps, maps_empty, vio_pose_jumps.
// Parameter `backend` picks the pipeline: `native` (TerrainMapper, the default) or `pcl`
// (PclTerrainMapper: PCL's CropBox, VoxelGrid, SACSegmentation, EuclideanClusterExtraction);
// both fill the same TerrainMap. `pcd_file` dumps one frame's levelled cloud as a .pcd.
#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <type_traits>

#include "footfall/mapping/pcl_cloud.hpp"
#include "footfall/mapping/pcl_terrain_mapper.hpp"
#include "footfall/mapping/pose_interpolation.hpp"
#include "footfall/mapping/pose_jump_check.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/component_registry.hpp"
#include "map_conversion.hpp"
#include "points_to_msg.hpp"

namespace footfall::mapping {

namespace mc = footfall::msg_conversion;
using runtime::QosProfile;

class TerrainMapperComponent : public runtime::Component {
 public:
  explicit TerrainMapperComponent(const runtime::ComponentOptions& options) : Component(options) {
    const std::string preset = declare_parameter<std::string>(
        "preset", "default", {"starting values: 1 cm map, or the narrow path's 0.5 cm on a reduced region", {}, {},
                              {"default", "narrow_path"}});
    const std::string backend = declare_parameter<std::string>(
        "backend", "native",
        {"the Sec. IV pipeline: native (the fast stages) or pcl (PCL's CropBox, VoxelGrid, SACSegmentation, "
         "EuclideanClusterExtraction: the reference path)", {}, {}, {"native", "pcl"}});
    MapperBackendKind kind = MapperBackendKind::kNative;
    if (!ParseMapperBackend(backend, &kind))
      throw std::invalid_argument(fmt::format("parameter 'backend': unknown backend '{}' (native or pcl)", backend));
    MapperOptions o = preset == "narrow_path" ? MapperOptions::NarrowPath() : MapperOptions{};
    // Every mapper option is a parameter of the same name (mapper_options.hpp documents them).
    VisitOptions(&o, [this](const char* name, auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, double>) {
        field = declare_parameter<double>(name, field);
      } else if constexpr (std::is_same_v<T, bool>) {
        field = declare_parameter<bool>(name, field);
      } else if constexpr (std::is_same_v<T, int>) {
        field = declare_parameter<int>(name, field);
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        field = static_cast<std::uint64_t>(declare_parameter<std::int64_t>(name, static_cast<std::int64_t>(field), {"", 0.0, {}}));
      } else if constexpr (std::is_same_v<T, FloorPolicy>) {
        const std::string s = declare_parameter<std::string>(name, ToString(field));
        if (!ParseFloorPolicy(s, &field)) throw std::invalid_argument(fmt::format("parameter '{}': unknown floor policy '{}'", name, s));
      }
    });
    if (const std::string err = o.Validate(); !err.empty()) throw std::invalid_argument("mapper options: " + err);
    pose_tolerance_s_ = declare_parameter<double>("pose_tolerance_s", 0.02, {"a frame needs a VIO pose this close, s", 1e-4, 1.0});
    publish_points_ = declare_parameter<bool>("publish_points", true);
    bt_file_ = declare_parameter<std::string>("bt_file", "", {"write the OcTree here (octovis opens it); '' = never"});
    bt_every_ = declare_parameter<int>("bt_every_frames", 30, {"write bt_file every N frames", 1, 100000});
    pcd_file_ = declare_parameter<std::string>(
        "pcd_file", "", {"write one frame's levelled cloud (before the crop) here as a binary .pcd; '' = never"});
    pcd_frame_ = declare_parameter<int>("pcd_frame", 1, {"the depth frame (counted from 1) pcd_file gets", 1, 100000000});
    camera_frame_ = declare_parameter<std::string>("camera_frame_id", "camera_depth_optical",
                                                   {"frame_id the depth image and CameraInfo must carry"});
    odom_frame_ = declare_parameter<std::string>("odom_frame_id", "vio_odom", {"frame_id both VIO poses must carry"});
    // Relative to the newest VIO pose, not the clock: the poses are the mapper's own
    // measure of "now" (they share the camera's time base, whatever clock the host runs),
    // and a frame this far behind them shows a scene the robot has already moved on from.
    // Below the planner's max_map_age_s (0.5 s), so the mapper says why first.
    max_image_age_s_ = declare_parameter<double>(
        "max_image_age_s", 0.25, {"a frame older than the newest VIO pose by more is stale, s", 0.001, 10.0});
    diagnostics();  // on /diagnostics from the start
    mapper_ = MakeMapperBackend(kind, o);
    logger()->info("backend {}", ToString(mapper_->kind()));

    map_pub_ = create_publisher<footfall::msg::TerrainMap>("/terrain/map", QosProfile::Reliable(1), 4);
    points_pub_ = create_publisher<sensor_msgs::msg::PointCloud2>("/terrain/points", QosProfile::BestEffort(1), 4);
    info_sub_ = create_subscription<sensor_msgs::msg::CameraInfo>(
        "/camera/depth/camera_info", QosProfile::Latched(),
        [this](const std::shared_ptr<const sensor_msgs::msg::CameraInfo>& i) { OnInfo(*i); });
    pelvis_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/vio/pose", QosProfile::BestEffort(10),
        [this](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& p) {
          Push(*p, "vio_pose", &pelvis_poses_, &newest_pelvis_);
        });
    camera_sub_ = create_subscription<geometry_msgs::msg::PoseStamped>(
        "/vio/camera_pose", QosProfile::BestEffort(10),
        [this](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& p) {
          Push(*p, "vio_camera_pose", &camera_poses_, &newest_camera_);
        });
    image_sub_ = create_subscription<sensor_msgs::msg::Image>(
        "/camera/depth/image_raw", QosProfile::BestEffort(2),
        [this](const std::shared_ptr<const sensor_msgs::msg::Image>& img) { OnFrame(img); });
    // A restarted simulator: poses and a waiting frame of the old run would pair the new
    // run's frames with old poses (or refuse them as older), so the buffers start again.
    reset_ = on_clock_reset([this](runtime::Time, runtime::Time) {
      pelvis_poses_.Clear();
      camera_poses_.Clear();
      has_last_pose_ = false;
      newest_pelvis_ = newest_camera_ = -1e300;
      pending_.reset();
      diagnostics().Count("clock_resets");
    });
  }

 private:
  void OnInfo(const sensor_msgs::msg::CameraInfo& info) {
    const auto& k = info.k();
    // 16384 pixels a side is far beyond any depth camera; more is a corrupt header.
    if (!(k[0] > 0) || !(k[4] > 0) || !std::isfinite(k[0]) || !std::isfinite(k[4]) || !std::isfinite(k[2]) ||
        !std::isfinite(k[5]) || info.width() == 0 || info.height() == 0 || info.width() > 16384 || info.height() > 16384) {
      Refuse("camera_info", fmt::format("CameraInfo with fx {}, fy {}, cx {}, cy {}, {} x {} refused", k[0], k[4], k[2], k[5],
                                        info.width(), info.height()));
      return;
    }
    if (info.header().frame_id() != camera_frame_) {
      Refuse("camera_info", fmt::format("CameraInfo in frame '{}' refused ('{}' expected)", info.header().frame_id(),
                                        camera_frame_));
      return;
    }
    intrinsics_.width = static_cast<int>(info.width());
    intrinsics_.height = static_cast<int>(info.height());
    intrinsics_.fx = k[0];
    intrinsics_.fy = k[4];
    intrinsics_.cx = k[2];
    intrinsics_.cy = k[5];
    has_info_ = true;
  }

  void Push(const geometry_msgs::msg::PoseStamped& p, const char* what, PoseBuffer* buffer, double* newest) {
    if (!mc::IsValid(p.pose())) {
      Refuse(what, "VIO pose with NaN or a non-unit quaternion refused", 100);
      return;
    }
    if (p.header().frame_id() != odom_frame_) {
      // A pose in another frame would place the map wrongly, and mixing frames between
      // the pelvis and camera topics would tilt it.
      Refuse(what, fmt::format("VIO pose in frame '{}' refused ('{}' expected)", p.header().frame_id(), odom_frame_), 100);
      return;
    }
    const double t = mc::FromTimeMsg(p.header().stamp());
    if (buffer->Push({t, mc::FromMsg(p.pose())})) *newest = std::max(*newest, t);
    if (pending_ && PosesCover(mc::FromTimeMsg(pending_->header().stamp()))) {
      auto frame = std::move(pending_);
      pending_.reset();
      OnImage(*frame);
    }
  }

  // VIO poses at and after `stamp` have arrived, so the frame's pose is interpolated, not
  // extrapolated from older samples.
  bool PosesCover(double stamp) const { return newest_pelvis_ >= stamp && newest_camera_ >= stamp; }

  // A frame waits (at most one, the newest) until the VIO has caught up with its stamp: the
  // camera and the VIO are separate sensors, and their samples need not arrive in order.
  void OnFrame(const std::shared_ptr<const sensor_msgs::msg::Image>& img) {
    const double stamp = mc::FromTimeMsg(img->header().stamp());
    if (!has_info_ || PosesCover(stamp) || pelvis_poses_.size() == 0) {
      OnImage(*img);
      return;
    }
    if (pending_)
      Refuse("image_dropped", fmt::format("frame at {:.3f} s replaced by a newer one before its VIO pose came: dropped",
                                  mc::FromTimeMsg(pending_->header().stamp())));
    pending_ = img;
  }

  void OnImage(const sensor_msgs::msg::Image& img) {
    if (!has_info_) {
      Refuse("image_dropped", "depth frame before CameraInfo: dropped");
      return;
    }
    const double stamp = mc::FromTimeMsg(img.header().stamp());
    const std::string why = Check(img);
    auto msg = map_pub_->Borrow();
    if (!why.empty()) {
      // A bad frame gets an answer: an empty map flagged as such, never the old map again.
      PublishEmpty(stamp, "bad frame: " + why, msg);
      return;
    }
    const PoseLookup pelvis = pelvis_poses_.Lookup(stamp, pose_tolerance_s_);
    const PoseLookup camera = camera_poses_.Lookup(stamp, pose_tolerance_s_);
    if (!pelvis.ok || !camera.ok) {
      Refuse("image_dropped", fmt::format("frame at {:.3f} s has no VIO pose within {} s ({}): dropped", stamp, pose_tolerance_s_,
                                  pelvis.ok ? camera.reason : pelvis.reason));
      return;
    }
    // Checked once the frame has a pose (one without is dropped above, however old).
    if (const double age = std::max(newest_pelvis_, newest_camera_) - stamp; age > max_image_age_s_) {
      PublishEmpty(stamp, fmt::format("bad frame: stale: stamped {:.3f} s, {:.3f} s before the newest VIO pose (max_image_age_s {})",
                                      stamp, age, max_image_age_s_), msg);
      return;
    }
    if (has_last_pose_) {
      const PoseJump jump = CheckPoseJump(last_pose_, {stamp, pelvis.pose}, jump_limits_);
      if (jump.jumped) {
        diagnostics().Count("vio_pose_jumps");
        logger()->warn("VIO pose jump: {}", jump.reason);
      }
    }
    last_pose_ = {stamp, pelvis.pose};
    has_last_pose_ = true;
    DepthFrame frame;
    frame.depth_m = depth_.data();
    frame.size = depth_.size();
    frame.intrinsics = intrinsics_;
    frame.stamp_s = stamp;
    // The core wants the optical frame in the LEVELLED base frame (the map's frame, which
    // the planner places with LevelledFrame(base_pose)); the pelvis frame itself pitches
    // and rolls a few degrees every step, which would tilt the map.
    mapper_->Process(frame, LevelledFrame(pelvis.pose).inverse() * camera.pose, &map_);
    if (++frames_mapped_ == static_cast<std::uint64_t>(pcd_frame_) && !pcd_file_.empty()) DumpCloud();
    // The published sequence counts every map this component sends, good or empty, so
    // an empty map's number never repeats a good one's (the core counts only its frames).
    map_.frame_seq = ++map_seq_;
    if (map_.status == MapStatus::kOk) {
      diagnostics().Count("maps");
    } else {
      diagnostics().Count("maps_empty");
      // The core refused the frame itself (no valid depth, a bad pose); an empty map for
      // terrain with nothing steppable on it is an answer, not a refusal.
      if (map_.status == MapStatus::kBadFrame || map_.status == MapStatus::kBadPose || map_.status == MapStatus::kNoValidDepth)
        Refuse("image", "bad frame: " + map_.empty_reason);
    }
    MapToMsg(map_, pelvis.pose, msg.get());
    map_pub_->Publish(std::move(msg));
    if (publish_points_ && map_.status == MapStatus::kOk) {
      auto pts = points_pub_->Borrow();
      PointsToMsg(map_, pts.get());
      points_pub_->Publish(std::move(pts));
    }
    if (!bt_file_.empty() && map_.frame_seq % static_cast<std::uint32_t>(bt_every_) == 0 && !mapper_->WriteOctreeFile(bt_file_))
      logger()->warn("cannot write '{}'", bt_file_);
  }

  // The frame's levelled cloud to pcd_file (once, on the pcd_frame-th frame).
  void DumpCloud() {
    if (const std::string why = SaveCloudPcd(mapper_->last_cloud(), pcd_file_); !why.empty())
      logger()->warn("pcd_file: {}", why);
    else
      logger()->info("wrote frame {} ({} points) to '{}'", frames_mapped_, mapper_->last_cloud().size, pcd_file_);
  }

  // "" when the frame is in the camera's frame and readable (then depth_ holds it as float
  // metres), else why not.
  std::string Check(const sensor_msgs::msg::Image& img) {
    if (img.header().frame_id() != camera_frame_)
      return fmt::format("frame_id '{}' ('{}' expected)", img.header().frame_id(), camera_frame_);
    return Decode(img);
  }

  // The image as float metres in depth_; "" or why it cannot be read.
  std::string Decode(const sensor_msgs::msg::Image& img) {
    if (static_cast<int>(img.width()) != intrinsics_.width || static_cast<int>(img.height()) != intrinsics_.height)
      return fmt::format("{} x {} image, CameraInfo says {} x {}", img.width(), img.height(), intrinsics_.width, intrinsics_.height);
    const std::size_t n = static_cast<std::size_t>(img.width()) * img.height();
    // Sizes are checked before depth_ grows: a header claiming a huge image must not
    // allocate (or throw bad_alloc in the callback) for data it does not carry.
    if (img.encoding() == "32FC1") {
      if (img.step() != img.width() * 4 || img.data().size() != n * 4) return "32FC1 image with a wrong step or size";
      depth_.resize(n);
      std::memcpy(depth_.data(), img.data().data(), n * 4);
    } else if (img.encoding() == "16UC1") {
      if (img.step() != img.width() * 2 || img.data().size() != n * 2) return "16UC1 image with a wrong step or size";
      depth_.resize(n);
      const auto* mm = reinterpret_cast<const std::uint16_t*>(img.data().data());
      for (std::size_t i = 0; i < n; ++i) depth_[i] = mm[i] == 0 ? NAN : static_cast<float>(mm[i]) * 1e-3f;
    } else {
      return "encoding '" + img.encoding() + "' (32FC1 or 16UC1 expected)";
    }
    if (img.is_bigendian()) return "big-endian image";
    return "";
  }

  void PublishEmpty(double stamp, const std::string& reason, std::shared_ptr<footfall::msg::TerrainMap>& msg) {
    TerrainMap empty;
    empty.geometry.stamp_s = stamp;
    empty.status = MapStatus::kBadFrame;
    empty.empty_reason = reason;
    empty.frame_seq = ++map_seq_;
    MapToMsg(empty, Eigen::Isometry3d::Identity(), msg.get());
    map_pub_->Publish(std::move(msg));
    diagnostics().Count("maps_empty");
    Refuse("image", reason);
  }

  // Counts the refusal of `what` on /diagnostics and logs the 1st, (every+1)th, ... one.
  void Refuse(const char* what, const std::string& reason, std::uint64_t every = 30) {
    const std::uint64_t n = diagnostics().Reject(what, reason);
    if (n % every == 1 || every == 1) logger()->warn("{} ({} {} refusals so far)", reason, n, what);
  }

  std::unique_ptr<MapperBackend> mapper_;
  TerrainMap map_;
  CameraIntrinsics intrinsics_;
  bool has_info_ = false;
  double pose_tolerance_s_ = 0.02;
  bool publish_points_ = true;
  std::string bt_file_;
  int bt_every_ = 30;
  std::string pcd_file_;
  int pcd_frame_ = 1;
  std::uint64_t frames_mapped_ = 0;  // frames given to the mapper (pcd_frame counts these)
  PoseBuffer pelvis_poses_, camera_poses_;
  PoseJumpLimits jump_limits_;
  StampedPose last_pose_;
  bool has_last_pose_ = false;
  std::vector<float> depth_;
  std::string camera_frame_, odom_frame_;
  double max_image_age_s_ = 0.25;
  double newest_pelvis_ = -1e300, newest_camera_ = -1e300;  // newest VIO stamps, s
  std::shared_ptr<const sensor_msgs::msg::Image> pending_;   // a frame waiting for its pose
  std::uint32_t map_seq_ = 0;  // maps published, good or empty: each map's frame_seq
  std::shared_ptr<runtime::Publisher<footfall::msg::TerrainMap>> map_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::PointCloud2>> points_pub_;
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::CameraInfo>> info_sub_;
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::PoseStamped>> pelvis_sub_, camera_sub_;
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::Image>> image_sub_;
  std::unique_ptr<ClockResetHandle> reset_;  // last: unregistered before the state goes
};

}  // namespace footfall::mapping

FOOTFALL_REGISTER_COMPONENT(footfall::mapping::TerrainMapperComponent)
