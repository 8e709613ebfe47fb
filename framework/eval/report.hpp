// The HTML report of `hanav eval`: one self-contained page (inline CSS, no scripts, nothing
// fetched from the network) with the summary tables and, per run, its metrics, expectation
// results and figures.
//
// The figures are not embedded: each run names its SVG files by a path relative to the report
// (e.g. "runs/narrow_corridor/cohan/seed_1/timeseries.svg"), so the page stays small and the files
// stay usable on their own. A path that is not relative (absolute, or with a scheme such as
// "http:") is listed as text, not linked. All text from runs and scenarios is escaped.
#pragma once

#include <string>
#include <vector>

#include "framework/eval/expectations.hpp"
#include "framework/eval/summary.hpp"

namespace hanav::framework::eval {

struct ReportRun {
  RunRecord record;
  std::string end_reason;  // EpisodeLog::end_reason
  std::vector<ExpectationResult> expectations;
  std::string timeseries_svg;  // relative paths; empty: not shown
  std::string trajectory_svg;
  std::string folder;  // the run's folder (CSV files, metrics.json, player.html); empty: no links
  std::string beliefs_svg;  // goal posteriors (goal_bayes runs); empty: not shown
};

std::string report_html(const std::vector<GroupSummary>& groups, const std::vector<ReportRun>& runs,
                        const std::string& title);

// True for a relative reference without a scheme ("runs/a/b.svg"; not "/x", "//host/x", "http:x").
bool is_relative_reference(const std::string& path);

}  // namespace hanav::framework::eval
