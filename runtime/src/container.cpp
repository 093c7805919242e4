#include "footfall/runtime/container.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "footfall/runtime/component_registry.hpp"
#include "footfall/runtime/logger.hpp"
#include "closest_name.hpp"

namespace footfall::runtime {

namespace {

std::string Join(const std::set<std::string>& names) {
  return names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "));
}

// Refuses remaps and QoS overrides of topics `node`'s component does not use. The topics
// its code asks for are learnt by building it again without remaps or overrides in a
// private context with DDS off: that context's topic table is exactly its own.
void CheckTopicsUsed(const NodeConfig& node, const ComponentOptions& built_with, ClockType clock) {
  if (node.remappings.empty() && node.qos_overrides.empty()) return;
  ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 0;
  o.clock = clock;
  Context probe(o);
  ComponentOptions plain = built_with;
  plain.context = &probe;
  plain.remappings.clear();
  plain.qos_overrides.clear();
  ComponentRegistry::Instance().Create(node.plugin, plain).reset();
  std::set<std::string> code, resolved;
  for (const auto& t : probe.Topics()) {
    code.insert(t.name);
    auto r = node.remappings.find(t.name);
    resolved.insert(r == node.remappings.end() ? t.name : r->second);
  }
  for (const auto& [from, to] : node.remappings)
    if (!code.count(from))
      throw LaunchConfigError(fmt::format("{}: component '{}' ({}) uses no topic '{}' to remap (it uses: {})",
                                          node.remap_where.at(from), node.name, node.plugin, from, Join(code)));
  for (const auto& [topic, q] : node.qos_overrides)
    if (!resolved.count(topic))
      throw LaunchConfigError(fmt::format("{}: component '{}' ({}) uses no topic '{}' to override its QoS (it uses{}: {})",
                                          node.qos_where.at(topic), node.name, node.plugin, topic,
                                          node.remappings.empty() ? "" : ", after its remaps", Join(resolved)));
}

// One line per parameter the config sets and the component never declared, each with the
// nearest declared name and the whole list: a typo is found at a glance.
std::string UndeclaredParameters(const std::vector<std::pair<std::string, std::string>>& unused,
                                 const ParameterSet& parameters, const std::string& plugin) {
  std::vector<std::string> declared;
  for (const auto& d : parameters.Declared()) declared.push_back(d.name);
  const std::string list = declared.empty() ? "it declares none" : fmt::format("it declares: {}", fmt::join(declared, ", "));
  std::vector<std::string> lines;
  for (const auto& [pname, where] : unused) {
    const std::string near = detail::ClosestName(pname, declared);
    lines.push_back(fmt::format("{}: parameter '{}' is not declared by {}{} ({})", where, pname, plugin,
                                near.empty() ? "" : "; did you mean '" + near + "'?", list));
  }
  return fmt::format("{}", fmt::join(lines, "\n"));
}

// Turns the named loggers off while alive and restores their levels after: the checking
// pass builds every component once more, and its log lines would print twice.
class QuietLoggers {
 public:
  explicit QuietLoggers(const std::vector<std::string>& names) {
    for (const auto& n : names) {
      auto logger = GetLogger(n);
      saved_.emplace_back(logger, logger->level());
      logger->set_level(spdlog::level::off);
    }
  }
  ~QuietLoggers() {
    for (auto& [logger, level] : saved_) logger->set_level(level);
  }

 private:
  std::vector<std::pair<Logger, spdlog::level::level_enum>> saved_;
};

}  // namespace

Container::Container(Context& context, const ContainerConfig& config,
                     const std::vector<std::string>& library_dirs, bool check_topics)
    : name_(config.name) {
  for (const auto& node : config.nodes) {
    try {
      if (!node.pkg.empty()) LoadComponentLibrary(node.pkg, library_dirs);
      ComponentOptions options;
      options.context = &context;
      options.name = node.name;
      options.parameters = node.parameters;
      options.remappings = node.remappings;
      options.qos_overrides = node.qos_overrides;
      auto component = ComponentRegistry::Instance().Create(node.plugin, options);
      const auto unused = component->parameters().Unused();
      if (!unused.empty()) throw LaunchConfigError(UndeclaredParameters(unused, component->parameters(), node.plugin));
      if (check_topics) CheckTopicsUsed(node, options, context.options().clock);
      components_.push_back(std::move(component));
      nodes_.push_back(node);
    } catch (const LaunchConfigError&) {
      throw;
    } catch (const ParameterError& e) {
      throw LaunchConfigError(e.what());  // it names the file, line, component and parameter
    } catch (const std::exception& e) {
      // A remap onto a topic of another type is the remap's mistake: point at it.
      for (const auto& [from, to] : node.remappings)
        if (std::string(e.what()).rfind("topic '" + to + "' has type ", 0) == 0)
          throw LaunchConfigError(fmt::format("{}: remapping '{}' -> '{}' of component '{}' ({}): {}",
                                              node.remap_where.at(from), from, to, node.name, node.plugin, e.what()));
      throw LaunchConfigError(fmt::format("{}: container '{}', component '{}' ({}): {}", node.where,
                                          config.name, node.name, node.plugin, e.what()));
    }
  }
}

Container::~Container() {
  Stop();
  // Destroy in reverse order of creation, as the graph was built.
  while (!components_.empty()) components_.pop_back();
}

void Container::Start() {
  if (started_) return;
  started_ = true;
  for (auto& c : components_) c->OnStart();
}

void Container::Stop() {
  if (!started_) return;
  started_ = false;
  for (auto it = components_.rbegin(); it != components_.rend(); ++it) (*it)->OnStop();
}

Component* Container::Find(const std::string& name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

std::vector<std::string> Graph::DefaultLibraryDirs() { return DefaultComponentSearchPath(); }

Graph::Graph(const LaunchConfig& config, const std::string& only_container,
             std::vector<std::string> library_dirs)
    : file_(config.file), args_(config.args) {
  std::vector<const ContainerConfig*> selected;
  if (only_container.empty()) {
    for (const auto& c : config.containers) selected.push_back(&c);
  } else {
    selected.push_back(&config.Container(only_container));
  }
  ContextOptions options;
  options.enable_dds = config.dds_enabled;
  options.dds = config.dds;
  // DDS Security: the config's `security:` entry and the ROS_SECURITY_* variables, decided
  // before the first pass so that a missing key under Enforce starts nothing. Security set
  // on the config by a program is kept as it is.
  if (config.dds_enabled && !options.dds.security.enabled) {
    std::string warning;
    options.dds.security = ResolveSecurity(config.security, selected.size() == 1 ? selected[0]->name : "",
                                           SecurityEnvironment::FromProcess(), &warning);
    if (!warning.empty()) GetLogger("dds")->warn("{}", warning);
  }
  if (options.enable_dds && options.dds.security.enabled)
    GetLogger("dds")->info("DDS Security on: {}", options.dds.security.Describe());
  options.clock = config.clock;
  // Containers in one process share one executor: it gets the most threads any asks for.
  options.executor_threads = 0;
  for (const auto* c : selected) options.executor_threads = std::max(options.executor_threads, c->threads);

  // Pass 1 (see the class comment): the whole graph in a context without DDS or threads.
  {
    std::vector<std::string> names;
    for (const auto* c : selected)
      for (const auto& n : c->nodes) names.push_back(n.name);
    QuietLoggers quiet(names);
    ContextOptions check = options;
    check.enable_dds = false;
    check.executor_threads = 0;
    Context context(check);
    std::vector<std::unique_ptr<Container>> trial;
    for (const auto* c : selected)
      trial.push_back(std::make_unique<Container>(context, *c, library_dirs, /*check_topics=*/true));
    while (!trial.empty()) trial.pop_back();
  }
  // Pass 2: for real.
  context_ = std::make_unique<Context>(options);
  for (const auto* c : selected)
    containers_.push_back(std::make_unique<Container>(*context_, *c, library_dirs));
}

Graph::~Graph() {
  Stop();
  containers_.clear();
  context_.reset();
}

void Graph::Start() {
  context_->Start();
  for (auto& c : containers_) c->Start();
}

void Graph::Stop() {
  for (auto it = containers_.rbegin(); it != containers_.rend(); ++it) (*it)->Stop();
  if (context_) context_->Stop();
}

Component* Graph::Find(const std::string& component_name) const {
  for (const auto& c : containers_)
    if (auto* found = c->Find(component_name)) return found;
  return nullptr;
}

}  // namespace footfall::runtime
