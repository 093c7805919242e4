// The MJCF (components/sim/models/biped.xml) against docs/robot_model.md.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <map>

#include "footfall/sim/robot_model.hpp"
#include "footfall/sim/sim_scene.hpp"

namespace footfall::sim {
namespace {

class BipedModel : public ::testing::Test {
 protected:
  void SetUp() override {
    char error[1000] = "";
    m_ = mj_loadXML(DefaultBipedModelPath().c_str(), nullptr, error, sizeof(error));
    ASSERT_NE(m_, nullptr) << error;
    d_ = mj_makeData(m_);
  }
  void TearDown() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  int Body(const std::string& n) const { return mj_name2id(m_, mjOBJ_BODY, n.c_str()); }
  int Site(const std::string& n) const { return mj_name2id(m_, mjOBJ_SITE, n.c_str()); }
  Eigen::Vector3d BodyPos(const std::string& n) const {
    return Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * Body(n));
  }
  Eigen::Vector3d SitePos(const std::string& n) const {
    return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * Site(n));
  }
  void Pose(const std::array<double, kNumJoints>& q) {
    mju_zero(d_->qpos, m_->nq);
    d_->qpos[3] = 1;  // pelvis at the origin, level
    for (int i = 0; i < kNumJoints; ++i)
      d_->qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, JointNames()[i].c_str())]] = q[i];
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

TEST_F(BipedModel, MassesMatchTheContract) {
  const std::map<std::string, double> mass = {
      {"pelvis", 26.0}, {"hip_yaw_link", 0.3}, {"hip_roll_link", 0.3}, {"thigh", 2.0},
      {"shank", 1.2},   {"ankle_link", 0.2},   {"foot", 0.6}};
  double total = 0;
  for (const auto& [name, kg] : mass) {
    if (name == "pelvis") {
      EXPECT_DOUBLE_EQ(m_->body_mass[Body("pelvis")], kg);
      continue;
    }
    for (const char* side : {"left_", "right_"}) {
      const int b = Body(side + name);
      ASSERT_GE(b, 0) << side << name;
      EXPECT_DOUBLE_EQ(m_->body_mass[b], kg) << side << name;
    }
  }
  for (int b = 0; b < m_->nbody; ++b) total += m_->body_mass[b];
  EXPECT_NEAR(total, kTotalMassKg, 1e-9);
  // Torso CoM 0.10 m above the pelvis origin.
  EXPECT_NEAR(m_->body_ipos[3 * Body("pelvis") + 2], 0.10, 1e-12);
}

TEST_F(BipedModel, JointsOrderAxesLimitsAndActuators) {
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  EXPECT_EQ(m_->nu, kNumJoints);
  EXPECT_EQ(m_->nq, 7 + kNumJoints);
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, JointNames()[i].c_str());
    ASSERT_GE(j, 0) << JointNames()[i];
    EXPECT_EQ(j, i + 1) << "joint order";  // joint 0 is the free joint
    EXPECT_TRUE(Eigen::Map<const Eigen::Vector3d>(m_->jnt_axis + 3 * j).isApprox(axes[i % 6]))
        << JointNames()[i];
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * j], kJointLower[i]) << JointNames()[i];
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * j + 1], kJointUpper[i]) << JointNames()[i];
    EXPECT_DOUBLE_EQ(m_->dof_armature[m_->jnt_dofadr[j]], 0.05);
    EXPECT_DOUBLE_EQ(m_->dof_damping[m_->jnt_dofadr[j]], 0.5);
    EXPECT_EQ(m_->actuator_trnid[2 * i], j);
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * i + 1], kTorqueLimit[i]);
    EXPECT_DOUBLE_EQ(m_->actuator_ctrlrange[2 * i], -kTorqueLimit[i]);
  }
}

TEST_F(BipedModel, ForwardKinematicsAtZeroPose) {
  Pose({});
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "left_" : "right_";
    const double y = s == 0 ? kHipHalfWidthM : -kHipHalfWidthM;
    EXPECT_TRUE(BodyPos(p + "thigh").isApprox(Eigen::Vector3d(0, y, 0), 1e-12)) << p;
    EXPECT_TRUE(BodyPos(p + "shank").isApprox(Eigen::Vector3d(0, y, -kThighLengthM), 1e-12)) << p;
    EXPECT_TRUE(SitePos(p + "ankle_ft").isApprox(Eigen::Vector3d(0, y, -0.8), 1e-12)) << p;
    EXPECT_TRUE(SitePos(p + "sole").isApprox(Eigen::Vector3d(0, y, -0.85), 1e-12)) << p;
    // Three hip axes intersect at the hip centre, the two ankle axes at the ankle centre.
    EXPECT_TRUE(BodyPos(p + "hip_yaw_link").isApprox(BodyPos(p + "hip_roll_link")));
    EXPECT_TRUE(BodyPos(p + "ankle_link").isApprox(BodyPos(p + "foot")));
    const int g = mj_name2id(m_, mjOBJ_GEOM, (p + "foot_geom").c_str());
    EXPECT_DOUBLE_EQ(2 * m_->geom_size[3 * g], kFootLengthM);
    EXPECT_DOUBLE_EQ(2 * m_->geom_size[3 * g + 1], kFootWidthM);
    EXPECT_DOUBLE_EQ(2 * m_->geom_size[3 * g + 2], 0.03);
    EXPECT_NEAR(m_->geom_pos[3 * g + 2] - m_->geom_size[3 * g + 2], -kAnkleHeightM, 1e-12);
    EXPECT_DOUBLE_EQ(m_->geom_friction[3 * g], 1.0);
    EXPECT_DOUBLE_EQ(m_->geom_solref[2 * g], 0.02);
    EXPECT_EQ(m_->geom_condim[g], 3);
  }
  EXPECT_DOUBLE_EQ(m_->opt.timestep, kPhysicsDt);
  EXPECT_EQ(m_->opt.integrator, mjINT_EULER);
  EXPECT_EQ(m_->njmax, 600);
  EXPECT_EQ(m_->nconmax, 150);
}

TEST_F(BipedModel, ForwardKinematicsAtStandingPose) {
  Pose(StandingPose());
  for (const char* p : {"left_", "right_"}) {
    const Eigen::Vector3d hip = BodyPos(std::string(p) + "thigh");
    const Eigen::Vector3d knee = BodyPos(std::string(p) + "shank");
    const Eigen::Vector3d ankle = SitePos(std::string(p) + "ankle_ft");
    EXPECT_NEAR((knee - hip).norm(), kThighLengthM, 1e-12);
    EXPECT_NEAR((ankle - knee).norm(), kShankLengthM, 1e-12);
    EXPECT_GT(knee.x(), 0.1);  // positive knee bends forward
    EXPECT_NEAR(ankle.x(), 0.0, 1e-12);
    EXPECT_NEAR(-ankle.z(), 0.7177, 1e-4);  // hip-to-ankle
    EXPECT_NEAR(-SitePos(std::string(p) + "sole").z(), kStandingPelvisHeightM, 5e-4);
    // Feet flat.
    const int b = Body(std::string(p) + "foot");
    EXPECT_NEAR(d_->xmat[9 * b + 8], 1.0, 1e-12);
  }
  // Whole-body CoM: 0.751 m above the soles, 1.6 cm ahead of the ankles.
  const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * Body("pelvis"));
  EXPECT_NEAR(com.z() + kStandingPelvisHeightM, 0.751, 0.002);
  EXPECT_NEAR(com.x(), 0.016, 0.002);
}

TEST_F(BipedModel, SensorsAndSites) {
  for (const char* s : {"imu_quat", "imu_gyro", "imu_accel", "left_ankle_force", "left_ankle_torque",
                        "right_ankle_force", "right_ankle_torque"})
    EXPECT_GE(mj_name2id(m_, mjOBJ_SENSOR, s), 0) << s;
  EXPECT_EQ(m_->site_bodyid[Site("left_ankle_ft")], Body("left_foot"));
  EXPECT_EQ(m_->site_bodyid[Site("imu")], Body("pelvis"));
  EXPECT_EQ(m_->site_bodyid[Site("head_camera")], Body("pelvis"));
}

}  // namespace
}  // namespace footfall::sim
