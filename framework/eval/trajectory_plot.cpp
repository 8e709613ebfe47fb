// SVG of the robot's and the humans' trajectories on the map, coloured by time (plots.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/eval/plot_util.hpp"
#include "framework/eval/plots.hpp"
#include "framework/eval/text.hpp"
#include "framework/render/map_svg.hpp"

namespace hanav::framework::eval {

namespace {

using plot::kFont;

constexpr double kSamplePeriod = 0.5;   // s between drawn circles
constexpr double kTitleHeight = 26.0;   // px above the map
constexpr double kLegendHeight = 64.0;  // px below the map

struct Frame {
  double min_x = 0.0, min_y = 0.0, max_x = 1.0, max_y = 1.0;  // m
  double scale = 1.0;                                         // px per m
  [[nodiscard]] double sx(double x) const { return (x - min_x) * scale; }
  [[nodiscard]] double sy(double y) const { return kTitleHeight + (max_y - y) * scale; }
};

// The map's extent, or (empty map) everything drawn plus a margin of 1 m.
Frame make_frame(const sim::EpisodeLog& log, const Costmap& map) {
  Frame f;
  if (map.size_x() > 0 && map.size_y() > 0) {
    const GridGeometry& g = map.geometry();
    f = {g.origin_x, g.origin_y, g.origin_x + g.size_x * g.resolution, g.origin_y + g.size_y * g.resolution, 1.0};
  } else {
    double lo_x = std::min(log.start.x, log.goal.x), hi_x = std::max(log.start.x, log.goal.x);
    double lo_y = std::min(log.start.y, log.goal.y), hi_y = std::max(log.start.y, log.goal.y);
    const auto include = [&](double x, double y) {
      if (!std::isfinite(x) || !std::isfinite(y)) return;
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    };
    for (const sim::StepSample& s : log.steps) include(s.robot.x, s.robot.y);
    for (const sim::HumanSample& h : log.humans) include(h.x, h.y);
    f = {lo_x - 1.0, lo_y - 1.0, hi_x + 1.0, hi_y + 1.0, 1.0};
  }
  f.scale = std::min(800.0 / (f.max_x - f.min_x), 600.0 / (f.max_y - f.min_y));
  return f;
}

constexpr int kPlanSnapshots = 3;  // cycles whose plans are drawn

// The plans of a few cycles as the CoHAN paper's Fig. 3 draws them: the robot's band (dots) and each
// human band (squares), every knot coloured by the time it is planned for. The cycles: evenly
// spread over those that planned human bands (none: nothing drawn).
std::string plan_snapshots(const sim::EpisodeLog& log, const Frame& f, double t0, double t1) {
  std::vector<const sim::CycleSample*> joint;
  for (const sim::CycleSample& c : log.cycles) {
    const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(c.plan_begin) + c.plan_count, log.plan_knots.size());
    for (std::size_t i = c.plan_begin; i < end; ++i) {
      if (log.plan_knots[i].band != 0) {
        joint.push_back(&c);
        break;
      }
    }
  }
  std::string out;
  const int count = std::min<int>(kPlanSnapshots, static_cast<int>(joint.size()));
  for (int k = 0; k < count; ++k) {
    const sim::CycleSample& c = *joint[joint.size() * static_cast<std::size_t>(2 * k + 1) / static_cast<std::size_t>(2 * count)];
    out += fmt::format("<g class=\"plan\" data-t=\"{:.2f}\"><title>plans at {:.1f} s</title>\n", c.t, c.t);
    const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(c.plan_begin) + c.plan_count, log.plan_knots.size());
    for (std::size_t i = c.plan_begin; i < end; ++i) {
      const sim::PlanKnot& knot = log.plan_knots[i];
      const double t = c.t + knot.t;
      if (t > t1) continue;  // planned beyond the end of the run: no colour for it
      const std::string colour = time_colour((t - t0) / (t1 - t0));
      if (knot.band == 0) {
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"/>\n", f.sx(knot.x), f.sy(knot.y), colour);
      } else {
        out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"5\" height=\"5\" fill=\"none\" stroke=\"{}\"/>\n",
                           f.sx(knot.x) - 2.5, f.sy(knot.y) - 2.5, colour);
      }
    }
    out += "</g>\n";
  }
  return out;
}

// The robot's path coloured by the planning mode of each step (mode_colour, as timeseries.svg), and
// at every mode change a label with the new mode and the humans banded in that cycle ("DualBand H1 H2").
std::string mode_path(const sim::EpisodeLog& log, const Frame& f) {
  std::string out, labels, points;
  std::size_t cycle = 0;
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    const sim::StepSample& s = log.steps[k];
    while (cycle + 1 < log.cycles.size() && log.cycles[cycle + 1].t <= s.t + 1e-9) ++cycle;
    const std::string point = fmt::format("{:.1f},{:.1f} ", f.sx(s.robot.x), f.sy(s.robot.y));
    if (k > 0 && log.steps[k - 1].mode == s.mode) {
      points += point;
      continue;
    }
    if (!points.empty()) {
      out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"3\" stroke-opacity=\"0.7\" points=\"{}\"/>\n",
                         mode_colour(log.steps[k - 1].mode), points + point);
    }
    points = point;
    std::string banded;
    if (cycle < log.cycles.size() && log.cycles[cycle].t <= s.t + 1e-9) {
      for (const char c : log.cycles[cycle].banded) banded += c == ' ' ? std::string(" H") : std::string(1, c);
      if (!banded.empty()) banded = " H" + banded;
    }
    labels += fmt::format(
        "<text class=\"mode-change\" x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"10\" fill=\"{}\">{}{}<title>{:.1f} s</title></text>\n",
        f.sx(s.robot.x) + 4, f.sy(s.robot.y) + 14, kFont, mode_colour(s.mode), to_string(s.mode), banded, s.t);
  }
  if (!points.empty()) {
    out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"3\" stroke-opacity=\"0.7\" points=\"{}\"/>\n",
                       mode_colour(log.steps.back().mode), points);
  }
  return out + labels;
}

void draw_legend(std::string& svg, const Frame& f, double t0, double t1) {
  const double top = kTitleHeight + (f.max_y - f.min_y) * f.scale + 12.0;
  constexpr int kCells = 30;
  constexpr double kRampLeft = 40.0, kRampWidth = 300.0;
  for (int i = 0; i < kCells; ++i) {
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"12\" fill=\"{}\"/>\n",
                       kRampLeft + i * kRampWidth / kCells, top, kRampWidth / kCells + 0.5,
                       time_colour((i + 0.5) / kCells));
  }
  const double step = plot::tick_step(t1 - t0, 5);
  for (double i = std::ceil(t0 / step - 1e-9); i * step <= t1 + 1e-9; i += 1.0) {
    const double x = kRampLeft + (i * step - t0) / (t1 - t0) * kRampWidth;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" {4} font-size=\"11\" text-anchor=\"middle\">{5}</text>\n",
        x, top + 12, top + 16, top + 28, kFont, fixed(i * step, step < 1.0 ? 1 : 0));
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\">time (s)</text>\n",
                     kRampLeft + kRampWidth + 8, top + 11, kFont);
  const double y = top + 46;
  const double x = 40.0;
  svg += fmt::format(
      "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"6\" fill=\"#3b528b\" fill-opacity=\"0.35\" stroke=\"#3b528b\"/>"
      "<text x=\"{2:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">robot</text>\n"
      "<circle cx=\"{5:.1f}\" cy=\"{1:.1f}\" r=\"6\" fill=\"none\" stroke=\"#3b528b\" stroke-dasharray=\"3,2\"/>"
      "<text x=\"{6:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">human</text>\n"
      "<rect x=\"{7:.1f}\" y=\"{8:.1f}\" width=\"12\" height=\"12\" fill=\"none\" stroke=\"#000\" stroke-width=\"2\"/>"
      "<text x=\"{9:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">start</text>\n"
      "<path d=\"M{10:.1f},{8:.1f} l12,12 m0,-12 l-12,12\" stroke=\"#d62728\" stroke-width=\"3\"/>"
      "<text x=\"{11:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">goal</text>\n",
      x, y, x + 10, y + 4, kFont, x + 80, x + 90, x + 154, y - 6, x + 172, x + 234, x + 252);
}

}  // namespace

std::string trajectory_svg(const sim::EpisodeLog& log, const Costmap& map) {
  const Frame f = make_frame(log, map);
  const double width = (f.max_x - f.min_x) * f.scale;
  const double height = (f.max_y - f.min_y) * f.scale;
  const std::string title = plot::title_of(log);
  std::string svg = plot::svg_open(std::max(width, 420.0), kTitleHeight + height + kLegendHeight, title);
  svg += fmt::format("<text x=\"4\" y=\"18\" {} font-size=\"14\">{}</text>\n", kFont, title);
  if (map.size_x() > 0 && map.size_y() > 0) {
    svg += fmt::format(
        "<image x=\"0\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" preserveAspectRatio=\"none\" "
        "style=\"image-rendering:pixelated\" href=\"{}\"/>\n",
        kTitleHeight, width, height, render::costmap_png_data_uri(map));
  } else {
    svg +=
        fmt::format("<rect x=\"0\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#fff\" stroke=\"#999\"/>\n",
                    kTitleHeight, width, height);
  }

  // Whatever leaves the map (a robot pushed outside, a replayed pedestrian) is clipped to it.
  svg += fmt::format(
      "<defs><clipPath id=\"map-area\"><rect x=\"0\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/>"
      "</clipPath></defs>\n<g clip-path=\"url(#map-area)\">\n",
      kTitleHeight, width, height);
  const double t0 = log.steps.empty() ? 0.0 : log.steps.front().t;
  double t1 = log.steps.empty() ? 1.0 : log.steps.back().t;
  if (!(t1 > t0)) t1 = t0 + 1.0;
  svg += mode_path(log, f);

  const std::size_t stride =
      log.sim_dt > 0.0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kSamplePeriod / log.sim_dt)))
                       : 1;
  std::vector<int> labelled;
  std::string humans, robot, labels;
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    if (k % stride != 0 && k + 1 != log.steps.size()) continue;
    const sim::StepSample& s = log.steps[k];
    const std::string colour = time_colour((s.t - t0) / (t1 - t0));
    const std::size_t end =
        std::min<std::size_t>(static_cast<std::size_t>(s.human_begin) + s.human_count, log.humans.size());
    for (std::size_t i = s.human_begin; i < end; ++i) {
      const sim::HumanSample& h = log.humans[i];
      humans += fmt::format(
          "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" fill-opacity=\"0.12\" stroke=\"{}\" "
          "stroke-dasharray=\"3,2\"/>\n",
          f.sx(h.x), f.sy(h.y), h.radius * f.scale, colour, colour);
      if (std::find(labelled.begin(), labelled.end(), h.id) == labelled.end()) {
        labelled.push_back(h.id);
        labels += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" font-weight=\"bold\">H{}</text>\n",
                              f.sx(h.x) + h.radius * f.scale + 2, f.sy(h.y) - h.radius * f.scale, kFont, h.id);
      }
    }
    const double r = log.robot_radius * f.scale;
    robot += fmt::format(
        "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"{2:.1f}\" fill=\"{3}\" fill-opacity=\"0.35\" "
        "stroke=\"{3}\"/><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{4:.1f}\" y2=\"{5:.1f}\" stroke=\"{3}\"/>\n",
        f.sx(s.robot.x), f.sy(s.robot.y), r, colour, f.sx(s.robot.x) + r * std::cos(s.robot.theta),
        f.sy(s.robot.y) - r * std::sin(s.robot.theta));
  }
  svg += humans + robot + plan_snapshots(log, f, t0, t1) + labels;
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" height=\"12\" fill=\"none\" stroke=\"#000\" "
      "stroke-width=\"2\"><title>start</title></rect>\n",
      f.sx(log.start.x) - 6, f.sy(log.start.y) - 6);
  svg += fmt::format(
      "<path d=\"M{:.1f},{:.1f} l12,12 m0,-12 l-12,12\" stroke=\"#d62728\" stroke-width=\"3\">"
      "<title>goal</title></path>\n",
      f.sx(log.goal.x) - 6, f.sy(log.goal.y) - 6);
  svg += "</g>\n";
  draw_legend(svg, f, t0, t1);
  return svg + "</svg>\n";
}

}  // namespace hanav::framework::eval
