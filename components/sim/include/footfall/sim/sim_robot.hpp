// The simulated biped in its scenario: MuJoCo physics at 2 kHz, the joint PD servos of
// docs/robot_model.md every physics step, the sensors a real robot gives (encoders, IMU,
// ankle F/T) and the truth a judge needs (poses, CoM, contacts, terrain). One call of
// Step() is one 2 ms control period.
//
// Timing: each physics step runs mj_step1 (kinematics, collisions, position/velocity
// sensors), then the servos on that state, then mj_step2 (forces, acceleration sensors,
// Euler integration). The sensors and the truth of a period therefore describe one
// instant, the start of its last physics step (stamp_s = time() - physics dt), and the
// servo torque reported is the one applied at that instant.
//
// Deterministic: MuJoCo runs single-threaded; identical scenarios and command sequences
// give bit-identical states. Step() neither allocates nor throws.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "footfall/sim/depth_camera.hpp"
#include "footfall/sim/robot_io.hpp"
#include "footfall/sim/scenario.hpp"
#include "footfall/sim/scripted_events.hpp"
#include "footfall/sim/sim_scene.hpp"

namespace footfall::sim {

/// Optional white noise on what the sensors report (sd per component; 0 = exact, the
/// default). Drawn from a seeded generator in a fixed order, so runs stay deterministic.
struct SensorNoise {
  double joint_position_rad = 0.0;  ///< encoder noise, rad
  double joint_velocity_rad_s = 0.0;
  double gyro_rad_s = 0.0;
  double accel_m_s2 = 0.0;
  double ft_force_n = 0.0;
  double ft_torque_nm = 0.0;
  std::uint64_t seed = 1;  ///< the scenario's seed + trial, typically
};

struct SimRobotOptions {
  std::string model_path = DefaultBipedModelPath();  ///< the robot's MJCF
  double kp = kServoKp;            ///< servo stiffness, N m/rad, >= 0
  double kd = kServoKd;            ///< servo damping, N m s/rad, >= 0
  double physics_dt = kPhysicsDt;  ///< s, > 0; overrides the MJCF's timestep
  int physics_steps_per_control = 4;  ///< physics steps per Step(): 4 x 0.5 ms = 2 ms
  /// Remove the foot's own weight from the F/T reading (robot_model.md "Sensors"), so a
  /// standing robot's two ankle forces sum to its whole weight.
  bool compensate_foot_weight = true;
  SensorNoise noise;  ///< none by default

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

class SimRobot {
 public:
  /// Builds the scene, stands the robot in the standing pose on the start support (soles
  /// touching, zero velocity) and holds that pose. @throws std::invalid_argument (options),
  /// ScenarioError (scenario) or std::runtime_error (MuJoCo).
  SimRobot(const Scenario& scenario, const SimRobotOptions& options = {});
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  /// The targets used from the next physics step on. A switch to kHold latches the joint
  /// positions measured at that moment. A command with a non-finite value is refused
  /// (returns false; the previous command stays), so a bad controller output cannot
  /// poison the physics.
  bool SetCommand(const JointTargets& command);
  /// Gait information for gait-triggered events, from the controller's status.
  void SetGaitInfo(const GaitInfo& gait) { gait_ = gait; }

  /// One control period: physics_steps_per_control physics steps, then the samples.
  void Step();
  /// One physics step (Step() without refreshing sensors()/truth()).
  void StepPhysics();

  const RobotSensors& sensors() const { return sensors_; }
  const GroundTruth& truth() const { return truth_; }
  const ContactState& contacts() const { return contacts_; }
  /// Terrain boxes at their current poses: [0] = floor, [i + 1] = scenario.terrain[i].
  const std::vector<Box>& boxes() const { return boxes_; }
  /// The ground's wrench on a foot (0 left, 1 right) from the contact forces, at the ankle
  /// site in the foot's axes: the truth the F/T reading approximates.
  Wrench ContactWrench(int side) const;

  double time() const;  ///< simulated time, s
  std::uint64_t tick() const { return sensors_.tick; }
  int events_fired() const { return events_.fired(); }
  const ScriptedEvents& events() const { return events_; }
  const Scenario& scenario() const { return scene_.scenario(); }
  const SimRobotOptions& options() const { return options_; }

  /// The MuJoCo model and data, for benchmarks, tests and a viewer. Changing them voids
  /// the guarantees above.
  const mjModel* model() const { return scene_.model(); }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }

  /// MuJoCo's warnings so far (contact buffer full, unstable accelerations and the
  /// automatic reset that follows...): the name of the first kind raised, or nullptr. A
  /// run with a warning is not trustworthy (report it as an error).
  const char* physics_warning() const;

  /// Whole-body mass from the model, kg.
  double total_mass() const { return total_mass_; }

 private:
  void ApplyEvents();
  void ApplyServos();
  void Sample();
  void ClassifyContacts();
  void AddSensorNoise();
  double Normal();

  SimRobotOptions options_;
  SimScene scene_;
  mjData* data_ = nullptr;
  ScriptedEvents events_;
  std::vector<Box> boxes_;
  std::vector<Eigen::Vector3d> box_start_;  // initial centre per box

  // MuJoCo addresses, resolved once.
  std::array<int, kNumJoints> qpos_adr_{}, dof_adr_{};
  int pelvis_body_ = -1, camera_site_ = -1, imu_site_ = -1;
  std::array<int, 2> foot_body_{}, foot_geom_{}, ft_site_{}, sole_site_{};
  std::array<int, 2> force_adr_{}, torque_adr_{};
  int quat_adr_ = -1, gyro_adr_ = -1, accel_adr_ = -1;
  std::vector<char> robot_geom_;  // per geom: 1 if it belongs to the robot

  JointTargets command_;
  std::array<double, kNumJoints> hold_{};
  std::array<double, kNumJoints> q_sample_{}, dq_sample_{}, tau_sample_{};
  GaitInfo gait_;
  double total_mass_ = 0;
  std::mt19937_64 rng_;

  RobotSensors sensors_;
  GroundTruth truth_;
  ContactState contacts_;
};

}  // namespace footfall::sim
