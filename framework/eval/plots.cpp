// SVG time series and trajectory figures of one episode (plots.hpp).
#include "framework/eval/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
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
  for (double i = 0.0; p.y0 + i * ty <= p.y1 + 1e-9; i += 1.0) {
    const double y = p.y0 + i * ty;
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

void draw_contacts(std::string& svg, const Panel& p, const sim::EpisodeLog& log) {
  for (const sim::ContactEvent& c : log.contacts) {
    if (c.t < p.t0 || c.t > p.t1) continue;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#000\" "
        "stroke-dasharray=\"4,3\"><title>contact at {3} s</title></line>\n",
        p.px(c.t), p.top, p.top + p.height, fixed(c.t, 2));
  }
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
  constexpr double kWidth = 820.0, kHeight = 540.0, kLeft = 70.0, kPanelWidth = 730.0, kPanelHeight = 180.0;
  std::vector<double> speed(log.steps.size()), distance(log.steps.size(), kNaN);
  double max_speed = 0.0, max_distance = 0.0;
  bool any_human = false;
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    const sim::StepSample& s = log.steps[k];
    speed[k] = planar_norm(s.robot_velocity.vx, s.robot_velocity.vy);
    if (std::isfinite(speed[k])) max_speed = std::max(max_speed, speed[k]);
    const std::size_t end =
        std::min<std::size_t>(static_cast<std::size_t>(s.human_begin) + s.human_count, log.humans.size());
    for (std::size_t i = s.human_begin; i < end; ++i) {
      const double d = planar_norm(s.robot.x - log.humans[i].x, s.robot.y - log.humans[i].y);
      if (!(distance[k] <= d)) distance[k] = d;  // also replaces the initial NaN
    }
    if (std::isfinite(distance[k])) {
      any_human = true;
      max_distance = std::max(max_distance, distance[k]);
    }
  }
  const double t0 = log.steps.empty() ? 0.0 : std::min(0.0, log.steps.front().t);
  double t1 = std::max(log.end_time, log.steps.empty() ? 0.0 : log.steps.back().t);
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const Panel top{kLeft, 60.0, kPanelWidth, kPanelHeight, t0, t1, 0.0, nice_top(max_speed, 0.1)};
  const Panel bottom{kLeft, 60.0 + kPanelHeight + 60.0, kPanelWidth, kPanelHeight, t0, t1,
                     0.0,   nice_top(max_distance, 1.0)};

  const std::string title = plot::title_of(log);
  std::string svg = plot::svg_open(kWidth, kHeight, title);
  svg += fmt::format("<text x=\"{:.0f}\" y=\"20\" {} font-size=\"14\">{}</text>\n", kLeft, kFont, title);
  double x = kLeft;
  for (PlanningMode mode : kModes) {
    svg += fmt::format(
        "<line x1=\"{0:.0f}\" y1=\"38\" x2=\"{1:.0f}\" y2=\"38\" stroke=\"{2}\" stroke-width=\"4\"/>"
        "<text x=\"{3:.0f}\" y=\"42\" {4} font-size=\"12\">{5}</text>\n",
        x, x + 24, mode_colour(mode), x + 30, kFont, to_string(mode));
    x += 120;
  }
  svg += fmt::format(
      "<line x1=\"{0:.0f}\" y1=\"38\" x2=\"{1:.0f}\" y2=\"38\" stroke=\"#000\" stroke-dasharray=\"4,3\"/>"
      "<text x=\"{2:.0f}\" y=\"42\" {3} font-size=\"12\">contact</text>\n",
      x, x + 24, x + 30, kFont);
  draw_axes(svg, top, "robot speed (m/s)", false);
  draw_mode_series(svg, top, log, speed);
  draw_contacts(svg, top, log);
  draw_axes(svg, bottom, "min human distance (m)", true);
  draw_mode_series(svg, bottom, log, distance);
  draw_contacts(svg, bottom, log);
  if (!any_human) {
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" {} font-size=\"12\" text-anchor=\"middle\" fill=\"#666\">"
        "no human present</text>\n",
        bottom.left + bottom.width / 2, bottom.top + bottom.height / 2, kFont);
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
