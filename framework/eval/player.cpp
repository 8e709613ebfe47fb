// The episode player page (player.hpp).
#include "framework/eval/player.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/eval/csv_columns.hpp"
#include "framework/eval/metrics.hpp"
#include "framework/eval/player_assets.hpp"
#include "framework/eval/text.hpp"
#include "framework/render/png.hpp"

namespace hanav::framework::eval {

namespace {

namespace fs = std::filesystem;

bool read_file(const fs::path& path, std::string& out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream text;
  text << file.rdbuf();
  out = text.str();
  return static_cast<bool>(file) || file.eof();
}

// A JSON object file of the folder: null when missing; invalid when it does not parse.
Status read_json(const fs::path& path, nlohmann::json& out) {
  std::string text;
  out = nullptr;
  if (!read_file(path, text)) return Status::ok();
  out = nlohmann::json::parse(text, nullptr, false);
  if (out.is_discarded() || !out.is_object()) return Status::invalid(path.string() + ": not a JSON object (truncated?)");
  return Status::ok();
}

// JSON text safe inside <script>: "<" only occurs in strings, where \u003c reads the same.
std::string script_json(const nlohmann::json& doc) {
  const std::string text = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (const char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

// A file the page shows: its numeric columns as whole numbers of 1/scale (mm, ms, mrad: what a
// picture can show, and a third of the CSV's size), the text columns as strings. Other columns
// are left out.
struct TableSpec {
  const char* file;
  std::vector<std::pair<std::string, double>> numbers;  // column, scale
  std::vector<std::string> texts;
};

const std::vector<TableSpec> kTables = {
    {"steps.csv",
     {{"t", 1e3}, {"x", 1e3}, {"y", 1e3}, {"theta", 1e3}, {"vx", 1e3}, {"vy", 1e3}, {"omega", 1e3}, {"cmd_vx", 1e3},
      {"cmd_vy", 1e3}, {"cmd_omega", 1e3}},
     {"mode"}},
    {"humans.csv", {{"t", 1e3}, {"id", 1}, {"x", 1e3}, {"y", 1e3}, {"vx", 1e3}, {"vy", 1e3}, {"theta", 1e3}, {"radius", 1e3}}, {}},
    {"timing.csv", {{"t", 1e3}, {"cycle_ms", 1e2}, {"solver_iterations", 1}}, {"status", "banded", "reason"}},
    {"plans.csv", {{"t", 1e3}, {"band", 1}, {"x", 1e3}, {"y", 1e3}, {"knot_t", 1e3}}, {}},
    {"global_plan.csv", {{"t", 1e3}, {"x", 1e3}, {"y", 1e3}}, {}},
    {"costmaps.csv",
     {{"t", 1e3}, {"origin_x", 1e3}, {"origin_y", 1e3}, {"resolution", 1e6}, {"size_x", 1}, {"size_y", 1}},
     {"name", "png_base64"}},
    {"events.csv", {{"t", 1e3}}, {"event", "object", "detail"}},
};

// The table as {"rows":N,"scale":{...},"num":{...},"text":{...}}; false (and a note) when the
// file cannot be shown.
bool compact_table(const TableSpec& spec, const std::string& text, std::string& out, nlohmann::json& notes) {
  std::vector<std::string> numeric;
  for (const auto& [name, scale] : spec.numbers) numeric.push_back(name);
  const CsvColumns cols = csv_columns(text, numeric, &spec.texts);
  if (cols.numbers.empty() && cols.texts.empty()) {
    notes.push_back(fmt::format("{} is empty", spec.file));
    return false;
  }
  if (!cols.missing_columns.empty()) {
    notes.push_back(fmt::format("{} lacks the columns {}", spec.file, fmt::join(cols.missing_columns, ", ")));
    return false;
  }
  for (const std::string& t : spec.texts) {
    if (cols.texts.count(t) == 0) {
      notes.push_back(fmt::format("{} lacks the column {}", spec.file, t));
      return false;
    }
  }
  if (cols.skipped > 0) {
    notes.push_back(fmt::format("{}: {} malformed row{} skipped{}", spec.file, cols.skipped, cols.skipped > 1 ? "s" : "",
                                cols.unterminated ? " (the file is truncated)" : ""));
  } else if (cols.unterminated) {
    notes.push_back(fmt::format("{} does not end with a line break (truncated?)", spec.file));
  }
  out = fmt::format("{{\"rows\":{},\"scale\":{{", cols.rows);
  for (std::size_t i = 0; i < spec.numbers.size(); ++i)
    out += fmt::format("{}\"{}\":{}", i ? "," : "", spec.numbers[i].first, spec.numbers[i].second);
  out += "},\"num\":{";
  for (std::size_t i = 0; i < spec.numbers.size(); ++i) {
    const auto& [name, scale] = spec.numbers[i];
    out += fmt::format("{}\"{}\":[", i ? "," : "", name);
    bool first = true;
    for (const double v : cols.numbers.at(name)) {
      // Whole numbers of 1/scale, clamped far beyond any map (the CSV holds finite numbers only).
      const double q = std::clamp(v * scale, -9e15, 9e15);
      fmt::format_to(std::back_inserter(out), "{}{}", first ? "" : ",", std::llround(q));
      first = false;
    }
    out += "]";
  }
  out += "},\"text\":";
  nlohmann::json texts = nlohmann::json::object();
  for (const std::string& t : spec.texts) texts[t] = cols.texts.at(t);
  out += script_json(texts) + "}";
  return true;
}

}  // namespace

Status player_html(const fs::path& run_dir, std::string& html) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) return Status::invalid(run_dir.string() + ": not a folder");
  if (!fs::exists(run_dir / "run.json", ec) && !fs::exists(run_dir / "steps.csv", ec)) {
    return Status::invalid(run_dir.string() +
                           ": not a run folder (it has neither run.json nor steps.csv; `hanav run --out DIR` and "
                           "`hanav eval` write run folders)");
  }
  nlohmann::json run, metrics;
  if (Status s = read_json(run_dir / "run.json", run); !s) return s;
  if (Status s = read_json(run_dir / "metrics.json", metrics); !s) return s;

  nlohmann::json data;
  data["missing"] = nlohmann::json::array();
  if (run.is_null()) data["missing"].push_back("run.json is missing: no map, start, goal or robot size");
  std::string tables;
  for (const TableSpec& spec : kTables) {
    std::string text;
    if (!read_file(run_dir / spec.file, text)) {
      data["missing"].push_back(fmt::format("{} is missing", spec.file));
      continue;
    }
    std::string table;
    if (compact_table(spec, text, table, data["missing"])) tables += fmt::format("{}\"{}\":{}", tables.empty() ? "" : ",", spec.file, table);
  }
  if (run.is_null()) run = nlohmann::json::object();
  data["run"] = run;
  data["map_png"] = nullptr;
  if (run.contains("map") && run["map"].is_object()) {
    std::string png;
    if (read_file(run_dir / "map.png", png)) {
      data["map_png"] = "data:image/png;base64," + render::base64(std::vector<std::uint8_t>(png.begin(), png.end()));
    } else {
      data["missing"].push_back("map.png is missing: no map drawn");
    }
  }

  const auto text_of = [&run](const char* key) {
    if (!run.contains(key)) return std::string("?");
    return run[key].is_string() ? run[key].get<std::string>() : run[key].dump();
  };
  const std::string scenario = text_of("scenario");
  const std::string pipeline = text_of("pipeline");
  const std::string seed = text_of("seed");
  std::string outcome;
  if (metrics.is_object() && metrics.contains("success") && metrics["success"].is_boolean() && metrics.contains("collisions") &&
      metrics["collisions"].is_number_integer()) {
    const bool success = metrics["success"].get<bool>();
    outcome = fmt::format("<span class=\"{}\">{}</span>", success ? "ok" : "fault",
                          escape_xml(outcome_text(success, metrics["collisions"].get<int>(),
                                                  run.contains("end_reason") && run["end_reason"].is_string() ? run["end_reason"].get<std::string>() : std::string())));
  } else {
    outcome = "<span class=\"note\">outcome unknown (metrics.json missing)</span>";
    data["missing"].push_back("metrics.json is missing: the outcome is not known");
  }
  data["outcome_html"] = outcome;

  const std::string title = fmt::format("{} / {} / seed {}", scenario, pipeline, seed);
  html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n<style>{1}</style>\n"
      "</head>\n<body>\n<h1>{0}: <span id=\"outcome\"></span></h1>\n<div id=\"notes\"></div>\n"
      "<div id=\"controls\"><button id=\"back\" title=\"step back (←)\">◀ step</button>"
      "<button id=\"play\" title=\"play / pause (space)\">▶</button>"
      "<button id=\"forward\" title=\"step forward (→)\">step ▶</button>"
      "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"time\">"
      "<label>speed <select id=\"speed\"><option value=\"0.25\">0.25×</option><option value=\"0.5\">0.5×</option>"
      "<option value=\"1\" selected>1×</option><option value=\"2\">2×</option><option value=\"4\">4×</option>"
      "<option value=\"8\">8×</option><option value=\"16\">16×</option></select></label>"
      "<label>overlay <select id=\"overlay\"><option value=\"\">none</option></select></label>"
      "<label><input id=\"bands\" type=\"checkbox\" checked> plans</label>"
      "<label><input id=\"global\" type=\"checkbox\" checked> global path</label>"
      "<label><input id=\"trails\" type=\"checkbox\" checked> robot trail</label>"
      "<button id=\"home\" title=\"reset zoom (wheel zooms, drag pans)\">⌂</button></div>\n"
      "<div id=\"main\"><canvas id=\"view\" width=\"860\" height=\"620\"></canvas>\n"
      "<div id=\"side\"><table id=\"info\"></table><p class=\"legend\" id=\"legend\"></p></div></div>\n"
      "<canvas id=\"series\" width=\"1200\" height=\"330\"></canvas>\n"
      "<pre id=\"hanav-state\"></pre>\n"
      "<script type=\"application/json\" id=\"hanav-data\">{2}</script>\n<script>{3}</script>\n</body>\n</html>\n",
      escape_xml(title), player_assets::kStyle, script_json(data).insert(1, "\"tables\":{" + tables + "},"),
      player_assets::kScript);
  return Status::ok();
}

}  // namespace hanav::framework::eval
