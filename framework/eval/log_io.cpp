// CSV files of an episode log (log_io.hpp).
#include "framework/eval/log_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/eval/text.hpp"
#include "framework/render/png.hpp"

namespace hanav::framework::eval {

namespace {

std::string num(double value) { return fixed(value, kCsvDecimals); }

struct EventRow {
  double t = 0.0;
  int order = 0;  // mode, contact, human_goal, end: the tie-break at equal times
  std::string text;
};

}  // namespace

std::string steps_csv(const sim::EpisodeLog& log) {
  std::string out = "t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode\n";
  for (const sim::StepSample& s : log.steps) {
    out +=
        fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", num(s.t), num(s.robot.x), num(s.robot.y), num(s.robot.theta),
                    num(s.robot_velocity.vx), num(s.robot_velocity.vy), num(s.robot_velocity.omega), num(s.command.vx),
                    num(s.command.vy), num(s.command.omega), to_string(s.mode));
  }
  return out;
}

std::string humans_csv(const sim::EpisodeLog& log) {
  std::string out = "t,id,x,y,vx,vy,theta,radius\n";
  for (const sim::StepSample& s : log.steps) {
    const std::size_t begin = std::min<std::size_t>(s.human_begin, log.humans.size());
    const std::size_t end = std::min<std::size_t>(begin + s.human_count, log.humans.size());
    for (std::size_t i = begin; i < end; ++i) {
      const sim::HumanSample& h = log.humans[i];
      out += fmt::format("{},{},{},{},{},{},{},{}\n", num(s.t), h.id, num(h.x), num(h.y), num(h.vx), num(h.vy),
                         num(h.theta), num(h.radius));
    }
  }
  return out;
}

std::string events_csv(const sim::EpisodeLog& log) {
  std::vector<EventRow> rows;
  std::size_t cycle = 0;  // the cycle that chose the step's mode: the last one at or before it
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    const sim::StepSample& s = log.steps[k];
    while (cycle + 1 < log.cycles.size() && log.cycles[cycle + 1].t <= s.t + 1e-9) ++cycle;
    if (k > 0 && log.steps[k - 1].mode == s.mode) continue;
    const std::string from = k == 0 ? "start" : to_string(log.steps[k - 1].mode);
    std::string detail = fmt::format("{} -> {}", from, to_string(s.mode));
    if (cycle < log.cycles.size() && log.cycles[cycle].t <= s.t + 1e-9) {
      const sim::CycleSample& c = log.cycles[cycle];
      if (!c.banded.empty()) detail += " [bands: " + c.banded + "]";
      if (!c.reason.empty()) detail += ": " + c.reason;
    }
    rows.push_back({s.t, 0, fmt::format("{},mode,,{}", num(s.t), csv_field(detail))});
  }
  for (const sim::ContactEvent& c : log.contacts) {
    const std::string what = c.object == 0 ? std::string("obstacle") : fmt::format("human {}", c.object);
    rows.push_back({c.t, 1, fmt::format("{},contact,{},{}", num(c.t), c.object, what)});
  }
  for (const sim::PlannerEvent& e : log.planner_events)
    rows.push_back({e.t, 1, fmt::format("{},{},,{}", num(e.t), to_string(e.code), csv_field(e.message))});
  for (const sim::HumanOutcome& h : log.human_outcomes) {
    if (!h.has_goal || !std::isfinite(h.reached_time)) continue;
    rows.push_back({h.reached_time, 2, fmt::format("{},human_goal,{},reached its goal", num(h.reached_time), h.id)});
  }
  const std::string reason = log.end_reason.empty() ? std::string(sim::to_string(log.end))
                                                    : std::string(sim::to_string(log.end)) + ": " + log.end_reason;
  rows.push_back({log.end_time, 3, fmt::format("{},end,,{}", num(log.end_time), csv_field(reason))});
  std::stable_sort(rows.begin(), rows.end(), [](const EventRow& a, const EventRow& b) {
    return std::tie(a.t, a.order) < std::tie(b.t, b.order);
  });
  std::string out = "t,event,object,detail\n";
  for (const EventRow& r : rows) out += r.text + "\n";
  return out;
}

std::string timing_csv(const sim::EpisodeLog& log) {
  std::string out = "t,cycle_ms,solver_iterations,status,mode,banded,reason\n";
  for (const sim::CycleSample& c : log.cycles) {
    out += fmt::format("{},{},{},{},{},{},{}\n", num(c.t), num(c.cycle_ms), c.solver_iterations, to_string(c.status),
                       to_string(c.mode), csv_field(c.banded), csv_field(c.reason));
  }
  return out;
}

std::string plans_csv(const sim::EpisodeLog& log) {
  std::string out = "t,band,knot,x,y,theta,knot_t\n";
  for (const sim::CycleSample& c : log.cycles) {
    const std::size_t begin = std::min<std::size_t>(c.plan_begin, log.plan_knots.size());
    const std::size_t end = std::min<std::size_t>(begin + c.plan_count, log.plan_knots.size());
    int knot = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const sim::PlanKnot& k = log.plan_knots[i];
      if (i > begin && log.plan_knots[i - 1].band != k.band) knot = 0;
      out += fmt::format("{},{},{},{},{},{},{}\n", num(c.t), k.band, knot++, num(k.x), num(k.y), num(k.theta), num(k.t));
    }
  }
  return out;
}

std::string beliefs_csv(const sim::EpisodeLog& log) {
  std::string out = "t,human,goal_x,goal_y,probability\n";
  for (const sim::BeliefSample& b : log.beliefs)
    out += fmt::format("{},{},{},{},{}\n", num(b.t), b.human, num(b.goal_x), num(b.goal_y), num(b.probability));
  return out;
}

std::string global_plan_csv(const sim::EpisodeLog& log) {
  std::string out = "t,knot,x,y,theta\n";
  for (const sim::GlobalPathSample& g : log.global_paths) {
    const std::size_t begin = std::min<std::size_t>(g.begin, log.global_path_points.size());
    const std::size_t end = std::min<std::size_t>(begin + g.count, log.global_path_points.size());
    for (std::size_t i = begin; i < end; ++i) {
      const Pose2D& p = log.global_path_points[i];
      out += fmt::format("{},{},{},{},{}\n", num(g.t), i - begin, num(p.x), num(p.y), num(p.theta));
    }
  }
  return out;
}

std::string costmaps_csv(const sim::EpisodeLog& log) {
  std::string out = "t,name,origin_x,origin_y,resolution,size_x,size_y,png_base64\n";
  for (const sim::CostmapSample& c : log.costmaps) {
    out += fmt::format("{},{},{},{},{},{},{},{}\n", num(c.t), csv_field(c.name), num(c.geometry.origin_x),
                       num(c.geometry.origin_y), num(c.geometry.resolution), c.geometry.size_x, c.geometry.size_y,
                       render::base64(c.png));
  }
  return out;
}

std::string run_json(const sim::EpisodeLog& log, const Costmap& map) {
  const auto pose = [](const Pose2D& p) { return nlohmann::json{{"x", p.x}, {"y", p.y}, {"theta", p.theta}}; };
  nlohmann::json doc;
  doc["format"] = "hanav-run";
  doc["version"] = 1;
  doc["scenario"] = log.scenario;
  doc["pipeline"] = log.pipeline;
  doc["seed"] = log.seed;
  doc["sim_dt"] = log.sim_dt;
  doc["timeout"] = log.timeout;
  doc["robot_radius"] = log.robot_radius;
  doc["start"] = pose(log.start);
  doc["goal"] = pose(log.goal);
  doc["xy_goal_tolerance"] = log.xy_goal_tolerance;
  doc["end"] = sim::to_string(log.end);
  doc["end_time"] = log.end_time;
  doc["end_reason"] = log.end_reason;
  if (map.size_x() > 0 && map.size_y() > 0) {
    const GridGeometry& g = map.geometry();
    doc["map"] = {{"file", "map.png"}, {"origin_x", g.origin_x}, {"origin_y", g.origin_y},
                  {"resolution", g.resolution}, {"size_x", g.size_x}, {"size_y", g.size_y}};
  } else {
    doc["map"] = nullptr;
  }
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Status write_text_file(const std::filesystem::path& path, const std::string& text) {
  // A new file renamed over the old one: a hard link to the old one (a merged evaluation's run
  // folder, docs/scaling.md) keeps the old bytes, and a reader never sees half a file.
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
  if (!file) return Status::invalid(path.string() + ": cannot create the file (" + std::strerror(errno) + ")");
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  file.close();
  std::error_code ec;
  if (!file) {
    std::filesystem::remove(tmp, ec);
    return Status::invalid(path.string() + ": cannot write the file (" + std::strerror(errno) + ")");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Status::invalid(path.string() + ": cannot write the file (" + ec.message() + ")");
  }
  return Status::ok();
}

Status write_log_files(const sim::EpisodeLog& log, const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return Status::invalid(folder.string() + ": cannot create the run folder (" + ec.message() + ")");
  const std::pair<const char*, std::string> files[] = {{"steps.csv", steps_csv(log)},
                                                       {"humans.csv", humans_csv(log)},
                                                       {"events.csv", events_csv(log)},
                                                       {"timing.csv", timing_csv(log)},
                                                       {"plans.csv", plans_csv(log)},
                                                       {"beliefs.csv", beliefs_csv(log)},
                                                       {"global_plan.csv", global_plan_csv(log)},
                                                       {"costmaps.csv", costmaps_csv(log)}};
  for (const auto& [name, text] : files) {
    if (Status s = write_text_file(folder / name, text); !s) return s;
  }
  return Status::ok();
}

}  // namespace hanav::framework::eval
