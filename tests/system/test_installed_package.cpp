// A framework people install and build on (issue 13): `cmake --install` of this build into
// a scratch prefix lays out the tools, libraries, components, headers, IDL, data and the
// CMake package; a component written outside the tree builds against that prefix with
// find_package(footfall), installs into it, and the installed `footfall` loads it with
// FOOTFALL_COMPONENT_PATH unset; the installed `footfall scenario` finds its graph, robot
// and courses in the prefix's share/footfall.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "plan_fixture.hpp"

namespace fs = std::filesystem;
namespace ft = footfall::test;

namespace {

// Runs `command` in a shell with its output into `log`; its exit status.
int Shell(const std::string& command, const std::string& log) {
  return std::system((command + " > " + log + " 2>&1").c_str());
}

class InstalledPackage : public ::testing::Test {
 protected:
  // One install for the whole suite: it copies the built tree (no build).
  static void SetUpTestSuite() {
    dir_ = ft::TempDir("installed_package");
    prefix_ = dir_ + "/prefix";
    install_status_ = Shell(fmt::format("cmake --install {} --prefix {}", FOOTFALL_BINARY_DIR, prefix_), dir_ + "/install.log");
  }
  void SetUp() override { ASSERT_EQ(install_status_, 0) << ft::ReadFile(dir_ + "/install.log"); }

  static std::string dir_, prefix_;
  static int install_status_;
};
std::string InstalledPackage::dir_, InstalledPackage::prefix_;
int InstalledPackage::install_status_ = -1;

}  // namespace

TEST_F(InstalledPackage, LaysOutToolsLibrariesComponentsHeadersAndData) {
  for (const char* f : {"bin/footfall", "bin/footfall-scenario", "bin/footfall-bag", "lib/libfootfall_runtime.so", "lib/libfootfall_msgs.so",
                        "lib/libfootfall_planning.a", "lib/libfootfall_control.a", "lib/libfootfall_mapping.a",
                        "lib/libfootfall_sim.a", "lib/libfootfall_terrain.a",
                        "lib/footfall/components/libfootfall_sim_components.so",
                        "lib/footfall/components/libfootfall_mapping_components.so",
                        "lib/footfall/components/libfootfall_planning_components.so",
                        "lib/footfall/components/libfootfall_control_components.so",
                        "include/footfall/runtime/component.hpp", "include/footfall/runtime/log_output.hpp",
                        "include/footfall/planning/footstep_planner.hpp",
                        "include/footfall/msg_conversion/geometry.hpp", "include/footfall/msgs/footfall_msgs/types.hpp",
                        "include/footfall/msgs/footfall/msg/FootstepPlan.h",
                        "include/footfall/msgs/footfall/msg/FootstepPlanPubSubTypes.h",
                        "share/footfall/idl/footfall/msg/FootstepPlan.idl", "share/footfall/launch_configs/default.yaml",
                        "share/footfall/launch_configs/scenarios/stepping_stones.yaml",
                        "share/footfall/launch_configs/courses/course_sparse_1.yaml", "share/footfall/models/biped.xml",
                        "lib/cmake/footfall/footfallConfig.cmake", "lib/cmake/footfall/footfallTargets.cmake"})
    EXPECT_TRUE(fs::exists(prefix_ + "/" + f)) << f;
  // No test or benchmark goes into a user's prefix.
  EXPECT_FALSE(fs::exists(prefix_ + "/bin/test_system_installed_package"));
  EXPECT_FALSE(fs::exists(prefix_ + "/bin/bench_planning"));
}

TEST_F(InstalledPackage, AComponentBuiltAgainstThePrefixJoinsAGraphOfTheInstalledFootfall) {
  const std::string src = FOOTFALL_SOURCE_DIR "/tests/runtime/out_of_tree";
  const std::string build = dir_ + "/my_build";
  // CMAKE_PREFIX_PATH only: no footfall_DIR, so the package can come from nowhere else.
  ASSERT_EQ(Shell(fmt::format("cmake -S {} -B {} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH={} -DCMAKE_INSTALL_PREFIX={}",
                              src, build, prefix_, prefix_),
                  dir_ + "/configure.log"),
            0)
      << ft::ReadFile(dir_ + "/configure.log");
  EXPECT_NE(ft::ReadFile(build + "/CMakeCache.txt").find("footfall_DIR:PATH=" + prefix_ + "/lib/cmake/footfall"),
            std::string::npos);
  ASSERT_EQ(Shell(fmt::format("cmake --build {} && cmake --install {}", build, build), dir_ + "/build.log"), 0)
      << ft::ReadFile(dir_ + "/build.log");
  ASSERT_TRUE(fs::exists(prefix_ + "/lib/footfall/components/libmy_footfall_components.so"));

  const std::string out_file = dir_ + "/doubled.txt";
  // The plans come from the test components of this build, named by path; the user's
  // component by its library name alone, found in the prefix.
  ft::WriteFile(dir_ + "/graph.yaml", fmt::format(R"(launch:
  - dds: {{enabled: false}}
  - node_container:
      name: host
      composable_node:
        - {{pkg: my_footfall_components, plugin: my_pkg::PlanDoubler, name: doubler}}
        - pkg: {0}/lib/libfootfall_test_components.so
          plugin: footfall::test::PlanListener
          name: listener
          param: [{{name: topic, value: /test/doubled}}, {{name: out_file, value: "{1}"}}]
        - pkg: {0}/lib/libfootfall_test_components.so
          plugin: footfall::test::PlanTalker
          name: talker
          param: [{{name: count, value: 5}}, {{name: period_s, value: 0.01}}]
)",
                                                  FOOTFALL_BINARY_DIR, out_file));
  unsetenv("FOOTFALL_COMPONENT_PATH");
  ft::ChildProcess run({prefix_ + "/bin/footfall", "run", dir_ + "/graph.yaml", "--duration", "3"}, dir_ + "/run.log");
  ASSERT_TRUE(run.Wait(30));
  EXPECT_EQ(run.exit_code(), 0) << run.Output();
  std::stringstream ss(ft::ReadFile(out_file));
  std::vector<std::string> got;
  for (std::string l; std::getline(ss, l);) got.push_back(l);
  ASSERT_EQ(got.size(), 5u) << run.Output();
  for (std::uint32_t i = 0; i < 5; ++i) {
    auto expected = ft::MakePlan(i);
    expected.request_seq(2 * i);
    EXPECT_EQ(got[i], ft::PlanDigest(expected));
  }
  // Its logger() lines, with the message accessors' values (plan 3 has 1 + 3 % 4 steps).
  EXPECT_NE(run.Output().find("[doubler] [info] plan 3 (4 steps) -> request_seq 6"), std::string::npos) << run.Output();
  EXPECT_NE(run.Output().find("[doubler] [info] 5 plans passed on"), std::string::npos) << run.Output();
}

TEST_F(InstalledPackage, TheInstalledScenarioToolFindsGraphRobotAndCoursesInShare) {
  // From a folder with no launch_configs in it, by the scenario's name alone.
  const std::string work = dir_ + "/elsewhere";
  fs::create_directories(work);
  unsetenv("FOOTFALL_COMPONENT_PATH");
  ft::ChildProcess sc({"sh", "-c", "cd " + work + " && " + prefix_ + "/bin/footfall scenario flat.yaml --dry-run"},
                      dir_ + "/scenario.log");
  ASSERT_TRUE(sc.Wait(60));
  const std::string out = sc.Output();
  ASSERT_EQ(sc.exit_code(), 0) << out;
  EXPECT_NE(out.find("graph " + prefix_ + "/share/footfall/launch_configs/default.yaml"), std::string::npos) << out;
  EXPECT_NE(out.find("scenario := " + prefix_ + "/share/footfall/launch_configs/scenarios/flat.yaml"), std::string::npos)
      << out;
  EXPECT_EQ(out.find(FOOTFALL_SOURCE_DIR), std::string::npos) << "the installed tool used the source tree:\n" << out;
}
