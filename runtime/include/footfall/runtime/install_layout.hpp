// Where Footfall's own files are at run time, found from the libfootfall_runtime.so this
// process loaded, so an installed prefix can be moved (or unpacked from the .deb) anywhere:
//   <prefix>/lib/libfootfall_runtime.so          this library
//   <prefix>/lib/footfall/components/            the component libraries the container loads
//   <prefix>/share/footfall/launch_configs/      graphs, scenarios, courses
//   <prefix>/share/footfall/models/biped.xml     the robot
// Run from a build tree (the library in <build>/lib), the data is the source tree's.
#pragma once

#include <string>

namespace footfall::runtime {

/// True when this libfootfall_runtime.so is an installed one (not the build tree's).
bool RunningInstalled();

/// Footfall's data folder: <prefix>/share/footfall installed, the source tree otherwise.
/// Both hold launch_configs/ (default.yaml, scenarios/, courses/, examples/).
std::string DataDir();

/// <prefix>/lib/footfall/components when installed, "" in a build tree.
std::string InstalledComponentDir();

/// `path` if it exists (relative to the working directory); otherwise the first of
/// DataDir()/launch_configs/<subdir>/path and DataDir()/path that exists; otherwise `path`
/// unchanged (the caller reports it missing). For `scenarios`, `stepping_stones.yaml` and
/// `launch_configs/scenarios/stepping_stones.yaml` both work from any folder.
std::string ResolveDataFile(const std::string& path, const std::string& subdir);

}  // namespace footfall::runtime
