// SVG of the robot's and the humans' trajectories on the map, coloured by time (plots.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <array>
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
constexpr double kAxisLeft = 44.0;      // px left of the map: the y axis
constexpr double kAxisBottom = 34.0;    // px below the map: the x axis
constexpr double kLegendHeight = 125.0; // px below the x axis

struct Frame {
  double min_x = 0.0, min_y = 0.0, max_x = 1.0, max_y = 1.0;  // m
  double scale = 1.0;                                         // px per m
  [[nodiscard]] double sx(double x) const { return kAxisLeft + (x - min_x) * scale; }
  [[nodiscard]] double sy(double y) const { return kTitleHeight + (max_y - y) * scale; }
  [[nodiscard]] double width() const { return (max_x - min_x) * scale; }
  [[nodiscard]] double height() const { return (max_y - min_y) * scale; }
};

// The robot in blues, the humans in oranges, light at the start and dark at the end (ColorBrewer
// Blues and Oranges, Harrower and Brewer 2003); plans keep the viridis ramp of planned time.
std::string ramp(double fraction, const std::array<std::array<double, 3>, 3>& stops) {
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * 2.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(f), 1);
  const double u = f - static_cast<double>(i);
  const auto channel = [&](int c) { return static_cast<int>(std::lround(stops[i][c] + u * (stops[i + 1][c] - stops[i][c]))); };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(0), channel(1), channel(2));
}
constexpr std::array<std::array<double, 3>, 3> kBlues = {{{158, 202, 225}, {49, 130, 189}, {8, 48, 107}}};
constexpr std::array<std::array<double, 3>, 3> kOranges = {{{253, 174, 107}, {230, 85, 13}, {127, 39, 4}}};
std::string robot_colour(double fraction) { return ramp(fraction, kBlues); }
std::string human_colour(double fraction) { return ramp(fraction, kOranges); }

// Axes in metres along the map's left and bottom edges, and a scale bar in its lower right corner.
void draw_axes(std::string& svg, const Frame& f) {
  const double step = plot::tick_step(std::max(f.max_x - f.min_x, f.max_y - f.min_y), 8);
  const double bottom = kTitleHeight + f.height();
  svg += fmt::format("<g class=\"axes\" {} font-size=\"11\">\n", kFont);
  for (double i = std::ceil(f.min_x / step - 1e-9); i * step <= f.max_x + 1e-9; i += 1.0) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#444\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
                       f.sx(i * step), bottom, bottom + 4, bottom + 15, fixed(i * step, step < 1.0 ? 1 : 0));
  }
  for (double i = std::ceil(f.min_y / step - 1e-9); i * step <= f.max_y + 1e-9; i += 1.0) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#444\"/>"
                       "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                       kAxisLeft - 4, f.sy(i * step), kAxisLeft, kAxisLeft - 6, f.sy(i * step) + 4,
                       fixed(i * step, step < 1.0 ? 1 : 0));
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">x (m)</text>\n", kAxisLeft + f.width() / 2,
                     bottom + 29);
  svg += fmt::format("<text transform=\"translate(12,{:.1f}) rotate(-90)\" text-anchor=\"middle\">y (m)</text>\n",
                     kTitleHeight + f.height() / 2);
  svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
                     kAxisLeft, kTitleHeight, f.width(), f.height());
  const double bar = plot::tick_step(f.max_x - f.min_x, 5);
  const double bx = kAxisLeft + f.width() - 10 - bar * f.scale, by = bottom - 10;
  svg += fmt::format(
      "<g class=\"scale-bar\"><rect x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"{2:.1f}\" height=\"20\" fill=\"#fff\" "
      "fill-opacity=\"0.8\"/><line x1=\"{3:.1f}\" y1=\"{4:.1f}\" x2=\"{5:.1f}\" y2=\"{4:.1f}\" stroke=\"#000\" "
      "stroke-width=\"3\"/><text x=\"{6:.1f}\" y=\"{7:.1f}\" text-anchor=\"middle\">{8} m</text></g>\n</g>\n",
      bx - 5, by - 15, bar * f.scale + 10, bx, by, bx + bar * f.scale, bx + bar * f.scale / 2, by - 4,
      fixed(bar, bar < 1.0 ? 1 : 0));
}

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
std::string plan_snapshots(const sim::EpisodeLog& log, const Frame& f, double t0, double t1, const std::vector<double>& at) {
  std::vector<const sim::CycleSample*> joint;
  if (!at.empty()) {  // the cycles at or before the chosen times
    for (const double ts : at) {
      const auto it = std::upper_bound(log.cycles.begin(), log.cycles.end(), ts + 1e-9,
                                       [](double t, const sim::CycleSample& c) { return t < c.t; });
      if (it != log.cycles.begin()) joint.push_back(&*(it - 1));
    }
  }
  for (const sim::CycleSample& c : log.cycles) {
    if (!at.empty()) break;  // chosen times above
    const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(c.plan_begin) + c.plan_count, log.plan_knots.size());
    for (std::size_t i = c.plan_begin; i < end; ++i) {
      if (log.plan_knots[i].band != 0) {
        joint.push_back(&c);
        break;
      }
    }
  }
  std::string out;
  const int count = at.empty() ? std::min<int>(kPlanSnapshots, static_cast<int>(joint.size())) : static_cast<int>(joint.size());
  for (int k = 0; k < count; ++k) {
    const sim::CycleSample& c =
        at.empty() ? *joint[joint.size() * static_cast<std::size_t>(2 * k + 1) / static_cast<std::size_t>(2 * count)] : *joint[k];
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

// One time ramp of the legend: `colour` over [t0, t1] with time ticks, at (left, top).
void draw_ramp(std::string& svg, double left, double top, double t0, double t1, std::string (*colour)(double),
               const char* label) {
  constexpr int kCells = 30;
  constexpr double kRampWidth = 240.0;
  for (int i = 0; i < kCells; ++i) {
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"10\" fill=\"{}\"/>\n",
                       left + i * kRampWidth / kCells, top, kRampWidth / kCells + 0.5, colour((i + 0.5) / kCells));
  }
  const double step = plot::tick_step(t1 - t0, 5);
  for (double i = std::ceil(t0 / step - 1e-9); i * step <= t1 + 1e-9; i += 1.0) {
    const double x = left + (i * step - t0) / (t1 - t0) * kRampWidth;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" {4} font-size=\"10\" text-anchor=\"middle\">{5}</text>\n",
        x, top + 10, top + 13, top + 23, kFont, fixed(i * step, step < 1.0 ? 1 : 0));
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\">{}</text>\n", left + kRampWidth + 8, top + 10,
                     kFont, label);
}

void draw_legend(std::string& svg, const Frame& f, double t0, double t1) {
  const double top = kTitleHeight + f.height() + kAxisBottom + 8.0;
  draw_ramp(svg, 40.0, top, t0, t1, robot_colour, "robot, time (s)");
  draw_ramp(svg, 40.0, top + 30.0, t0, t1, human_colour, "humans, time (s)");
  draw_ramp(svg, 40.0, top + 60.0, t0, t1, time_colour, "plans: the time a knot is planned for (s)");
  const double y = top + 102;
  const double x = 40.0;
  svg += fmt::format(
      "<rect x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"12\" height=\"12\" fill=\"none\" stroke=\"#000\" stroke-width=\"2\"/>"
      "<text x=\"{2:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">start</text>\n"
      "<path d=\"M{5:.1f},{1:.1f} l12,12 m0,-12 l-12,12\" stroke=\"#000\" stroke-width=\"3\"/>"
      "<text x=\"{6:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">goal</text>\n"
      "<circle cx=\"{7:.1f}\" cy=\"{8:.1f}\" r=\"6\" fill=\"{9}\" stroke=\"#000\" stroke-width=\"2\"/>"
      "<text x=\"{10:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">robot at the end</text>\n"
      "<circle cx=\"{11:.1f}\" cy=\"{8:.1f}\" r=\"6\" fill=\"{12}\" stroke=\"#000\" stroke-width=\"2\" stroke-dasharray=\"3,2\"/>"
      "<text x=\"{13:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">human at the end</text>\n"
      "<circle cx=\"{14:.1f}\" cy=\"{8:.1f}\" r=\"2.5\" fill=\"{15}\"/><rect x=\"{16:.1f}\" y=\"{17:.1f}\" width=\"5\" "
      "height=\"5\" fill=\"none\" stroke=\"{15}\"/><text x=\"{18:.1f}\" y=\"{3:.1f}\" {4} font-size=\"12\">robot band, "
      "human band knots</text>\n",
      x, y - 6, x + 18, y + 4, kFont, x + 70, x + 88, x + 146, y, robot_colour(1.0), x + 156, x + 276, human_colour(1.0),
      x + 286, x + 416, time_colour(0.5), x + 424, y - 2.5, x + 436);
}

}  // namespace

std::string trajectory_svg(const sim::EpisodeLog& log, const Costmap& map, const TrajectoryOptions& options) {
  const Frame f = make_frame(log, map);
  const double width = f.width();
  const double height = f.height();
  const std::string title = plot::title_of(log);
  std::string svg = plot::svg_open(std::max(kAxisLeft + width + 8.0, 760.0), kTitleHeight + height + kAxisBottom + kLegendHeight, title);
  svg += fmt::format("<text x=\"4\" y=\"18\" {} font-size=\"14\">{}</text>\n", kFont, title);
  if (map.size_x() > 0 && map.size_y() > 0) {
    svg += fmt::format(
        "<image x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" preserveAspectRatio=\"none\" "
        "style=\"image-rendering:pixelated\" href=\"{}\"/>\n",
        kAxisLeft, kTitleHeight, width, height, render::costmap_png_data_uri(map));
  } else {
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#fff\" stroke=\"#999\"/>\n",
                       kAxisLeft, kTitleHeight, width, height);
  }

  // Whatever leaves the map (a robot pushed outside, a replayed pedestrian) is clipped to it.
  svg += fmt::format(
      "<defs><clipPath id=\"map-area\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/>"
      "</clipPath></defs>\n<g clip-path=\"url(#map-area)\">\n",
      kAxisLeft, kTitleHeight, width, height);
  const double t0 = log.steps.empty() ? 0.0 : log.steps.front().t;
  double t1 = log.steps.empty() ? 1.0 : log.steps.back().t;
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const auto fraction = [&](double t) { return (t - t0) / (t1 - t0); };
  svg += mode_path(log, f);

  // The steps drawn: every kSamplePeriod s and the last; with snapshots, the last step at or
  // before each snapshot time.
  std::vector<std::size_t> drawn;
  if (options.snapshots.empty()) {
    const std::size_t stride =
        log.sim_dt > 0.0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kSamplePeriod / log.sim_dt))) : 1;
    for (std::size_t k = 0; k < log.steps.size(); ++k)
      if (k % stride == 0 || k + 1 == log.steps.size()) drawn.push_back(k);
  } else {
    for (const double ts : options.snapshots) {
      const auto it = std::upper_bound(log.steps.begin(), log.steps.end(), ts + 1e-9,
                                       [](double t, const sim::StepSample& s) { return t < s.t; });
      if (it != log.steps.begin()) drawn.push_back(static_cast<std::size_t>(it - log.steps.begin()) - 1);
    }
  }
  // Time labels every few seconds (about six along the run), beside the robot, and beside the
  // humans when there are few of them; every snapshot is labelled.
  const double label_period = plot::tick_step(t1 - t0, 6);
  std::size_t human_ids = 0;
  {
    std::vector<int> seen;
    for (const sim::HumanSample& h : log.humans)
      if (std::find(seen.begin(), seen.end(), h.id) == seen.end()) seen.push_back(h.id);
    human_ids = seen.size();
  }
  double next_label = std::ceil(t0 / label_period - 1e-9) * label_period;
  std::vector<int> labelled;
  std::string humans, robot, labels;
  for (std::size_t n = 0; n < drawn.size(); ++n) {
    const std::size_t k = drawn[n];
    const sim::StepSample& s = log.steps[k];
    const bool last = k + 1 == log.steps.size();
    const bool time_label = !options.snapshots.empty() || s.t + 1e-9 >= next_label;
    if (options.snapshots.empty() && time_label) next_label += label_period;
    const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(s.human_begin) + s.human_count, log.humans.size());
    for (std::size_t i = s.human_begin; i < end; ++i) {
      const sim::HumanSample& h = log.humans[i];
      const std::string colour = human_colour(fraction(s.t));
      const double r = h.radius * f.scale;
      humans += fmt::format(
          "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"{2:.1f}\" fill=\"{3}\" fill-opacity=\"{4}\" stroke=\"{5}\" "
          "stroke-width=\"{6}\" stroke-dasharray=\"3,2\"/><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{7:.1f}\" y2=\"{8:.1f}\" "
          "stroke=\"{3}\"/>\n",
          f.sx(h.x), f.sy(h.y), r, colour, last ? 0.9 : 0.15, last ? std::string("#000") : colour, last ? 2 : 1,
          f.sx(h.x) + r * std::cos(h.theta), f.sy(h.y) - r * std::sin(h.theta));
      if (std::find(labelled.begin(), labelled.end(), h.id) == labelled.end()) {
        labelled.push_back(h.id);
        labels += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" font-weight=\"bold\" fill=\"#7f2704\">H{}</text>\n",
                              f.sx(h.x) + r + 2, f.sy(h.y) - r, kFont, h.id);
      }
      if (time_label && (human_ids <= 4 || !options.snapshots.empty()) && !last) {
        labels += fmt::format("<text class=\"time-label\" x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"10\" fill=\"#7f2704\">{}</text>\n",
                              f.sx(h.x) + r + 2, f.sy(h.y) + r + 8, kFont,
                              fixed(s.t, label_period < 1.0 || !options.snapshots.empty() ? 1 : 0));
      }
    }
    const double r = log.robot_radius * f.scale;
    const std::string colour = robot_colour(fraction(s.t));
    robot += fmt::format(
        "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"{2:.1f}\" fill=\"{3}\" fill-opacity=\"{6}\" stroke=\"{7}\" "
        "stroke-width=\"{8}\"/><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{4:.1f}\" y2=\"{5:.1f}\" stroke=\"{9}\" stroke-width=\"1.5\"/>\n",
        f.sx(s.robot.x), f.sy(s.robot.y), r, colour, f.sx(s.robot.x) + r * std::cos(s.robot.theta),
        f.sy(s.robot.y) - r * std::sin(s.robot.theta), last ? 0.9 : 0.35, last ? std::string("#000") : colour, last ? 2 : 1,
        last ? std::string("#fff") : colour);
    if (time_label || last) {
      labels += fmt::format("<text class=\"time-label\" x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"11\" fill=\"#08306b\">{}{} s</text>\n",
                            f.sx(s.robot.x) - r, f.sy(s.robot.y) - r - 3, kFont, last ? "end " : "",
                            fixed(s.t, last || label_period < 1.0 || !options.snapshots.empty() ? 1 : 0));
    }
  }
  std::vector<double> plan_times = options.snapshots;
  svg += humans + robot + plan_snapshots(log, f, t0, t1, plan_times) + labels;
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" height=\"12\" fill=\"none\" stroke=\"#000\" "
      "stroke-width=\"2\"><title>start</title></rect>\n",
      f.sx(log.start.x) - 6, f.sy(log.start.y) - 6);
  svg += fmt::format(
      "<path d=\"M{:.1f},{:.1f} l12,12 m0,-12 l-12,12\" stroke=\"#000\" stroke-width=\"3\">"
      "<title>goal</title></path>\n",
      f.sx(log.goal.x) - 6, f.sy(log.goal.y) - 6);
  svg += "</g>\n";
  draw_axes(svg, f);
  draw_legend(svg, f, t0, t1);
  return svg + "</svg>\n";
}

}  // namespace hanav::framework::eval
