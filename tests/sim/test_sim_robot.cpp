#include "footfall/sim/sim_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "footfall/sim/depth_camera.hpp"
#include "sim_test_util.hpp"

namespace footfall::sim {
namespace {

using testing::FlatScenario;
using testing::PlatformScenario;

constexpr double kG = 9.81;

TEST(SimRobot, StandsTenSecondsUnderPositionHold) {
  SimRobot robot(PlatformScenario());
  const double z0 = robot.truth().pelvis.translation().z();
  EXPECT_NEAR(z0, 0.1 + kStandingPelvisHeightM, 2e-3);
  JointTargets hold;
  hold.mode = CommandMode::kPosition;
  hold.position = StandingPose();
  robot.SetCommand(hold);
  double zmin = z0, zmax = z0;
  double max_tilt = 0;
  for (int i = 0; i < 5000; ++i) {  // 10 s of 2 ms periods
    robot.Step();
    const double z = robot.truth().pelvis.translation().z();
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
    const Eigen::Vector3d up = robot.truth().pelvis.linear().col(2);
    max_tilt = std::max(max_tilt, std::acos(std::min(1.0, up.z())));
    ASSERT_FALSE(robot.contacts().non_foot_on_terrain) << "at t = " << robot.time();
    ASSERT_FALSE(robot.contacts().foot_on_forbidden[0] || robot.contacts().foot_on_forbidden[1]);
  }
  EXPECT_NEAR(robot.time(), 10.0, 1e-9);
  EXPECT_EQ(robot.tick(), 5000u);
  EXPECT_GT(zmin, z0 - 0.03);
  EXPECT_LT(zmax, z0 + 0.01);
  EXPECT_LT(max_tilt, 0.05);
  EXPECT_TRUE(robot.contacts().foot_on_terrain[0]);
  EXPECT_TRUE(robot.contacts().foot_on_terrain[1]);
  EXPECT_EQ(robot.contacts().foot_box[0], 1);  // "start" is box 1 (the floor is 0)
  EXPECT_NEAR(robot.truth().pelvis.translation().x(), 0.0, 0.01);
}

TEST(SimRobot, AnkleWrenchesSumToTheWeightStanding) {
  SimRobot robot(FlatScenario());
  for (int i = 0; i < 1000; ++i) robot.Step();  // 2 s to settle
  const double weight = robot.total_mass() * kG;
  EXPECT_NEAR(robot.total_mass(), kTotalMassKg, 1e-9);
  double sum_fz = 0;
  for (int i = 0; i < 100; ++i) {
    robot.Step();
    const auto& s = robot.sensors();
    // Feet are flat: the foot axes are the world's, fz is the vertical force.
    sum_fz += s.left_ankle_wrench.force.z() + s.right_ankle_wrench.force.z();
  }
  sum_fz /= 100;
  EXPECT_NEAR(sum_fz, weight, 0.02 * weight);
  EXPECT_NEAR(sum_fz, weight, 0.002 * weight) << "static: should be nearly exact";
  // Symmetric stance: the weight splits evenly, no large horizontal force.
  const auto& s = robot.sensors();
  EXPECT_NEAR(s.left_ankle_wrench.force.z(), s.right_ankle_wrench.force.z(), 0.05 * weight);
  EXPECT_LT(std::abs(s.left_ankle_wrench.force.x()), 0.02 * weight);
}

TEST(SimRobot, FtReadingMatchesTheContactWrench) {
  SimRobot robot(FlatScenario());
  for (int i = 0; i < 1000; ++i) robot.Step();
  for (int side = 0; side < 2; ++side) {
    const Wrench truth = robot.ContactWrench(side);
    const Wrench& ft = side == 0 ? robot.sensors().left_ankle_wrench : robot.sensors().right_ankle_wrench;
    EXPECT_NEAR(ft.force.z(), truth.force.z(), 0.01 * truth.force.z()) << side;
    EXPECT_LT((ft.force - truth.force).norm(), 2.0) << side;
    EXPECT_LT((ft.torque - truth.torque).norm(), 0.5) << side;
    // The ZMP under the ankle (SIM-NOTES): px = -(tau_y + d fx) / fz lies inside the sole.
    const double px = -(ft.torque.y() + kAnkleHeightM * ft.force.x()) / ft.force.z();
    EXPECT_LT(std::abs(px), 0.5 * kFootLengthM) << side;
  }
}

TEST(SimRobot, ImuAtRestReadsGravityAndLevel) {
  SimRobot robot(FlatScenario());
  for (int i = 0; i < 500; ++i) robot.Step();
  const auto& s = robot.sensors();
  EXPECT_NEAR(s.imu_linear_acceleration.z(), kG, 0.05);
  EXPECT_LT(s.imu_angular_velocity.norm(), 0.01);
  EXPECT_LT(s.imu_orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.02);
  EXPECT_NEAR(s.stamp_s, robot.time() - kPhysicsDt, 1e-12);
}

TEST(SimRobot, ServoTorqueIsClampedToTheLimits) {
  SimRobot robot(FlatScenario());
  JointTargets cmd;
  cmd.mode = CommandMode::kPosition;
  cmd.position = StandingPose();
  cmd.position[3] += 0.5;  // left knee: kp * 0.5 = 5000 N m asked, 200 allowed
  robot.SetCommand(cmd);
  robot.Step();
  EXPECT_DOUBLE_EQ(robot.sensors().joint_effort[3], kTorqueLimit[3]);
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_LE(std::abs(robot.sensors().joint_effort[i]), kTorqueLimit[i]) << i;
}

TEST(SimRobot, CameraMountLooksForwardDown) {
  SimRobot robot(FlatScenario());
  const Eigen::Isometry3d& cam = robot.truth().camera_optical;
  const Eigen::Vector3d z = cam.linear().col(2);
  EXPECT_GT(z.x(), 0.6);
  EXPECT_LT(z.z(), -0.6);
  EXPECT_NEAR(cam.linear().col(0).y(), -1.0, 1e-9);  // optical x = robot right
  EXPECT_NEAR(cam.translation().z(), kStandingPelvisHeightM + 0.5, 0.01);
}

TEST(SimRobot, ForbiddenFloorContactIsAMisstepAndLinksOnTerrainAreReported) {
  Scenario s = FlatScenario();
  s.forbidden_ground = true;
  // The floor is forbidden but a box supports the feet: fine. Without the box the start
  // fails validation, so build the "standing on forbidden ground" case on an allowed floor
  // with a forbidden box under the feet.
  TerrainBoxSpec bad;
  bad.name = "lava";
  bad.center = {0, 0, 0.025};
  bad.size = {1, 1, 0.05};
  bad.forbidden = true;
  s.forbidden_ground = false;
  s.terrain = {bad};
  SimRobot robot(s);
  robot.Step();
  EXPECT_TRUE(robot.contacts().foot_on_forbidden[0]);
  EXPECT_TRUE(robot.contacts().foot_on_forbidden[1]);
  EXPECT_FALSE(robot.contacts().foot_on_terrain[0]);
  // Servos off: the robot collapses and something other than a foot meets the ground.
  JointTargets damp;
  damp.mode = CommandMode::kDamp;
  robot.SetCommand(damp);
  bool link = false;
  for (int i = 0; i < 1500 && !link; ++i) {
    robot.Step();
    link = robot.contacts().non_foot_on_terrain;
  }
  EXPECT_TRUE(link);
  EXPECT_STRNE(robot.contacts().non_foot_link, "");
}

// A fixed, non-trivial command sequence: sway the hips and bend the knees.
JointTargets Sway(int tick) {
  JointTargets c;
  c.mode = CommandMode::kPosition;
  c.position = StandingPose();
  const double t = tick * kControlPeriod;
  c.position[1] = c.position[7] = 0.08 * std::sin(2 * M_PI * 0.7 * t);
  c.position[5] = c.position[11] = -c.position[1];
  c.position[3] += 0.2 * std::sin(2 * M_PI * 0.5 * t);
  c.position[9] += 0.2 * std::sin(2 * M_PI * 0.5 * t);
  c.position[2] -= 0.1 * std::sin(2 * M_PI * 0.5 * t);
  c.position[8] -= 0.1 * std::sin(2 * M_PI * 0.5 * t);
  return c;
}

bool SameSensors(const RobotSensors& a, const RobotSensors& b) {
  auto same = [](const double* x, const double* y, int n) {
    return std::memcmp(x, y, sizeof(double) * n) == 0;
  };
  return a.stamp_s == b.stamp_s && a.tick == b.tick &&
         same(a.joint_position.data(), b.joint_position.data(), kNumJoints) &&
         same(a.joint_velocity.data(), b.joint_velocity.data(), kNumJoints) &&
         same(a.joint_effort.data(), b.joint_effort.data(), kNumJoints) &&
         same(a.imu_orientation.coeffs().data(), b.imu_orientation.coeffs().data(), 4) &&
         same(a.imu_angular_velocity.data(), b.imu_angular_velocity.data(), 3) &&
         same(a.imu_linear_acceleration.data(), b.imu_linear_acceleration.data(), 3) &&
         same(a.left_ankle_wrench.force.data(), b.left_ankle_wrench.force.data(), 3) &&
         same(a.left_ankle_wrench.torque.data(), b.left_ankle_wrench.torque.data(), 3) &&
         same(a.right_ankle_wrench.force.data(), b.right_ankle_wrench.force.data(), 3) &&
         same(a.right_ankle_wrench.torque.data(), b.right_ankle_wrench.torque.data(), 3);
}

TEST(SimRobot, LockStepRunsAreBitIdentical) {
  Scenario s = testing::ScenarioPath("moving_stone").empty() ? FlatScenario()
                                                               : LoadScenario(testing::ScenarioPath("moving_stone"));
  s.events[0].at_gait.reset();
  s.events[0].at_time_s = 0.5;
  SimRobot a(s), b(s);
  bool differs_from_start = false;
  for (int i = 0; i < 1500; ++i) {
    a.SetCommand(Sway(i));
    b.SetCommand(Sway(i));
    a.Step();
    b.Step();
    ASSERT_TRUE(SameSensors(a.sensors(), b.sensors())) << "tick " << i;
    differs_from_start |= a.sensors().joint_position[3] > StandingPose()[3] + 0.1;
  }
  EXPECT_TRUE(differs_from_start);
  EXPECT_EQ(std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * a.model()->nq), 0);
  EXPECT_EQ(std::memcmp(a.data()->qvel, b.data()->qvel, sizeof(mjtNum) * a.model()->nv), 0);
  // A different command stream gives a different state: the comparison can fail.
  SimRobot c(s);
  for (int i = 0; i < 10; ++i) {
    JointTargets cmd = Sway(i);
    cmd.position[0] += 0.01;
    c.SetCommand(cmd);
    c.Step();
  }
  SimRobot d(s);
  for (int i = 0; i < 10; ++i) {
    d.SetCommand(Sway(i));
    d.Step();
  }
  EXPECT_FALSE(SameSensors(c.sensors(), d.sensors()));
}

TEST(SimRobotOptions, ValidateNamesTheField) {
  SimRobotOptions o;
  o.physics_steps_per_control = 0;
  try {
    SimRobot r(FlatScenario(), o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SimRobotOptions.physics_steps_per_control = 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace footfall::sim

namespace footfall::sim {
namespace {

// The camera's points, moved back into the world with the pose the robot reports, lie on
// the terrain it reports (stepping_stones.yaml, seen from the head).
TEST(SimRobot, HeadCameraPointsLieOnTheReportedTerrain) {
  SimRobot robot(LoadScenario(testing::ScenarioPath("stepping_stones")));
  for (int i = 0; i < 50; ++i) robot.Step();
  DepthCamera cam(DepthCameraModel{});
  std::vector<float> depth;
  cam.Render(robot.boxes(), robot.truth().camera_optical, &depth);
  const auto& boxes = robot.boxes();
  std::vector<int> hits(boxes.size(), 0);
  int valid = 0;
  double worst = 0;
  for (int v = 0; v < 512; v += 3)
    for (int u = 0; u < 512; u += 3) {
      const float z = depth[v * 512 + u];
      if (std::isnan(z)) continue;
      ++valid;
      const Eigen::Vector3d p = robot.truth().camera_optical * cam.Unproject(u, v, z);
      // Distance to the nearest box surface, and which box.
      double best = 1e9;
      int which = -1;
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        const Eigen::Vector3d q = boxes[b].pose.inverse() * p;
        const Eigen::Vector3d d = q.cwiseAbs() - 0.5 * boxes[b].size;
        const double dist = std::abs(d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0));
        if (dist < best) best = dist, which = static_cast<int>(b);
      }
      worst = std::max(worst, best);
      ++hits[which];
    }
  EXPECT_GT(valid, 5000);
  // z noise is cut at 3.46 sigma; along the ray the point moves by at most |d| = 2 times that.
  EXPECT_LT(worst, 3.5 * 0.005 * 2.0);
  for (const char* stone : {"start", "s1", "s2", "s3", "s4"})
    EXPECT_GT(hits[robot.scenario().FindBox(stone) + 1], 50) << stone;
}

}  // namespace
}  // namespace footfall::sim

namespace footfall::sim {
namespace {

TEST(SimRobot, RefusesNonFiniteCommandsAndReportsNoWarningsWhenHealthy) {
  SimRobot robot(testing::FlatScenario());
  JointTargets bad;
  bad.mode = CommandMode::kPosition;
  bad.position = StandingPose();
  bad.position[4] = std::nan("");
  EXPECT_FALSE(robot.SetCommand(bad));
  for (int i = 0; i < 200; ++i) robot.Step();
  EXPECT_NEAR(robot.truth().pelvis.translation().z(), kStandingPelvisHeightM, 0.01);
  EXPECT_EQ(robot.physics_warning(), nullptr);
}

TEST(SimRobot, OptionalSensorNoiseIsSeededAndHasItsSpread) {
  SimRobotOptions o;
  o.noise.joint_position_rad = 0.001;
  o.noise.ft_force_n = 2.0;
  o.noise.seed = 3;
  SimRobot exact(testing::FlatScenario());
  SimRobot a(testing::FlatScenario(), o), b(testing::FlatScenario(), o);
  double s2 = 0;
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    exact.Step();
    a.Step();
    b.Step();
    ASSERT_EQ(a.sensors().joint_position, b.sensors().joint_position);
    for (int j = 0; j < kNumJoints; ++j, ++n) {
      const double e = a.sensors().joint_position[j] - exact.sensors().joint_position[j];
      s2 += e * e;
    }
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.001, 0.0001);
  EXPECT_EQ(a.sensors().imu_angular_velocity, exact.sensors().imu_angular_velocity);  // no gyro noise
  // The truth is noise-free.
  EXPECT_TRUE(a.truth().pelvis.isApprox(exact.truth().pelvis, 1e-12));
}

}  // namespace
}  // namespace footfall::sim

namespace footfall::sim {
namespace {

TEST(SimRobot, StandsOnEveryShippedScenarioAndAtAYawedStart) {
  std::vector<Scenario> all;
  for (const char* name : {"flat", "stepping_stones", "moving_stone", "narrow_path"})
    all.push_back(LoadScenario(testing::ScenarioPath(name)));
  Scenario yawed = testing::PlatformScenario();
  yawed.robot.yaw = 0.6;
  all.push_back(yawed);
  for (const Scenario& s : all) {
    SCOPED_TRACE(s.name);
    SimRobot robot(s);
    const double z0 = robot.truth().pelvis.translation().z();
    for (int i = 0; i < 1000; ++i) robot.Step();
    EXPECT_NEAR(robot.truth().pelvis.translation().z(), z0, 0.01);
    EXPECT_TRUE(robot.contacts().foot_on_terrain[0] && robot.contacts().foot_on_terrain[1]);
    EXPECT_FALSE(robot.contacts().foot_on_forbidden[0] || robot.contacts().foot_on_forbidden[1]);
    EXPECT_FALSE(robot.contacts().non_foot_on_terrain);
    const double yaw = std::atan2(robot.truth().pelvis.linear()(1, 0), robot.truth().pelvis.linear()(0, 0));
    EXPECT_NEAR(yaw, s.robot.yaw, 0.01);
    EXPECT_EQ(robot.physics_warning(), nullptr);
  }
}

TEST(SimScene, MissingModelFileIsReported) {
  try {
    SimScene scene(testing::FlatScenario(), "/nonexistent/biped.xml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "SimScene: cannot read the robot model '/nonexistent/biped.xml'");
  }
}

TEST(SimScene, TerrainBecomesGeomsAndBoxes) {
  const Scenario s = LoadScenario(testing::ScenarioPath("stepping_stones"));
  SimScene scene(s);
  ASSERT_EQ(scene.initial_boxes().size(), s.terrain.size() + 1);
  EXPECT_EQ(scene.initial_boxes()[0].name, "floor");
  EXPECT_TRUE(scene.initial_boxes()[0].forbidden);
  EXPECT_DOUBLE_EQ(scene.initial_boxes()[0].pose.translation().z() + 0.5 * scene.initial_boxes()[0].size.z(), 0.0);
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const int g = scene.box_geom(static_cast<int>(i) + 1);
    EXPECT_EQ(scene.geom_box(g), static_cast<int>(i) + 1);
    EXPECT_NEAR(2 * scene.model()->geom_size[3 * g], s.terrain[i].size.x(), 1e-12);
    EXPECT_EQ(scene.box_mocap(static_cast<int>(i) + 1), -1);  // no events: all static
  }
}

}  // namespace
}  // namespace footfall::sim

namespace footfall::sim {
namespace {

TEST(SimRobot, FootBoxMatchesTheFootGeom) {
  SimRobot robot(testing::FlatScenario());
  for (int side = 0; side < 2; ++side) {
    const Box b = FootBox("foot", side == 0 ? robot.truth().left_sole : robot.truth().right_sole);
    const int g = mj_name2id(robot.model(), mjOBJ_GEOM, side == 0 ? "left_foot_geom" : "right_foot_geom");
    const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(robot.data()->geom_xpos + 3 * g);
    EXPECT_TRUE(b.pose.translation().isApprox(centre, 1e-9)) << side;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.size[k], 2 * robot.model()->geom_size[3 * g + k], 1e-12);
  }
}

}  // namespace
}  // namespace footfall::sim
