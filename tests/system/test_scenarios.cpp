// The paper's three experiments (and flat ground) walked by the whole graph in one
// process: simulated camera and VIO -> terrain mapper -> footstep planner -> walking
// controller -> MuJoCo biped, judged by the simulator's truth. Lock step: deterministic.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall/sim/scenario.hpp"
#include "robot_component.hpp"
#include "scenario_run.hpp"
#include "vision_host_process.hpp"

namespace fs = footfall::sim;

namespace {

fs::ScenarioRunOptions Options(const std::string& scenario) {
  fs::ScenarioRunOptions o;
  o.scenario_path = FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/" + scenario + ".yaml";
  o.graph_path = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  o.progress = false;
  return o;
}

// Every executed footstep landed on a terrain box, none on forbidden ground.
void ExpectEveryStepOnTerrain(const fs::ScenarioRunResult& r) {
  for (const auto& t : r.touchdowns) {
    EXPECT_FALSE(t.forbidden) << "step at t = " << t.time_s << " landed on forbidden ground";
    EXPECT_GE(t.box, 1) << "step at t = " << t.time_s << " touched no terrain box";
  }
}

}  // namespace

TEST(Scenarios, FlatGroundThreeMetresAtWalkingSpeed) {
  const auto r = fs::RunScenario(Options("flat"));
  EXPECT_EQ(r.outcome, "success") << r.reason;
  EXPECT_GE(r.distance_m, 3.0);
  EXPECT_GE(r.steps, 8);
  EXPECT_EQ(r.plans_failed, 0);
}

// Goals anywhere (issue 10): a point goal reaches the controller as a goal pose, and the
// controller steers toward it; the planner turns the feet within its reachable yaw.
double MeanYawOfLastSteps(const fs::ScenarioRunResult& r, int n) {
  double sum = 0.0;
  int k = 0;
  for (auto it = r.touchdowns.rbegin(); it != r.touchdowns.rend() && k < n; ++it, ++k) sum += it->yaw;
  return k > 0 ? sum / k : 0.0;
}

TEST(Scenarios, FlatGroundTurnsNinetyDegreesToAGoalOnItsLeft) {
  const auto r = fs::RunScenario(Options("turn_flat"));
  ASSERT_EQ(r.outcome, "success") << r.reason;
  EXPECT_GT(MeanYawOfLastSteps(r, 2), 1.3) << "the feet did not turn toward the goal";
  EXPECT_LT(r.sim_time_s, 20.0) << "a detour (a circle) instead of an arc to the goal";
}

TEST(Scenarios, StonesThatBendLeadToAGoalAheadAndToTheSide) {
  const auto r = fs::RunScenario(Options("bend_stones"));
  ASSERT_EQ(r.outcome, "success") << r.reason;
  ExpectEveryStepOnTerrain(r);
  EXPECT_GT(MeanYawOfLastSteps(r, 2), 0.4) << "the feet did not follow the bend";
}

TEST(Scenarios, SteppingStonesCrossedWithoutAMisstep) {
  const auto r = fs::RunScenario(Options("stepping_stones"));
  ASSERT_EQ(r.outcome, "success") << r.reason;
  ExpectEveryStepOnTerrain(r);
  // Continuous walking: no stop on the stones (the paper's 0.3 m/s over 3 m).
  EXPECT_GT(r.distance_m / r.sim_time_s, 0.2);
  // Perception in the loop: the planner answered from maps.
  EXPECT_GT(r.plans, 10);
  EXPECT_FALSE(r.mapping_us.empty());
}

TEST(Scenarios, MovingStoneTriggersARevisedLandingMidSwing) {
  const auto r = fs::RunScenario(Options("moving_stone"));
  ASSERT_EQ(r.outcome, "success") << r.reason;
  ExpectEveryStepOnTerrain(r);
  // The planner pushed a revision after the stone moved, and it reached the controller
  // within the swing.
  ASSERT_EQ(r.terrain_change_to_swing_ms.size(), 1u);
  EXPECT_LT(r.terrain_change_to_swing_ms[0], 200.0);
  // The foot that landed on the moved stone is on its new position, not the old one.
  const fs::Scenario sc = fs::LoadScenario(FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/moving_stone.yaml");
  const int s4 = sc.FindBox("s4") + 1;  // world box index: 0 is the floor
  bool landed = false;
  for (const auto& t : r.touchdowns) {
    if (t.box != s4) continue;
    const auto& moved = r.boxes[static_cast<std::size_t>(s4)];
    // Moved 8 cm forward, s4's corner sits beside s5 (their y ranges overlap by 8 cm): a
    // foot on s5 whose centre is not over s4 may touch that corner as it rocks (recorded as
    // a touchdown on s4 at the s5 foothold, x 1.507 against s4's centre 1.28). Not a landing
    // on s4.
    if (std::abs(t.sole.y() - moved.pose.translation().y()) > 0.5 * moved.size.y()) continue;
    landed = true;
    EXPECT_LT(std::abs(t.sole.x() - moved.pose.translation().x()), 0.5 * moved.size.x() - 0.05)
        << "sole x " << t.sole.x() << " vs moved stone centre " << moved.pose.translation().x();
  }
  EXPECT_TRUE(landed) << "no foot landed on s4";
}

TEST(Scenarios, NarrowPathWalkedOneFootAheadOfTheOther) {
  auto o = Options("narrow_path");
  o.params["terrain_mapper.preset"] = "narrow_path";  // 0.5 cm map on a reduced region, as in the paper
  const auto r = fs::RunScenario(o);
  ASSERT_EQ(r.outcome, "success") << r.reason;
  ExpectEveryStepOnTerrain(r);
}

TEST(Scenarios, LockStepRunsAreDeterministic) {
  const auto a = fs::RunScenario(Options("stepping_stones"));
  const auto b = fs::RunScenario(Options("stepping_stones"));
  ASSERT_EQ(a.touchdowns.size(), b.touchdowns.size());
  for (std::size_t i = 0; i < a.touchdowns.size(); ++i) {
    EXPECT_EQ(a.touchdowns[i].time_s, b.touchdowns[i].time_s);
    EXPECT_EQ(a.touchdowns[i].sole, b.touchdowns[i].sole) << "step " << i;
  }
  ASSERT_EQ(a.series.com.size(), b.series.com.size());
  for (std::size_t i = 0; i < a.series.com.size(); ++i) ASSERT_EQ(a.series.com[i], b.series.com[i]) << "sample " << i;
  EXPECT_EQ(a.plans, b.plans);
  EXPECT_EQ(a.replans, b.replans);
}

TEST(Scenarios, BadScenarioFileIsAPreciseError) {
  auto o = Options("flat");
  o.scenario_path = "/nonexistent/scenario.yaml";
  EXPECT_THROW(fs::RunScenario(o), std::exception);
}

TEST(Scenarios, UnknownParameterOverrideNamesTheComponent) {
  auto o = Options("flat");
  o.params["no_such_component.x"] = "1";
  try {
    fs::RunScenario(o);
    FAIL() << "ran";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no component 'no_such_component'"), std::string::npos) << e.what();
  }
}

TEST(Scenarios, RealTimeGraphRunsTheRobotLoopAndThePipeline) {
  // `footfall run launch_configs/default.yaml`: the robot's own wall-clock loop drives
  // simulated time; the vision side runs on the executor's threads.
  auto cfg = footfall::runtime::LoadLaunchConfig(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml");
  cfg.dds_enabled = false;
  footfall::runtime::Graph graph(cfg);
  auto* robot = dynamic_cast<fs::RobotComponent*>(graph.Find("robot"));
  ASSERT_NE(robot, nullptr);
  graph.Start();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  graph.Stop();
  // Behaviour, not speed: the loop ran, time advanced, the robot was commanded.
  EXPECT_GT(robot->robot().tick(), 50u);
  EXPECT_GT(robot->commands_applied(), 50u);
  EXPECT_EQ(robot->commands_rejected(), 0u);
}

namespace {

// The vision host of --two-host runs a graph file the runner writes: the runner's --param
// values must be in it, not only in the in-process motion host (they were dropped).
TEST(TwoHostGraphFile, CarriesTheRunnersParamsIntoTheVisionHost) {
  const std::string out = ::testing::TempDir() + "/vision_graph_params.yaml";
  footfall::runtime::DdsOptions dds;
  dds.domain_id = 77;
  footfall::sim::WriteGraphWithDds(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml", dds, out,
                                   {{"footstep_planner.pose_extrapolation_s", "0.012"},
                                    {"footstep_planner.time_budget_us", "2500"}});
  const auto cfg = footfall::runtime::LoadLaunchConfig(out);
  const footfall::runtime::NodeConfig* planner = nullptr;
  for (const auto& c : cfg.containers)
    for (const auto& n : c.nodes)
      if (n.name == "footstep_planner") planner = &n;
  ASSERT_NE(planner, nullptr);
  ASSERT_TRUE(planner->parameters.Has("pose_extrapolation_s"));
  ASSERT_TRUE(planner->parameters.Has("time_budget_us"));
  EXPECT_EQ(cfg.dds.domain_id, 77);
  EXPECT_DOUBLE_EQ(planner->parameters.Get<double>("footstep_planner", "pose_extrapolation_s", 0.0, {}), 0.012);
  EXPECT_EQ(planner->parameters.Get<int>("footstep_planner", "time_budget_us", 0, {}), 2500) << "an existing entry is replaced";
}

}  // namespace
