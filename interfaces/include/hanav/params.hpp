// Parameter schemas and validated parameter values.
//
// What it is for: every plugin declares its parameters (name, type, default, unit, range, one-line
// doc). The host validates each YAML block against that schema *before* building anything
// (unknown keys, wrong types and out-of-range values are errors with file:line:col), fills in
// defaults, resolves `kPath` values relative to the file they came from, and hands the plugin a
// `Params` whose every key exists with the declared type.
//
//   ParamSchema schema;
//   schema.add(ParamSpec::real("inflation_radius", 0.55).unit("m").range(0.0, 50.0)
//                  .doc("distance from lethal cells over which cost decays"));
//
// A spec without a default is required.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hanav {

enum class ParamType : std::uint8_t { kBool, kInt, kReal, kString, kPath, kRealList, kStringList };

constexpr const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kReal: return "real";
    case ParamType::kString: return "string";
    case ParamType::kPath: return "path";
    case ParamType::kRealList: return "real_list";
    case ParamType::kStringList: return "string_list";
  }
  return "unknown";
}

using ParamValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kReal;
  std::optional<ParamValue> default_value;  // empty: required
  std::string units;                        // "m", "s", "rad/s", ... ("" when dimensionless)
  std::optional<double> min;                // inclusive; for kInt, kReal and each kRealList element
  std::optional<double> max;
  std::vector<std::string> choices;         // for kString: the allowed values (empty: any)
  std::string description;

  static ParamSpec boolean(std::string n, bool d) { return make(std::move(n), ParamType::kBool, d); }
  static ParamSpec integer(std::string n, std::int64_t d) { return make(std::move(n), ParamType::kInt, d); }
  static ParamSpec real(std::string n, double d) { return make(std::move(n), ParamType::kReal, d); }
  static ParamSpec string(std::string n, std::string d) {
    return make(std::move(n), ParamType::kString, std::move(d));
  }
  static ParamSpec path(std::string n, std::string d) { return make(std::move(n), ParamType::kPath, std::move(d)); }
  static ParamSpec real_list(std::string n, std::vector<double> d) {
    return make(std::move(n), ParamType::kRealList, std::move(d));
  }
  static ParamSpec string_list(std::string n, std::vector<std::string> d) {
    return make(std::move(n), ParamType::kStringList, std::move(d));
  }
  // A required parameter (no default).
  static ParamSpec required(std::string n, ParamType t) {
    ParamSpec s;
    s.name = std::move(n);
    s.type = t;
    return s;
  }

  ParamSpec unit(std::string u) const { ParamSpec s = *this; s.units = std::move(u); return s; }
  ParamSpec range(double lo, double hi) const { ParamSpec s = *this; s.min = lo; s.max = hi; return s; }
  ParamSpec at_least(double lo) const { ParamSpec s = *this; s.min = lo; return s; }
  ParamSpec one_of(std::vector<std::string> c) const { ParamSpec s = *this; s.choices = std::move(c); return s; }
  ParamSpec doc(std::string d) const { ParamSpec s = *this; s.description = std::move(d); return s; }

 private:
  static ParamSpec make(std::string n, ParamType t, ParamValue d) {
    ParamSpec s;
    s.name = std::move(n);
    s.type = t;
    s.default_value = std::move(d);
    return s;
  }
};

class ParamSchema {
 public:
  ParamSchema() = default;
  ParamSchema(std::initializer_list<ParamSpec> specs) : specs_(specs) {}
  ParamSchema& add(ParamSpec spec) {
    specs_.push_back(std::move(spec));
    return *this;
  }
  [[nodiscard]] const ParamSpec* find(const std::string& name) const {
    for (const auto& s : specs_)
      if (s.name == name) return &s;
    return nullptr;
  }
  [[nodiscard]] const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  std::vector<ParamSpec> specs_;
};

// Validated values: every key of the schema is present with its declared type (kInt as
// std::int64_t, kReal as double, kPath as an absolute std::string).
class Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0; }

  [[nodiscard]] bool boolean(const std::string& name) const { return get<bool>(name); }
  [[nodiscard]] std::int64_t integer(const std::string& name) const { return get<std::int64_t>(name); }
  [[nodiscard]] double real(const std::string& name) const { return get<double>(name); }
  [[nodiscard]] const std::string& string(const std::string& name) const { return get<std::string>(name); }
  [[nodiscard]] const std::vector<double>& real_list(const std::string& name) const {
    return get<std::vector<double>>(name);
  }
  [[nodiscard]] const std::vector<std::string>& string_list(const std::string& name) const {
    return get<std::vector<std::string>>(name);
  }
  [[nodiscard]] const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  // Asking for a key the schema does not declare, or with another type, is a broken internal
  // assumption of the plugin (error tier 1): abort with a message rather than guess.
  template <class T>
  const T& get(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end() || !std::holds_alternative<T>(it->second)) {
      std::fprintf(stderr, "hanav: parameter '%s' requested with a type or name its schema does not declare\n",
                   name.c_str());
      std::abort();
    }
    return std::get<T>(it->second);
  }
  std::map<std::string, ParamValue> values_;
};

}  // namespace hanav
