#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/install_layout.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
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

namespace {
// Every Register call, duplicates included: a library whose loading adds none has no
// FOOTFALL_REGISTER_COMPONENT in it (LoadComponentLibrary says so).
std::atomic<long> g_register_calls{0};
}  // namespace

bool ComponentRegistry::Register(const std::string& plugin, ComponentFactory factory) {
  ++g_register_calls;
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
  std::string errors, opened;
  auto try_open = [&](const std::string& path) {
    // Linked into the program already (footfall-scenario links the sim components): its
    // registrations ran before main, so this load adds none and that is fine.
    const bool resident = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD) != nullptr;
    const long calls = g_register_calls;
    if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      (void)handle;  // kept loaded for the life of the process: its factories live there
      if (!resident && g_register_calls == calls)
        throw std::runtime_error(fmt::format(
            "component library '{}' ({}) loaded but registered no component: put "
            "FOOTFALL_REGISTER_COMPONENT(your_ns::YourClass) at the end of the component's .cpp, and that .cpp "
            "into the library",
            library, path));
      opened = path;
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
  if (!ok) {
    const char* env = std::getenv("FOOTFALL_COMPONENT_PATH");
    throw std::runtime_error(fmt::format(
        "cannot load component library '{}': {} searched {} (FOOTFALL_COMPONENT_PATH {}, then the installed and the "
        "build tree's component folders), then the dynamic loader's path; add the folder holding {} to "
        "FOOTFALL_COMPONENT_PATH (colon separated), or give pkg as a path:{}",
        library, file, search_dirs.empty() ? "no folders" : fmt::format("{}", fmt::join(search_dirs, ", ")),
        env ? fmt::format("is '{}'", env) : std::string("is not set"), file, errors));
  }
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
