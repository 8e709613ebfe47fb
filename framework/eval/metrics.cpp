// Episode metrics from a run log; definitions in metrics.hpp and docs/spec/metrics.md.
#include "framework/eval/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "framework/eval/text.hpp"
#include "hanav/sdk/social.hpp"

namespace hanav::framework::eval {

namespace {

constexpr double kNearHumanRange = 5.0;  // m, centre distance for mean_clearance
constexpr double kIntimate = 0.45;       // m, Hall's proxemic zones (metrics.md)
constexpr double kPersonal = 1.2;
constexpr double kSocial = 3.6;
constexpr double kTtcThreshold = 5.0;    // s, CoHAN's ttc_threshold
constexpr double kStillSpeed = 0.01;     // m/s
constexpr double kStillTurnRate = 0.02;  // rad/s

// The order of numeric_metrics (documented in metrics.hpp).
constexpr std::array<const char*, 21> kNumericNames = {
    "time_to_goal",         "path_length",     "path_efficiency", "min_human_distance", "min_clearance",
    "mean_clearance",       "intimate_pct",    "personal_pct",    "social_pct",         "min_ttc",
    "ttc_below_5s_pct",     "time_not_moving", "mean_jerk",       "heading_changes",    "human_delay",
    "cycle_ms_median",      "cycle_ms_p95",    "cycle_ms_p99",    "cycle_ms_max",       "solver_iterations_median",
    "solver_iterations_max"};

// The humans present at one step, or an empty span when the slice does not fit in `humans`.
std::span<const sim::HumanSample> humans_at(const sim::EpisodeLog& log, const sim::StepSample& step) {
  const std::size_t begin = step.human_begin;
  const std::size_t count = step.human_count;
  if (begin > log.humans.size() || count > log.humans.size() - begin) return {};
  return {log.humans.data() + begin, count};
}

// Linear interpolation between closest ranks (Hyndman and Fan 1996, definition 7; numpy's default).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  return sorted[lower] + fraction * (sorted[upper] - sorted[lower]);
}

double percent(std::size_t count, std::size_t total) {
  return total == 0 ? kNaN : 100.0 * static_cast<double>(count) / static_cast<double>(total);
}

bool reached_goal(const sim::EpisodeLog& log) {
  if (log.end != sim::EpisodeEnd::kGoalReached || log.steps.empty() || !log.contacts.empty()) return false;
  if (log.timeout > 0.0 && log.end_time > log.timeout) return false;
  const Pose2D& last = log.steps.back().robot;
  return distance(last, log.goal) <= log.xy_goal_tolerance &&
         std::abs(normalize_angle(last.theta - log.goal.theta)) <= log.yaw_goal_tolerance;
}

void compute_human_delay(const sim::EpisodeLog& log, const sim::EpisodeLog& without_robot, EpisodeMetrics& m) {
  double sum = 0.0;
  for (const sim::HumanOutcome& with : log.human_outcomes) {
    if (!with.has_goal || !std::isfinite(with.reached_time)) continue;
    const auto alone = std::find_if(without_robot.human_outcomes.begin(), without_robot.human_outcomes.end(),
                                    [&](const sim::HumanOutcome& o) { return o.id == with.id; });
    if (alone == without_robot.human_outcomes.end() || !alone->has_goal || !std::isfinite(alone->reached_time)) {
      continue;
    }
    HumanDelay d;
    d.id = with.id;
    d.with_robot = with.reached_time - with.start_time;
    d.without_robot = alone->reached_time - alone->start_time;
    d.delay = d.with_robot - d.without_robot;
    sum += d.delay;
    m.human_delays.push_back(d);
  }
  if (!m.human_delays.empty()) m.human_delay = sum / static_cast<double>(m.human_delays.size());
}

void compute_modes(const sim::EpisodeLog& log, EpisodeMetrics& m) {
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    const sim::StepSample& s = log.steps[k];
    if (m.modes.empty() || m.modes.back().mode != s.mode) m.modes.push_back({s.mode, s.t, 0.0});
    const double end = k + 1 < log.steps.size() ? log.steps[k + 1].t : s.t + log.sim_dt;
    m.modes.back().duration = end - m.modes.back().start;
  }
}

void compute_cycle_stats(const sim::EpisodeLog& log, EpisodeMetrics& m) {
  if (log.cycles.empty()) return;
  std::vector<double> ms;
  std::vector<double> iterations;
  ms.reserve(log.cycles.size());
  iterations.reserve(log.cycles.size());
  for (const sim::CycleSample& c : log.cycles) {
    ms.push_back(c.cycle_ms);
    iterations.push_back(static_cast<double>(c.solver_iterations));
  }
  std::sort(ms.begin(), ms.end());
  std::sort(iterations.begin(), iterations.end());
  m.cycle_ms = {quantile(ms, 0.5), quantile(ms, 0.95), quantile(ms, 0.99), ms.back()};
  m.solver_iterations = {quantile(iterations, 0.5), iterations.back()};
}

// Path length, heading changes, jerk and stillness: the robot's own motion.
void compute_motion(const sim::EpisodeLog& log, EpisodeMetrics& m) {
  const std::vector<sim::StepSample>& steps = log.steps;
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    m.path_length += distance(steps[k].robot, steps[k + 1].robot);
    m.heading_changes += std::abs(normalize_angle(steps[k + 1].robot.theta - steps[k].robot.theta));
  }
  if (m.path_length > 0.0) m.path_efficiency = log.reference_length / m.path_length;

  // Third backward difference of the positions at sim_dt: (p3 - 3 p2 + 3 p1 - p0) / dt^3.
  if (steps.size() >= 4 && log.sim_dt > 0.0) {
    const double dt3 = log.sim_dt * log.sim_dt * log.sim_dt;
    double sum = 0.0;
    for (std::size_t k = 0; k + 3 < steps.size(); ++k) {
      const Pose2D& p0 = steps[k].robot;
      const Pose2D& p1 = steps[k + 1].robot;
      const Pose2D& p2 = steps[k + 2].robot;
      const Pose2D& p3 = steps[k + 3].robot;
      sum += planar_norm(p3.x - 3.0 * p2.x + 3.0 * p1.x - p0.x, p3.y - 3.0 * p2.y + 3.0 * p1.y - p0.y) / dt3;
    }
    m.mean_jerk = sum / static_cast<double>(steps.size() - 3);
  }

  std::size_t still = 0;
  for (const sim::StepSample& s : steps) {
    const Twist2D& v = s.robot_velocity;
    if (planar_norm(v.vx, v.vy) < kStillSpeed && std::abs(v.omega) < kStillTurnRate) ++still;
  }
  m.time_not_moving = static_cast<double>(still) * log.sim_dt;
}

// Distances, proxemic bands and time-to-collision: the robot among the humans.
void compute_social(const sim::EpisodeLog& log, EpisodeMetrics& m) {
  std::size_t intimate = 0, personal = 0, social = 0, ttc_below = 0, near_steps = 0;
  double clearance_sum = 0.0;
  for (const sim::StepSample& s : log.steps) {
    const double c = std::cos(s.robot.theta);
    const double sn = std::sin(s.robot.theta);
    const double robot_vx = c * s.robot_velocity.vx - sn * s.robot_velocity.vy;  // body -> map frame
    const double robot_vy = sn * s.robot_velocity.vx + c * s.robot_velocity.vy;
    double centre_min = kInf;
    double clearance = kInf;
    double ttc = kInf;
    for (const sim::HumanSample& h : humans_at(log, s)) {
      const double rx = s.robot.x - h.x;
      const double ry = s.robot.y - h.y;
      const double centre = planar_norm(rx, ry);
      centre_min = std::min(centre_min, centre);
      clearance = std::min(clearance, centre - log.robot_radius - h.radius);
      ttc =
          std::min(ttc, disc_time_to_collision(rx, ry, robot_vx - h.vx, robot_vy - h.vy, log.robot_radius + h.radius));
    }
    m.min_human_distance = std::min(m.min_human_distance, centre_min);
    m.min_clearance = std::min(m.min_clearance, clearance);
    m.min_ttc = std::min(m.min_ttc, ttc);
    if (centre_min <= kNearHumanRange) {
      clearance_sum += clearance;
      ++near_steps;
    }
    if (clearance >= 0.0 && clearance < kIntimate) ++intimate;
    if (clearance >= kIntimate && clearance < kPersonal) ++personal;
    if (clearance >= kPersonal && clearance < kSocial) ++social;
    if (ttc < kTtcThreshold) ++ttc_below;
  }
  if (near_steps > 0) m.mean_clearance = clearance_sum / static_cast<double>(near_steps);
  const std::size_t n = log.steps.size();
  m.intimate_pct = percent(intimate, n);
  m.personal_pct = percent(personal, n);
  m.social_pct = percent(social, n);
  m.ttc_below_5s_pct = percent(ttc_below, n);
}

}  // namespace

double disc_time_to_collision(double rx, double ry, double vx, double vy, double combined_radius) {
  // The one formula of the metric and the planner's ttc terms (hanav/sdk/social.hpp; metrics.md).
  return sdk::disc_time_to_collision(rx, ry, vx, vy, combined_radius, sdk::DiscOverlap::kInfinite);
}

Status check_episode_log(const sim::EpisodeLog& log) {
  std::vector<std::string> problems;
  if (!(log.sim_dt > 0.0) || !std::isfinite(log.sim_dt)) {
    problems.push_back(fmt::format("sim_dt must be a positive number (got {})", log.sim_dt));
  }
  if (!(log.robot_radius >= 0.0))
    problems.push_back(fmt::format("robot_radius must be >= 0 (got {})", log.robot_radius));
  for (std::size_t k = 0; k < log.steps.size() && problems.size() < 20; ++k) {
    const sim::StepSample& s = log.steps[k];
    if (k > 0 && !(s.t >= log.steps[k - 1].t)) {
      problems.push_back(fmt::format("step {}: time {} is before the previous step's {}", k, s.t, log.steps[k - 1].t));
    }
    if (!std::isfinite(s.robot.x) || !std::isfinite(s.robot.y) || !std::isfinite(s.robot.theta)) {
      problems.push_back(fmt::format("step {} (t = {}): robot pose is not finite", k, s.t));
    }
    if (static_cast<std::size_t>(s.human_begin) + s.human_count > log.humans.size()) {
      problems.push_back(fmt::format("step {} (t = {}): humans [{}, {}) outside the {} human samples", k, s.t,
                                     s.human_begin, static_cast<std::size_t>(s.human_begin) + s.human_count,
                                     log.humans.size()));
    }
  }
  if (problems.empty()) return Status::ok();
  std::string message = "episode log '" + log.scenario + "' is unusable: " + problems.front();
  for (std::size_t i = 1; i < problems.size(); ++i) message += "; " + problems[i];
  return Status::invalid(message);
}

std::string outcome_text(bool success, int collisions, const std::string& end_reason) {
  if (success) return end_reason.empty() ? std::string("success") : fmt::format("success ({})", end_reason);
  std::string why = collisions > 0 ? fmt::format("{} contact{}", collisions, collisions == 1 ? "" : "s") : std::string();
  if (!end_reason.empty()) why += (why.empty() ? "" : "; ") + end_reason;
  return why.empty() ? std::string("failure") : "failure: " + why;
}

std::string outcome_text(const sim::EpisodeLog& log) {
  return outcome_text(reached_goal(log), static_cast<int>(log.contacts.size()), log.end_reason);
}

EpisodeMetrics compute_metrics(const sim::EpisodeLog& log, const sim::EpisodeLog* without_robot) {
  EpisodeMetrics m;
  m.collisions = static_cast<int>(log.contacts.size());
  m.success = reached_goal(log);
  if (m.success) m.time_to_goal = log.end_time;
  compute_motion(log, m);
  compute_social(log, m);
  if (without_robot != nullptr) compute_human_delay(log, *without_robot, m);
  compute_modes(log, m);
  compute_cycle_stats(log, m);
  return m;
}

std::vector<std::pair<std::string, double>> numeric_metrics(const EpisodeMetrics& m) {
  const double values[] = {
      m.time_to_goal,         m.path_length,     m.path_efficiency, m.min_human_distance, m.min_clearance,
      m.mean_clearance,       m.intimate_pct,    m.personal_pct,    m.social_pct,         m.min_ttc,
      m.ttc_below_5s_pct,     m.time_not_moving, m.mean_jerk,       m.heading_changes,    m.human_delay,
      m.cycle_ms.median,      m.cycle_ms.p95,    m.cycle_ms.p99,    m.cycle_ms.max,       m.solver_iterations.median,
      m.solver_iterations.max};
  static_assert(std::size(values) == kNumericNames.size(), "kNumericNames must name every value, in this order");
  std::vector<std::pair<std::string, double>> out;
  out.reserve(kNumericNames.size());
  for (std::size_t i = 0; i < kNumericNames.size(); ++i) out.emplace_back(kNumericNames[i], values[i]);
  return out;
}

const std::vector<std::string>& numeric_metric_names() {
  static const std::vector<std::string> names(kNumericNames.begin(), kNumericNames.end());
  return names;
}

std::string mode_time_totals(const std::vector<ModeSegment>& segments) {
  std::vector<std::pair<PlanningMode, double>> totals;
  for (const ModeSegment& s : segments) {
    auto it = std::find_if(totals.begin(), totals.end(), [&](const auto& t) { return t.first == s.mode; });
    if (it == totals.end()) {
      totals.emplace_back(s.mode, 0.0);
      it = totals.end() - 1;
    }
    it->second += s.duration;
  }
  std::string out;
  for (const auto& [mode, seconds] : totals)
    out += fmt::format("{}{} {} s", out.empty() ? "" : ", ", to_string(mode), fixed(seconds, 1));
  return out.empty() ? "–" : out;
}

}  // namespace hanav::framework::eval
