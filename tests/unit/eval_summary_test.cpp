// Aggregation over repetitions and the Markdown / CSV / JSON / text writers (framework/eval/summary.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "framework/eval/summary.hpp"

namespace ev = hanav::framework::eval;

namespace {

ev::RunRecord record(const std::string& scenario, const std::string& pipeline, std::uint64_t seed, double path_length,
                     double time_to_goal, int collisions = 0) {
  ev::RunRecord r;
  r.scenario = scenario;
  r.pipeline = pipeline;
  r.seed = seed;
  r.metrics.path_length = path_length;
  r.metrics.time_to_goal = time_to_goal;
  r.metrics.success = std::isfinite(time_to_goal);
  r.metrics.collisions = collisions;
  r.metrics.min_human_distance = 1.0 + 0.1 * static_cast<double>(seed);
  r.expectations_held = r.metrics.success && collisions == 0;
  r.end = r.metrics.success ? "goal_reached" : "timeout";
  return r;
}

std::vector<ev::RunRecord> three_groups() {
  return {record("corridor", "cohan", 1, 1.0, 10.0), record("corridor", "cohan", 2, 2.0, ev::kNaN, 2),
          record("open_space", "cohan", 1, 5.0, 7.0), record("corridor", "cohan", 3, 3.0, 14.0),
          record("corridor", "teb", 1, 4.0, ev::kNaN, 1)};
}

}  // namespace

TEST(EvalSummary, GroupsInFirstSeenOrderWithRatesAndTotals) {
  const auto groups = ev::aggregate(three_groups());
  ASSERT_EQ(groups.size(), 3U);
  EXPECT_EQ(groups[0].scenario, "corridor");
  EXPECT_EQ(groups[0].pipeline, "cohan");
  EXPECT_EQ(groups[1].scenario, "open_space");
  EXPECT_EQ(groups[2].pipeline, "teb");
  EXPECT_EQ(groups[0].repetitions, 3);
  EXPECT_EQ(groups[0].successes, 2);
  EXPECT_DOUBLE_EQ(groups[0].success_rate, 2.0 / 3.0);
  EXPECT_EQ(groups[0].collisions, 2);
  EXPECT_DOUBLE_EQ(groups[0].collision_rate, 1.0 / 3.0);  // one run of three had contacts
  EXPECT_EQ(groups[0].expectations_held, 2);
  EXPECT_EQ(groups[2].collisions, 1);
  EXPECT_DOUBLE_EQ(groups[2].success_rate, 0.0);
}

TEST(EvalSummary, MeanAndSampleStdSkippingNonFiniteValues) {
  const auto groups = ev::aggregate(three_groups());
  const ev::MetricStats* length = ev::find_metric(groups[0], "path_length");
  ASSERT_NE(length, nullptr);
  EXPECT_DOUBLE_EQ(length->mean, 2.0);
  EXPECT_DOUBLE_EQ(length->std, 1.0);  // sample std of 1, 2, 3
  EXPECT_EQ(length->count, 3);

  const ev::MetricStats* time = ev::find_metric(groups[0], "time_to_goal");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->count, 2);  // the failed run's NaN is skipped
  EXPECT_DOUBLE_EQ(time->mean, 12.0);
  EXPECT_NEAR(time->std, std::sqrt(8.0), 1e-12);

  // One run: std 0. All values NaN: mean and std NaN, count 0. +inf (no human) is skipped too.
  EXPECT_DOUBLE_EQ(ev::find_metric(groups[1], "path_length")->std, 0.0);
  const ev::MetricStats* failed = ev::find_metric(groups[2], "time_to_goal");
  EXPECT_EQ(failed->count, 0);
  EXPECT_TRUE(std::isnan(failed->mean));
  EXPECT_TRUE(std::isnan(failed->std));
  EXPECT_EQ(ev::find_metric(groups[0], "min_ttc")->count, 0);  // +inf in every run
  EXPECT_EQ(ev::find_metric(groups[0], "no_such_metric"), nullptr);
}

TEST(EvalSummary, JsonRecordsHaveTheKeysAndNullsForMissingValues) {
  const auto json = nlohmann::json::parse(ev::summary_json(ev::aggregate(three_groups())));
  ASSERT_TRUE(json.is_array());
  ASSERT_EQ(json.size(), 3U);
  const auto& first = json[0];
  EXPECT_EQ(first["scenario"], "corridor");
  EXPECT_EQ(first["pipeline"], "cohan");
  EXPECT_EQ(first["repetitions"], 3);
  EXPECT_DOUBLE_EQ(first["success_rate"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(first["collisions"], 2);
  for (const std::string& name : ev::numeric_metric_names()) {
    ASSERT_TRUE(first.contains(name)) << name;
    EXPECT_TRUE(first[name].contains("mean")) << name;
    EXPECT_TRUE(first[name].contains("std")) << name;
  }
  EXPECT_DOUBLE_EQ(first["path_length"]["mean"].get<double>(), 2.0);
  EXPECT_TRUE(first["min_ttc"]["mean"].is_null());
  EXPECT_TRUE(json[2]["time_to_goal"]["mean"].is_null());
  EXPECT_TRUE(json[2]["time_to_goal"]["std"].is_null());
}

TEST(EvalSummary, MarkdownHasTableOneColumnsThenTheOtherMetrics) {
  const std::string md = ev::summary_markdown(ev::aggregate(three_groups()));
  EXPECT_NE(
      md.find("| Scenario | Pipeline | Success | Collisions | Path Length (m) | Total Time (s) | Min HRDist (m) |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| corridor | cohan | 2/3 (67%) | 2 | 2.000 ± 1.000 | 12.000 ± 2.828 (n=2) | 1.200 ± 0.100 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| corridor | teb | 0/1 (0%) | 1 | 4.000 ± 0.000 | – |"), std::string::npos) << md;
  const std::size_t second = md.find("| Scenario | Pipeline | Path efficiency |");
  ASSERT_NE(second, std::string::npos) << md;
  EXPECT_GT(second, md.find("Min HRDist"));
  EXPECT_NE(md.find("Cycle p95 (ms)", second), std::string::npos);
}

TEST(EvalSummary, MarkdownEscapesPipesInNames) {
  std::vector<ev::RunRecord> records = {record("a|b", "cohan", 1, 1.0, 1.0)};
  EXPECT_NE(ev::summary_markdown(ev::aggregate(records)).find("| a\\|b | cohan |"), std::string::npos);
}

TEST(EvalSummary, CsvHasOneRowPerGroupAndAMeanStdPairPerMetric) {
  const std::string csv = ev::summary_csv(ev::aggregate(three_groups()));
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = csv.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(csv.substr(start, end - start));
  }
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0].rfind("scenario,pipeline,overrides,repetitions,success_rate,collisions,collision_rate,expectations_held,"
                           "time_to_goal_mean,time_to_goal_std,path_length_mean,path_length_std,",
                           0),
            0U)
      << lines[0];
  const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  EXPECT_EQ(columns(lines[0]), 8 + 2 * static_cast<long>(ev::numeric_metric_names().size()));
  for (const std::string& line : lines) EXPECT_EQ(columns(line), columns(lines[0])) << line;
  EXPECT_EQ(lines[1].rfind("corridor,cohan,,3,0.666667,2,0.333333,2,12.000000,2.828427,2.000000,1.000000,", 0), 0U)
      << lines[1];
  EXPECT_EQ(lines[3].rfind("corridor,teb,,1,0.000000,1,1.000000,0,,,4.000000,0.000000,", 0), 0U) << lines[3];
}

TEST(EvalSummary, EpisodeJsonHasEveryMetricsKey) {
  ev::EpisodeMetrics m;
  m.success = true;
  m.collisions = 0;
  m.time_to_goal = 16.0;
  m.path_length = 9.2;
  m.human_delays = {{1, 12.0, 10.0, 2.0}};
  m.human_delay = 2.0;
  m.modes = {{hanav::PlanningMode::kSingleBand, 0.0, 3.0}, {hanav::PlanningMode::kDualBand, 3.0, 13.0}};
  m.cycle_ms = {5.0, 9.0, 11.0, 12.0};
  const auto json = nlohmann::json::parse(ev::episode_metrics_json(m));
  for (const char* key : {"success",
                          "collisions",
                          "time_to_goal",
                          "path_length",
                          "path_efficiency",
                          "min_human_distance",
                          "min_clearance",
                          "mean_clearance",
                          "intimate_pct",
                          "personal_pct",
                          "social_pct",
                          "min_ttc",
                          "ttc_below_5s_pct",
                          "time_not_moving",
                          "mean_jerk",
                          "heading_changes",
                          "human_delay",
                          "human_delay_per_human",
                          "modes",
                          "cycle_ms",
                          "solver_iterations"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["success"], true);
  EXPECT_DOUBLE_EQ(json["time_to_goal"].get<double>(), 16.0);
  EXPECT_TRUE(json["min_human_distance"].is_null());  // +inf
  EXPECT_TRUE(json["path_efficiency"].is_null());     // NaN
  EXPECT_EQ(json["modes"][1]["mode"], "DualBand");
  EXPECT_DOUBLE_EQ(json["modes"][1]["duration"].get<double>(), 13.0);
  EXPECT_EQ(json["human_delay_per_human"][0]["id"], 1);
  EXPECT_DOUBLE_EQ(json["cycle_ms"]["p99"].get<double>(), 11.0);
  EXPECT_TRUE(json["solver_iterations"]["median"].is_null());

  const std::string text = ev::episode_metrics_text(m);
  EXPECT_NE(text.find("success            yes (time_to_goal 16.00 s)"), std::string::npos) << text;
  EXPECT_NE(text.find("DualBand at 3.00 s for 13.00 s"), std::string::npos) << text;
}
