// Validation of YAML blocks: parameter blocks against a plugin's ParamSchema, and structural maps
// against their allowed keys. Problems are added to `Diagnostics`; nothing stops at the first one.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include "framework/config/yaml_file.hpp"
#include "hanav/params.hpp"
#include "hanav/status.hpp"

namespace hanav::framework {

struct ValidationContext {
  const YamlFile* file = nullptr;
  Diagnostics* diagnostics = nullptr;
  void error(const YAML::Node& at, const std::string& key, const std::string& message) const;
};

// Validates `block` (a map, or null/undefined for "no parameters") against `schema`: unknown keys,
// wrong types, out-of-range values, values not among the choices, and missing required keys are
// errors (located at `anchor`, the node that owns the block, when the block is absent). Returns the values with defaults filled in; kPath values are made absolute relative to
// the folder of the file. `key_prefix` is the dotted path of the block (for messages); `owner`
// names the plugin or node in messages ("plugin layer 'inflation'").
Params validate_params(const YAML::Node& block, const YAML::Node& anchor, const ParamSchema& schema, const std::string& key_prefix,
                       const std::string& owner, const ValidationContext& context);

struct KeyRule {
  std::string_view name;
  bool required = false;
};
// Checks that `map` is a map whose keys are among `rules`, and that required keys are present.
// Returns false when `map` is not a map at all.
bool check_keys(const YAML::Node& map, std::initializer_list<KeyRule> rules, const std::string& key_prefix,
                const std::string& what, const ValidationContext& context);

std::string join_key(const std::string& prefix, const std::string& key);

// Every parameter at its default (for plugins built from code, e.g. by `hanav bench`); fails when the
// schema has a required parameter.
Status default_params(const ParamSchema& schema, Params& out);

// Formats a parameter value for messages and listings ("0.55", "true", "[1, 2]", "\"text\"").
std::string format_param_value(const ParamValue& value);

}  // namespace hanav::framework
