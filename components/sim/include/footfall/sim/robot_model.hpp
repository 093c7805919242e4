// The numbers of docs/robot_model.md that code needs: joint order, limits, servo gains,
// the standing pose and the MJCF names. The MJCF (models/biped.xml) must agree; a test
// (tests/sim/test_biped_model.cpp) checks it against these constants.
#pragma once

#include <array>
#include <string>

namespace footfall::sim {

constexpr int kNumJoints = 12;

/// Joint order everywhere (RobotState, JointCommand, IK): left leg then right leg.
inline const std::array<std::string, kNumJoints>& JointNames() {
  static const std::array<std::string, kNumJoints> names = {
      "left_hip_yaw",  "left_hip_roll",  "left_hip_pitch",  "left_knee",
      "left_ankle_pitch",  "left_ankle_roll", "right_hip_yaw", "right_hip_roll",
      "right_hip_pitch", "right_knee", "right_ankle_pitch", "right_ankle_roll"};
  return names;
}

/// Joint torque limits, N m (robot_model.md "Joints").
constexpr std::array<double, kNumJoints> kTorqueLimit = {60, 150, 150, 200, 100, 60,
                                                         60, 150, 150, 200, 100, 60};
/// Joint position limits, rad.
constexpr std::array<double, kNumJoints> kJointLower = {-0.8, -0.6, -1.8, 0.0, -1.2, -0.6,
                                                        -0.8, -0.6, -1.8, 0.0, -1.2, -0.6};
constexpr std::array<double, kNumJoints> kJointUpper = {0.8, 0.6, 1.0, 2.4, 1.0, 0.6,
                                                        0.8, 0.6, 1.0, 2.4, 1.0, 0.6};

constexpr double kTotalMassKg = 35.2;
constexpr double kFootMassKg = 0.6;
constexpr double kHipHalfWidthM = 0.10;   ///< hip centres at y = +-0.10 in the pelvis frame
constexpr double kThighLengthM = 0.40;    ///< hip centre to knee
constexpr double kShankLengthM = 0.40;    ///< knee to ankle centre
constexpr double kAnkleHeightM = 0.05;    ///< ankle centre above the sole
constexpr double kFootLengthM = 0.22;
constexpr double kFootWidthM = 0.12;

/// Standing pose (robot_model.md "Standing pose"): pelvis 0.768 m above the soles.
constexpr double kStandingKneeRad = 0.915;
constexpr double kStandingPelvisHeightM = 0.768;
inline std::array<double, kNumJoints> StandingPose() {
  const double k = kStandingKneeRad, h = -0.5 * kStandingKneeRad;
  return {0, 0, h, k, h, 0, 0, 0, h, k, h, 0};
}

/// Servo defaults (robot_model.md "Servos").
constexpr double kServoKp = 10000.0;  ///< N m / rad
constexpr double kServoKd = 50.0;     ///< N m s / rad
constexpr double kPhysicsDt = 0.0005;     ///< s (2 kHz)
constexpr double kControlPeriod = 0.002;  ///< s (500 Hz)

}  // namespace footfall::sim
