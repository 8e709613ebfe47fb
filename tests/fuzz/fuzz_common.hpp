// What the fuzz targets share: a plugin registry loaded once (the main build's plugins, so that a
// pipeline's node parameters are validated against the real schemas), YAML text parsed as the
// loaders parse a file, and a scratch file for loaders that read by path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

#include "framework/config/yaml_file.hpp"
#include "framework/core/log.hpp"
#include "framework/plugin_host/plugin_registry.hpp"

namespace hanav::fuzz {

inline framework::PluginRegistry& registry() {
  static framework::PluginRegistry* r = [] {
    framework::log::set_level(LogLevel::kError);
    auto* reg = new framework::PluginRegistry;  // lives for the process (plugins stay loaded)
    framework::PluginSearchPath path;
    const char* env = std::getenv("HANAV_FUZZ_PLUGIN_DIR");
    path.entries.emplace_back(env != nullptr ? env : HANAV_FUZZ_PLUGIN_DIR);
    (void)reg->load_search_path(path);
    return reg;
  }();
  return *r;
}

// The input as a YAML file named `name` (as load_yaml_file would give it); nullopt for what the
// loader refuses before validation (a syntax error, not a map).
inline std::optional<framework::YamlFile> yaml(const std::uint8_t* data, std::size_t size, const char* name) {
  try {
    framework::YamlFile file{std::filesystem::path(name), YAML::Load(std::string(reinterpret_cast<const char*>(data), size)), {}};
    if (!file.root.IsMap()) return std::nullopt;
    return file;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

// A file of this process in the temporary folder holding `text`; its path.
inline std::filesystem::path scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("hanav_fuzz_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  return p;
}

}  // namespace hanav::fuzz
