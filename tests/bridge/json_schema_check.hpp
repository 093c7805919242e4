// A small JSON Schema check for the bridge's SceneUpdate tests (test_scene_update,
// test_robot_scene): every message is checked against the schema the channel carries.
#pragma once

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

namespace footfall::test {

using nlohmann::json;

// A small JSON Schema check: "type" (object, array, string, number, integer, boolean),
// "required", "properties", "items", "enum". Enough for the schema the bridge writes;
// returns "" or where the value breaks it.
inline std::string Check(const json& schema, const json& v, const std::string& at = "$") {
  if (schema.contains("type")) {
    const std::string t = schema["type"];
    const bool ok = (t == "object" && v.is_object()) || (t == "array" && v.is_array()) || (t == "string" && v.is_string()) ||
                    (t == "number" && v.is_number()) || (t == "integer" && v.is_number_integer()) ||
                    (t == "boolean" && v.is_boolean());
    if (!ok) return at + ": not " + t;
  }
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), v) == schema["enum"].end())
    return at + ": not one of " + schema["enum"].dump();
  if (schema.contains("minimum") && v.is_number() && v.get<double>() < schema["minimum"].get<double>()) return at + ": below minimum";
  if (schema.contains("required"))
    for (const auto& r : schema["required"])
      if (!v.contains(r.get<std::string>())) return at + ": no " + r.get<std::string>();
  if (schema.contains("properties") && v.is_object())
    for (const auto& [k, s] : schema["properties"].items())
      if (v.contains(k))
        if (auto e = Check(s, v[k], at + "." + k); !e.empty()) return e;
  if (schema.contains("items") && v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i)
      if (auto e = Check(schema["items"], v[i], at + "[" + std::to_string(i) + "]"); !e.empty()) return e;
  return "";
}

}  // namespace footfall::test
