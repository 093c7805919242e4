// Typed parameters from the launch config. A component declares each parameter with a
// default and a descriptor; the declaration returns the effective value or throws a
// ParameterError naming the component, the parameter, and the config file and line.
// After construction the container rejects parameters nobody declared (typos fail).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace footfall::runtime {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ParameterValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                    std::vector<std::int64_t>, std::vector<std::string>>;

struct ParameterDescriptor {
  std::string description;
  std::optional<double> min;  ///< inclusive, numbers (and each element of number lists)
  std::optional<double> max;  ///< inclusive
  std::vector<std::string> choices;  ///< strings: allowed values (empty = any)
};

/// Where a parameter's effective value came from.
enum class ParameterOrigin {
  kDefault,   ///< the component's declared default (nothing set it)
  kConfig,    ///< written in the launch config
  kArgument,  ///< the launch config, through a $(var NAME) launch argument
  kProgram,   ///< set by a program on the loaded config (e.g. `footfall scenario --param`)
};
/// "default", "config", "arg", "program".
const char* ToString(ParameterOrigin origin);

/// One declared parameter as the component saw it: what `footfall run --print-params` shows.
struct DeclaredParameter {
  std::string name;
  ParameterValue value;          ///< effective
  ParameterValue default_value;  ///< the component's own default
  ParameterOrigin origin = ParameterOrigin::kDefault;
  std::string where;             ///< the Set() location; "" for the default
  ParameterDescriptor descriptor;
};

class ParameterSet {
 public:
  /// Sets `name`; `where` says where it came from ("graph.yaml:12:9"), for errors.
  void Set(const std::string& name, ParameterValue value, std::string where = "",
           ParameterOrigin origin = ParameterOrigin::kProgram);
  bool Has(const std::string& name) const { return values_.count(name) > 0; }

  /// The value of `name` as T, or `default_value` if unset. Marks it used. Ints are
  /// accepted for doubles. Throws ParameterError for a wrong type or out-of-range value.
  template <class T>
  T Get(const std::string& component, const std::string& name, const T& default_value,
        const ParameterDescriptor& d) const;

  /// Names set but never read, with where they were set.
  std::vector<std::pair<std::string, std::string>> Unused() const;
  std::vector<std::string> Names() const;
  /// Every parameter read with Get (declared), in declaration order, with its effective
  /// value and origin. Read-only: for reports, after the component is constructed.
  std::vector<DeclaredParameter> Declared() const { return declared_; }

 private:
  struct Entry {
    ParameterValue value;
    std::string where;
    ParameterOrigin origin = ParameterOrigin::kProgram;
    mutable bool used = false;
  };
  std::map<std::string, Entry> values_;
  // Filled by Get (const: declaring reads the set); a later Get of the same name replaces.
  mutable std::vector<DeclaredParameter> declared_;
};

/// The type's name as the launch config would write it ("double", "string", ...).
std::string ParameterTypeName(const ParameterValue& v);

}  // namespace footfall::runtime
