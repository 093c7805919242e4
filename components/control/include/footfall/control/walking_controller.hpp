// The walking controller (paper Sec. VI, motion host of Fig. 2): Step Data Buffer ->
// preview control -> swing trajectory -> stabiliser -> pelvis fix and leg IK, one Tick()
// per 2 ms control period.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/control/change_result.hpp"
#include "footfall/control/com_model.hpp"
#include "footfall/control/preview_controller.hpp"
#include "footfall/control/quintic.hpp"
#include "footfall/control/robot_model.hpp"
#include "footfall/control/stabiliser.hpp"
#include "footfall/control/state_estimator.hpp"
#include "footfall/control/step_data_buffer.hpp"
#include "footfall/control/swing_trajectory.hpp"
#include "footfall/control/types.hpp"
#include "footfall/control/walking_state_machine.hpp"

namespace footfall::control {

/// Every parameter of the controller, one struct per part. Defaults are documented in
/// each part's header and in docs/control.md.
/// Ticks of the levelled base the controller keeps for its footstep requests
/// (WalkingControllerOptions::request_pose_lag_s).
inline constexpr int kRequestBaseHistoryTicks = 32;

struct WalkingControllerOptions {
  RobotModel model;
  PreviewOptions preview;            ///< preview.dt is the control period
  StepDataBufferOptions buffer;
  SwingOptions swing;
  StabiliserOptions stabiliser;      ///< com_height, mass, foot size are taken from preview/model
  StateEstimatorOptions estimator;   ///< estimator.dt is taken from preview.dt
  StateMachineOptions state_machine;
  /// Walking ends (stopping) when a footstep request has gone unanswered this long, s;
  /// 0 = never. The planner then counts as lost (planner_lost()) until a plan is accepted.
  /// Any answer of the planner counts (PlannerAnswered()), "no feasible plan" included: a
  /// planner that answers is alive, and the robot walks out the steps it holds.
  double planner_timeout_s = 1.0;
  /// A plan answering a request made before steps landed must agree with where they
  /// landed (the rest of the plan stands on them): position within this, m.
  double max_landed_mismatch_m = 0.05;
  /// Same, yaw, rad.
  double max_landed_mismatch_yaw_rad = 0.15;
  /// Ask the planner once per single support when this fraction of it has passed.
  double request_phase = 0.05;
  /// While standing with a non-zero walk command, ask this often, s.
  double standing_request_period_s = 0.5;
  /// A footstep request describes the robot as it was this long ago, s: the newest tick at
  /// least this old gives the base its poses are relative to, and the request's stamp. The
  /// footholds (stance sole, swing target, buffered steps) are fixed in the world, so any
  /// recent instant describes them; one the vision host's VIO (200 Hz) has already sampled
  /// lets the planner answer at once instead of waiting up to a VIO period and its transport
  /// for a pose at the stamp (Sec. V-A: a footstep update of a few ms). 0 = the newest tick.
  /// In [0, (kRequestBaseHistoryTicks - 1) control periods]; 0.01 is two VIO periods.
  double request_pose_lag_s = 0.01;
  /// Time to bring the CoM from its initial height to preview.com_height, s.
  double height_settle_s = 1.0;
  int pelvis_iterations = 3;         ///< fixed-point iterations of the pelvis fix
  /// Swing-leg ZMP compensation kappa, s^2: the cart-table ZMP reference is lowered by
  /// kappa times the swing foot's horizontal acceleration (the multi-body ZMP shift the
  /// cart-table model ignores: a leg accelerating below the CoM pushes the ZMP its way,
  /// sum_i m_i (z_c - z_i) x_i'' / (M g)). 0 = off. docs/control.md for the value.
  double swing_zmp_gain = 0.003;
  /// Mid-feet position (x, y) of the controller's world frame at start, m.
  Eigen::Vector2d start_position = Eigen::Vector2d::Zero();
  /// Empty when valid, else the field and value.
  std::string Validate() const;
};

/// Tick() outcome.
enum class TickStatus : std::uint8_t {
  kOk = 0,
  kIkLimited = 1,     ///< a joint was clamped to its limit this tick (targets still valid)
  kIkUnreachable = 2, ///< a foot target was beyond the leg; the leg is stretched towards it
  kBadInput = 3,      ///< non-finite sensor input; the last targets are repeated
  kFallen = 4,        ///< fallen (latched); the last targets are repeated
  kFault = 5,         ///< fault (latched); the last targets are repeated
};
const char* Name(TickStatus s);

/// The joint position targets for the servos, robot_model.md order.
struct JointTargets {
  std::array<double, kNumJoints> position{};  ///< rad
  std::array<double, kNumJoints> velocity{};  ///< rad/s (derivative of the command)
  TickStatus status = TickStatus::kOk;
  WalkingState state = WalkingState::kStanding;
};

/// Every internal signal, for logging and plots (lipm_walking_controller habit).
struct ControllerSignals {
  double t = 0.0;
  WalkingState state = WalkingState::kStanding;
  GaitPhase phase = GaitPhase::kStanding;
  Eigen::Vector3d com_ref = Eigen::Vector3d::Zero();      ///< preview model CoM, m
  Eigen::Vector3d com_vel_ref = Eigen::Vector3d::Zero();  ///< m/s
  Eigen::Vector3d com_cmd = Eigen::Vector3d::Zero();      ///< after the stabiliser, m
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< estimated, m
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();      ///< estimated, m/s
  Eigen::Vector2d zmp_ref = Eigen::Vector2d::Zero();      ///< from the buffer, m
  Eigen::Vector2d zmp_model = Eigen::Vector2d::Zero();    ///< preview model's C x, m
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();          ///< measured (F/T), m
  Eigen::Vector2d zmp_compensated = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_ref = Eigen::Vector2d::Zero(), dcm = Eigen::Vector2d::Zero();
  bool swinging = false;
  Side swing_side = Side::kLeft;
  SwingState swing;                                       ///< commanded swing foot
  FootPose foot_cmd[2];                                   ///< commanded soles (left, right)
  Eigen::Vector3d pelvis_cmd = Eigen::Vector3d::Zero();
  Eigen::Vector2d tilt = Eigen::Vector2d::Zero();
  double fz[2] = {0, 0};
  StabiliserOutput stabiliser;
  IkStatus ik[2] = {IkStatus::kOk, IkStatus::kOk};
  double pelvis_residual = 0.0;  ///< CoM error after the pelvis fix, m
  int completed_steps = 0;
  int buffered_steps = 0;
};

/// A footstep request for the planner (footfall/msg/FootstepRequest.idl, DESIGN.md
/// footstep protocol). Poses are relative to the levelled base (pelvis position, pelvis
/// yaw, gravity-aligned): frame "base_level".
struct FootstepRequestInfo {
  std::uint32_t seq = 0;
  double stamp = 0.0;                        ///< controller time the poses describe, s
  Footstep stance;                           ///< stance foot (side, pose)
  Footstep swing_target;                     ///< where the swing foot is heading (or stands)
  bool swinging = false;
  int buffered_count = 0;                    ///< steps after the swing target
  std::array<Footstep, 8> buffered{};
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  ///< vx, vy (m/s), yaw rate (rad/s)
  double time_to_touchdown_s = 0.0;          ///< from stamp to the swing's touchdown, s
};

/// The walking controller facade. One thread calls everything (the adapter queues plans
/// into the control thread). Tick() never allocates and never throws; the plan methods
/// never allocate either (the reason of a refusal is a fixed buffer).
class WalkingController {
 public:
  /// @throws std::invalid_argument naming the option when options.Validate() fails.
  explicit WalkingController(const WalkingControllerOptions& options = WalkingControllerOptions());

  /// One control period at time t (s). The first call initialises from the sensors (the
  /// robot should be standing on both feet).
  JointTargets Tick(const SensorInput& in, double t);

  /// Replaces the buffer's not-yet-landed steps (controller world frame). steps[0] is the
  /// next landing; mid-swing it is the swinging step, subject to the landing-change bounds.
  ChangeResult SetPlan(const Footstep* steps, int count, double t);
  ChangeResult SetPlan(const std::vector<Footstep>& steps, double t) {
    return SetPlan(steps.data(), static_cast<int>(steps.size()), t);
  }
  /// The planner's answer (or an unasked revision): steps relative to the stance sole of
  /// request `request_seq` (x forward, y left of that sole, yaw relative); steps[0] is the
  /// landing that was next when the request was made. Steps that have landed since are
  /// dropped; refused if the request is unknown (only the last 8 are kept) or all its steps
  /// have landed.
  ChangeResult SetPlanFromRequest(std::uint32_t request_seq, const Footstep* steps_rel, int count,
                                  double t);
  /// Changes one buffered step (0 = next landing).
  ChangeResult ModifyStep(int index, const Footstep& step, double t);
  /// Stop on request: drop every step after the swinging one; ends in double support. Plans
  /// answering requests made before the stop are refused from now on (they would walk on),
  /// and no request goes out until a non-zero walk command.
  void RequestStop(double t);
  /// Commanded walking velocity for requests (vx, vy m/s, yaw rate rad/s).
  /// A non-zero command also ends a stop (RequestStop): requests go out again.
  void SetWalkCommand(const Eigen::Vector3d& command) {
    command_ = command;
    if (command.norm() > 1e-9) stopping_ = false;
  }

  /// True when the planner should be asked now (once per single support, DESIGN.md; and
  /// periodically while standing with a non-zero walk command).
  bool FootstepRequestNeeded(double t) const;
  /// Builds the request and marks it sent.
  FootstepRequestInfo MakeFootstepRequest(double t);

  /// Back to uninitialised (after a fall, a fault, or a robot reset).
  void Reset();

  const ControllerSignals& signals() const { return signals_; }
  WalkingState state() const { return machine_.state(); }
  const char* state_reason() const { return machine_.reason(); }
  const StepDataBuffer& buffer() const { return buffer_; }
  const WalkingControllerOptions& options() const { return options_; }
  const std::vector<std::string>& warnings() const { return stabiliser_.warnings(); }
  /// The planner answered the outstanding request, with a plan or without one ("no
  /// feasible plan", or a plan refused for its content): it is alive, so the silence timer
  /// of planner_timeout_s stops until the next request. Does not clear planner_lost().
  void PlannerAnswered();
  /// No answer came for planner_timeout_s after a request: walking stops after the
  /// swinging step (or does not start). Cleared by the next accepted plan.
  bool planner_lost() const { return planner_lost_; }
  /// The newest request made (0 before the first).
  std::uint32_t newest_request_seq() const { return next_seq_ - 1; }
  std::uint32_t plans_accepted() const { return plans_accepted_; }
  /// Mid-swing landing changes that regenerated the swing trajectory, and the time of the
  /// newest one (s; -1 before the first): the end of the terrain-change-to-swing latency.
  std::uint32_t swing_retargets() const { return swing_retargets_; }
  double last_swing_retarget_s() const { return last_swing_retarget_s_; }
  std::uint32_t plans_rejected() const { return plans_rejected_; }
  const char* last_rejection() const { return last_rejection_.reason; }
  const PreviewController& preview() const { return preview_; }

 private:
  void Initialise(const SensorInput& in, double t);
  ChangeResult AfterChange(const ChangeResult& r, double t);
  void RetargetSwingIfNeeded(double t);
  void CompensateSwingZmp(double t, int n);
  JointTargets Hold(TickStatus status) const;

  WalkingControllerOptions options_;
  StepDataBuffer buffer_;
  PreviewController preview_;
  SwingTrajectory swing_;
  Stabiliser stabiliser_;
  StateEstimator estimator_;
  CenterOfMassModel com_model_;
  WalkingStateMachine machine_;

  bool initialised_ = false;
  double dt_ = 0.002;
  std::vector<double> ref_x_, ref_y_, ref_z_;  // preview window, sized once
  Quintic height_;                              // CoM height above the support, s -> m
  bool swing_active_ = false;
  Side swing_side_ = Side::kLeft;
  Eigen::Vector3d pelvis_ = Eigen::Vector3d::Zero();
  JointTargets last_;
  bool has_last_ = false;
  int ik_unreachable_ticks_ = 0, bad_input_ticks_ = 0;
  double last_plan_time_ = 0.0;
  double last_tick_time_ = 0.0;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  // Footstep requests.
  bool requested_this_swing_ = false;
  double last_request_time_ = -1e9;
  double unanswered_since_ = -1.0;  // first request since the last accepted plan, -1 if none
  bool planner_lost_ = false;
  std::uint32_t swing_retargets_ = 0;
  double last_swing_retarget_s_ = -1.0;
  std::uint32_t next_seq_ = 1;
  std::uint32_t stop_fence_seq_ = 0;  // plans answering requests before this are refused (RequestStop)
  bool stopping_ = false;              // RequestStop until a non-zero walk command: no requests in the swing
  struct RequestRecord {
    std::uint32_t seq = 0;
    FootPose stance;
    int completed = -1;
  };
  std::array<RequestRecord, 8> requests_{};
  // The levelled base of the last ticks, for requests of request_pose_lag_s ago (a ring;
  // no allocation on the control thread).
  struct BaseSample {
    double t = 0.0;
    Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
    double yaw = 0.0;
  };
  std::array<BaseSample, kRequestBaseHistoryTicks> base_history_{};
  int base_history_size_ = 0, base_history_next_ = 0;
  const BaseSample& BaseAtLeastAgo(double t, double lag) const;
  static BaseSample BaseOf(const EstimatedState& est, double t);  // the levelled base at t
  std::uint32_t plans_accepted_ = 0, plans_rejected_ = 0;
  ChangeResult last_rejection_;
  ControllerSignals signals_;
};

}  // namespace footfall::control
