// Robot profiles (configs/robots/<name>.yaml): footprint and limits, validated against a schema.
//
//   hanav_robot: 1
//   name: pr2
//   description: ...
//   model: {max_vel_x: 0.7, max_vel_theta: 0.6, footprint_radius: 0.34, ...}
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/config/param_validation.hpp"
#include "hanav/types.hpp"

namespace hanav::framework {

const ParamSchema& robot_model_schema();
RobotLimits robot_limits_from(const Params& params);

// Folders searched for `robots/<profile>.yaml`: next to the referring file (`../robots`, `robots`),
// HANAV_CONFIG_DIR, the source tree's configs/ and the install prefix's share/hanav/configs.
std::vector<std::filesystem::path> config_search_dirs(const std::filesystem::path& referring_file);

// Checks a robot profile file (`hanav_robot: 1`): its keys and its `model:` against
// robot_model_schema(); `label` names it in messages. The parameters, or nullopt with diagnostics.
std::optional<Params> validate_robot_profile(const YamlFile& file, const std::string& label, Diagnostics& diagnostics);

// Resolves and loads a profile by name. Adds diagnostics located at `at` when the profile is not
// found, and with the profile file's own locations for problems inside it.
std::optional<Params> load_robot_profile(const std::string& profile, const YAML::Node& at,
                                         const ValidationContext& referring, Diagnostics& diagnostics);

}  // namespace hanav::framework
