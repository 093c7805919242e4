// bench_sim: physics step, one robot control period and the depth camera frame, each with
// the reference it must beat (DEPENDENCY-NOTES: mj_step ~17 us; mj_ray ~25 ms a frame).
#include <mujoco/mujoco.h>

#include <time.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "footfall/sim/depth_camera.hpp"
#include "footfall/sim/scenario.hpp"
#include "footfall/sim/sim_robot.hpp"

namespace fb = footfall::bench;
namespace fs = footfall::sim;

namespace {

std::string ScenarioFile(const std::string& name) {
  return std::string(FOOTFALL_SOURCE_DIR) + "/launch_configs/scenarios/" + name + ".yaml";
}

// A gentle sway so the contacts and the solver do real work (not a robot frozen at rest).
fs::JointTargets Sway(int tick) {
  fs::JointTargets c;
  c.mode = fs::CommandMode::kPosition;
  c.position = fs::StandingPose();
  const double t = tick * fs::kControlPeriod;
  c.position[1] = c.position[7] = 0.06 * std::sin(2 * M_PI * 0.7 * t);
  c.position[5] = c.position[11] = -c.position[1];
  c.position[3] += 0.15 * std::sin(2 * M_PI * 0.5 * t);
  c.position[9] += 0.15 * std::sin(2 * M_PI * 0.5 * t);
  return c;
}

// mj_ray for every pixel of rows [row0, row1): z-depth like DepthCamera (NaN: no hit).
void MjRayRows(const mjModel* m, const mjData* d, const fs::DepthCamera& cam,
               const Eigen::Isometry3d& T, int row0, int row1, std::vector<float>* depth) {
  const auto& k = cam.model();
  const mjtByte terrain_only[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const Eigen::Vector3d p = T.translation();
  int geomid = -1;
  for (int v = row0; v < row1; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d dir = T.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
      // With an unnormalised direction mj_ray returns the distance in units of |dir|,
      // which is the z-depth here.
      const mjtNum t = mj_ray(m, d, p.data(), dir.data(), terrain_only, 1, -1, &geomid);
      (*depth)[v * k.width + u] = t < 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(t);
    }
}

// CPU time of this thread, us: what one core spends, apart from preemption by other
// processes (the shared VM runs several builds at once; wall-clock tails show them).
double ThreadCpuUs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

}  // namespace

int main(int argc, char** argv) {
  const fb::BenchArgs args = fb::ParseBenchArgs(
      argc, argv, "bench_sim: mj_step, one 2 ms robot control period, depth frame vs mj_ray");
  fb::BenchReport report("bench_sim");
  const int periods = args.quick ? 500 : 5000;

  // --- Physics and the control period, on the stepping-stone scene. ---
  const fs::Scenario stones = fs::LoadScenario(ScenarioFile("stepping_stones"));
  {
    fs::SimRobot robot(stones);
    mjData* scratch = mj_makeData(robot.model());
    std::vector<double> step_us, period_us, period_pct, period_cpu_us;
    for (int i = 0; i < periods; ++i) {
      robot.SetCommand(Sway(i));
      const double c0 = ThreadCpuUs();
      const double t0 = fb::NowUs();
      robot.Step();
      const double t1 = fb::NowUs();
      period_cpu_us.push_back(ThreadCpuUs() - c0);
      period_us.push_back(t1 - t0);
      period_pct.push_back(100.0 * (t1 - t0) / (fs::kControlPeriod * 1e6));
      // mj_step alone on a copy of the same state (same contacts, same servo torques).
      mj_copyData(scratch, robot.model(), robot.data());
      const double s0 = fb::NowUs();
      mj_step(robot.model(), scratch);
      step_us.push_back(fb::NowUs() - s0);
    }
    mj_deleteData(scratch);
    const std::string setting = "biped 12 DOF + stepping_stones.yaml (13 boxes), dt 0.5 ms, " +
                                std::to_string(robot.contacts().num_contacts) + " contacts";
    report.Add("mj_step", step_us, "us", setting);
    report.Add("control_period", period_us, "us",
               "SimRobot::Step: 4 physics steps + PD servos + events + sensors + contacts");
    report.Add("control_period_of_2ms", period_pct, "%", "target: <= 10% (>= 90% of 2 ms free)");
    report.Add("control_period_cpu", period_cpu_us, "us", "thread CPU time of SimRobot::Step");
  }

  // --- Depth frame at 512 x 512 on the stepping-stone scene, from the head camera. ---
  {
    fs::SimRobot robot(stones);
    robot.Step();
    const Eigen::Isometry3d T = robot.truth().camera_optical;
    fs::DepthCameraModel model;
    fs::DepthCamera cam(model);
    std::vector<float> depth, clean;
    std::vector<double> frame_ms, noiseless_ms, frame_cpu_ms;
    const int frames = args.quick ? 20 : 200;
    for (int i = 0; i < frames; ++i) {
      const double c0 = ThreadCpuUs();
      const double t0 = fb::NowUs();
      cam.Render(robot.boxes(), T, &depth);
      frame_ms.push_back((fb::NowUs() - t0) / 1000.0);
      frame_cpu_ms.push_back((ThreadCpuUs() - c0) / 1000.0);
      const double t1 = fb::NowUs();
      cam.RenderNoiseless(robot.boxes(), T, &clean);
      noiseless_ms.push_back((fb::NowUs() - t1) / 1000.0);
    }
    int valid = 0;
    for (float z : clean) valid += !std::isnan(z);
    const std::string setting = "512x512, 120 deg, " + std::to_string(robot.boxes().size()) +
                                " boxes (" + std::to_string(cam.last_boxes_cast()) + " cast), " +
                                std::to_string(valid) + " returns, 1 core";
    report.Add("depth_frame", frame_ms, "ms", setting + ", 5 mm noise");
    report.Add("depth_frame_noiseless", noiseless_ms, "ms", setting);
    report.Add("depth_frame_cpu", frame_cpu_ms, "ms", "thread CPU time of one noisy frame");

    // MuJoCo's mj_ray for the same image (terrain geoms only, after mj_forward). Slow, so
    // --quick times 32 rows and scales to the full frame.
    mj_forward(robot.model(), robot.data());
    const int rows = args.quick ? 32 : model.height;
    const int reps = args.quick ? 1 : 3;
    std::vector<float> ray(clean.size(), std::numeric_limits<float>::quiet_NaN());
    std::vector<double> ray_ms;
    for (int r = 0; r < reps; ++r) {
      const int row0 = (model.height - rows) / 2;
      const double t0 = fb::NowUs();
      MjRayRows(robot.model(), robot.data(), cam, T, row0, row0 + rows, &ray);
      ray_ms.push_back((fb::NowUs() - t0) / 1000.0 * model.height / rows);
    }
    report.Add("mj_ray_frame", ray_ms, "ms",
               rows == model.height ? "512x512, every pixel, mj_forward first"
                                    : "32 middle rows timed, scaled x16 to 512x512");
    report.AddRatio("depth_frame_noiseless / mj_ray_frame", "depth_frame_noiseless", "mj_ray_frame");
    // Agreement where both see a surface within the sensor's range.
    double worst = 0;
    int compared = 0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
      if (std::isnan(clean[i]) || std::isnan(ray[i])) continue;
      worst = std::max(worst, static_cast<double>(std::abs(clean[i] - ray[i])));
      ++compared;
    }
    report.AddValue("depth_vs_mj_ray_max_abs_diff", worst * 1000.0, "mm", compared,
                    "over pixels both return (box caster limits applied)");
  }
  return report.Finish(args);
}
