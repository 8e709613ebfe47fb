// Helpers shared by the SVG figures (plots.cpp, trajectory_plot.cpp); not part of the eval API.
#pragma once

#include <string>

#include "framework/sim/episode_log.hpp"

namespace hanav::framework::eval::plot {

inline constexpr const char* kFont = "font-family=\"sans-serif\"";

// A tick step of 1, 2 or 5 times a power of ten giving about `target` intervals over `range` > 0.
double tick_step(double range, int target);

// "scenario / pipeline / seed N", escaped for XML.
std::string title_of(const sim::EpisodeLog& log);

// The svg element's opening tag with a white background and the escaped <title>.
std::string svg_open(double width, double height, const std::string& escaped_title);

}  // namespace hanav::framework::eval::plot
