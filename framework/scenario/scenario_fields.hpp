// Internal to framework/scenario: typed reading of scenario-file values (numbers with ranges,
// points, poses, corner pairs, files), each problem reported through the ValidationContext with the
// node's file:line:col and the dotted key, in the wording every scenario message shares.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/config/param_validation.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::scenario::detail {

// Allowed interval of a real value; open ends exclude the bound ("> 0" rather than ">= 0").
struct RealRange {
  std::optional<double> min;
  std::optional<double> max;
  bool min_open = false;
  bool max_open = false;
  static RealRange any() { return {}; }
  static RealRange positive() { return {0.0, std::nullopt, true, false}; }
  static RealRange non_negative() { return {0.0, std::nullopt, false, false}; }
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;  // "> 0", ">= 0", "in (0, 6.28319]"
};

// Every reader returns false (after reporting the problem) when the value is missing its shape or
// range; `out` is left as it was then, so defaults survive a bad value.
class Fields {
 public:
  explicit Fields(const ValidationContext& context) : ctx_(context) {}
  [[nodiscard]] const ValidationContext& context() const { return ctx_; }
  void error(const YAML::Node& at, const std::string& key, const std::string& message) const {
    ctx_.error(at, key, message);
  }

  bool real(const YAML::Node& node, const std::string& key, RealRange range, double& out) const;
  bool integer(const YAML::Node& node, const std::string& key, std::int64_t min, std::int64_t max,
               std::int64_t& out) const;
  bool boolean(const YAML::Node& node, const std::string& key, bool& out) const;
  bool text(const YAML::Node& node, const std::string& key, std::string& out) const;
  // [x, y]: exactly 2 finite numbers.
  bool point(const YAML::Node& node, const std::string& key, Point2D& out) const;
  // [x, y, yaw]: exactly 3 finite numbers; yaw normalised to (-pi, pi].
  bool pose(const YAML::Node& node, const std::string& key, Pose2D& out) const;
  // [[min_x, min_y], [max_x, max_y]] with min < max on both axes.
  bool corners(const YAML::Node& node, const std::string& key, Point2D& min, Point2D& max) const;
  // A list of [x, y] points.
  bool points(const YAML::Node& node, const std::string& key, std::vector<Point2D>& out) const;
  // A YAML sequence (an empty or null value counts as an empty list); false with a message otherwise.
  bool sequence(const YAML::Node& node, const std::string& key, const char* what) const;
  // A file relative to the scenario file's folder, made absolute; it must exist.
  bool existing_file(const YAML::Node& node, const std::string& key, const char* what,
                     std::filesystem::path& out) const;

 private:
  const ValidationContext& ctx_;
};

// "humans.0" style keys for list items (the --set syntax).
std::string item_key(const std::string& list_key, std::size_t index);

// Calls parse_item(item, "key.i") for each item of an optional list (absent or null: none).
template <class ParseItem>
void for_each_item(const Fields& fields, const YAML::Node& list, const std::string& key, const char* what,
                   ParseItem parse_item) {
  if (!list || !fields.sequence(list, key, what)) return;
  for (std::size_t i = 0; i < list.size(); ++i) parse_item(list[i], item_key(key, i));
}

}  // namespace hanav::framework::scenario::detail
