#include "framework/config/robot_profile.hpp"

#include <fmt/format.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>

#ifndef HANAV_SOURCE_CONFIG_DIR
#define HANAV_SOURCE_CONFIG_DIR ""
#endif
#ifndef HANAV_INSTALL_CONFIG_RELATIVE
#define HANAV_INSTALL_CONFIG_RELATIVE "share/hanav/configs"
#endif

namespace hanav::framework {
namespace fs = std::filesystem;

const ParamSchema& robot_model_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.add(ParamSpec::real("max_vel_x", 0.7).unit("m/s").range(0.0, 10.0).doc("maximum forward speed"));
    s.add(ParamSpec::real("max_vel_x_backwards", 0.2).unit("m/s").range(0.0, 10.0).doc("maximum backward speed"));
    s.add(ParamSpec::real("max_vel_y", 0.0).unit("m/s").range(0.0, 10.0).doc("maximum sideways speed; 0 = differential drive"));
    s.add(ParamSpec::real("max_vel_theta", 0.6).unit("rad/s").range(0.0, 20.0).doc("maximum turn rate"));
    s.add(ParamSpec::real("acc_lim_x", 0.5).unit("m/s^2").range(0.0, 20.0).doc("forward acceleration limit"));
    s.add(ParamSpec::real("acc_lim_y", 0.0).unit("m/s^2").range(0.0, 20.0).doc("sideways acceleration limit"));
    s.add(ParamSpec::real("acc_lim_theta", 0.5).unit("rad/s^2").range(0.0, 50.0).doc("angular acceleration limit"));
    s.add(ParamSpec::real("footprint_radius", 0.34).unit("m").range(0.01, 5.0).doc("circular footprint radius"));
    return s;
  }();
  return schema;
}

RobotLimits robot_limits_from(const Params& p) {
  RobotLimits r;
  r.max_vel_x = p.real("max_vel_x");
  r.max_vel_x_backwards = p.real("max_vel_x_backwards");
  r.max_vel_y = p.real("max_vel_y");
  r.max_vel_theta = p.real("max_vel_theta");
  r.acc_lim_x = p.real("acc_lim_x");
  r.acc_lim_y = p.real("acc_lim_y");
  r.acc_lim_theta = p.real("acc_lim_theta");
  r.footprint_radius = p.real("footprint_radius");
  return r;
}

std::vector<fs::path> config_search_dirs(const fs::path& referring_file) {
  std::vector<fs::path> dirs;
  const fs::path here = fs::absolute(referring_file).parent_path();
  dirs.push_back(here.parent_path());
  dirs.push_back(here);
  if (const char* env = std::getenv("HANAV_CONFIG_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  if (*HANAV_SOURCE_CONFIG_DIR != '\0') dirs.emplace_back(HANAV_SOURCE_CONFIG_DIR);
  // The install prefix, found from where the running binary is (works for relocated installs).
  std::error_code ec;
  const fs::path exe = boost::dll::program_location(ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / HANAV_INSTALL_CONFIG_RELATIVE);
  return dirs;
}

std::optional<Params> validate_robot_profile(const YamlFile& file, const std::string& label, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  ValidationContext ctx{&file, &diagnostics};
  check_keys(file.root, {{"hanav_robot", true}, {"name", true}, {"description"}, {"model", true}}, "", "a robot profile",
             ctx);
  if (file.root.IsMap() && file.root["hanav_robot"] &&
      (!file.root["hanav_robot"].IsScalar() || file.root["hanav_robot"].Scalar() != "1")) {
    ctx.error(file.root["hanav_robot"], "hanav_robot", "unsupported robot profile version (expected 1)");
  }
  if (!file.root.IsMap()) return std::nullopt;
  Params params = validate_params(file.root["model"], file.root, robot_model_schema(), "model", label, ctx);
  if (diagnostics.size() != before) return std::nullopt;
  return params;
}

std::optional<Params> load_robot_profile(const std::string& profile, const YAML::Node& at,
                                         const ValidationContext& referring, Diagnostics& diagnostics) {
  bool valid_name = !profile.empty();
  for (char c : profile) valid_name = valid_name && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
  if (!valid_name) {
    referring.error(at, "robot.profile", fmt::format("robot profile name '{}' must match [a-z0-9_]+", profile));
    return std::nullopt;
  }
  std::vector<std::string> tried;
  for (const fs::path& dir : config_search_dirs(referring.file->path)) {
    const fs::path candidate = dir / "robots" / (profile + ".yaml");
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) {
      tried.push_back(candidate.lexically_normal().string());
      continue;
    }
    auto file = load_yaml_file(candidate, diagnostics);
    if (!file) return std::nullopt;
    return validate_robot_profile(*file, fmt::format("robot profile '{}'", profile), diagnostics);
  }
  referring.error(at, "robot.profile",
                  fmt::format("robot profile '{}' not found (looked for {})", profile, fmt::join(tried, ", ")));
  return std::nullopt;
}

}  // namespace hanav::framework
