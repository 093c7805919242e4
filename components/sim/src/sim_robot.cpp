#include "footfall/sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {
namespace {

[[noreturn]] void Reject(const std::string& field, double value, const std::string& why) {
  std::ostringstream os;
  os << "SimRobotOptions." << field << " = " << value << ": " << why;
  throw std::invalid_argument(os.str());
}

int Require(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("SimRobot: the model has no '" + name + "'");
  return id;
}

int SensorAdr(const mjModel* m, const std::string& name) {
  return m->sensor_adr[Require(m, mjOBJ_SENSOR, name)];
}

Eigen::Matrix3d Mat(const mjtNum* xmat) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat);
}

Eigen::Isometry3d SitePose(const mjData* d, int site) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Mat(d->site_xmat + 9 * site);
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  return T;
}

}  // namespace

void SimRobotOptions::Validate() const {
  if (!(kp >= 0) || !std::isfinite(kp)) Reject("kp", kp, "must be finite and >= 0");
  if (!(kd >= 0) || !std::isfinite(kd)) Reject("kd", kd, "must be finite and >= 0");
  if (!(physics_dt > 0) || physics_dt > 0.01) Reject("physics_dt", physics_dt, "must be in (0, 0.01] s");
  if (physics_steps_per_control < 1)
    Reject("physics_steps_per_control", physics_steps_per_control, "must be >= 1");
  const std::pair<const char*, double> sds[] = {
      {"noise.joint_position_rad", noise.joint_position_rad},
      {"noise.joint_velocity_rad_s", noise.joint_velocity_rad_s},
      {"noise.gyro_rad_s", noise.gyro_rad_s},
      {"noise.accel_m_s2", noise.accel_m_s2},
      {"noise.ft_force_n", noise.ft_force_n},
      {"noise.ft_torque_nm", noise.ft_torque_nm}};
  for (const auto& [field, sd] : sds)
    if (!(sd >= 0) || !std::isfinite(sd)) Reject(field, sd, "must be finite and >= 0");
}

SimRobot::SimRobot(const Scenario& scenario, const SimRobotOptions& options)
    : options_((options.Validate(), options)),
      scene_((ValidateScenario(scenario), scenario), options.model_path),
      events_(scenario) {
  mjModel* m = scene_.mutable_model();
  m->opt.timestep = options_.physics_dt;
  rng_.seed(options_.noise.seed);
  data_ = mj_makeData(m);
  if (!data_) throw std::runtime_error("SimRobot: mj_makeData failed");

  const auto& names = JointNames();
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = Require(m, mjOBJ_JOINT, names[i]);
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    const int a = Require(m, mjOBJ_ACTUATOR, names[i]);
    if (a != i || m->actuator_trnid[2 * a] != j)
      throw std::runtime_error("SimRobot: actuator " + std::to_string(i) + " must drive joint '" +
                               names[i] + "'");
  }
  pelvis_body_ = Require(m, mjOBJ_BODY, "pelvis");
  camera_site_ = Require(m, mjOBJ_SITE, "head_camera");
  imu_site_ = Require(m, mjOBJ_SITE, "imu");
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = sides[s];
    foot_body_[s] = Require(m, mjOBJ_BODY, p + "_foot");
    foot_geom_[s] = Require(m, mjOBJ_GEOM, p + "_foot_geom");
    ft_site_[s] = Require(m, mjOBJ_SITE, p + "_ankle_ft");
    sole_site_[s] = Require(m, mjOBJ_SITE, p + "_sole");
    force_adr_[s] = SensorAdr(m, p + "_ankle_force");
    torque_adr_[s] = SensorAdr(m, p + "_ankle_torque");
  }
  quat_adr_ = SensorAdr(m, "imu_quat");
  gyro_adr_ = SensorAdr(m, "imu_gyro");
  accel_adr_ = SensorAdr(m, "imu_accel");
  robot_geom_.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g)
    robot_geom_[g] = m->body_rootid[m->geom_bodyid[g]] == pelvis_body_ ? 1 : 0;
  total_mass_ = m->body_subtreemass[pelvis_body_];

  boxes_ = scene_.initial_boxes();
  for (const auto& b : boxes_) box_start_.push_back(b.pose.translation());

  // Stand on the start support: standing pose, yaw, soles exactly at the support height.
  const Scenario& sc = scene_.scenario();
  const auto pose = StandingPose();
  for (int i = 0; i < kNumJoints; ++i) data_->qpos[qpos_adr_[i]] = pose[i];
  const int root = m->jnt_qposadr[m->body_jntadr[pelvis_body_]];
  data_->qpos[root + 0] = sc.robot.x;
  data_->qpos[root + 1] = sc.robot.y;
  data_->qpos[root + 2] = kStandingPelvisHeightM;
  data_->qpos[root + 3] = std::cos(0.5 * sc.robot.yaw);
  data_->qpos[root + 4] = 0;
  data_->qpos[root + 5] = 0;
  data_->qpos[root + 6] = std::sin(0.5 * sc.robot.yaw);
  mj_kinematics(m, data_);
  const double sole_z = std::min(data_->site_xpos[3 * sole_site_[0] + 2],
                                 data_->site_xpos[3 * sole_site_[1] + 2]);
  data_->qpos[root + 2] += sc.StartSupportZ() - sole_z;
  mj_forward(m, data_);

  command_.mode = CommandMode::kHold;
  hold_ = pose;
  for (int i = 0; i < kNumJoints; ++i) {
    q_sample_[i] = data_->qpos[qpos_adr_[i]];
    dq_sample_[i] = 0;
  }
  Sample();
  sensors_.stamp_s = data_->time;
  truth_.stamp_s = data_->time;
}

SimRobot::~SimRobot() { mj_deleteData(data_); }

double SimRobot::time() const { return data_->time; }

bool SimRobot::SetCommand(const JointTargets& command) {
  for (int i = 0; i < kNumJoints; ++i)
    if (!std::isfinite(command.position[i]) || !std::isfinite(command.velocity[i]) ||
        !std::isfinite(command.torque[i]))
      return false;
  if (command.mode != CommandMode::kHold && command.mode != CommandMode::kPosition &&
      command.mode != CommandMode::kDamp)
    return false;
  if (command.mode == CommandMode::kHold && command_.mode != CommandMode::kHold)
    for (int i = 0; i < kNumJoints; ++i) hold_[i] = data_->qpos[qpos_adr_[i]];
  command_ = command;
  return true;
}

const char* SimRobot::physics_warning() const {
  static const char* kNames[mjNWARNING] = {"mjWARN_INERTIA",   "mjWARN_CONTACTFULL",
                                           "mjWARN_CNSTRFULL", "mjWARN_VGEOMFULL",
                                           "mjWARN_BADQPOS",   "mjWARN_BADQVEL",
                                           "mjWARN_BADQACC",   "mjWARN_BADCTRL"};
  for (int i = 0; i < mjNWARNING; ++i)
    if (data_->warning[i].number > 0) return kNames[i];
  return nullptr;
}

// Box-Muller on the raw 64-bit stream (the same sequence on every standard library).
double SimRobot::Normal() {
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

void SimRobot::AddSensorNoise() {
  const SensorNoise& n = options_.noise;
  auto add = [this](double sd, double* x, int count) {
    if (sd == 0) return;
    for (int i = 0; i < count; ++i) x[i] += sd * Normal();
  };
  add(n.joint_position_rad, sensors_.joint_position.data(), kNumJoints);
  add(n.joint_velocity_rad_s, sensors_.joint_velocity.data(), kNumJoints);
  add(n.gyro_rad_s, sensors_.imu_angular_velocity.data(), 3);
  add(n.accel_m_s2, sensors_.imu_linear_acceleration.data(), 3);
  for (Wrench* w : {&sensors_.left_ankle_wrench, &sensors_.right_ankle_wrench}) {
    add(n.ft_force_n, w->force.data(), 3);
    add(n.ft_torque_nm, w->torque.data(), 3);
  }
}

void SimRobot::ApplyEvents() {
  events_.Update(data_->time, gait_);
  for (int box : events_.moving_boxes()) {
    const Eigen::Vector3d p = box_start_[box] + events_.Offset(box, data_->time);
    const int mocap = scene_.box_mocap(box);
    for (int k = 0; k < 3; ++k) data_->mocap_pos[3 * mocap + k] = p[k];
    boxes_[box].pose.translation() = p;
  }
}

// tau = clamp(kp (q_ref - q) + kd (dq_ref - dq) + tau_ff, -limit, limit) (robot_model.md).
void SimRobot::ApplyServos() {
  const double kp = options_.kp, kd = options_.kd;
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = data_->qpos[qpos_adr_[i]];
    const double dq = data_->qvel[dof_adr_[i]];
    double tau = 0;
    switch (command_.mode) {
      case CommandMode::kHold:
        tau = kp * (hold_[i] - q) - kd * dq;
        break;
      case CommandMode::kPosition:
        tau = kp * (command_.position[i] - q) + kd * (command_.velocity[i] - dq) + command_.torque[i];
        break;
      case CommandMode::kDamp:
        tau = -kd * dq;
        break;
    }
    tau = std::clamp(tau, -kTorqueLimit[i], kTorqueLimit[i]);
    data_->ctrl[i] = tau;
    q_sample_[i] = q;
    dq_sample_[i] = dq;
    tau_sample_[i] = tau;
  }
  for (int k = 0; k < 3; ++k) truth_.pelvis_velocity[k] = data_->qvel[k];  // world frame
}

void SimRobot::StepPhysics() {
  const mjModel* m = scene_.model();
  ApplyEvents();
  mj_step1(m, data_);
  ApplyServos();
  mj_step2(m, data_);
}

void SimRobot::Step() {
  for (int i = 0; i < options_.physics_steps_per_control; ++i) StepPhysics();
  ++sensors_.tick;
  Sample();
}

void SimRobot::Sample() {
  const mjModel* m = scene_.model();
  const mjData* d = data_;
  const double stamp = d->time > 0 ? d->time - m->opt.timestep : 0.0;
  sensors_.stamp_s = stamp;
  sensors_.joint_position = q_sample_;
  sensors_.joint_velocity = dq_sample_;
  sensors_.joint_effort = tau_sample_;
  const mjtNum* s = d->sensordata;
  sensors_.imu_orientation =
      Eigen::Quaterniond(s[quat_adr_], s[quat_adr_ + 1], s[quat_adr_ + 2], s[quat_adr_ + 3]);
  sensors_.imu_angular_velocity = Eigen::Map<const Eigen::Vector3d>(s + gyro_adr_);
  sensors_.imu_linear_acceleration = Eigen::Map<const Eigen::Vector3d>(s + accel_adr_);

  // The force/torque sensors report the parent's (ankle link's) wrench on the foot at the
  // site (SIM-NOTES pitfalls). Statically the foot balances it, the ground's wrench and its
  // weight: ground = -reading - weight, the weight acting at the foot's CoM.
  const Eigen::Vector3d g = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Matrix3d R = Mat(d->site_xmat + 9 * ft_site_[side]);
    Wrench w;
    w.force = -Eigen::Map<const Eigen::Vector3d>(s + force_adr_[side]);
    w.torque = -Eigen::Map<const Eigen::Vector3d>(s + torque_adr_[side]);
    if (options_.compensate_foot_weight) {
      const double mass = m->body_mass[foot_body_[side]];
      const Eigen::Vector3d weight = R.transpose() * (mass * g);
      const Eigen::Vector3d r =
          R.transpose() * (Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * foot_body_[side]) -
                           Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * ft_site_[side]));
      w.force -= weight;
      w.torque -= r.cross(weight);
    }
    (side == 0 ? sensors_.left_ankle_wrench : sensors_.right_ankle_wrench) = w;
  }

  AddSensorNoise();

  truth_.stamp_s = stamp;
  truth_.pelvis = Eigen::Isometry3d::Identity();
  const mjtNum* q = d->xquat + 4 * pelvis_body_;
  truth_.pelvis.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  truth_.pelvis.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * pelvis_body_);
  truth_.camera_optical = SitePose(d, camera_site_);
  truth_.left_sole = SitePose(d, sole_site_[0]);
  truth_.right_sole = SitePose(d, sole_site_[1]);
  truth_.com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * pelvis_body_);
  ClassifyContacts();
}

void SimRobot::ClassifyContacts() {
  const mjModel* m = scene_.model();
  ContactState c;
  c.num_contacts = data_->ncon;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& con = data_->contact[i];
    int robot = -1, terrain = -1;
    if (robot_geom_[con.geom1] && scene_.geom_box(con.geom2) >= 0) {
      robot = con.geom1, terrain = scene_.geom_box(con.geom2);
    } else if (robot_geom_[con.geom2] && scene_.geom_box(con.geom1) >= 0) {
      robot = con.geom2, terrain = scene_.geom_box(con.geom1);
    } else {
      continue;
    }
    const int side = robot == foot_geom_[0] ? 0 : robot == foot_geom_[1] ? 1 : -1;
    if (side < 0) {
      if (!c.non_foot_on_terrain) {
        c.non_foot_on_terrain = true;
        c.non_foot_link = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[robot]);
        c.non_foot_box = terrain;
      }
      continue;
    }
    if (boxes_[terrain].forbidden) {
      c.foot_on_forbidden[side] = true;
    } else {
      c.foot_on_terrain[side] = true;
      c.foot_box[side] = terrain;
    }
  }
  contacts_ = c;
}

Wrench SimRobot::ContactWrench(int side) const {
  const mjModel* m = scene_.model();
  const mjData* d = data_;
  const Eigen::Matrix3d R = Mat(d->site_xmat + 9 * ft_site_[side]);
  const Eigen::Vector3d site = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * ft_site_[side]);
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    const double sign = con.geom2 == foot_geom_[side] ? 1.0 : con.geom1 == foot_geom_[side] ? -1.0 : 0.0;
    if (sign == 0) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // Rows of con.frame are the contact axes (normal first); the force acts on geom2.
    const Eigen::Matrix3d frame = Mat(con.frame);
    const Eigen::Vector3d fw = sign * (frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]));
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(con.pos);
    f += fw;
    t += (p - site).cross(fw);
  }
  Wrench w;
  w.force = R.transpose() * f;
  w.torque = R.transpose() * t;
  return w;
}

}  // namespace footfall::sim
