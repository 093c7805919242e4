#include "footfall/runtime/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace footfall::runtime {

namespace {

template <class T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, bool>) return "bool";
  if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) return "int";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::string>) return "string";
  if constexpr (std::is_same_v<T, std::vector<double>>) return "double list";
  if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) return "int list";
  if constexpr (std::is_same_v<T, std::vector<std::string>>) return "string list";
  return "?";
}

// Converts a stored value to T; false if the types do not fit.
template <class T>
bool Convert(const ParameterValue& v, T* out) {
  if constexpr (std::is_same_v<T, double>) {
    if (auto d = std::get_if<double>(&v)) return *out = *d, true;
    if (auto i = std::get_if<std::int64_t>(&v)) return *out = static_cast<double>(*i), true;
    return false;
  } else if constexpr (std::is_same_v<T, int>) {
    auto i = std::get_if<std::int64_t>(&v);
    if (!i || *i < INT32_MIN || *i > INT32_MAX) return false;
    *out = static_cast<int>(*i);
    return true;
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    if (auto d = std::get_if<std::vector<double>>(&v)) return *out = *d, true;
    if (auto i = std::get_if<std::vector<std::int64_t>>(&v)) {
      out->assign(i->begin(), i->end());
      return true;
    }
    return false;
  } else {
    if (auto x = std::get_if<T>(&v)) return *out = *x, true;
    return false;
  }
}

template <class T>
std::string Show(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) return "'" + v + "'";
  else if constexpr (std::is_arithmetic_v<T>) return fmt::format("{}", v);
  else return fmt::format("[{}]", fmt::join(v, ", "));
}

// The stored form of a T (ints are kept as 64-bit).
template <class T>
ParameterValue ToValue(const T& v) {
  if constexpr (std::is_same_v<T, int>) return static_cast<std::int64_t>(v);
  else return v;
}

}  // namespace

const char* ToString(ParameterOrigin origin) {
  switch (origin) {
    case ParameterOrigin::kDefault: return "default";
    case ParameterOrigin::kConfig: return "config";
    case ParameterOrigin::kArgument: return "arg";
    case ParameterOrigin::kProgram: return "program";
  }
  return "?";
}

std::string ParameterTypeName(const ParameterValue& v) {
  return std::visit([](const auto& x) { return std::string(TypeName<std::decay_t<decltype(x)>>()); }, v);
}

void ParameterSet::Set(const std::string& name, ParameterValue value, std::string where, ParameterOrigin origin) {
  values_[name] = Entry{std::move(value), std::move(where), origin, false};
}

template <class T>
T ParameterSet::Get(const std::string& component, const std::string& name, const T& default_value,
                    const ParameterDescriptor& d) const {
  T value = default_value;
  std::string where = "default";
  ParameterOrigin origin = ParameterOrigin::kDefault;
  auto it = values_.find(name);
  if (it != values_.end()) {
    it->second.used = true;
    where = it->second.where;
    origin = it->second.origin;
    if (!Convert(it->second.value, &value))
      throw ParameterError(fmt::format("{}: component '{}': parameter '{}' must be {}, got {}{}",
                                       where, component, name, TypeName<T>(),
                                       ParameterTypeName(it->second.value),
                                       d.description.empty() ? "" : " (" + d.description + ")"));
  }
  auto check = [&](double x) {
    if (std::isnan(x) || (d.min && x < *d.min) || (d.max && x > *d.max))
      throw ParameterError(fmt::format(
          "{}: component '{}': parameter '{}' = {} is outside [{}, {}]{}", where, component, name,
          Show(value), d.min ? fmt::format("{}", *d.min) : "-inf",
          d.max ? fmt::format("{}", *d.max) : "inf",
          d.description.empty() ? "" : " (" + d.description + ")"));
  };
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    check(static_cast<double>(value));
  } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                       std::is_same_v<T, std::vector<std::int64_t>>) {
    for (auto x : value) check(static_cast<double>(x));
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!d.choices.empty() &&
        std::find(d.choices.begin(), d.choices.end(), value) == d.choices.end())
      throw ParameterError(fmt::format("{}: component '{}': parameter '{}' = '{}' is not one of: {}",
                                       where, component, name, value, fmt::join(d.choices, ", ")));
  }
  DeclaredParameter record{name, ToValue(value), ToValue(default_value), origin,
                           origin == ParameterOrigin::kDefault ? "" : where, d};
  auto same = std::find_if(declared_.begin(), declared_.end(), [&](const auto& p) { return p.name == name; });
  if (same != declared_.end()) *same = std::move(record);
  else declared_.push_back(std::move(record));
  return value;
}

std::vector<std::pair<std::string, std::string>> ParameterSet::Unused() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, e] : values_)
    if (!e.used) out.emplace_back(name, e.where);
  return out;
}

std::vector<std::string> ParameterSet::Names() const {
  std::vector<std::string> out;
  for (const auto& [name, e] : values_) out.push_back(name);
  return out;
}

template bool ParameterSet::Get(const std::string&, const std::string&, const bool&, const ParameterDescriptor&) const;
template int ParameterSet::Get(const std::string&, const std::string&, const int&, const ParameterDescriptor&) const;
template std::int64_t ParameterSet::Get(const std::string&, const std::string&, const std::int64_t&, const ParameterDescriptor&) const;
template double ParameterSet::Get(const std::string&, const std::string&, const double&, const ParameterDescriptor&) const;
template std::string ParameterSet::Get(const std::string&, const std::string&, const std::string&, const ParameterDescriptor&) const;
template std::vector<double> ParameterSet::Get(const std::string&, const std::string&, const std::vector<double>&, const ParameterDescriptor&) const;
template std::vector<std::int64_t> ParameterSet::Get(const std::string&, const std::string&, const std::vector<std::int64_t>&, const ParameterDescriptor&) const;
template std::vector<std::string> ParameterSet::Get(const std::string&, const std::string&, const std::vector<std::string>&, const ParameterDescriptor&) const;

}  // namespace footfall::runtime
