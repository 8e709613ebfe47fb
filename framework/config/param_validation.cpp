#include "framework/config/param_validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace hanav::framework {

void ValidationContext::error(const YAML::Node& at, const std::string& key, const std::string& message) const {
  // Values that came from --set have no place in the file: name the override instead.
  for (auto it = file->overridden.rbegin(); it != file->overridden.rend(); ++it) {
    const std::string& k = it->first;
    if (key == k || (key.size() > k.size() && key.compare(0, k.size(), k) == 0 && key[k.size()] == '.')) {
      diagnostics->add({it->second + " (applied to " + file->path.string() + ")", 0, 0}, key, message);
      return;
    }
  }
  const SourceLocation where = location_of(*file, at);
  // A block with no place in the file that an override reaches into (`--set nodes.foo.bar=1`
  // makes the node `foo`): the first override that made it is named. The error's key may be the
  // block's or one of its missing children's (`nodes.foo.plugin`): the nearest enclosing block an
  // override reaches into is the one.
  if (where.line == 0) {
    for (std::string block = key; !block.empty();) {
      for (const auto& [k, origin] : file->overridden) {
        if (k.size() > block.size() && k.compare(0, block.size(), block) == 0 && k[block.size()] == '.') {
          diagnostics->add({origin + " (applied to " + file->path.string() + ", which made '" + block + "')", 0, 0}, key,
                           message);
          return;
        }
      }
      const auto dot = block.rfind('.');
      block = dot == std::string::npos ? std::string() : block.substr(0, dot);
    }
  }
  diagnostics->add(where, key, message);
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string format_param_value(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmt::format("{}", d); }
    std::string operator()(const std::string& s) const { return fmt::format("\"{}\"", s); }
    std::string operator()(const std::vector<double>& v) const { return fmt::format("[{}]", fmt::join(v, ", ")); }
    std::string operator()(const std::vector<std::string>& v) const {
      return fmt::format("[{}]", fmt::join(v, ", "));
    }
  };
  return std::visit(Visitor{}, value);
}

namespace {

std::optional<double> as_real(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::string describe_range(const ParamSpec& spec) {
  if (spec.min && spec.max) return fmt::format("[{}, {}]", *spec.min, *spec.max);
  if (spec.min) return fmt::format(">= {}", *spec.min);
  if (spec.max) return fmt::format("<= {}", *spec.max);
  return "any";
}

bool in_range(const ParamSpec& spec, double v) {
  return (!spec.min || v >= *spec.min) && (!spec.max || v <= *spec.max);
}

std::optional<ParamValue> convert(const YAML::Node& node, const ParamSpec& spec, const std::string& key,
                                  const std::string& owner, const ValidationContext& ctx) {
  const auto type_error = [&](const char* expected) {
    ctx.error(node, key, fmt::format("{}: parameter '{}' must be {}, got {} '{}'", owner, spec.name, expected,
                                     yaml_type_name(node), node.IsScalar() ? node.Scalar() : std::string("...")));
    return std::nullopt;
  };
  switch (spec.type) {
    case ParamType::kBool: {
      if (!node.IsScalar()) return type_error("true or false");
      const std::string& s = node.Scalar();
      if (s == "true" || s == "True" || s == "TRUE") return ParamValue(true);
      if (s == "false" || s == "False" || s == "FALSE") return ParamValue(false);
      return type_error("true or false");
    }
    case ParamType::kInt: {
      if (!node.IsScalar()) return type_error("an integer");
      try {
        const auto v = node.as<std::int64_t>();
        if (!in_range(spec, static_cast<double>(v))) {
          ctx.error(node, key, fmt::format("{}: parameter '{}' = {} is out of range {}", owner, spec.name, v,
                                           describe_range(spec)));
          return std::nullopt;
        }
        return ParamValue(v);
      } catch (const YAML::Exception&) {
        return type_error("an integer");
      }
    }
    case ParamType::kReal: {
      const auto v = as_real(node);
      if (!v || !std::isfinite(*v)) return type_error("a finite number");
      if (!in_range(spec, *v)) {
        ctx.error(node, key, fmt::format("{}: parameter '{}' = {} is out of range {}", owner, spec.name, *v,
                                         describe_range(spec)));
        return std::nullopt;
      }
      return ParamValue(*v);
    }
    case ParamType::kString:
    case ParamType::kPath: {
      if (!node.IsScalar()) return type_error("a string");
      std::string s = node.Scalar();
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        ctx.error(node, key, fmt::format("{}: parameter '{}' = '{}' is not one of: {}", owner, spec.name, s,
                                         fmt::join(spec.choices, ", ")));
        return std::nullopt;
      }
      if (spec.type == ParamType::kPath && !s.empty()) {
        std::filesystem::path p(s);
        if (p.is_relative()) p = std::filesystem::absolute(ctx.file->path).parent_path() / p;
        s = p.lexically_normal().string();
      }
      return ParamValue(std::move(s));
    }
    case ParamType::kRealList: {
      if (!node.IsSequence()) return type_error("a list of numbers");
      std::vector<double> out;
      for (const auto& item : node) {
        const auto v = as_real(item);
        if (!v || !std::isfinite(*v)) return type_error("a list of finite numbers");
        if (!in_range(spec, *v)) {
          ctx.error(item, key, fmt::format("{}: an element of parameter '{}' = {} is out of range {}", owner,
                                           spec.name, *v, describe_range(spec)));
          return std::nullopt;
        }
        out.push_back(*v);
      }
      return ParamValue(std::move(out));
    }
    case ParamType::kStringList: {
      if (!node.IsSequence()) return type_error("a list of strings");
      std::vector<std::string> out;
      for (const auto& item : node) {
        if (!item.IsScalar()) return type_error("a list of strings");
        out.push_back(item.Scalar());
      }
      return ParamValue(std::move(out));
    }
  }
  return std::nullopt;
}

}  // namespace

Params validate_params(const YAML::Node& block, const YAML::Node& anchor, const ParamSchema& schema, const std::string& key_prefix,
                       const std::string& owner, const ValidationContext& context) {
  Params params;
  const bool present = block.IsDefined() && !block.IsNull();
  if (present && !block.IsMap()) {
    context.error(block, key_prefix, fmt::format("{}: parameters must be a map, got a {}", owner, yaml_type_name(block)));
  }
  if (present && block.IsMap()) {
    for (const auto& item : block) {
      const std::string name = item.first.Scalar();
      const std::string key = join_key(key_prefix, name);
      const ParamSpec* spec = schema.find(name);
      if (spec == nullptr) {
        std::vector<std::string> known;
        for (const auto& s : schema.specs()) known.push_back(s.name);
        context.error(item.first, key,
                      fmt::format("{}: unknown parameter '{}'{}", owner, name,
                                  known.empty() ? std::string(" (it takes no parameters)")
                                                : fmt::format(" (known: {})", fmt::join(known, ", "))));
        continue;
      }
      if (auto value = convert(item.second, *spec, key, owner, context)) params.set(name, std::move(*value));
    }
  }
  for (const auto& spec : schema.specs()) {
    if (params.has(spec.name)) continue;
    if (spec.default_value) {
      ParamValue value = *spec.default_value;
      if (spec.type == ParamType::kPath) {
        auto& s = std::get<std::string>(value);
        if (!s.empty() && std::filesystem::path(s).is_relative()) {
          s = (std::filesystem::absolute(context.file->path).parent_path() / s).lexically_normal().string();
        }
      }
      params.set(spec.name, std::move(value));
    } else if (!(present && block.IsMap() && block[spec.name])) {
      context.error(present ? block : anchor, join_key(key_prefix, spec.name),
                    fmt::format("{}: missing required parameter '{}' ({})", owner, spec.name, to_string(spec.type)));
    }
  }
  return params;
}

Status default_params(const ParamSchema& schema, Params& out) {
  out = Params();
  for (const auto& spec : schema.specs()) {
    if (!spec.default_value) return Status::invalid(fmt::format("parameter '{}' is required and has no default", spec.name));
    out.set(spec.name, *spec.default_value);
  }
  return Status::ok();
}

bool check_keys(const YAML::Node& map, std::initializer_list<KeyRule> rules, const std::string& key_prefix,
                const std::string& what, const ValidationContext& context) {
  if (!map.IsMap()) {
    context.error(map, key_prefix, fmt::format("{} must be a map, got a {}", what, yaml_type_name(map)));
    return false;
  }
  for (const auto& item : map) {
    const std::string name = item.first.Scalar();
    const bool known = std::any_of(rules.begin(), rules.end(), [&](const KeyRule& r) { return r.name == name; });
    if (!known) {
      std::vector<std::string> names;
      for (const auto& r : rules) names.emplace_back(r.name);
      context.error(item.first, join_key(key_prefix, name),
                    fmt::format("unknown key '{}' in {} (allowed: {})", name, what, fmt::join(names, ", ")));
    }
  }
  for (const auto& r : rules) {
    if (r.required && !map[std::string(r.name)]) {
      context.error(map, join_key(key_prefix, std::string(r.name)),
                    fmt::format("{} is missing the required key '{}'", what, r.name));
    }
  }
  return true;
}

}  // namespace hanav::framework
