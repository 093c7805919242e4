// The Step Data Buffer (paper Sec. VI-A): current and future footsteps with their timing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "footfall/control/change_result.hpp"
#include "footfall/control/types.hpp"

namespace footfall::control {

/// Bounds the buffer enforces. Defaults and units in the comments.
struct StepDataBufferOptions {
  double max_landing_change_m = 0.5;   ///< mid-swing: farthest a landing may move (paper), m
  double min_swing_time_left_s = 0.15; ///< mid-swing: least swing time left for a change, s
  double max_step_reach_m = 0.6;       ///< horizontal stance-to-landing distance limit, m
  double min_step_width_m = 0.08;      ///< least lateral sole distance (no crossing), m
  double max_step_height_m = 0.25;     ///< |landing z - stance z| limit, m
  double max_yaw_change_rad = 0.6;     ///< |landing yaw - stance yaw| limit, rad
  double min_single_support_s = 0.2;   ///< s
  double max_single_support_s = 2.0;   ///< s
  double min_double_support_s = 0.05;  ///< s
  double max_double_support_s = 2.0;   ///< s
  double max_swing_height_m = 0.3;     ///< clearance limit, m
  double start_delay_s = 1.0;          ///< from standing: wait before the ZMP moves, so the
                                       ///< preview sees the start coming (its reaction time), s
  double start_shift_s = 0.5;          ///< ZMP shift from standing to the first stance foot, s
  /// From standing with no step taken yet, the foot that swings first (the other one is
  /// the stance foot of the first footstep request). Scenario courses put step 1 on the
  /// left (+y) side.
  Side first_swing_side = Side::kLeft;
  double final_shift_s = 0.5;          ///< least time to bring the ZMP back to mid-feet, s
  std::string Validate() const;        ///< empty when valid, else field and value
};

/// Where the gait is at a time.
enum class GaitPhase : std::uint8_t {
  kStanding = 0,       ///< no steps, ZMP at mid-feet
  kDoubleSupport = 1,  ///< both feet down, ZMP moving between feet
  kSingleSupport = 2,  ///< step 0 swinging
};

/// What Advance() saw happen.
struct BufferEvent {
  bool landed = false;   ///< step 0 touched down (its pose became a support foot)
  Side side = Side::kLeft;
  FootPose pose;
};

/// The Step Data Buffer, a fixed-capacity vector of footsteps (paper Sec. VI-A: "an efficient
/// vector-type struct ... dynamically modified any time during the gait cycle by the planner
/// or balancing controller, even in the middle of the swing-foot phase").
///
/// Timeline. Step k is the swing of foot s_k onto pose p_k during [t_k, t_k + T_ss,k),
/// followed by double support until t_{k+1} = t_k + T_ss,k + T_ds,k. Step 0's t_0 (the
/// anchor) is fixed once the walk starts; later times follow from the durations, so a
/// change of a duration moves every later step. Before t_0 lies a transition (the start
/// shift, or the double support after the last landing) from where the ZMP reference was to
/// step 0's stance foot. From standing, the shift begins start_delay_s after the plan: a
/// preview controller tracks only what it has seen coming (a shift starting at once made
/// the cart-table ZMP swing 8 cm the wrong way first). When the buffer runs out the ZMP goes back to mid-feet.
///
/// ZMP reference (Kajita 2003, Sec. 3; the reference the preview controller previews):
/// at the stance sole centre during single support, linear from one stance sole to the
/// next during double support, mid-feet when standing. Its z (the support height, which
/// the CoM height follows) is interpolated with a smoothstep so the CoM height is C^1.
///
/// Changes. SetPlan replaces every step not yet landed; ModifyStep one step. A change of
/// the swinging step's landing (mid-swing) is accepted only within
/// max_landing_change_m of the previous target and with at least min_swing_time_left_s of
/// swing left; the swinging step's timing is kept. Every step must alternate feet, stay
/// within reach of its stance foot and have durations within the bounds. A refused change
/// leaves the buffer as it was and says why. No method allocates.
class StepDataBuffer {
 public:
  static constexpr int kCapacity = 16;

  /// @throws std::invalid_argument when options.Validate() fails.
  explicit StepDataBuffer(const StepDataBufferOptions& options = StepDataBufferOptions());

  /// Both feet standing where given, no steps, at time t.
  void Reset(const FootPose& left, const FootPose& right, double t);

  /// Replaces all steps that have not landed with `steps[0..count)` (steps[0] = the next
  /// landing, i.e. the swinging step when one swings). count 0 means stop.
  ChangeResult SetPlan(const Footstep* steps, int count, double t_now);
  /// Replaces step `index` (0 = the next landing).
  ChangeResult ModifyStep(int index, const Footstep& step, double t_now);
  /// Keeps the first `keep` steps (the swinging one is always kept), drops the rest.
  void Truncate(int keep, double t_now);

  /// Moves time on: pops step 0 when it lands. Call once per tick before the queries.
  BufferEvent Advance(double t);

  GaitPhase PhaseAt(double t) const;
  /// Fills n samples (times t0 + i dt) of the ZMP reference: x, y and the support height z.
  /// Any pointer may be null.
  void FillZmpReference(double t0, double dt, int n, double* x, double* y, double* z) const;

  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  const Footstep& step(int i) const { return steps_[i]; }
  /// Support (or lift-off) pose of each foot: where it stands, or where it left from.
  const FootPose& foot(Side s) const { return feet_[Index(s)]; }
  double step_start_time(int i) const;  ///< t_i, s
  double step_landing_time(int i) const { return step_start_time(i) + steps_[i].single_support_s; }
  /// Swinging step, if t is in single support (step 0).
  bool swinging(double t) const { return PhaseAt(t) == GaitPhase::kSingleSupport; }
  /// The foot carrying the robot: the non-swinging foot in single support, otherwise the
  /// foot that landed last (or left when nothing has landed).
  Side stance_side(double t) const;
  int completed_steps() const { return completed_; }
  /// End of the current transition (start of step 0's swing, or the end of the shift back
  /// to mid-feet when the buffer is empty), s.
  double transition_end() const { return count_ > 0 ? anchor_ : trans_end_; }
  const StepDataBufferOptions& options() const { return options_; }

 private:
  struct Segment {  // one piece of the ZMP reference
    double t0, t1;
    Eigen::Vector3d from, to;
  };
  ChangeResult Validate(const Footstep* steps, int count, double t_now) const;
  int BuildSegments(std::array<Segment, 2 * kCapacity + 2>& seg) const;
  Eigen::Vector3d ZmpAt(double t) const;
  Eigen::Vector3d MidFeet(const FootPose* feet) const;

  StepDataBufferOptions options_;
  std::array<Footstep, kCapacity> steps_{};
  int count_ = 0;
  std::array<FootPose, 2> feet_{};
  double anchor_ = 0.0;        // t_0
  double trans_begin_ = 0.0;   // transition before t_0 (or towards mid-feet when empty)
  double trans_end_ = 0.0;     // end of the shift to mid-feet when empty
  Eigen::Vector3d trans_from_ = Eigen::Vector3d::Zero();
  bool has_landed_ = false;
  Side last_landed_ = Side::kLeft;
  int completed_ = 0;
};

}  // namespace footfall::control
