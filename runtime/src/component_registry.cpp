#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/install_layout.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace footfall::runtime {

ComponentRegistry& ComponentRegistry::Instance() {
  static ComponentRegistry registry;
  return registry;
}

bool ComponentRegistry::Register(const std::string& plugin, ComponentFactory factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  return factories_.emplace(plugin, std::move(factory)).second;
}

bool ComponentRegistry::Has(const std::string& plugin) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return factories_.count(plugin) > 0;
}

std::vector<std::string> ComponentRegistry::Names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, f] : factories_) out.push_back(name);
  return out;
}

std::unique_ptr<Component> ComponentRegistry::Create(const std::string& plugin,
                                                     const ComponentOptions& options) const {
  ComponentFactory factory;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = factories_.find(plugin);
    if (it == factories_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, f] : factories_) names.push_back(name);
      throw std::invalid_argument(fmt::format("unknown component '{}' (known: {})", plugin,
                                              names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
    }
    factory = it->second;
  }
  return factory(options);
}

void LoadComponentLibrary(const std::string& library, const std::vector<std::string>& search_dirs) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(library)) return;
  const std::string file = library.find('/') != std::string::npos ? library : "lib" + library + ".so";
  std::vector<std::string> tried;
  std::string errors;
  auto try_open = [&](const std::string& path) {
    tried.push_back(path);
    if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      (void)handle;  // kept loaded for the life of the process: its factories live there
      return true;
    }
    errors += std::string("\n  ") + dlerror();
    return false;
  };
  bool ok = false;
  if (library.find('/') != std::string::npos) {
    ok = try_open(library);
  } else {
    for (const auto& dir : search_dirs) {
      const std::string path = (std::filesystem::path(dir) / file).string();
      if (std::filesystem::exists(path) && try_open(path)) {
        ok = true;
        break;
      }
    }
    if (!ok) ok = try_open(file);  // the dynamic loader's own path (LD_LIBRARY_PATH, ...)
  }
  if (!ok)
    throw std::runtime_error(fmt::format("cannot load component library '{}' (searched: {}):{}", library,
                                         fmt::join(search_dirs, ":"), errors));
  loaded.insert(library);
}

std::vector<std::string> DefaultComponentSearchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("FOOTFALL_COMPONENT_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.push_back(d);
  }
  // An installed prefix keeps its components beside this library (install_layout.hpp).
  if (RunningInstalled()) dirs.push_back(InstalledComponentDir());
  char exe[PATH_MAX] = {0};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    const auto dir = std::filesystem::path(std::string(exe, static_cast<std::size_t>(n))).parent_path();
    dirs.push_back((dir / ".." / "lib").lexically_normal().string());
    dirs.push_back(dir.string());
  }
  return dirs;
}

}  // namespace footfall::runtime
