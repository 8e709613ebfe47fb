#include "framework/config/yaml_file.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>

namespace hanav::framework {

std::optional<YamlFile> load_yaml_file(const std::filesystem::path& path, Diagnostics& diagnostics) {
  const SourceLocation file_location{path.string(), 0, 0};
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) {
    diagnostics.add(file_location, "", "is a directory; a YAML file is expected here");
    return std::nullopt;
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    diagnostics.add(file_location, "", "is not a regular file; a YAML file is expected here");
    return std::nullopt;
  }
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxYamlFileBytes) {
      diagnostics.add(file_location, "",
                      fmt::format("is {} bytes; a pipeline or scenario file may have at most {} bytes", size, kMaxYamlFileBytes));
      return std::nullopt;
    }
  }
  std::ifstream in(path);
  if (!in) {
    diagnostics.add(file_location, "", "cannot open file");
    return std::nullopt;
  }
  try {
    YamlFile file{path, YAML::Load(in), {}};
    if (!file.root.IsMap()) {
      const bool empty = !file.root.IsDefined() || file.root.IsNull();
      diagnostics.add(location_of(file, file.root), "",
                      empty ? "the file is empty; it must hold a YAML map at its top level (e.g. 'hanav_pipeline: 1' or "
                              "'hanav_scenario: 1' and the rest)"
                            : "the file must hold a YAML map at its top level");
      return std::nullopt;
    }
    return file;
  } catch (const YAML::Exception& e) {
    diagnostics.add({path.string(), e.mark.line + 1, e.mark.column + 1}, "", fmt::format("YAML syntax error: {}", e.msg));
    return std::nullopt;
  } catch (const std::exception& e) {  // a read error (e.g. the file vanished or is unreadable)
    diagnostics.add(file_location, "", fmt::format("cannot read file: {}", e.what()));
    return std::nullopt;
  }
}

SourceLocation location_of(const YamlFile& file, const YAML::Node& node) {
  // An absent key, or what operator[] of a missing key on a const node gives (Mark() would throw
  // YAML::InvalidNode: fuzz_scenario found it with a crowd without `region`), has no place.
  if (!node.IsDefined()) return {file.path.string(), 0, 0};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return {file.path.string(), 0, 0};
  return {file.path.string(), mark.line + 1, mark.column + 1};
}

bool parse_override(const std::string& text, Override& out, Diagnostics& diagnostics) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diagnostics.add({"--set", 0, 0}, text, "an override has the form key.path=value");
    return false;
  }
  out.key = text.substr(0, eq);
  out.value = text.substr(eq + 1);
  return true;
}

namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= key.size()) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool parse_index(const std::string& s, std::size_t& index) {
  const auto* end = s.data() + s.size();
  const auto result = std::from_chars(s.data(), end, index);
  return result.ec == std::errc() && result.ptr == end && !s.empty();
}

}  // namespace

void apply_overrides(YamlFile& file, const std::vector<Override>& overrides, Diagnostics& diagnostics) {
  for (const Override& o : overrides) {
    const SourceLocation where{o.origin + " " + o.key + "=" + o.value, 0, 0};
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      diagnostics.add(where, o.key, fmt::format("the value is not valid YAML: {}", e.msg));
      continue;
    }
    file.overridden.emplace_back(o.key, o.origin + " " + o.key + "=" + o.value);
    const std::vector<std::string> parts = split_key(o.key);
    YAML::Node current;
    current.reset(file.root);
    bool ok = true;
    for (std::size_t i = 0; i < parts.size() && ok; ++i) {
      const std::string& part = parts[i];
      const bool last = i + 1 == parts.size();
      if (part.empty()) {
        diagnostics.add(where, o.key, "empty segment in the key path");
        ok = false;
      } else if (current.IsSequence()) {
        std::size_t index = 0;
        if (!parse_index(part, index) || index >= current.size()) {
          diagnostics.add(where, o.key,
                          fmt::format("'{}' is not an index of the list (it has {} items)", part, current.size()));
          ok = false;
        } else if (last) {
          current[index] = value;
        } else {
          YAML::Node next = current[index];
          current.reset(next);
        }
      } else if (current.IsMap() || current.IsNull()) {
        if (last) {
          current[part] = value;
        } else {
          if (!current[part]) current[part] = YAML::Node(YAML::NodeType::Map);
          YAML::Node next = current[part];
          current.reset(next);
        }
      } else {
        diagnostics.add(where, o.key, fmt::format("cannot descend into '{}': it is a {}", part, yaml_type_name(current)));
        ok = false;
      }
    }
  }
}

const char* yaml_type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "map";
    case YAML::NodeType::Sequence: return "sequence";
    case YAML::NodeType::Scalar: return "scalar";
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Undefined: return "missing value";
  }
  return "unknown";
}

std::optional<YamlFile> load_yaml_with_overrides(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                                 Diagnostics& diagnostics) {
  auto file = load_yaml_file(path, diagnostics);
  if (!file) return std::nullopt;
  const std::size_t before = diagnostics.size();
  apply_overrides(*file, overrides, diagnostics);
  if (diagnostics.size() != before) return std::nullopt;
  return file;
}

}  // namespace hanav::framework
