// The effective parameters of a built graph, for `footfall run --print-params` /
// `--dump-params` and `footfall scenario`: what each component actually runs with and
// where each value came from.
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "footfall/runtime/container.hpp"

namespace footfall::runtime {

namespace {

// JSON has no infinity or NaN: those doubles are written as the strings ".inf", "-.inf",
// ".nan" (YAML's spelling, so the value can be pasted back into a launch config).
nlohmann::ordered_json Number(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  return d;
}

nlohmann::ordered_json ToJson(const ParameterValue& v) {
  return std::visit(
      [](const auto& x) -> nlohmann::ordered_json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) {
          return Number(x);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          nlohmann::ordered_json a = nlohmann::ordered_json::array();
          for (double d : x) a.push_back(Number(d));
          return a;
        } else {
          return x;
        }
      },
      v);
}

std::string DoubleText(double d) {
  if (std::isnan(d)) return ".nan";
  if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", d);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // stays a double if pasted back
  return s;
}

// As a launch config would write the value.
std::string ToText(const ParameterValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, double>) return DoubleText(x);
        else if constexpr (std::is_same_v<T, std::string>) return x.empty() ? "''" : x;
        else {
          std::vector<std::string> items;
          for (const auto& e : x) {
            if constexpr (std::is_same_v<std::decay_t<decltype(e)>, double>) items.push_back(DoubleText(e));
            else items.push_back(fmt::format("{}", e));
          }
          return fmt::format("[{}]", fmt::join(items, ", "));
        }
      },
      v);
}

}  // namespace

std::string EffectiveParametersJson(const Graph& graph) {
  nlohmann::ordered_json j;
  j["file"] = graph.file();
  j["args"] = nlohmann::ordered_json::array();
  for (const auto& a : graph.args()) {
    nlohmann::ordered_json arg{{"name", a.name}, {"value", a.value}, {"source", a.Source()}};
    if (a.default_value) arg["default"] = *a.default_value;
    if (!a.description.empty()) arg["description"] = a.description;
    j["args"].push_back(arg);
  }
  j["components"] = nlohmann::ordered_json::array();
  for (const auto& container : graph.containers()) {
    for (std::size_t i = 0; i < container->components().size(); ++i) {
      const auto& c = container->components()[i];
      nlohmann::ordered_json comp{{"container", container->name()}, {"name", c->name()}, {"plugin", container->node(i).plugin}};
      comp["parameters"] = nlohmann::ordered_json::array();
      for (const auto& p : c->parameters().Declared()) {
        nlohmann::ordered_json e{{"name", p.name},
                         {"type", ParameterTypeName(p.value)},
                         {"value", ToJson(p.value)},
                         {"default", ToJson(p.default_value)},
                         {"source", ToString(p.origin)}};
        if (!p.where.empty()) e["where"] = p.where;
        if (!p.descriptor.description.empty()) e["description"] = p.descriptor.description;
        if (p.descriptor.min) e["min"] = Number(*p.descriptor.min);
        if (p.descriptor.max) e["max"] = Number(*p.descriptor.max);
        if (!p.descriptor.choices.empty()) e["choices"] = p.descriptor.choices;
        comp["parameters"].push_back(e);
      }
      j["components"].push_back(comp);
    }
  }
  return j.dump(2);
}

std::string EffectiveParametersText(const Graph& graph) {
  std::string out;
  std::vector<std::string> args;
  for (const auto& a : graph.args()) args.push_back(fmt::format("{}:={} ({})", a.name, a.value, a.Source()));
  out += fmt::format("{}: launch arguments: {}\n", graph.file(), args.empty() ? "none declared" : fmt::format("{}", fmt::join(args, ", ")));
  for (const auto& container : graph.containers()) {
    for (std::size_t i = 0; i < container->components().size(); ++i) {
      const auto& c = container->components()[i];
      out += fmt::format("{} ({}, container {})\n", c->name(), container->node(i).plugin, container->name());
      for (const auto& p : c->parameters().Declared()) {
        std::string source = ToString(p.origin);
        if (p.origin != ParameterOrigin::kDefault) source += ": " + p.where;
        else source += " of the component";
        out += fmt::format("  {} = {}  [{}]\n", p.name, ToText(p.value), source);
      }
    }
  }
  return out;
}

}  // namespace footfall::runtime
