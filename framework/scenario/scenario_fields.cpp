#include "framework/scenario/scenario_fields.hpp"

#include <fmt/format.h>

#include <cmath>

#include "framework/scenario/scenario.hpp"

namespace hanav::framework::scenario::detail {
namespace {

std::optional<double> finite_number(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string got(const YAML::Node& node) {
  if (node.IsScalar()) return fmt::format("'{}'", node.Scalar());
  if (!node.IsSequence()) return fmt::format("a {}", yaml_type_name(node));
  for (const auto& item : node) {
    if (!item.IsSequence() && !finite_number(item)) {
      return fmt::format(
          "a list of {} holding {}, which is not a finite number", node.size(),
          item.IsScalar() ? fmt::format("'{}'", item.Scalar()) : fmt::format("a {}", yaml_type_name(item)));
    }
  }
  return fmt::format("a list of {}", node.size());
}

// Reads exactly `n` finite numbers of a flow list into `values`.
bool numbers(const YAML::Node& node, std::size_t n, double* values) {
  if (!node.IsSequence() || node.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = finite_number(node[i]);
    if (!v) return false;
    values[i] = *v;
  }
  return true;
}

// The coordinates of a point, pose or corner lie within ±kMaxCoordinate m (a scenario is a
// building, not a planet; beyond that the cells a coordinate falls into overflow nothing, but the
// number is a typo). False, with the offending value in `bad`, otherwise.
bool within_world(const double* values, std::size_t n, double& bad) {
  for (std::size_t i = 0; i < n; ++i) {
    if (std::fabs(values[i]) > kMaxCoordinate) {
      bad = values[i];
      return false;
    }
  }
  return true;
}

}  // namespace

bool RealRange::contains(double v) const {
  if (min && (min_open ? !(v > *min) : !(v >= *min))) return false;
  if (max && (max_open ? !(v < *max) : !(v <= *max))) return false;
  return true;
}

std::string RealRange::describe() const {
  if (min && max) return fmt::format("in {}{}, {}{}", min_open ? '(' : '[', *min, *max, max_open ? ')' : ']');
  if (min) return fmt::format("{} {}", min_open ? ">" : ">=", *min);
  if (max) return fmt::format("{} {}", max_open ? "<" : "<=", *max);
  return "a finite number";
}

bool Fields::real(const YAML::Node& node, const std::string& key, RealRange range, double& out) const {
  const auto v = finite_number(node);
  if (!v) {
    error(node, key, fmt::format("{} must be a finite number, got {}", key, got(node)));
    return false;
  }
  if (!range.contains(*v)) {
    error(node, key, fmt::format("{} must be {}, got {}", key, range.describe(), *v));
    return false;
  }
  out = *v;
  return true;
}

bool Fields::integer(const YAML::Node& node, const std::string& key, std::int64_t min, std::int64_t max,
                     std::int64_t& out) const {
  std::int64_t v = 0;
  if (!node.IsScalar() || !YAML::convert<std::int64_t>::decode(node, v)) {
    error(node, key, fmt::format("{} must be a whole number, got {}", key, got(node)));
    return false;
  }
  if (v < min || v > max) {
    error(node, key, fmt::format("{} must be in [{}, {}], got {}", key, min, max, v));
    return false;
  }
  out = v;
  return true;
}

bool Fields::boolean(const YAML::Node& node, const std::string& key, bool& out) const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    error(node, key, fmt::format("{} must be true or false, got {}", key, got(node)));
    return false;
  }
  out = v;
  return true;
}

bool Fields::text(const YAML::Node& node, const std::string& key, std::string& out) const {
  if (!node.IsScalar()) {
    error(node, key, fmt::format("{} must be a string, got {}", key, got(node)));
    return false;
  }
  out = node.Scalar();
  return true;
}

bool Fields::point(const YAML::Node& node, const std::string& key, Point2D& out) const {
  double v[2] = {0.0, 0.0};
  if (!numbers(node, 2, v)) {
    error(node, key, fmt::format("{} must be a point [x, y] of exactly 2 numbers, got {}", key, got(node)));
    return false;
  }
  if (double bad = 0.0; !within_world(v, 2, bad)) {
    error(node, key, fmt::format("{}: coordinates must be within ±{:g} m, got {}", key, kMaxCoordinate, bad));
    return false;
  }
  out = {v[0], v[1]};
  return true;
}

bool Fields::pose(const YAML::Node& node, const std::string& key, Pose2D& out) const {
  double v[3] = {0.0, 0.0, 0.0};
  if (!numbers(node, 3, v)) {
    error(node, key, fmt::format("{} must be a pose [x, y, yaw] of exactly 3 numbers, got {}", key, got(node)));
    return false;
  }
  if (double bad = 0.0; !within_world(v, 2, bad)) {
    error(node, key, fmt::format("{}: coordinates must be within ±{:g} m, got {}", key, kMaxCoordinate, bad));
    return false;
  }
  out = {v[0], v[1], normalize_angle(v[2])};
  return true;
}

bool Fields::corners(const YAML::Node& node, const std::string& key, Point2D& min, Point2D& max) const {
  double a[2] = {0.0, 0.0};
  double b[2] = {0.0, 0.0};
  if (!node.IsSequence() || node.size() != 2 || !numbers(node[0], 2, a) || !numbers(node[1], 2, b)) {
    error(node, key,
          fmt::format("{} must be two corners [[min_x, min_y], [max_x, max_y]] of 2 numbers each, got {}", key,
                      got(node)));
    return false;
  }
  if (double bad = 0.0; !within_world(a, 2, bad) || !within_world(b, 2, bad)) {
    error(node, key, fmt::format("{}: coordinates must be within ±{:g} m, got {}", key, kMaxCoordinate, bad));
    return false;
  }
  if (!(a[0] < b[0]) || !(a[1] < b[1])) {
    error(node, key,
          fmt::format("{}: the first corner must be below and left of the second (min < max on both axes), got "
                      "[[{}, {}], [{}, {}]]",
                      key, a[0], a[1], b[0], b[1]));
    return false;
  }
  min = {a[0], a[1]};
  max = {b[0], b[1]};
  return true;
}

bool Fields::points(const YAML::Node& node, const std::string& key, std::vector<Point2D>& out) const {
  if (!sequence(node, key, "a list of points [x, y]")) return false;
  bool ok = true;
  std::vector<Point2D> result;
  for (std::size_t i = 0; i < node.size(); ++i) {
    Point2D p;
    if (point(node[i], item_key(key, i), p)) {
      result.push_back(p);
    } else {
      ok = false;
    }
  }
  if (ok) out = std::move(result);
  return ok;
}

bool Fields::sequence(const YAML::Node& node, const std::string& key, const char* what) const {
  if (node.IsSequence() || node.IsNull()) return true;
  error(node, key, fmt::format("{} must be {}, got {}", key, what, got(node)));
  return false;
}

bool Fields::existing_file(const YAML::Node& node, const std::string& key, const char* what,
                           std::filesystem::path& out) const {
  std::string text_value;
  if (!text(node, key, text_value)) return false;
  if (text_value.empty()) {
    error(node, key, fmt::format("{} must name {}", key, what));
    return false;
  }
  std::filesystem::path p(text_value);
  if (p.is_relative()) p = std::filesystem::absolute(ctx_.file->path).parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    error(node, key,
          fmt::format("{}: {} '{}' not found (looked for {}; paths are relative to the scenario file)", key, what,
                      text_value, p.string()));
    return false;
  }
  out = p;
  return true;
}

std::string item_key(const std::string& list_key, std::size_t index) { return fmt::format("{}.{}", list_key, index); }

}  // namespace hanav::framework::scenario::detail
