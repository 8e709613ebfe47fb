// The self-contained HTML report (report.hpp).
#include "framework/eval/report.hpp"

#include <fmt/format.h>

#include <cctype>

#include "framework/eval/text.hpp"

namespace hanav::framework::eval {

namespace {

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:2em;color:#222;max-width:1400px}
table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}
th{background:#eee}td.name,th.name{text-align:left}.held{color:#1a7f37}.violated{color:#c62828;font-weight:bold}
.run{border-top:2px solid #888;margin-top:2em;padding-top:0.5em}.figures img{max-width:100%;margin:0.3em 0}
.scroll{overflow-x:auto}code{background:#f4f4f4;padding:0 3px})";

// Percent-encodes what is not an unreserved URI character or '/', then escapes for the attribute.
std::string encode_path(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return escape_xml(out);
}

// A link to a relative path, or the text with a note when the path is not relative.
std::string link(const std::string& path, const std::string& text) {
  if (!is_relative_reference(path)) return "<code>" + escape_xml(path) + "</code> is not a relative path; not linked";
  return fmt::format("<a href=\"{}\">{}</a>", encode_path(path), escape_xml(text));
}

void summary_table(std::string& html, const std::vector<GroupSummary>& groups, const std::vector<MetricColumn>& columns,
                   bool with_counts) {
  html += "<div class=\"scroll\"><table>\n<tr><th class=\"name\">Scenario</th><th class=\"name\">Pipeline</th>";
  if (with_counts) html += "<th>Success</th><th>Collisions</th>";
  for (const MetricColumn& c : columns) html += "<th>" + escape_xml(c.title) + "</th>";
  html += "</tr>\n";
  for (const GroupSummary& g : groups) {
    html += fmt::format("<tr><td class=\"name\">{}</td><td class=\"name\">{}</td>", escape_xml(g.scenario),
                        escape_xml(g.pipeline));
    if (with_counts) {
      html += fmt::format("<td>{}/{} ({:.0f}%)</td><td>{}</td>", g.successes, g.repetitions, 100.0 * g.success_rate,
                          g.collisions);
    }
    for (const MetricColumn& c : columns) {
      const MetricStats* s = find_metric(g, c.key);
      html += "<td>" + escape_xml(s == nullptr ? "–" : format_mean_std(*s, g.repetitions)) + "</td>";
    }
    html += "</tr>\n";
  }
  html += "</table></div>\n";
}

void run_section(std::string& html, const ReportRun& run) {
  const RunRecord& r = run.record;
  const EpisodeMetrics& m = r.metrics;
  html += fmt::format("<div class=\"run\">\n<h3>{} / {} / seed {}: {}</h3>\n<p>End: <code>{}</code>{}{}</p>\n",
                      escape_xml(r.scenario), escape_xml(r.pipeline), r.seed,
                      escape_xml(outcome_text(m.success, m.collisions, run.end_reason)), escape_xml(r.end),
                      run.end_reason.empty() ? "" : " — ", escape_xml(run.end_reason));
  html += "<div class=\"scroll\"><table>\n<tr><th class=\"name\">metric</th><th>value</th></tr>\n";
  html += fmt::format("<tr><td class=\"name\">success</td><td>{}</td></tr>\n", m.success ? "yes" : "no");
  html += fmt::format("<tr><td class=\"name\">collisions</td><td>{}</td></tr>\n", m.collisions);
  for (const auto& [name, value] : numeric_metrics(m)) {
    html += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td></tr>\n", name, fixed(value, 3, "n/a"));
  }
  std::string modes;
  for (const ModeSegment& s : m.modes) {
    modes += fmt::format("{}{} {}–{} s", modes.empty() ? "" : ", ", to_string(s.mode), fixed(s.start, 2),
                         fixed(s.start + s.duration, 2));
  }
  html += fmt::format("<tr><td class=\"name\">time in modes</td><td class=\"name\">{}</td></tr>\n",
                      escape_xml(mode_time_totals(m.modes)));
  html +=
      fmt::format("<tr><td class=\"name\">modes</td><td class=\"name\">{}</td></tr>\n", modes.empty() ? "–" : modes);
  for (const HumanDelay& d : m.human_delays) {
    html +=
        fmt::format("<tr><td class=\"name\">human {} delay</td><td>{} s ({} with, {} without the robot)</td></tr>\n",
                    d.id, fixed(d.delay, 2), fixed(d.with_robot, 2), fixed(d.without_robot, 2));
  }
  html += "</table></div>\n";
  if (!run.expectations.empty()) {
    html += "<ul>\n";
    for (const ExpectationResult& e : run.expectations) {
      html += fmt::format("<li class=\"{}\">{} {}: {}</li>\n", e.held ? "held" : "violated", e.held ? "✔" : "✘",
                          escape_xml(e.name), escape_xml(e.detail));
    }
    html += "</ul>\n";
  }
  if (!run.folder.empty()) {
    html += "<p>" + link(run.folder + "/player.html", "▶ play the episode") + " (the planner's bands, costmaps and modes over time) · Files: " +
            link(run.folder, run.folder) + "</p>\n";
  }
  html += "<div class=\"figures\">\n";
  for (const auto& [caption, path] :
       {std::pair{"time series", &run.timeseries_svg}, std::pair{"trajectory", &run.trajectory_svg},
        std::pair{"goal posteriors", &run.beliefs_svg}}) {
    if (path->empty()) continue;
    if (is_relative_reference(*path)) {
      html += fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                          encode_path(*path), caption, caption);
    } else {
      html += fmt::format("<p class=\"violated\">{}: {}</p>\n", caption, link(*path, *path));
    }
  }
  html += "</div>\n</div>\n";
}

}  // namespace

bool is_relative_reference(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.front() == '\\') return false;
  const std::size_t colon = path.find(':');
  const std::size_t slash = path.find('/');
  return colon == std::string::npos || (slash != std::string::npos && slash < colon);
}

std::string report_html(const std::vector<GroupSummary>& groups, const std::vector<ReportRun>& runs,
                        const std::string& title) {
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n<style>{1}</style>\n"
      "</head>\n<body>\n<h1>{0}</h1>\n<h2>Summary</h2>\n"
      "<p>Mean ± sample standard deviation over the repetitions; (n=k): the metric was defined in k runs "
      "(e.g. total time only for successful runs).</p>\n",
      escape_xml(title), kStyle);
  summary_table(html, groups, table_one_columns(), true);
  summary_table(html, groups, other_metric_columns(), false);
  html += fmt::format("<h2>Runs ({})</h2>\n", runs.size());
  for (const ReportRun& run : runs) run_section(html, run);
  return html + "</body>\n</html>\n";
}

}  // namespace hanav::framework::eval
