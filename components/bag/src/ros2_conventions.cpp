#include "footfall/bag/ros2_conventions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace footfall::bag {

namespace {

std::vector<std::string> Split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t next = s.find(sep, at);
    out.push_back(s.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) return out;
    at = next + sep.size();
  }
}

std::string Join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

// The rosidl DDS mapping's parts without "dds_" and the trailing '_': {pkg, msg, Name}.
std::vector<std::string> RosParts(const std::string& dds_type) {
  std::string t = dds_type.rfind("::", 0) == 0 ? dds_type.substr(2) : dds_type;
  auto parts = Split(t, "::");
  if (parts.size() == 4 && parts[2] == "dds_" && parts[3].size() > 1 && parts[3].back() == '_') {
    parts.erase(parts.begin() + 2);
    parts[2].pop_back();
  }
  return parts;
}

// Resolves a struct name as written inside `scope` ("a::b::"), as IDL does: the name
// itself (fully qualified), then inside each enclosing scope from the innermost out.
std::string Resolve(const runtime::IdlSchema& schema, const runtime::IdlType& t) {
  std::string name = t.struct_name.rfind("::", 0) == 0 ? t.struct_name.substr(2) : t.struct_name;
  if (schema.Has(name)) return name;
  std::string scope = t.primitive;  // the parser keeps the scope a name was written in here
  while (!scope.empty()) {
    if (schema.Has(scope + name)) return scope + name;
    scope.resize(scope.size() - 2);
    const auto cut = scope.rfind("::");
    scope.resize(cut == std::string::npos ? 0 : cut + 2);
  }
  throw runtime::IdlError("unknown type '" + t.struct_name + "' (its IDL is not in the schema)");
}

std::string TypeText(const runtime::IdlSchema& schema, const runtime::IdlType& t) {
  using K = runtime::IdlType::Kind;
  switch (t.kind) {
    case K::kPrimitive: return t.primitive;
    case K::kString: return t.bound ? fmt::format("string<{}>", t.bound) : "string";
    case K::kSequence:
      return t.bound ? fmt::format("sequence<{}, {}>", TypeText(schema, *t.element), t.bound)
                     : fmt::format("sequence<{}>", TypeText(schema, *t.element));
    case K::kArray: return TypeText(schema, *t.element);  // dimensions follow the member name
    case K::kStruct: return Join(RosParts(Resolve(schema, t)), "::");
  }
  return "";
}

// The structs `t` refers to, directly or through sequences and arrays.
void Uses(const runtime::IdlSchema& schema, const runtime::IdlType& t, std::vector<std::string>* out) {
  using K = runtime::IdlType::Kind;
  if (t.kind == K::kStruct) out->push_back(Resolve(schema, t));
  else if ((t.kind == K::kSequence || t.kind == K::kArray) && t.element) Uses(schema, *t.element, out);
}

}  // namespace

std::string RosTypeName(const std::string& dds_type) { return Join(RosParts(dds_type), "/"); }

std::string DdsTypeName(const std::string& ros_type) {
  const auto parts = Split(ros_type, "/");
  if (parts.size() != 3 || parts[0].empty() || parts[1].empty() || parts[2].empty())
    throw std::invalid_argument(fmt::format("'{}' is not a ROS 2 type name (pkg/msg/Name)", ros_type));
  return fmt::format("{}::{}::dds_::{}_", parts[0], parts[1], parts[2]);
}

std::string Ros2IdlSchema(const runtime::IdlSchema& schema, const std::string& dds_type) {
  // The type first, then what it uses, each once, depth first.
  std::vector<std::string> order;
  std::set<std::string> seen;
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    if (!seen.insert(name).second) return;
    order.push_back(name);
    for (const auto& m : schema.Get(name).members) {
      std::vector<std::string> used;
      Uses(schema, m.type, &used);
      for (const auto& u : used) visit(u);
    }
  };
  visit(dds_type.rfind("::", 0) == 0 ? dds_type.substr(2) : dds_type);

  std::ostringstream out;
  for (const auto& name : order) {
    const auto& st = schema.Get(name);
    const auto parts = RosParts(name);
    out << std::string(80, '=') << "\nIDL: " << Join(parts, "/") << "\n";
    std::set<std::string> includes;
    for (const auto& m : st.members) {
      std::vector<std::string> used;
      Uses(schema, m.type, &used);
      for (const auto& u : used) includes.insert(Join(RosParts(u), "/"));
    }
    for (const auto& inc : includes) out << "#include \"" << inc << ".idl\"\n";
    std::string indent;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      out << indent << "module " << parts[i] << " {\n";
      indent += "  ";
    }
    out << indent << "struct " << parts.back() << " {\n";
    for (const auto& m : st.members) {
      out << indent << "  " << TypeText(schema, m.type) << " " << m.name;
      if (m.type.kind == runtime::IdlType::Kind::kArray)
        for (auto d : m.type.dims) out << "[" << d << "]";
      out << ";\n";
    }
    out << indent << "};\n";
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      indent.resize(indent.size() - 2);
      out << indent << "};\n";
    }
  }
  return out.str();
}

std::string OfferedQosYaml(const std::vector<OfferedQos>& publishers) {
  std::string out;
  for (const auto& q : publishers) {
    // The layout of rosbag2's recorder (string enums, as the MCAP registry's ros2 profile
    // describes); deadline, lifespan and lease are "infinite" as Footfall sets none.
    out += fmt::format(
        "- history: keep_last\n  depth: {}\n  reliability: {}\n  durability: {}\n"
        "  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
        "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
        "  liveliness: automatic\n"
        "  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n"
        "  avoid_ros_namespace_conventions: false\n",
        q.depth, q.reliable ? "reliable" : "best_effort", q.transient_local ? "transient_local" : "volatile");
  }
  return out;
}

OfferedQos PlaybackQos(const std::string& yaml) {
  OfferedQos q;
  int profiles = 0, reliable = 0, transient = 0;
  std::istringstream in(yaml);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    key.erase(0, key.find_first_not_of(" -"));
    value.erase(0, value.find_first_not_of(' '));
    if (line.rfind("- ", 0) == 0) ++profiles;
    // rosbag2 of Humble writes the enums as numbers (1 = reliable, 1 = transient_local).
    if (key == "reliability") reliable += value == "reliable" || value == "1";
    if (key == "durability") transient += value == "transient_local" || value == "1";
    if (key == "depth") q.depth = std::max(q.depth, std::atoi(value.c_str()));
  }
  q.reliable = profiles == 0 || reliable == profiles;
  q.transient_local = profiles > 0 && transient == profiles;
  return q;
}

}  // namespace footfall::bag
