// bench_control: how long one 2 ms control tick of the walking controller takes (preview
// update over 2 x 800 samples, swing trajectory, estimator, stabiliser, pelvis fix and leg
// IK), each part alone, and a mid-swing replan (Step Data Buffer change to new swing
// trajectory). Target (issue 6): tick p99 <= 50 us.
#include <cstdio>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "fake_lipm_robot.hpp"
#include "footfall/control/walking_controller.hpp"
#include "walk_plans.hpp"
#ifdef FOOTFALL_BENCH_WITH_SIM
#include "sim_loop.hpp"
#endif

using footfall::bench::NowUs;
namespace fc = footfall::control;

namespace {

fc::WalkingControllerOptions FakeOptions() {
  fc::WalkingControllerOptions o;
  o.planner_timeout_s = 0.0;
  o.stabiliser.ankle_admittance = 0.0;  // the fake's contacts are rigid (see the tests)
  o.stabiliser.force_admittance = 0.0;
  return o;
}

struct Samples {
  std::vector<double> tick, replan, preview, swing, estimator, stabiliser, pelvis_ik;
};

// Walks the fake LIPM robot; times every tick, and during swings a landing change.
void RunFake(int steps, Samples& out) {
  fc::WalkingController c(FakeOptions());
  fc::testing::FakeLipmRobot robot;
  double t = 0.0;
  const double dt = 0.002;
  int replans = 0;
  const auto plan = fc::testing::StraightWalk(steps, 0.21);
  const int ticks = static_cast<int>((2.0 + 1.5 + steps * 0.7 + 1.0) / dt);
  for (int k = 0; k < ticks; ++k) {
    if (k == 250 && !c.SetPlan(plan, t)) std::fprintf(stderr, "plan refused\n");
    const fc::SensorInput in = robot.Read();
    const double t0 = NowUs();
    const fc::JointTargets targets = c.Tick(in, t);
    out.tick.push_back(NowUs() - t0);
    const fc::ControllerSignals& s = c.signals();
    // A mid-swing replan every 10th swing tick with time to spare: 2 cm forward and back.
    if (s.swinging && c.buffer().step_landing_time(0) - t > 0.2 && k % 10 == 0) {
      fc::Footstep step = c.buffer().step(0);
      step.pose.position.x() += (replans++ % 2 == 0) ? 0.02 : -0.02;
      const double r0 = NowUs();
      const fc::ChangeResult r = c.ModifyStep(0, step, t);
      out.replan.push_back(NowUs() - r0);
      if (!r) std::fprintf(stderr, "replan refused: %s\n", r.reason);
    }
    bool support[2] = {true, true};
    if (s.swinging) support[fc::Index(s.swing_side)] = false;
    const fc::FootPose soles[2] = {c.buffer().foot(fc::Side::kLeft), c.buffer().foot(fc::Side::kRight)};
    robot.Apply(targets, support, soles);
    t += dt;
  }
}

// The parts alone, on representative inputs (mid-walk).
void RunParts(int n, Samples& out) {
  fc::StepDataBufferOptions bo;
  bo.start_delay_s = 0.0;
  fc::StepDataBuffer buffer(bo);
  fc::FootPose l, r;
  l.position = Eigen::Vector3d(0, 0.1, 0);
  r.position = Eigen::Vector3d(0, -0.1, 0);
  buffer.Reset(l, r, 0.0);
  const auto plan = fc::testing::StraightWalk(8, 0.21);
  buffer.SetPlan(plan.data(), 8, 0.0);
  fc::PreviewController preview;
  const int m = preview.preview_steps() + 1;
  std::vector<double> rx(m), ry(m), rz(m);
  fc::SwingTrajectory swing;
  swing.Start(l, plan[0].pose, 0.5, 0.5, 0.05, std::nan(""));
  fc::Stabiliser stabiliser;
  fc::StabiliserInput si;
  si.feet[0] = l;
  si.feet[1] = r;
  si.support[0] = false;
  si.wrench[1].force.z() = 345.0;
  si.com = si.com_ref = Eigen::Vector3d(0.01, -0.05, 0.7);
  const fc::RobotModel model;
  fc::StateEstimator estimator(model, fc::StateEstimatorOptions());
  fc::SensorInput in;
  in.q << model.q_stand, model.q_stand;
  in.wrench[1].force.z() = 345.0;
  const bool support[2] = {false, true};
  const fc::FootPose soles[2] = {l, r};
  fc::CenterOfMassModel com_model(model);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pelvis(0.0, -0.03, 0.71);
  double sink = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = 0.6 + 0.3 * (k % 100) / 100.0;
    double t0 = NowUs();
    buffer.FillZmpReference(t, 0.002, m, rx.data(), ry.data(), rz.data());
    preview.Update(rx.data(), ry.data());
    out.preview.push_back(NowUs() - t0);
    t0 = NowUs();
    const fc::SwingState sw = swing.Eval(t);
    out.swing.push_back(NowUs() - t0);
    t0 = NowUs();
    const fc::EstimatedState& est = estimator.Update(in, support, soles);
    out.estimator.push_back(NowUs() - t0);
    t0 = NowUs();
    const fc::StabiliserOutput so = stabiliser.Update(si, 0.002);
    out.stabiliser.push_back(NowUs() - t0);
    t0 = NowUs();
    const fc::PelvisSolution ps = com_model.SolvePelvis(so.com_cmd, I, sw.position, I, r.position, I, pelvis, 3);
    out.pelvis_ik.push_back(NowUs() - t0);
    sink += ps.q_left[3] + est.com.x() + preview.com().x();
  }
  if (sink == 12345.678) std::printf(" ");
}

}  // namespace

int main(int argc, char** argv) {
  const footfall::bench::BenchArgs args = footfall::bench::ParseBenchArgs(
      argc, argv, "bench_control: walking controller tick and mid-swing replan compute time");
  const int steps = 14;  // per walk (the buffer holds 16)
  const int walks = args.quick ? 1 : 5;
  const int parts = args.quick ? 2000 : 20000;
  Samples s;
  for (int w = 0; w < walks; ++w) RunFake(steps, s);
  RunParts(parts, s);
  footfall::bench::BenchReport report("bench_control");
  const std::string walk = std::to_string(walks) + " walks of " + std::to_string(steps) +
                           " steps of 0.21 m / 0.7 s on the fake LIPM robot";
  report.Add("tick", s.tick, "us",
             "whole Tick(): preview T=2ms N=800 x2 with swing-leg ZMP compensation, swing, estimator, stabiliser, 3-iteration pelvis fix + 2 leg IK; " + walk);
  report.Add("replan_mid_swing", s.replan, "us",
             "ModifyStep(0) mid-swing: validation + buffer change + quintic swing regeneration; " + walk);
  report.Add("part_preview", s.preview, "us", "ZMP reference rebuilt from the buffer (2 x 801 samples) + preview update, both axes");
  report.Add("part_swing", s.swing, "us", "swing trajectory sample (5 quintics)");
  report.Add("part_estimator", s.estimator, "us", "leg FK x2, mass-model CoM, F/T ZMP, velocity filter");
  report.Add("part_stabiliser", s.stabiliser, "us", "DCM feedback, ankle torque, force distribution");
  report.Add("part_pelvis_ik", s.pelvis_ik, "us", "pelvis fix: 4 x (2 leg IK + mass-model CoM)");
#ifdef FOOTFALL_BENCH_WITH_SIM
  {
    // Ticks on the MuJoCo biped's own sensor readings (only the controller is timed).
    fc::testing::SimLoop loop(std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/flat.yaml");
    std::vector<double> tick_sim;
    const int n_steps = args.quick ? 4 : 16;
    fc::WalkingController& c = loop.controller();
    footfall::sim::SimRobot& robot = loop.robot();
    const auto plan = fc::testing::StraightWalk(n_steps, 0.21);
    double t = 0.0;
    const int ticks = static_cast<int>((1.0 + 1.5 + n_steps * 0.7 + 1.0) / 0.002);
    for (int k = 0; k < ticks; ++k) {
      if (k == 500) c.SetPlan(plan, t);
      const fc::SensorInput in = fc::testing::ToSensorInput(robot.sensors());
      const double t0 = NowUs();
      const fc::JointTargets out = c.Tick(in, t);
      tick_sim.push_back(NowUs() - t0);
      footfall::sim::JointTargets cmd;
      cmd.mode = footfall::sim::CommandMode::kPosition;
      cmd.position = out.position;
      robot.SetCommand(cmd);
      robot.Step();
      t += 0.002;
    }
    report.Add("tick_mujoco", tick_sim, "us",
               "whole Tick() on the MuJoCo biped's sensors, " + std::to_string(n_steps) + " steps flat at 0.3 m/s");
  }
#endif
  return report.Finish(args);
}
