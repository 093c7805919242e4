// Components register by name; the container creates them from the launch config.
// Each component family builds as a shared library the container dlopens, so a user's
// own component joins a graph without rebuilding Footfall (rclcpp_components' way).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "footfall/runtime/component.hpp"

namespace footfall::runtime {

using ComponentFactory = std::function<std::unique_ptr<Component>(const ComponentOptions&)>;

class ComponentRegistry {
 public:
  static ComponentRegistry& Instance();

  /// Registers `plugin` (its fully qualified class name). A second registration of the
  /// same name is ignored and returns false.
  bool Register(const std::string& plugin, ComponentFactory factory);
  bool Has(const std::string& plugin) const;
  std::vector<std::string> Names() const;
  /// Throws std::invalid_argument if `plugin` is unknown (listing the known ones).
  std::unique_ptr<Component> Create(const std::string& plugin, const ComponentOptions& options) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, ComponentFactory> factories_;
};

/// Loads the shared library `library` ("footfall_sim_components" finds
/// libfootfall_sim_components.so) from `search_dirs` (then the dynamic loader's path);
/// its static registrations run on load. Loading twice is a no-op. Throws
/// std::runtime_error with dlerror()'s text, the directories searched and
/// FOOTFALL_COMPONENT_PATH's value, or when the library loads but registers nothing.
void LoadComponentLibrary(const std::string& library, const std::vector<std::string>& search_dirs);

/// FOOTFALL_COMPONENT_PATH (colon separated), then, installed, `<prefix>/lib/footfall/components`
/// (install_layout.hpp), then `<dir of the running executable>/../lib` and that dir itself.
std::vector<std::string> DefaultComponentSearchPath();

}  // namespace footfall::runtime

#define FOOTFALL_REGISTER_COMPONENT_IMPL2(Class, Line)                                  \
  namespace {                                                                          \
  const bool footfall_component_registered_##Line =                                    \
      ::footfall::runtime::ComponentRegistry::Instance().Register(                     \
          #Class, [](const ::footfall::runtime::ComponentOptions& options)             \
                      -> std::unique_ptr<::footfall::runtime::Component> {             \
            return std::make_unique<Class>(options);                                   \
          });                                                                          \
  }
#define FOOTFALL_REGISTER_COMPONENT_IMPL(Class, Line) FOOTFALL_REGISTER_COMPONENT_IMPL2(Class, Line)
/// Registers Class under its fully qualified name; put it at the end of the class's .cpp.
#define FOOTFALL_REGISTER_COMPONENT(Class) FOOTFALL_REGISTER_COMPONENT_IMPL(Class, __LINE__)
