// Scenario expectations against one run's metrics and log (rules in expectations.hpp).
#include "framework/eval/expectations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hanav::framework::eval {

namespace {

bool is_mode_name(const std::string& name) {
  for (PlanningMode mode :
       {PlanningMode::kSingleBand, PlanningMode::kDualBand, PlanningMode::kVelObs, PlanningMode::kBackoff}) {
    if (name == to_string(mode)) return true;
  }
  return false;
}

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out.empty() ? "(none)" : out;
}

std::string unknown_modes(const std::vector<std::string>& names) {
  std::vector<std::string> unknown;
  for (const std::string& name : names) {
    if (!is_mode_name(name)) unknown.push_back("'" + name + "'");
  }
  return unknown.empty() ? "" : "unknown mode " + join(unknown, ", ") + " (SingleBand, DualBand, VelObs, Backoff)";
}

ExpectationResult check_modes_visited(const std::vector<std::string>& wanted, const std::vector<std::string>& visited) {
  ExpectationResult r{"modes_visited", false, ""};
  if (const std::string unknown = unknown_modes(wanted); !unknown.empty()) {
    r.detail = unknown;
    return r;
  }
  std::size_t matched = 0;
  for (const std::string& mode : visited) {
    if (matched < wanted.size() && mode == wanted[matched]) ++matched;
  }
  r.held = matched == wanted.size();
  r.detail = fmt::format("visited {} {} {}", join(visited, " > "), r.held ? "contains" : "does not contain",
                         join(wanted, " > "));
  if (!r.held) r.detail += fmt::format(" (matched up to {})", matched == 0 ? "nothing" : wanted[matched - 1]);
  return r;
}

ExpectationResult check_modes_not_visited(const std::vector<std::string>& banned,
                                          const std::vector<std::string>& visited) {
  ExpectationResult r{"modes_not_visited", false, ""};
  if (const std::string unknown = unknown_modes(banned); !unknown.empty()) {
    r.detail = unknown;
    return r;
  }
  std::vector<std::string> seen;
  for (const std::string& mode : banned) {
    if (std::find(visited.begin(), visited.end(), mode) != visited.end()) seen.push_back(mode);
  }
  r.held = seen.empty();
  r.detail =
      r.held ? fmt::format("none of {} visited", join(banned, ", ")) : fmt::format("visited {}", join(seen, ", "));
  return r;
}

ExpectationResult check_humans_reached(const std::vector<int>& ids, const sim::EpisodeLog& log) {
  ExpectationResult r{"human_reached_goal", true, ""};
  std::vector<std::string> parts;
  for (int id : ids) {
    const auto it = std::find_if(log.human_outcomes.begin(), log.human_outcomes.end(),
                                 [&](const sim::HumanOutcome& o) { return o.id == id; });
    if (it == log.human_outcomes.end()) {
      r.held = false;
      parts.push_back(fmt::format("human {}: not in the run", id));
    } else if (!it->has_goal) {
      r.held = false;
      parts.push_back(fmt::format("human {}: has no goal", id));
    } else if (!std::isfinite(it->reached_time)) {
      r.held = false;
      parts.push_back(fmt::format("human {}: did not reach its goal", id));
    } else {
      parts.push_back(fmt::format("human {}: reached at {:.2f} s", id, it->reached_time));
    }
  }
  r.detail = join(parts, "; ");
  return r;
}

}  // namespace

std::vector<std::string> visited_modes(const EpisodeMetrics& metrics) {
  std::vector<std::string> out;
  for (const ModeSegment& s : metrics.modes) {
    if (out.empty() || out.back() != to_string(s.mode)) out.emplace_back(to_string(s.mode));
  }
  return out;
}

std::vector<ExpectationResult> check_expectations(const scenario::Expectations& expect, const EpisodeMetrics& metrics,
                                                  const sim::EpisodeLog& log) {
  std::vector<ExpectationResult> results;
  if (expect.success) {
    const bool held = metrics.success == *expect.success;
    results.push_back({"success", held,
                       fmt::format("success {} (expected {}; end: {})", metrics.success, *expect.success,
                                   log.end_reason.empty() ? sim::to_string(log.end) : log.end_reason)});
  }
  if (expect.collisions) {
    const bool held = metrics.collisions <= *expect.collisions;
    results.push_back({"collisions", held,
                       fmt::format("collisions {} {} {}", metrics.collisions, held ? "<=" : ">", *expect.collisions)});
  }
  if (expect.min_human_distance) {
    const double d = metrics.min_human_distance;
    const bool held = d >= *expect.min_human_distance;
    results.push_back({"min_human_distance", held,
                       std::isinf(d) ? std::string("min_human_distance: no human was ever present")
                                     : fmt::format("min_human_distance {:.2f} {} {}", d, held ? ">=" : "<",
                                                   *expect.min_human_distance)});
  }
  if (expect.max_time) {
    const double t = metrics.time_to_goal;
    const bool held = std::isfinite(t) && t <= *expect.max_time;
    results.push_back({"max_time", held,
                       std::isfinite(t)
                           ? fmt::format("time_to_goal {:.2f} {} {}", t, held ? "<=" : ">", *expect.max_time)
                           : fmt::format("time_to_goal: goal not reached (ended at {:.2f} s, limit {})", log.end_time,
                                         *expect.max_time)});
  }
  const std::vector<std::string> visited = visited_modes(metrics);
  if (!expect.modes_visited.empty()) results.push_back(check_modes_visited(expect.modes_visited, visited));
  if (!expect.modes_not_visited.empty()) results.push_back(check_modes_not_visited(expect.modes_not_visited, visited));
  if (!expect.human_reached_goal.empty()) results.push_back(check_humans_reached(expect.human_reached_goal, log));
  return results;
}

bool all_held(const std::vector<ExpectationResult>& results) {
  return std::all_of(results.begin(), results.end(), [](const ExpectationResult& r) { return r.held; });
}

}  // namespace hanav::framework::eval
