// SVG picture of a costmap with paths drawn on it (world coordinates, y up).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::render {

struct SvgPath {
  Path poses;
  std::string colour = "#d62728";
  std::string label;
};

struct SvgMarker {
  Pose2D pose;
  std::string colour;
  std::string label;
};

// The costmap as PNG file bytes, colours as below.
std::vector<std::uint8_t> costmap_png(const Costmap& costmap);

// The costmap as a PNG data URI ("data:image/png;base64,..."), image row 0 = the largest y, colours
// as below; for SVGs that draw their own overlays on the map.
std::string costmap_png_data_uri(const Costmap& costmap);

// The costmap is embedded as a PNG (free white, lethal black, inflated costs shaded blue, unknown
// grey); paths as polylines; markers as circles with a heading tick.
std::string costmap_svg(const Costmap& costmap, const std::vector<SvgPath>& paths, const std::vector<SvgMarker>& markers,
                        const std::string& title);

}  // namespace hanav::framework::render
