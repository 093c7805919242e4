#include "footfall/runtime/install_layout.hpp"

#include <dlfcn.h>

#include <filesystem>

namespace footfall::runtime {

namespace fs = std::filesystem;

namespace {

// The folder of the shared object this function is compiled into.
fs::path ThisLibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ThisLibraryDir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path lib = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  return (ec ? fs::path(info.dli_fname) : lib).parent_path();
}

struct Layout {
  bool installed = false;
  fs::path data, components;
};

const Layout& TheLayout() {
  static const Layout layout = [] {
    Layout l;
    const fs::path dir = ThisLibraryDir();
    std::error_code ec;
    // The build tree's library folder is known at compile time; anywhere else is a prefix.
    l.installed = !dir.empty() && !fs::equivalent(dir, FOOTFALL_BUILD_LIB_DIR, ec);
    if (l.installed) {
      l.data = (dir / FOOTFALL_LIB_TO_DATA_DIR).lexically_normal();
      l.components = (dir / FOOTFALL_LIB_TO_COMPONENT_DIR).lexically_normal();
    } else {
      l.data = FOOTFALL_SOURCE_DIR;
    }
    return l;
  }();
  return layout;
}

}  // namespace

bool RunningInstalled() { return TheLayout().installed; }
std::string DataDir() { return TheLayout().data.string(); }
std::string InstalledComponentDir() { return TheLayout().components.string(); }

std::string ResolveDataFile(const std::string& path, const std::string& subdir) {
  if (path.empty() || fs::exists(path) || fs::path(path).is_absolute()) return path;
  const fs::path data = DataDir();
  for (const fs::path& candidate : {data / "launch_configs" / subdir / path, data / path})
    if (fs::exists(candidate)) return candidate.string();
  return path;
}

}  // namespace footfall::runtime
