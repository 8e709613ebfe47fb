// Test helper: a `hanav::Params` built from a plugin's `ParamSchema`, as the host would build it.
//
// What it is for: plugin unit tests construct the plugin class directly (not through the loader)
// and call `configure`. The host hands `configure` a `Params` in which every schema key exists with
// its declared type; this helper does the same from the schema's defaults plus the test's overrides,
// so a test states only what it changes:
//
//   const hanav::Params params = hanav::testing::params_from_schema(
//       InflationLayer::schema(), {{"inflation_radius", 0.3}, {"inflate_unknown", true}});
//
// Unlike the host it does not check ranges or resolve relative paths (pass absolute paths). A
// required key without an override, an override the schema does not declare, or an override of the
// wrong type is a bug in the test: the helper prints the key and aborts.
// Only <hanav/...> headers are included, so any plugin's test may use it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <utility>
#include <variant>

#include "hanav/params.hpp"

namespace hanav::testing {

using ParamOverride = std::pair<std::string, ParamValue>;

// The variant alternative that holds a value of `type` (kPath is a std::string).
inline bool holds_param_type(const ParamValue& value, ParamType type) {
  switch (type) {
    case ParamType::kBool: return std::holds_alternative<bool>(value);
    case ParamType::kInt: return std::holds_alternative<std::int64_t>(value);
    case ParamType::kReal: return std::holds_alternative<double>(value);
    case ParamType::kString:
    case ParamType::kPath: return std::holds_alternative<std::string>(value);
    case ParamType::kRealList: return std::holds_alternative<std::vector<double>>(value);
    case ParamType::kStringList: return std::holds_alternative<std::vector<std::string>>(value);
  }
  return false;
}

[[noreturn]] inline void params_from_schema_abort(const char* what, const std::string& key) {
  std::fprintf(stderr, "params_from_schema: %s (key '%s')\n", what, key.c_str());
  std::abort();
}

inline Params params_from_schema(const ParamSchema& schema, std::initializer_list<ParamOverride> overrides = {}) {
  Params params;
  for (const ParamOverride& o : overrides) {
    const ParamSpec* spec = schema.find(o.first);
    if (spec == nullptr) params_from_schema_abort("override of a key the schema does not declare", o.first);
    // An int literal for a real parameter is what a YAML author would write: widen it.
    if (spec->type == ParamType::kReal && std::holds_alternative<std::int64_t>(o.second)) {
      params.set(o.first, static_cast<double>(std::get<std::int64_t>(o.second)));
      continue;
    }
    if (!holds_param_type(o.second, spec->type)) params_from_schema_abort("override has the wrong type", o.first);
    params.set(o.first, o.second);
  }
  for (const ParamSpec& spec : schema.specs()) {
    if (params.has(spec.name)) continue;
    if (!spec.default_value) params_from_schema_abort("required parameter needs an override", spec.name);
    params.set(spec.name, *spec.default_value);
  }
  return params;
}

}  // namespace hanav::testing
