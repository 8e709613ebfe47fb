// humans_markdown (scenario.hpp): the simulated humans of a scenario, as a markdown section.
#include <fmt/format.h>

#include <string>

#include "framework/config/param_validation.hpp"
#include "framework/scenario/scenario.hpp"

namespace hanav::framework::scenario {
namespace {

std::string parameters_text(const Params& params) {
  std::string out;
  for (const auto& [name, value] : params.values()) {
    if (!out.empty()) out += ", ";
    out += name + " " + format_param_value(value);
  }
  return out.empty() ? "(none)" : out;
}

}  // namespace

std::string humans_markdown(const Scenario& s) {
  std::string out = fmt::format("### {}\n\n", s.name);
  const Perception& p = s.run.perception;
  out += fmt::format(
      "Tracker: field of view {:.3g} rad, range {:.3g} m, occlusion {}, noise {:.3g} m / {:.3g} m/s, {:.3g} Hz.\n\n",
      p.field_of_view, p.range, p.occlusion ? "on" : "off", p.position_noise, p.velocity_noise, p.rate_hz);
  if (!s.humans.empty()) {
    out += "| human | model | speed (m/s) | radius (m) | parameters |\n|---|---|---|---|---|\n";
    for (const Human& h : s.humans)
      out += fmt::format("| {} | {} | {:.3g} | {:.3g} | {} |\n", h.agent.id, h.model, h.agent.speed, h.agent.radius,
                         parameters_text(h.params));
    out += "\n";
  }
  if (s.crowd) {
    const Crowd& c = *s.crowd;
    out += fmt::format("Crowd: {} × {}, desired speed N({:.3g}, {:.3g}) m/s, {}; parameters: {}.\n\n", c.count, c.model,
                       c.speed.mean, c.speed.std, c.respawn ? "new goals on arrival" : "one goal each",
                       parameters_text(c.params));
  }
  if (s.replay) out += fmt::format("Replay: {} (up to {} pedestrians at a time).\n\n", s.replay->file.filename().string(),
                                   s.replay->max_humans);
  return out;
}

}  // namespace hanav::framework::scenario
