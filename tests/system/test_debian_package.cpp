// The Debian package (issue 13): `cpack -G DEB` of this build makes footfall_<v>_<arch>.deb
// under /usr, whose file list holds the installed layout and whose Depends name the Debian
// package of every shared library its programs and components link (dpkg-shlibdeps
// computes them; this test checks them against the libraries, found independently), and
// whose payload, unpacked anywhere, runs.
// Skipped with a message where dpkg-deb is missing.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "child_process.hpp"

namespace fs = std::filesystem;
namespace ft = footfall::test;

namespace {

// The output of `command` (stderr to `log`), and its exit status.
std::string Capture(const std::string& command, int* status) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), p)) > 0;) out.append(buf, n);
  *status = pclose(p);
  return out;
}

bool Have(const std::string& tool) { return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0; }

// The package names in a Depends field ("a (>= 1), b | c" -> a, b, c).
std::set<std::string> PackageNames(const std::string& depends) {
  std::set<std::string> names;
  const std::regex name(R"((^|[,|]\s*)([a-z0-9][a-z0-9+.-]+))");
  for (auto it = std::sregex_iterator(depends.begin(), depends.end(), name); it != std::sregex_iterator(); ++it)
    names.insert((*it)[2]);
  return names;
}

}  // namespace

TEST(DebianPackage, HoldsTheInstalledLayoutAndDependsOnTheLibrariesItLinks) {
  if (!Have("dpkg-deb") || !Have("dpkg-shlibdeps")) GTEST_SKIP() << "dpkg-deb or dpkg-shlibdeps missing: no .deb check";
  const std::string dir = ft::TempDir("debian_package");
  int status = 0;
  const std::string log = Capture(
      fmt::format("cpack -G DEB --config {}/CPackConfig.cmake -B {} 2>&1", FOOTFALL_BINARY_DIR, dir), &status);
  ASSERT_EQ(status, 0) << log;
  std::string deb;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".deb") deb = e.path().string();
  ASSERT_FALSE(deb.empty()) << log;
  EXPECT_EQ(fs::path(deb).filename().string().rfind("footfall_", 0), 0u) << deb;

  const std::string files = Capture("dpkg-deb -c " + deb, &status);
  ASSERT_EQ(status, 0);
  for (const char* f : {"./usr/bin/footfall", "./usr/bin/footfall-scenario", "./usr/lib/libfootfall_runtime.so",
                        "./usr/lib/libfootfall_msgs.so", "./usr/lib/footfall/components/libfootfall_sim_components.so",
                        "./usr/lib/footfall/components/libfootfall_control_components.so",
                        "./usr/include/footfall/runtime/component.hpp", "./usr/include/footfall/msgs/footfall_msgs/types.hpp",
                        "./usr/share/footfall/idl/footfall/msg/FootstepPlan.idl",
                        "./usr/share/footfall/launch_configs/default.yaml", "./usr/share/footfall/models/biped.xml",
                        "./usr/lib/cmake/footfall/footfallConfig.cmake"})
    EXPECT_NE(files.find(std::string(f) + "\n"), std::string::npos) << f << " not in the package:\n" << files;

  const std::string depends = Capture("dpkg-deb -f " + deb + " Depends", &status);
  ASSERT_EQ(status, 0);
  const std::set<std::string> declared = PackageNames(depends);
  // Independently: every library the packaged programs and components link, outside
  // Footfall's own, and the Debian package that holds it.
  const std::string unpacked = dir + "/unpacked";
  ASSERT_EQ(std::system(("dpkg-deb -x " + deb + " " + unpacked).c_str()), 0);
  std::set<std::string> needed;
  for (const char* elf : {"usr/bin/footfall", "usr/bin/footfall-scenario", "usr/bin/footfall-bag",
                          "usr/lib/libfootfall_bag.so", "usr/lib/libfootfall_mcap.so", "usr/lib/libfootfall_runtime.so",
                          "usr/lib/libfootfall_msgs.so", "usr/lib/footfall/components/libfootfall_sim_components.so",
                          "usr/lib/footfall/components/libfootfall_mapping_components.so",
                          "usr/lib/footfall/components/libfootfall_planning_components.so",
                          "usr/lib/footfall/components/libfootfall_control_components.so"}) {
    std::stringstream ss(Capture(fmt::format("readelf -d {}/{} | sed -n 's/.*Shared library: \\[\\(.*\\)\\]/\\1/p'", unpacked, elf),
                                 &status));
    for (std::string so; std::getline(ss, so);)
      if (so.rfind("libfootfall_", 0) != 0) needed.insert(so);
  }
  ASSERT_FALSE(needed.empty());
  // The file the dynamic loader would pick for each, and the Debian package holding it,
  // asked of dpkg once for all (under both /lib and /usr/lib: merged /usr).
  std::map<std::string, std::string> path_of;  // soname -> path
  std::string query;
  for (const auto& so : needed) {
    std::string path = Capture("ldconfig -p | sed -n 's/^\\s*" + so + " (libc6,x86-64) => //p' | head -n1", &status);
    path = path.substr(0, path.find('\n'));
    ASSERT_FALSE(path.empty()) << so << " is not known to ldconfig";
    path_of[so] = path;
    const std::string other = path.rfind("/usr/", 0) == 0 ? path.substr(4) : "/usr" + path;
    query += " " + path + " " + other;
  }
  std::map<std::string, std::string> owner_of;  // path -> package ("pkg:arch: path" lines)
  std::stringstream found(Capture("dpkg -S" + query + " 2>/dev/null", &status));
  for (std::string line; std::getline(found, line);) {
    const auto colon = line.find(':'), sep = line.find(": ");
    if (colon == std::string::npos || sep == std::string::npos) continue;
    std::string path = line.substr(sep + 2);
    if (path.rfind("/usr/", 0) != 0) path = "/usr" + path;
    owner_of[path] = line.substr(0, colon);
  }
  // A package may be depended on by a name it provides (libspdlog1.10 provides libspdlog1.10-fmt9).
  std::set<std::string> owners;
  for (const auto& [so, path] : path_of) {
    const std::string key = path.rfind("/usr/", 0) == 0 ? path : "/usr" + path;
    ASSERT_TRUE(owner_of.count(key)) << so << " (" << path << ") belongs to no Debian package";
    owners.insert(owner_of[key]);
  }
  std::string names;
  for (const auto& o : owners) names += " " + o;
  std::stringstream provides(Capture("dpkg-query -W -f='${Package} ${Provides}\\n'" + names, &status));
  for (std::string line; std::getline(provides, line);) {
    const std::string owner = line.substr(0, line.find(' '));
    bool listed = declared.count(owner) > 0;
    for (const auto& alias : PackageNames(line.substr(line.find(' ') + 1))) listed = listed || declared.count(alias) > 0;
    EXPECT_TRUE(listed) << owner << " (holding a library the package links) is not in Depends, nor anything it provides: "
                        << depends;
  }
  // A readable floor: the runtime packages of the libraries Footfall is built on.
  for (const std::string must : {"libfastrtps", "libfastcdr", "libspdlog", "libfmt", "libmujoco", "libyaml-cpp",
                                 "libopencv-core", "liboctomap"}) {
    bool found = false;
    for (const auto& d : declared) found = found || d.rfind(must, 0) == 0;
    EXPECT_TRUE(found) << "no " << must << "* in Depends: " << depends;
  }
  // The payload runs where it was unpacked: its tools find their libraries, components,
  // graph and robot relative to themselves.
  const std::string dry = Capture(fmt::format("cd {} && env -u FOOTFALL_COMPONENT_PATH {}/usr/bin/footfall scenario flat.yaml "
                                              "--dry-run 2>&1",
                                              dir, unpacked),
                                  &status);
  EXPECT_EQ(status, 0) << dry;
  EXPECT_NE(dry.find("graph " + unpacked + "/usr/share/footfall/launch_configs/default.yaml"), std::string::npos) << dry;
  std::cout << "Depends: " << depends << "checked against " << needed.size() << " linked libraries of " << owners.size()
            << " packages\n";
}
