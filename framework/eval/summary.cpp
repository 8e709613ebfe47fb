// Aggregation over repetitions and the Markdown / CSV / JSON / text writers (summary.hpp).
#include "framework/eval/summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "framework/eval/text.hpp"

namespace hanav::framework::eval {

namespace {

using Json = nlohmann::ordered_json;

Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

// Markdown cells: a '|' in a name would split the cell.
std::string md_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string success_cell(const GroupSummary& g) {
  return fmt::format("{}/{} ({:.0f}%)", g.successes, g.repetitions, 100.0 * g.success_rate);
}

std::string metric_cell(const GroupSummary& g, const char* key) {
  const MetricStats* stats = find_metric(g, key);
  return stats == nullptr ? "–" : format_mean_std(*stats, g.repetitions);
}

void markdown_table(std::string& out, const std::vector<GroupSummary>& groups, const std::vector<MetricColumn>& columns,
                    bool with_counts) {
  out += "| Scenario | Pipeline |";
  if (with_counts) out += " Success | Collisions |";
  for (const MetricColumn& c : columns) out += fmt::format(" {} |", c.title);
  out += "\n|---|---|";
  if (with_counts) out += "---|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---|";
  out += "\n";
  for (const GroupSummary& g : groups) {
    out += fmt::format("| {} | {} |", md_cell(g.scenario), md_cell(g.pipeline));
    if (with_counts) out += fmt::format(" {} | {} |", success_cell(g), g.collisions);
    for (const MetricColumn& c : columns) out += fmt::format(" {} |", metric_cell(g, c.key));
    out += "\n";
  }
}

}  // namespace

const std::vector<MetricColumn>& table_one_columns() {
  static const std::vector<MetricColumn> columns = {
      {"path_length", "Path Length (m)"}, {"time_to_goal", "Total Time (s)"}, {"min_human_distance", "Min HRDist (m)"}};
  return columns;
}

const std::vector<MetricColumn>& other_metric_columns() {
  static const std::vector<MetricColumn> columns = {{"path_efficiency", "Path efficiency"},
                                                    {"min_clearance", "Min clearance (m)"},
                                                    {"mean_clearance", "Mean clearance (m)"},
                                                    {"intimate_pct", "Intimate (%)"},
                                                    {"personal_pct", "Personal (%)"},
                                                    {"social_pct", "Social (%)"},
                                                    {"min_ttc", "Min TTC (s)"},
                                                    {"ttc_below_5s_pct", "TTC < 5 s (%)"},
                                                    {"time_not_moving", "Not moving (s)"},
                                                    {"mean_jerk", "Mean jerk (m/s³)"},
                                                    {"heading_changes", "Heading changes (rad)"},
                                                    {"human_delay", "Human delay (s)"},
                                                    {"cycle_ms_median", "Cycle median (ms)"},
                                                    {"cycle_ms_p95", "Cycle p95 (ms)"},
                                                    {"cycle_ms_p99", "Cycle p99 (ms)"},
                                                    {"cycle_ms_max", "Cycle max (ms)"},
                                                    {"solver_iterations_median", "Iterations median"},
                                                    {"solver_iterations_max", "Iterations max"}};
  return columns;
}

std::vector<GroupSummary> aggregate(const std::vector<RunRecord>& records) {
  std::vector<GroupSummary> groups;
  std::vector<std::vector<const RunRecord*>> members;
  for (const RunRecord& r : records) {
    std::size_t i = 0;
    while (i < groups.size() && (groups[i].scenario != r.scenario || groups[i].pipeline != r.pipeline)) ++i;
    if (i == groups.size()) {
      groups.push_back({});
      groups.back().scenario = r.scenario;
      groups.back().pipeline = r.pipeline;
      groups.back().overrides = r.overrides;
      members.emplace_back();
    }
    members[i].push_back(&r);
  }
  const std::vector<std::string>& names = numeric_metric_names();
  for (std::size_t i = 0; i < groups.size(); ++i) {
    GroupSummary& g = groups[i];
    g.repetitions = static_cast<int>(members[i].size());
    int runs_with_contact = 0;
    std::vector<std::vector<double>> values(names.size());
    for (const RunRecord* r : members[i]) {
      g.successes += r->metrics.success ? 1 : 0;
      g.collisions += r->metrics.collisions;
      runs_with_contact += r->metrics.collisions > 0 ? 1 : 0;
      g.expectations_held += r->expectations_held ? 1 : 0;
      const auto numbers = numeric_metrics(r->metrics);
      for (std::size_t k = 0; k < numbers.size(); ++k) {
        if (std::isfinite(numbers[k].second)) values[k].push_back(numbers[k].second);
      }
    }
    g.success_rate = static_cast<double>(g.successes) / g.repetitions;
    g.collision_rate = static_cast<double>(runs_with_contact) / g.repetitions;
    for (std::size_t k = 0; k < names.size(); ++k) {
      MetricStats s{names[k], kNaN, kNaN, static_cast<int>(values[k].size())};
      if (s.count > 0) {
        double sum = 0.0;
        for (double v : values[k]) sum += v;
        s.mean = sum / s.count;
        double squares = 0.0;
        for (double v : values[k]) squares += (v - s.mean) * (v - s.mean);
        s.std = s.count > 1 ? std::sqrt(squares / (s.count - 1)) : 0.0;
      }
      g.metrics.push_back(std::move(s));
    }
  }
  return groups;
}

const MetricStats* find_metric(const GroupSummary& group, const std::string& name) {
  for (const MetricStats& s : group.metrics) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string format_mean_std(const MetricStats& stats, int repetitions, int precision) {
  if (stats.count == 0) return "–";
  std::string out = fixed(stats.mean, precision) + " ± " + fixed(stats.std, precision);
  if (stats.count < repetitions) out += fmt::format(" (n={})", stats.count);
  return out;
}

std::string summary_markdown(const std::vector<GroupSummary>& groups) {
  std::string out =
      "Mean ± sample standard deviation over the repetitions; (n=k): the metric was defined in k runs.\n\n";
  markdown_table(out, groups, table_one_columns(), true);
  out += "\n";
  markdown_table(out, groups, other_metric_columns(), false);
  return out;
}

std::string summary_csv(const std::vector<GroupSummary>& groups) {
  std::string out = "scenario,pipeline,overrides,repetitions,success_rate,collisions,collision_rate,expectations_held";
  for (const std::string& name : numeric_metric_names()) out += fmt::format(",{0}_mean,{0}_std", name);
  out += "\n";
  for (const GroupSummary& g : groups) {
    std::string overrides;
    for (const std::string& o : g.overrides) overrides += (overrides.empty() ? "" : ";") + o;
    out += fmt::format("{},{},{},{},{},{},{},{}", csv_field(g.scenario), csv_field(g.pipeline), csv_field(overrides),
                       g.repetitions,
                       fixed(g.success_rate, 6), g.collisions, fixed(g.collision_rate, 6), g.expectations_held);
    for (const MetricStats& s : g.metrics) out += fmt::format(",{},{}", fixed(s.mean, 6), fixed(s.std, 6));
    out += "\n";
  }
  return out;
}

std::string summary_json(const std::vector<GroupSummary>& groups) {
  Json array = Json::array();
  for (const GroupSummary& g : groups) {
    Json record;
    record["scenario"] = g.scenario;
    record["pipeline"] = g.pipeline;
    record["overrides"] = g.overrides;
    record["repetitions"] = g.repetitions;
    record["success_rate"] = g.success_rate;
    record["collisions"] = g.collisions;
    record["collision_rate"] = g.collision_rate;
    record["expectations_held"] = g.expectations_held;
    for (const MetricStats& s : g.metrics)
      record[s.name] = {{"mean", number(s.mean)}, {"std", number(s.std)}, {"count", s.count}};
    array.push_back(std::move(record));
  }
  return array.dump(2) + "\n";
}

std::string episode_metrics_json(const EpisodeMetrics& m) {
  Json j;
  j["success"] = m.success;
  j["collisions"] = m.collisions;
  for (const auto& [name, value] : numeric_metrics(m)) {
    if (name.starts_with("cycle_ms_") || name.starts_with("solver_iterations_")) continue;  // nested below
    j[name] = number(value);
  }
  Json delays = Json::array();
  for (const HumanDelay& d : m.human_delays) {
    delays.push_back(
        {{"id", d.id}, {"with_robot", d.with_robot}, {"without_robot", d.without_robot}, {"delay", d.delay}});
  }
  j["human_delay_per_human"] = std::move(delays);
  Json modes = Json::array();
  for (const ModeSegment& s : m.modes)
    modes.push_back({{"mode", to_string(s.mode)}, {"start", s.start}, {"duration", s.duration}});
  j["modes"] = std::move(modes);
  j["cycle_ms"] = {{"median", number(m.cycle_ms.median)},
                   {"p95", number(m.cycle_ms.p95)},
                   {"p99", number(m.cycle_ms.p99)},
                   {"max", number(m.cycle_ms.max)}};
  j["solver_iterations"] = {{"median", number(m.solver_iterations.median)}, {"max", number(m.solver_iterations.max)}};
  return j.dump(2);
}

std::string episode_metrics_text(const EpisodeMetrics& m) {
  const auto v = [](double value, int precision) { return fixed(value, precision, "n/a"); };
  std::string out;
  out += fmt::format("success            {}{}\n", m.success ? "yes" : "no",
                     m.success ? " (time_to_goal " + v(m.time_to_goal, 2) + " s)" : "");
  out += fmt::format("collisions         {}\n", m.collisions);
  out += fmt::format("path_length        {} m (efficiency {})\n", v(m.path_length, 3), v(m.path_efficiency, 3));
  out += fmt::format("min_human_distance {} m (clearance min {} m, mean {} m)\n", v(m.min_human_distance, 3),
                     v(m.min_clearance, 3), v(m.mean_clearance, 3));
  out += fmt::format("proxemics          intimate {} %, personal {} %, social {} %\n", v(m.intimate_pct, 1),
                     v(m.personal_pct, 1), v(m.social_pct, 1));
  out +=
      fmt::format("min_ttc            {} s (below 5 s in {} % of steps)\n", v(m.min_ttc, 2), v(m.ttc_below_5s_pct, 1));
  out += fmt::format("time_not_moving    {} s\n", v(m.time_not_moving, 2));
  out += fmt::format("smoothness         mean jerk {} m/s^3, heading changes {} rad\n", v(m.mean_jerk, 3),
                     v(m.heading_changes, 3));
  out += std::isfinite(m.human_delay) ? fmt::format("human_delay        {} s (mean over {} humans)\n",
                                                    v(m.human_delay, 2), m.human_delays.size())
                                      : std::string("human_delay        n/a\n");
  std::string modes;
  for (const ModeSegment& s : m.modes) {
    modes += fmt::format("{}{} at {} s for {} s", modes.empty() ? "" : ", ", to_string(s.mode), v(s.start, 2),
                         v(s.duration, 2));
  }
  out += fmt::format("time_in_modes      {}\n", mode_time_totals(m.modes));
  out += fmt::format("modes              {}\n", modes.empty() ? "(no steps)" : modes);
  out += fmt::format("cycle_ms           median {}, p95 {}, p99 {}, max {}\n", v(m.cycle_ms.median, 2),
                     v(m.cycle_ms.p95, 2), v(m.cycle_ms.p99, 2), v(m.cycle_ms.max, 2));
  out += fmt::format("solver_iterations  median {}, max {}\n", v(m.solver_iterations.median, 1),
                     v(m.solver_iterations.max, 0));
  return out;
}

}  // namespace hanav::framework::eval
