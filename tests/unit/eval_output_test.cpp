// The files of a run: CSV logs (log_io.hpp), SVG figures (plots.hpp) and the HTML report (report.hpp).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "framework/eval/csv_columns.hpp"
#include "framework/eval/log_io.hpp"
#include "framework/eval/player.hpp"
#include "framework/eval/plots.hpp"
#include "framework/eval/report.hpp"

namespace ev = hanav::framework::eval;
namespace sim = hanav::framework::sim;
namespace fs = std::filesystem;
using hanav::PlanningMode;

namespace {

// 4 s at 0.05 s: the robot drives along x at 0.5 m/s (SingleBand, DualBand, then Backoff), human 7
// walks towards it; a contact at 2 s.
sim::EpisodeLog sample_log() {
  sim::EpisodeLog log;
  log.scenario = "corridor";
  log.pipeline = "cohan";
  log.seed = 3;
  log.sim_dt = 0.05;
  log.robot_radius = 0.3;
  log.start = {1.0, 3.0, 0.0};
  log.goal = {9.0, 3.0, 0.0};
  for (int k = 0; k <= 80; ++k) {
    sim::StepSample s;
    s.t = 0.05 * k;
    s.robot = {1.0 + 0.025 * k, 3.0, k == 0 ? -1e-12 : 0.0};
    s.robot_velocity = {0.5, 0.0, 0.0};
    s.command = {0.5, 0.0, 0.0};
    s.mode = k < 20 ? PlanningMode::kSingleBand : (k < 60 ? PlanningMode::kDualBand : PlanningMode::kBackoff);
    s.human_begin = static_cast<std::uint32_t>(log.humans.size());
    s.human_count = 1;
    sim::HumanSample h;
    h.id = 7;
    h.x = 9.0 - 0.05 * k;
    h.y = 3.0;
    h.vx = -1.0;
    h.radius = 0.25;
    log.humans.push_back(h);
    log.steps.push_back(s);
  }
  log.contacts = {{2.0, 7}};
  log.human_outcomes = {{7, true, 0.0, 3.5}};
  log.cycles = {{0.0, 12.345, 8, hanav::StatusCode::kOk, PlanningMode::kSingleBand},
                {0.1, 7.5, 6, hanav::StatusCode::kNoSolution, PlanningMode::kSingleBand},
                {1.0, 9.0, 5, hanav::StatusCode::kOk, PlanningMode::kDualBand, "7", "human 7 moving, visible, 2.0 m"},
                {3.0, 4.0, 5, hanav::StatusCode::kOk, PlanningMode::kBackoff, "", "stuck beside human 7, backing off"}};
  log.end = sim::EpisodeEnd::kTimeout;
  log.end_time = 4.0;
  log.end_reason = "timeout after 4 s, \"stuck\"";
  return log;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Checks that every element is closed in order and every '&' starts a known entity; returns "" or
// the first problem.
std::string markup_problem(const std::string& text) {
  static const std::set<std::string> kVoid = {"meta", "img", "br", "hr", "link"};
  std::vector<std::string> open;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '&') {
      bool known = false;
      for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&#39;"})
        known = known || text.compare(i, std::strlen(entity), entity) == 0;
      if (!known) return "bare & at " + std::to_string(i);
    }
    if (text[i] == '>') return "stray > at " + std::to_string(i);
    if (text[i] != '<') continue;
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = text.substr(i + 1, end - i - 1);
    i = end;
    if (tag.empty() || tag[0] == '!' || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "unbalanced </" + tag.substr(1) + ">";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (tag.back() != '/' && kVoid.count(name) == 0) open.push_back(name);
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

}  // namespace

TEST(EvalLogIo, CsvFilesHaveFixedFormattingAndNoWallClockNumbers) {
  const sim::EpisodeLog log = sample_log();
  const std::string steps = ev::steps_csv(log);
  EXPECT_EQ(steps.rfind(
                "t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode\n"
                "0.000000,1.000000,3.000000,0.000000,0.500000,0.000000,0.000000,0.500000,0.000000,0.000000,SingleBand\n"
                "0.050000,1.025000,3.000000,",
                0),
            0U)
      << steps.substr(0, 300);
  EXPECT_EQ(count(steps, "\n"), 82U);
  const std::string humans = ev::humans_csv(log);
  EXPECT_EQ(humans.rfind(
                "t,id,x,y,vx,vy,theta,radius\n0.000000,7,9.000000,3.000000,-1.000000,0.000000,0.000000,0.250000\n", 0),
            0U);
  EXPECT_EQ(ev::events_csv(log),
            "t,event,object,detail\n"
            "0.000000,mode,,start -> SingleBand\n"
            "1.000000,mode,,\"SingleBand -> DualBand [bands: 7]: human 7 moving, visible, 2.0 m\"\n"
            "2.000000,contact,7,human 7\n"
            "3.000000,mode,,\"DualBand -> Backoff: stuck beside human 7, backing off\"\n"
            "3.500000,human_goal,7,reached its goal\n"
            "4.000000,end,,\"timeout: timeout after 4 s, \"\"stuck\"\"\"\n");
  const std::string timing = ev::timing_csv(log);
  EXPECT_EQ(timing.rfind("t,cycle_ms,solver_iterations,status,mode,banded,reason\n", 0), 0U) << timing;
  EXPECT_NE(timing.find("0.000000,12.345000,8,ok,SingleBand,,\n"), std::string::npos) << timing;
  EXPECT_NE(timing.find("1.000000,9.000000,5,ok,DualBand,7,\"human 7 moving, visible, 2.0 m\"\n"), std::string::npos)
      << timing;
  EXPECT_NE(timing.find("no_solution"), std::string::npos);
  for (const std::string* user_file : {&steps, &humans}) EXPECT_EQ(user_file->find("12.345"), std::string::npos);
}

TEST(EvalLogIo, SameLogGivesTheSameBytes) {
  const fs::path root = fs::path(testing::TempDir()) / "eval_log_io_test";
  fs::remove_all(root);
  sim::EpisodeLog copy = sample_log();
  ASSERT_TRUE(ev::write_log_files(sample_log(), root / "a").is_ok());
  ASSERT_TRUE(ev::write_log_files(copy, root / "b").is_ok());
  for (const char* name : {"steps.csv", "humans.csv", "events.csv", "timing.csv"}) {
    const std::string a = read_file(root / "a" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, read_file(root / "b" / name)) << name;
  }
  copy.steps[5].robot.x += 1e-3;  // and a different log gives different bytes
  EXPECT_NE(ev::steps_csv(copy), ev::steps_csv(sample_log()));
  fs::remove_all(root);
}

TEST(EvalLogIo, UnwritableFolderIsAClearError) {
  const fs::path root = fs::path(testing::TempDir()) / "eval_log_io_blocked";
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "file") << "x";
  const hanav::Status s = ev::write_log_files(sample_log(), root / "file" / "run");
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find((root / "file" / "run").string() + ": cannot create the run folder"), std::string::npos)
      << s.message();
  fs::remove_all(root);
}

TEST(EvalPlots, TimeseriesIsWellFormedAndColouredByMode) {
  const std::string svg = ev::timeseries_svg(sample_log());
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0U);
  EXPECT_EQ(markup_problem(svg), "");
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  // The speed panels, three mode stretches each: SingleBand, DualBand, Backoff; no VelObs curve.
  EXPECT_EQ(count(svg, "<polyline fill=\"none\" stroke=\"#1f77b4\""), 2U);
  EXPECT_EQ(count(svg, "<polyline fill=\"none\" stroke=\"#2ca02c\""), 2U);
  EXPECT_EQ(count(svg, "<polyline fill=\"none\" stroke=\"#d62728\""), 2U);
  EXPECT_EQ(count(svg, "<polyline fill=\"none\" stroke=\"#ff7f0e\""), 0U);
  for (const char* legend : {"SingleBand", "DualBand", "Backoff", "command", "time (s)", "forward speed v", "angular speed ω",
                             "distance to each human", ">intimate<", ">personal<", ">social<", ">contact<", "H7 (min "}) {
    EXPECT_NE(svg.find(legend), std::string::npos) << legend;
  }
  EXPECT_EQ(svg.find("VelObs"), std::string::npos);  // legends only for modes present
  EXPECT_NE(svg.find("contact at 2.00 s"), std::string::npos);
  // Signed speed: a run that reverses gets a negative axis; the command is drawn beside it.
  sim::EpisodeLog reversing = sample_log();
  for (sim::StepSample& s : reversing.steps) s.robot_velocity.vx = s.command.vx = -0.3;
  const std::string back = ev::timeseries_svg(reversing);
  EXPECT_NE(back.find(">-0.3</text>"), std::string::npos) << back;
  EXPECT_EQ(count(back, "stroke-dasharray=\"5,3\" points="), 2U);  // command vx and omega
  EXPECT_NE(ev::mode_colour(PlanningMode::kDualBand), std::string(ev::mode_colour(PlanningMode::kVelObs)));
}

TEST(EvalPlots, TimeseriesTitleIsEscapedAndEmptyLogsStillDraw) {
  sim::EpisodeLog log;
  log.scenario = "a<b&c";
  const std::string svg = ev::timeseries_svg(log);
  EXPECT_EQ(markup_problem(svg), "");
  EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_NE(svg.find("no human present"), std::string::npos);
}

TEST(EvalPlots, TrajectoryOnTheMapWithCirclesEveryHalfSecond) {
  hanav::Costmap map(hanav::GridGeometry{100, 60, 0.1, 0.0, 0.0});
  for (unsigned x = 0; x < 100; ++x) map.set(x, 0, hanav::cost::kLethal);
  const std::string svg = ev::trajectory_svg(sample_log(), map);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0U);
  EXPECT_EQ(markup_problem(svg), "");
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(count(svg, "href=\""), 1U);
  EXPECT_NE(svg.find("href=\"data:image/png;base64,"), std::string::npos);
  // 10 m x 6 m at 80 px/m: robot circles r = 0.3 m = 24 px, human circles 0.25 m = 20 px, every
  // 10 steps of 0.05 s over 81 steps: 9 each.
  EXPECT_EQ(count(svg, "r=\"24.0\""), 9U);
  EXPECT_EQ(count(svg, "r=\"20.0\""), 9U);
  // Robot in blues, humans in oranges, light to dark over time; the end poses outlined in black.
  EXPECT_NE(svg.find("fill=\"#9ecae1\" fill-opacity=\"0.35\""), std::string::npos);  // robot at 0 s
  EXPECT_NE(svg.find("fill=\"#08306b\" fill-opacity=\"0.9\" stroke=\"#000\""), std::string::npos);  // robot at the end
  EXPECT_NE(svg.find("fill=\"#fdae6b\" fill-opacity=\"0.15\""), std::string::npos);  // human at 0 s
  EXPECT_NE(svg.find("fill=\"#7f2704\" fill-opacity=\"0.9\" stroke=\"#000\""), std::string::npos);  // human at the end
  // Time labels every second (4 s run), the end's, axes in metres and a 2 m scale bar.
  EXPECT_EQ(count(svg, "class=\"time-label\""), 4U + 1U + 4U);  // robot 0-3 s and its end; the one human 0-3 s
  EXPECT_NE(svg.find(">end 4.0 s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">x (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">y (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">2 m</text></g>"), std::string::npos);
  // Snapshots: only the chosen times, each labelled.
  ev::TrajectoryOptions at;
  at.snapshots = {1.0, 2.5};
  const std::string snap = ev::trajectory_svg(sample_log(), map, at);
  EXPECT_EQ(markup_problem(snap), "");
  EXPECT_EQ(count(snap, "r=\"24.0\""), 2U);
  EXPECT_EQ(count(snap, "r=\"20.0\""), 2U);
  EXPECT_NE(snap.find(">1.0 s</text>"), std::string::npos);
  EXPECT_NE(snap.find(">2.5 s</text>"), std::string::npos);
  EXPECT_EQ(ev::time_colour(0.0), "#440154");
  EXPECT_EQ(ev::time_colour(1.0), "#fde725");
  EXPECT_NE(svg.find(">H7<"), std::string::npos);
  EXPECT_NE(svg.find("<title>start</title>"), std::string::npos);
  EXPECT_NE(svg.find("<title>goal</title>"), std::string::npos);
  EXPECT_NE(svg.find("time (s)"), std::string::npos);
}

TEST(EvalPlots, TrajectoryWithoutAMapUsesTheTrajectoriesExtent) {
  const std::string svg = ev::trajectory_svg(sample_log(), hanav::Costmap{});
  EXPECT_EQ(markup_problem(svg), "");
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"3,2\"/>"), 9U + 1U);  // the humans and the legend's symbol
}

TEST(EvalReport, SelfContainedEscapedAndLinksTheFigures) {
  ev::ReportRun run;
  run.record.scenario = "<b>corridor</b>";
  run.record.pipeline = "a&b";
  run.record.seed = 4;
  run.record.end = "timeout";
  run.record.metrics.path_length = 3.25;
  run.end_reason = "robot <stuck>";
  run.expectations = {{"min_human_distance", false, "min_human_distance 0.31 < 0.4"},
                      {"collisions", true, "collisions 0 <= 0"}};
  run.timeseries_svg = "runs/corridor-a&b-4/timeseries.svg";
  run.trajectory_svg = "/tmp/trajectory.svg";
  run.folder = "http://example.com/runs";
  ev::ReportRun second = run;
  second.record.seed = 5;
  second.timeseries_svg.clear();
  second.trajectory_svg = "runs/5/trajectory.svg";
  second.folder = "runs/5";
  ev::RunRecord r = run.record;
  const std::string html = ev::report_html(ev::aggregate({r}), {run, second}, "Eval <1>");

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_EQ(markup_problem(html.substr(html.find('\n') + 1)), "");
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_EQ(html.find("<stuck>"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;corridor&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(html.find("<title>Eval &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("robot &lt;stuck&gt;"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"runs/corridor-a%26b-4/timeseries.svg\""), std::string::npos);
  EXPECT_EQ(html.find("src=\"/tmp"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(count(html, "is not a relative path"), 3U);  // the first run's trajectory, folder and player
  EXPECT_EQ(count(html, "<img "), 2U);                   // the second run has no time series
  EXPECT_NE(html.find("<img src=\"runs/5/trajectory.svg\""), std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/5\">runs/5</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/5/player.html\">▶ play the episode</a>"), std::string::npos);
  // The header says the outcome and why (issue #13), escaped.
  EXPECT_NE(html.find("<h3>&lt;b&gt;corridor&lt;/b&gt; / a&amp;b / seed 5: failure: robot &lt;stuck&gt;</h3>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("<th>Path Length (m)</th><th>Total Time (s)</th><th>Min HRDist (m)</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>3.250 ± 0.000</td>"), std::string::npos);
  EXPECT_NE(html.find("class=\"violated\">✘ min_human_distance: min_human_distance 0.31 &lt; 0.4"), std::string::npos);
  EXPECT_NE(html.find("class=\"held\">✔ collisions"), std::string::npos);
}

TEST(EvalReport, RelativeReferences) {
  EXPECT_TRUE(ev::is_relative_reference("runs/a/b.svg"));
  EXPECT_TRUE(ev::is_relative_reference("runs/a:b/c.svg"));
  EXPECT_FALSE(ev::is_relative_reference(""));
  EXPECT_FALSE(ev::is_relative_reference("/abs/b.svg"));
  EXPECT_FALSE(ev::is_relative_reference("//host/b.svg"));
  EXPECT_FALSE(ev::is_relative_reference("https://host/b.svg"));
  EXPECT_FALSE(ev::is_relative_reference("javascript:alert(1)"));
}

// A run that reached its goal through a contact is a failure, and its header says so (issue #13).
TEST(EvalOutcome, TheHeaderSaysSuccessOrFailureAndWhy) {
  EXPECT_EQ(ev::outcome_text(true, 0, "goal reached at 14.95 s"), "success (goal reached at 14.95 s)");
  EXPECT_EQ(ev::outcome_text(false, 1, "goal reached at 12.30 s"), "failure: 1 contact; goal reached at 12.30 s");
  EXPECT_EQ(ev::outcome_text(false, 3, ""), "failure: 3 contacts");
  EXPECT_EQ(ev::outcome_text(false, 0, "timeout after 60.0 s"), "failure: timeout after 60.0 s");
}

// ---- the episode player (player.hpp) ----

namespace {

// A run folder as `hanav run --out` leaves it: the CSV files, run.json, metrics.json.
fs::path write_run_folder(const std::string& name, const sim::EpisodeLog& log) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  EXPECT_TRUE(ev::write_log_files(log, dir));
  EXPECT_TRUE(ev::write_text_file(dir / "run.json", ev::run_json(log, hanav::Costmap())));
  EXPECT_TRUE(ev::write_text_file(dir / "metrics.json", "{\"success\": false, \"collisions\": 1}\n"));
  return dir;
}

}  // namespace

TEST(EvalLogIo, GlobalPlanCostmapsAndRunJson) {
  sim::EpisodeLog log = sample_log();
  log.global_paths = {{0.0, 0, 2}, {1.5, 2, 1}};
  log.global_path_points = {{1.0, 3.0, 0.0}, {9.0, 3.0, 0.5}, {2.0, 3.5, 0.0}};
  log.costmaps = {{1.0, "local_costmap", {4, 2, 0.05, 0.5, 1.5}, {0x89, 'P', 'N', 'G'}}};
  EXPECT_EQ(ev::global_plan_csv(log),
            "t,knot,x,y,theta\n0.000000,0,1.000000,3.000000,0.000000\n0.000000,1,9.000000,3.000000,0.500000\n"
            "1.500000,0,2.000000,3.500000,0.000000\n");
  EXPECT_EQ(ev::costmaps_csv(log), "t,name,origin_x,origin_y,resolution,size_x,size_y,png_base64\n"
                                   "1.000000,local_costmap,0.500000,1.500000,0.050000,4,2,iVBORw==\n");
  const std::string run = ev::run_json(log, hanav::Costmap(hanav::GridGeometry{20, 10, 0.1, -1.0, -2.0}));
  EXPECT_NE(run.find("\"format\": \"hanav-run\""), std::string::npos);
  EXPECT_NE(run.find("\"scenario\": \"corridor\""), std::string::npos);
  EXPECT_NE(run.find("\"end\": \"timeout\""), std::string::npos);
  EXPECT_NE(run.find("\"file\": \"map.png\""), std::string::npos);
  EXPECT_NE(run.find("\"origin_x\": -1.0"), std::string::npos);
  EXPECT_NE(ev::run_json(log, hanav::Costmap()).find("\"map\": null"), std::string::npos);
  log.pipeline = "caf\xe9";  // not UTF-8 (a name from a Latin-1 file): replaced, not an exception
  EXPECT_NE(ev::run_json(log, hanav::Costmap()).find("\"pipeline\": \"caf\xef\xbf\xbd\""), std::string::npos);
}

TEST(EvalPlayer, EmbedsTheRunsFilesAsDataThatCannotBreakOutOfTheScript) {
  sim::EpisodeLog log = sample_log();
  log.end_reason = "stuck </script><script>alert(1)</script> & <b>";
  const fs::path dir = write_run_folder("player_embed", log);
  std::string html;
  ASSERT_TRUE(ev::player_html(dir, html));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  // Only the page's own two scripts close: the data block and the player.
  EXPECT_EQ(count(html, "</script>"), 2U);
  EXPECT_EQ(count(html, "<script"), 2U);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script>\\u003cscript>alert(1)"), std::string::npos);
  // The files as written, and the outcome from metrics.json and run.json, escaped.
  // The CSV columns as whole numbers of mm, ms, mrad (a third of the CSV's size).
  EXPECT_NE(html.find("\"steps.csv\":{\"rows\":81,\"scale\":{\"t\":1000,"), std::string::npos);
  EXPECT_NE(html.find("\"num\":{\"t\":[0,50,100,150,"), std::string::npos);
  EXPECT_NE(html.find("\"x\":[1000,1025,1050,"), std::string::npos);
  EXPECT_NE(html.find("\"mode\":[\"SingleBand\",\"SingleBand\","), std::string::npos);
  EXPECT_NE(html.find("<title>corridor / cohan / seed 3</title>"), std::string::npos);
  EXPECT_NE(html.find("failure: 1 contact"), std::string::npos);
  // Self-contained: nothing fetched.
  for (const char* remote : {"src=\"http", "href=\"http", "fetch(", "XMLHttpRequest", "import("})
    EXPECT_EQ(html.find(remote), std::string::npos) << remote;
  // Files of the folder that the page does not use stay out.
  EXPECT_EQ(html.find("metrics.json\":"), std::string::npos);
}

TEST(EvalPlayer, MissingFilesAreNamedAndOtherFoldersRefused) {
  const fs::path dir = write_run_folder("player_missing", sample_log());
  fs::remove(dir / "humans.csv");
  fs::remove(dir / "run.json");
  std::string html;
  ASSERT_TRUE(ev::player_html(dir, html));
  EXPECT_NE(html.find("humans.csv is missing"), std::string::npos);
  EXPECT_NE(html.find("run.json is missing"), std::string::npos);
  EXPECT_NE(html.find("\"run\":{}"), std::string::npos);

  std::ofstream(dir / "metrics.json") << "{\"success\": tr";
  hanav::Status s = ev::player_html(dir, html);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("metrics.json: not a JSON object"), std::string::npos) << s.message();

  const fs::path empty = fs::path(::testing::TempDir()) / "player_not_a_run";
  fs::create_directories(empty);
  s = ev::player_html(empty, html);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("not a run folder"), std::string::npos) << s.message();
  s = ev::player_html(empty / "nothing", html);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("not a folder"), std::string::npos) << s.message();
}

TEST(EvalCsvColumns, QuotedFieldsTruncatedAndMalformedRows) {
  // A quoted field with a comma, a doubled quote and a line break; a row with a non-number; a
  // row cut short at the end (no final line break).
  const ev::CsvColumns c = ev::csv_columns(
      "t,id,reason\n0.5,1,\"a, \"\"b\"\"\nc\"\n0.6,x,plain\n0.7,3,ok\n0.8,4,cu", {"t", "id"});
  EXPECT_EQ(c.rows, 3U);  // the last row has all its fields, only the text is cut
  EXPECT_EQ(c.skipped, 1U);
  EXPECT_TRUE(c.unterminated);
  ASSERT_EQ(c.numbers.at("id").size(), 3U);
  EXPECT_EQ(c.numbers.at("id")[1], 3.0);
  EXPECT_EQ(c.texts.at("reason")[0], "a, \"b\"\nc");
  const ev::CsvColumns cut = ev::csv_columns("t,id\n0.5,1\n0.6", {"t", "id", "x"});
  EXPECT_EQ(cut.rows, 1U);
  EXPECT_EQ(cut.skipped, 1U);
  EXPECT_EQ(cut.missing_columns, std::vector<std::string>{"x"});
  for (const char* bad : {"t\nnan\n", "t\ninf\n", "t\n1e999\n", "t\n\n", "t\n1.5x\n"})
    EXPECT_EQ(ev::csv_columns(bad, {"t"}).skipped, 1U) << bad;
}
