// SVG time series and trajectory figures of one episode (plots.hpp).
#include "framework/eval/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "framework/eval/metrics.hpp"
#include "framework/eval/plot_util.hpp"
#include "framework/eval/text.hpp"

namespace hanav::framework::eval {

namespace {

constexpr std::array<PlanningMode, 4> kModes = {PlanningMode::kSingleBand, PlanningMode::kDualBand,
                                                PlanningMode::kVelObs, PlanningMode::kBackoff};
using plot::kFont;
using plot::tick_step;

// The smallest multiple of a tick step at or above `value` (at least `minimum`).
double nice_top(double value, double minimum) {
  const double v = std::max(value, minimum);
  const double step = tick_step(v, 5);
  return std::ceil(v / step - 1e-9) * step;
}

struct Panel {
  double left, top, width, height;  // px
  double t0, t1, y0, y1;            // data range
  [[nodiscard]] double px(double t) const { return left + (t - t0) / (t1 - t0) * width; }
  [[nodiscard]] double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void draw_axes(std::string& svg, const Panel& p, const char* y_label, bool time_label) {
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n", p.left,
      p.top, p.width, p.height);
  const double tx = tick_step(p.t1 - p.t0, 8);
  for (double i = std::ceil(p.t0 / tx - 1e-9); i * tx <= p.t1 + 1e-9; i += 1.0) {
    const double t = i * tx;
    const double x = p.px(t);
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" {4} font-size=\"11\" text-anchor=\"middle\">{5}</text>\n",
        x, p.top, p.top + p.height, p.top + p.height + 14, kFont, fixed(t, tx < 1.0 ? 1 : 0));
  }
  const double ty = tick_step(p.y1 - p.y0, 4);
  for (double i = std::ceil(p.y0 / ty - 1e-9); i * ty <= p.y1 + 1e-9; i += 1.0) {
    const double y = i * ty;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" {5} font-size=\"11\" text-anchor=\"end\">{6}</text>\n",
        p.left, p.py(y), p.left + p.width, p.left - 5, p.py(y) + 4, kFont, fixed(y, ty < 1.0 ? 1 : 0));
  }
  svg += fmt::format(
      "<text transform=\"translate({:.1f},{:.1f}) rotate(-90)\" {} font-size=\"12\" "
      "text-anchor=\"middle\">{}</text>\n",
      p.left - 42, p.top + p.height / 2, kFont, y_label);
  if (time_label) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" text-anchor=\"middle\">time (s)</text>\n",
                       p.left + p.width / 2, p.top + p.height + 32, kFont);
  }
}

// Polylines through (t_k, value_k), a new one at each mode change (starting at the previous point,
// so the curve stays connected) and a gap where the value is not finite.
void draw_mode_series(std::string& svg, const Panel& p, const sim::EpisodeLog& log, const std::vector<double>& values) {
  std::string points;
  PlanningMode mode = PlanningMode::kSingleBand;
  const auto flush = [&] {
    if (points.find(' ') != points.rfind(' ')) {  // at least two points
      svg += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" points=\"{}\"/>\n",
                         mode_colour(mode), points);
    }
    points.clear();
  };
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    const double v = values[k];
    if (!std::isfinite(v)) {
      flush();
      continue;
    }
    const std::string point = fmt::format("{:.1f},{:.1f} ", p.px(log.steps[k].t), p.py(std::clamp(v, p.y0, p.y1)));
    if (!points.empty() && log.steps[k].mode != mode) {
      points += point;  // the segment into step k belongs to step k-1's mode
      flush();
    }
    mode = log.steps[k].mode;
    points += point;
  }
  flush();
}

// Contacts (black, dashed) and planner events (brown, dotted: stalled, no path, a plugin fault) as
// vertical lines with their description as a tooltip.
void draw_events(std::string& svg, const Panel& p, const sim::EpisodeLog& log) {
  for (const sim::ContactEvent& c : log.contacts) {
    if (c.t < p.t0 || c.t > p.t1) continue;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\" "
        "stroke-dasharray=\"4,3\"><title>contact at {3} s</title></line>\n",
        p.px(c.t), p.top, p.top + p.height, fixed(c.t, 2));
  }
  for (const sim::PlannerEvent& e : log.planner_events) {
    if (e.t < p.t0 || e.t > p.t1) continue;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#8c564b\" "
        "stroke-dasharray=\"1,3\"><title>{3} s: {4}</title></line>\n",
        p.px(e.t), p.top, p.top + p.height, fixed(e.t, 2), escape_xml(e.message));
  }
}

// A plain polyline through (t_k, value_k) with gaps where the value is not finite.
void draw_series(std::string& svg, const Panel& p, const sim::EpisodeLog& log, const std::vector<double>& values,
                 const std::string& style) {
  std::string points;
  const auto flush = [&] {
    if (points.find(' ') != points.rfind(' ')) svg += fmt::format("<polyline fill=\"none\" {} points=\"{}\"/>\n", style, points);
    points.clear();
  };
  for (std::size_t k = 0; k < log.steps.size() && k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      flush();
      continue;
    }
    points += fmt::format("{:.1f},{:.1f} ", p.px(log.steps[k].t), p.py(std::clamp(values[k], p.y0, p.y1)));
  }
  flush();
}

// A horizontal reference line across the panel with its label at the right end (`inside`: just
// above the line at the left end, for a label that would meet its neighbour's).
void draw_level(std::string& svg, const Panel& p, double y, const std::string& label, bool inside = false) {
  if (y < p.y0 || y > p.y1) return;
  svg += fmt::format(
      "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#888\" stroke-dasharray=\"2,3\"/>"
      "<text x=\"{3:.1f}\" y=\"{4:.1f}\" {5} font-size=\"10\" fill=\"#666\">{6}</text>\n",
      p.left, p.py(y), p.left + p.width, inside ? p.left + 4 : p.left + p.width + 4, inside ? p.py(y) - 3 : p.py(y) + 3,
      kFont, label);
}

// The range [lo, hi] of signed values with 0 inside, at least `minimum` wide, ends on ticks.
std::pair<double, double> signed_range(const std::vector<std::vector<double>*>& series, double minimum) {
  double lo = 0.0, hi = 0.0;
  for (const std::vector<double>* v : series) {
    for (const double x : *v) {
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (hi - lo < minimum) hi = lo + minimum;
  const double step = tick_step(hi - lo, 4);  // the ends on the axis's ticks
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

}  // namespace

namespace plot {

double tick_step(double range, int target) {
  const double raw = range / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw * (1.0 - 1e-9)) return m * power;
  }
  return 10.0 * power;
}

std::string title_of(const sim::EpisodeLog& log) {
  return escape_xml(fmt::format("{} / {} / seed {}: {}", log.scenario, log.pipeline, log.seed, outcome_text(log)));
}

std::string svg_open(double width, double height, const std::string& escaped_title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} "
      "{1:.0f}\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n",
      width, height, escaped_title);
}

}  // namespace plot

const char* mode_colour(PlanningMode mode) {
  switch (mode) {
    case PlanningMode::kSingleBand:
      return "#1f77b4";
    case PlanningMode::kDualBand:
      return "#2ca02c";
    case PlanningMode::kVelObs:
      return "#ff7f0e";
    case PlanningMode::kBackoff:
      return "#d62728";
  }
  return "#7f7f7f";
}

std::string time_colour(double fraction) {
  // Viridis (matplotlib, van der Walt and Smith 2015) sampled at 0, 1/4, 1/2, 3/4, 1.
  static constexpr std::array<std::array<double, 3>, 5> kRamp = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * 4.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(f), 3);
  const double u = f - static_cast<double>(i);
  const auto channel = [&](int c) {
    return static_cast<int>(std::lround(kRamp[i][c] + u * (kRamp[i + 1][c] - kRamp[i][c])));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(0), channel(1), channel(2));
}

std::string timeseries_svg(const sim::EpisodeLog& log) {
  constexpr double kWidth = 960.0, kLeft = 70.0, kPanelWidth = 700.0, kPanelHeight = 150.0, kGap = 50.0, kTop = 70.0;
  constexpr std::size_t kMaxHumanLines = 8;  // the humans that came nearest
  // Hall's proxemic distances (The Hidden Dimension, 1966), centre to centre as metrics.md measures.
  constexpr std::array<std::pair<double, const char*>, 3> kProxemics = {{{0.45, "intimate"}, {1.2, "personal"}, {3.6, "social"}}};
  static constexpr std::array<const char*, kMaxHumanLines> kHumanColours = {"#e6550d", "#a63603", "#fd8d3c", "#7f2704",
                                                                          "#d94801", "#f16913", "#8c2d04", "#fdae6b"};
  const std::size_t n = log.steps.size();
  std::vector<double> vx(n), cmd_vx(n), omega(n), cmd_omega(n);
  std::vector<bool> present_mode(kModes.size(), false);
  // Each human's distance per step (NaN while absent) and its minimum.
  std::vector<int> ids;  // in order of appearance
  std::unordered_map<int, std::size_t> index_of;
  std::vector<std::vector<double>> human_distance;
  std::vector<double> human_min;
  double human_radius = 0.3;
  for (std::size_t k = 0; k < n; ++k) {
    const sim::StepSample& s = log.steps[k];
    vx[k] = s.robot_velocity.vx;
    cmd_vx[k] = s.command.vx;
    omega[k] = s.robot_velocity.omega;
    cmd_omega[k] = s.command.omega;
    for (std::size_t m = 0; m < kModes.size(); ++m) present_mode[m] = present_mode[m] || kModes[m] == s.mode;
    const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(s.human_begin) + s.human_count, log.humans.size());
    for (std::size_t i = s.human_begin; i < end; ++i) {
      const sim::HumanSample& h = log.humans[i];
      const auto [it, added] = index_of.try_emplace(h.id, ids.size());
      if (added) {
        ids.push_back(h.id);
        human_distance.emplace_back(n, kNaN);
        human_min.push_back(kInf);
      }
      const std::size_t j = it->second;
      const double d = planar_norm(s.robot.x - h.x, s.robot.y - h.y);
      human_distance[j][k] = d;
      if (d < human_min[j]) human_min[j] = d;
      human_radius = h.radius;
    }
  }
  std::vector<std::size_t> nearest(ids.size());
  for (std::size_t j = 0; j < nearest.size(); ++j) nearest[j] = j;
  std::stable_sort(nearest.begin(), nearest.end(), [&](std::size_t a, std::size_t b) { return human_min[a] < human_min[b]; });
  if (nearest.size() > kMaxHumanLines) nearest.resize(kMaxHumanLines);
  double max_distance = 0.0;
  for (const std::size_t j : nearest)
    for (const double d : human_distance[j])
      if (std::isfinite(d)) max_distance = std::max(max_distance, d);

  const double t0 = log.steps.empty() ? 0.0 : std::min(0.0, log.steps.front().t);
  double t1 = std::max(log.end_time, log.steps.empty() ? 0.0 : log.steps.back().t);
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const auto [v0, v1] = signed_range({&vx, &cmd_vx}, 0.1);
  const auto [w0, w1] = signed_range({&omega, &cmd_omega}, 0.1);
  // Distances: from 0 to the farthest of the nearest humans, at most 5 m (beyond the social
  // distance nothing is read off this panel), at least 1 m.
  const double d1 = std::clamp(nice_top(max_distance, 1.0), 1.0, 5.0);
  const auto panel = [&](int i, double y0, double y1) {
    return Panel{kLeft, kTop + i * (kPanelHeight + kGap), kPanelWidth, kPanelHeight, t0, t1, y0, y1};
  };
  const Panel speed = panel(0, v0, v1), turn = panel(1, w0, w1), dist = panel(2, 0.0, d1);
  const double height = dist.top + dist.height + 45.0;

  const std::string title = plot::title_of(log);
  std::string svg = plot::svg_open(kWidth, height, title);
  svg += fmt::format("<text x=\"{:.0f}\" y=\"20\" {} font-size=\"14\">{}</text>\n", kLeft, kFont, title);
  // The legend: the modes present, the command, the events present.
  double x = kLeft;
  const auto legend = [&](const std::string& stroke, const char* dash, const std::string& label, double width) {
    svg += fmt::format(
        "<line x1=\"{0:.0f}\" y1=\"40\" x2=\"{1:.0f}\" y2=\"40\" stroke=\"{2}\" stroke-width=\"3\"{3}/>"
        "<text x=\"{4:.0f}\" y=\"44\" {5} font-size=\"12\">{6}</text>\n",
        x, x + 22, stroke, dash, x + 27, kFont, label);
    x += width;
  };
  for (std::size_t m = 0; m < kModes.size(); ++m)
    if (present_mode[m]) legend(mode_colour(kModes[m]), "", to_string(kModes[m]), 105);
  legend("#555", " stroke-dasharray=\"5,3\"", "command", 90);
  if (!log.contacts.empty()) legend("#000", " stroke-dasharray=\"4,3\"", "contact", 80);
  if (!log.planner_events.empty()) legend("#8c564b", " stroke-dasharray=\"1,3\"", "planner event", 110);

  const auto labelled = [&](const Panel& p, const char* label) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" font-weight=\"bold\">{}</text>\n", p.left,
                       p.top - 6, kFont, label);
  };
  // A signed speed: the actual coloured by mode, the command dashed beside it, a zero line.
  const auto speed_panel = [&](const Panel& p, const char* unit, const char* label, const std::vector<double>& actual,
                               const std::vector<double>& command) {
    draw_axes(svg, p, unit, false);
    labelled(p, label);
    draw_level(svg, p, 0.0, "0");
    draw_series(svg, p, log, command, "stroke=\"#555\" stroke-width=\"1.2\" stroke-dasharray=\"5,3\"");
    draw_mode_series(svg, p, log, actual);
    draw_events(svg, p, log);
  };
  speed_panel(speed, "m/s", "forward speed v<tspan baseline-shift=\"sub\" font-size=\"9\">x</tspan> (negative: reversing)", vx,
              cmd_vx);
  speed_panel(turn, "rad/s", "angular speed ω (positive: turning left)", omega, cmd_omega);
  draw_axes(svg, dist, "m", true);
  labelled(dist, "distance to each human (centres)");
  draw_level(svg, dist, log.robot_radius + human_radius, "contact", true);
  for (const auto& [d, name] : kProxemics) draw_level(svg, dist, d, name);
  for (std::size_t r = 0; r < nearest.size(); ++r) {
    const std::size_t j = nearest[r];
    const char* colour = kHumanColours[r];
    std::vector<double> shown = human_distance[j];  // beyond the panel's range: not drawn (not a flat line)
    for (double& d : shown) d = d > d1 ? kNaN : d;
    draw_series(svg, dist, log, shown, fmt::format("stroke=\"{}\" stroke-width=\"1.8\"", colour));
    const double ly = dist.top + 10.0 + static_cast<double>(r) * 14.0;
    svg += fmt::format(
        "<line x1=\"{0:.0f}\" y1=\"{1:.1f}\" x2=\"{2:.0f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
        "<text x=\"{4:.0f}\" y=\"{5:.1f}\" {6} font-size=\"10\">H{7} (min {8} m)</text>\n",
        dist.left + dist.width + 70, ly, dist.left + dist.width + 84, colour, dist.left + dist.width + 87, ly + 3, kFont,
        ids[j], fixed(human_min[j], 2));
  }
  if (ids.size() > nearest.size()) {
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.1f}\" {} font-size=\"10\" fill=\"#666\">+{} farther</text>\n",
                       dist.left + dist.width + 70, dist.top + 14.0 + static_cast<double>(nearest.size()) * 14.0, kFont,
                       ids.size() - nearest.size());
  }
  draw_events(svg, dist, log);
  if (ids.empty()) {
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" text-anchor=\"middle\" fill=\"#666\">"
        "no human present</text>\n",
        dist.left + dist.width / 2, dist.top + dist.height / 2, kFont);
  }
  return svg + "</svg>\n";
}

std::string beliefs_svg(const sim::EpisodeLog& log) {
  constexpr double kWidth = 820.0, kLeft = 70.0, kPanelWidth = 560.0, kPanelHeight = 140.0;
  constexpr std::size_t kMaxHumans = 4;
  static constexpr std::array<const char*, 8> kGoalColours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                              "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  std::vector<int> humans;
  for (const sim::BeliefSample& b : log.beliefs)
    if (std::find(humans.begin(), humans.end(), b.human) == humans.end() && humans.size() < kMaxHumans) humans.push_back(b.human);
  const double t0 = log.steps.empty() ? 0.0 : std::min(0.0, log.steps.front().t);
  double t1 = std::max(log.end_time, log.steps.empty() ? 0.0 : log.steps.back().t);
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const double height = 50.0 + static_cast<double>(std::max<std::size_t>(humans.size(), 1)) * (kPanelHeight + 50.0);
  const std::string title = plot::title_of(log) + ": goal posteriors";
  std::string svg = plot::svg_open(kWidth, height, title);
  svg += fmt::format("<text x=\"{:.0f}\" y=\"20\" {} font-size=\"14\">{}</text>\n", kLeft, kFont, title);
  for (std::size_t h = 0; h < humans.size(); ++h) {
    const Panel p{kLeft, 50.0 + static_cast<double>(h) * (kPanelHeight + 50.0), kPanelWidth, kPanelHeight, t0, t1, 0.0, 1.0};
    draw_axes(svg, p, "P(goal)", h + 1 == humans.size());
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\">human {}</text>\n", p.left, p.top - 6, kFont, humans[h]);
    // One polyline per goal, in order of first appearance; a goal is its position (to 1 cm).
    std::vector<std::pair<Point2D, std::string>> goals;
    for (const sim::BeliefSample& b : log.beliefs) {
      if (b.human != humans[h]) continue;
      auto g = std::find_if(goals.begin(), goals.end(),
                            [&](const auto& x) { return distance(x.first, Point2D{b.goal_x, b.goal_y}) < 0.01; });
      if (g == goals.end()) {
        goals.push_back({{b.goal_x, b.goal_y}, {}});
        g = goals.end() - 1;
      }
      g->second += fmt::format("{:.1f},{:.1f} ", p.px(b.t), p.py(std::clamp(b.probability, 0.0, 1.0)));
    }
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const char* colour = kGoalColours[g % kGoalColours.size()];
      svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", goals[g].second, colour);
      if (g < 8) {
        const double y = p.top + 10.0 + static_cast<double>(g) * 16.0;
        svg += fmt::format("<line x1=\"{0:.0f}\" y1=\"{1:.1f}\" x2=\"{2:.0f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
                           "<text x=\"{4:.0f}\" y=\"{5:.1f}\" {6} font-size=\"11\">goal ({7:.1f}, {8:.1f})</text>\n",
                           p.left + p.width + 12, y, p.left + p.width + 32, colour, p.left + p.width + 38, y + 4, kFont,
                           goals[g].first.x, goals[g].first.y);
      }
    }
  }
  return svg + "</svg>\n";
}

}  // namespace hanav::framework::eval
