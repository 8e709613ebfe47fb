// Loading YAML configuration files with source locations, and `--set key.path=value` overrides.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/diagnostics.hpp"

namespace hanav::framework {

struct YamlFile {
  std::filesystem::path path;  // as given
  YAML::Node root;
  std::vector<std::pair<std::string, std::string>> overridden;  // key path, "--set k=v" (applied overrides)
};

// The largest pipeline or scenario file accepted (the shipped ones are a few kB).
inline constexpr std::uintmax_t kMaxYamlFileBytes = 16u << 20;

// Parses `path`. On a missing file, a directory or special file, a file larger than
// kMaxYamlFileBytes, an empty file, a read error or a syntax error, returns nullopt and adds a
// diagnostic with the file (and the line and column of a syntax error).
std::optional<YamlFile> load_yaml_file(const std::filesystem::path& path, Diagnostics& diagnostics);

// Location of `node` in `file` (line/column 1-based; 0 for nodes without a mark, e.g. --set values).
SourceLocation location_of(const YamlFile& file, const YAML::Node& node);

// One `--set key.path=value` override; list indices are numbers (`terms.0.weight=2`).
struct Override {
  std::string key;    // dotted path
  std::string value;  // parsed as a YAML scalar / flow value
  std::string origin = "--set";  // what messages name: "--set", "--variant NAME"
};
// Parses "a.b=c"; false (and a diagnostic) when there is no '=' or the key is empty.
bool parse_override(const std::string& text, Override& out, Diagnostics& diagnostics);
// Applies overrides in order. Missing map keys are created (validation then rejects unknown keys);
// indexing past the end of a list or into a scalar is an error naming the override.
void apply_overrides(YamlFile& file, const std::vector<Override>& overrides, Diagnostics& diagnostics);

// load_yaml_file then apply_overrides; nullopt when either added a problem.
std::optional<YamlFile> load_yaml_with_overrides(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                                 Diagnostics& diagnostics);

// "map", "sequence", "scalar", "null" for messages.
const char* yaml_type_name(const YAML::Node& node);

}  // namespace hanav::framework
