#include "framework/optim/band_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "framework/plugin_host/guard.hpp"
#include "hanav/sdk/kinematics.hpp"

namespace hanav::framework::optim {

namespace {

using sdk::finite;

constexpr double kConstraintTolerance = 1e-3;  // largest accepted violation of a hard constraint

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BandPlannerSettings BandPlannerSettings::from(const Params& p) {
  BandPlannerSettings s;
  s.dt_ref = p.real("dt_ref");
  s.dt_hysteresis = p.real("dt_hysteresis");
  s.min_samples = static_cast<int>(p.integer("min_samples"));
  s.max_samples = static_cast<int>(p.integer("max_samples"));
  s.init_skip_distance = p.real("init_skip_distance");
  s.allow_init_with_backwards_motion = p.boolean("allow_init_with_backwards_motion");
  s.inner_iterations = static_cast<int>(p.integer("inner_iterations"));
  s.outer_iterations = static_cast<int>(p.integer("outer_iterations"));
  s.penalty_epsilon = p.real("penalty_epsilon");
  s.weight_adapt_factor = p.real("weight_adapt_factor");
  s.warm_start = p.boolean("warm_start");
  s.force_reinit_new_goal_dist = p.real("force_reinit_new_goal_dist");
  s.force_reinit_new_goal_angular = p.real("force_reinit_new_goal_angular");
  s.max_global_plan_lookahead_dist = p.real("max_global_plan_lookahead_dist");
  s.xy_goal_tolerance = p.real("xy_goal_tolerance");
  s.yaw_goal_tolerance = p.real("yaw_goal_tolerance");
  s.feasibility_check_poses = static_cast<int>(p.integer("feasibility_check_poses"));
  s.control_look_ahead_poses = static_cast<int>(p.integer("control_look_ahead_poses"));
  s.solve_budget_ms = p.real("solve_budget_ms");
  s.global_plan_viapoint_sep = p.real("global_plan_viapoint_sep");
  s.liveness.enabled = p.boolean("liveness_guard");
  s.liveness.stall_timeout_s = p.real("stall_timeout_s");
  s.liveness.progress_distance = p.real("stall_progress_distance");
  s.liveness.wait_distance = p.real("wait_human_distance");
  s.liveness.oscillation_window_s = p.real("oscillation_window_s");
  s.liveness.oscillation_v_eps = p.real("oscillation_v_eps");
  s.liveness.oscillation_omega_eps = p.real("oscillation_omega_eps");
  s.liveness.oscillation_sign_changes = static_cast<int>(p.integer("oscillation_sign_changes"));
  s.humans.max_bands = static_cast<int>(p.integer("human_bands"));
  s.humans.radius = p.real("human_band_radius");
  s.humans.front_only = p.boolean("human_band_front_only");
  s.humans.free_goal = p.boolean("human_band_free_goal");
  s.humans.jump_distance = p.real("human_band_jump_distance");
  s.humans.nominal_samples = static_cast<int>(p.integer("human_nominal_samples"));
  return s;
}

Status BandPlanner::configure(const BandPlannerSettings& settings, const RobotLimits& robot,
                              std::vector<PlannerTerm> terms, PluginPtr<Solver> solver, std::string solver_name) {
  settings_ = settings;
  robot_ = robot;
  terms_ = std::move(terms);
  solver_ = std::move(solver);
  solver_name_ = std::move(solver_name);
  band_.clear();
  liveness_.configure(settings_.liveness, robot_);
  human_bands_.configure(settings_.humans);
  if (!solver_) return Status::invalid("band planner: no solver");
  if (settings_.max_samples < settings_.min_samples) {
    return Status::invalid("band planner: max_samples must not be below min_samples");
  }
  const SolverCapabilities caps = solver_->capabilities();
  for (const PlannerTerm& t : terms_) {
    std::optional<TermSignature> got;
    if (Status g = guarded(t.name, [&] {
          got = t.term->signature();
          return Status::ok();
        });
        !g) {
      return g;
    }
    const TermSignature s = got.value_or(TermSignature{});
    // Residuals may be 0 before the first prepare (a term with nothing to bind until it sees a cycle).
    if (s.window < 1 || s.window > kMaxTermWindow || s.residuals < 0 || s.residuals > kMaxTermResiduals) {
      return Status::invalid(fmt::format("term '{}': unsupported signature (window {} must be 1..{}, residuals {} must be "
                                         "0..{})", t.name, s.window, kMaxTermWindow, s.residuals, kMaxTermResiduals));
    }
    if (t.constraint && !caps.constraints) {
      return Status::invalid(fmt::format("term '{}' has role constraint, but solver '{}' cannot handle constraints (it "
                                         "is least-squares only); use role: penalty or a solver with constraints, e.g. "
                                         "ipopt", t.name, solver_name_));
    }
    if (t.constraint && (s.constraint_rows < 1 || s.constraint_rows > kMaxTermResiduals)) {
      return Status::invalid(fmt::format("term '{}' has role constraint, but it offers no hard-constraint form "
                                         "(evaluate_constraints); use role: penalty", t.name));
    }
  }
  return Status::ok();
}

void BandPlanner::update_human_bands(const PlanRequest& request) {
  if (request.world == nullptr) {
    human_bands_.reset();
    return;
  }
  human_bands_.update(*request.world, request.banded_humans, request.predictions, band_);
}

PlanResult BandPlanner::fail(PlanResult result, Status status) {
  band_.clear();  // the next cycle starts clean
  human_bands_.reset();
  result.status = std::move(status);
  result.command = {};
  result.band.clear();
  result.trajectory.clear();
  result.human_trajectories.clear();
  return result;
}

bool BandPlanner::human_in_the_way(const PlanRequest& request) const {
  if (request.world == nullptr) return false;
  const double r = settings_.liveness.wait_distance;
  for (const HumanTrack& h : request.world->humans) {
    if (planar_norm(h.pose.x - request.robot.pose.x, h.pose.y - request.robot.pose.y) < r) return true;
    for (const Knot& k : band_)
      if (planar_norm(h.pose.x - k.x, h.pose.y - k.y) < r) return true;
  }
  return false;
}

double BandPlanner::local_path(const PlanRequest& request, Path& out) const {
  // The robot pose, then the global path up to the look-ahead distance (TEB pruneGlobalPlan /
  // transformGlobalPlan: skip the part already behind the robot, the nearest point first).
  const Path& path = *request.global_path;
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = planar_norm(path[i].x - request.robot.pose.x, path[i].y - request.robot.pose.y);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  double remaining = 0.0;
  for (std::size_t i = nearest + 1; i < path.size(); ++i) remaining += planar_norm(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  out.clear();
  out.push_back(request.robot.pose);
  double travelled = 0.0;
  for (std::size_t i = nearest; i < path.size(); ++i) {
    const Pose2D& prev = out.back();
    travelled += planar_norm(path[i].x - prev.x, path[i].y - prev.y);
    out.push_back(path[i]);
    if (travelled > settings_.max_global_plan_lookahead_dist) break;
  }
  if (out.size() < 2 || (out.size() == 2 && planar_norm(out[1].x - out[0].x, out[1].y - out[0].y) < 1e-9)) {
    out.resize(1);
    out.push_back(request.goal);
  }
  // The local goal keeps the goal's heading when it is the navigation goal, else faces along the path.
  Pose2D& last = out.back();
  if (planar_norm(last.x - request.goal.x, last.y - request.goal.y) > 1e-6) {
    const Pose2D& before = out[out.size() - 2];
    last.theta = std::atan2(last.y - before.y, last.x - before.x);
  } else {
    last.theta = request.goal.theta;
  }
  return remaining;
}

bool BandPlanner::warm_start(const Pose2D& start, const Pose2D& goal) {
  if (!settings_.warm_start || band_.size() < 2) return false;
  const Knot& g = band_.back();
  if (planar_norm(g.x - goal.x, g.y - goal.y) >= settings_.force_reinit_new_goal_dist ||
      std::abs(normalize_angle(g.theta - goal.theta)) >= settings_.force_reinit_new_goal_angular) {
    return false;
  }
  // TEB updateAndPruneTEB: drop the poses the robot has passed (look ahead at most 10, stop at the
  // first increase of distance), then pin the start and the goal.
  const int n = static_cast<int>(band_.size());
  const int look = std::min(n - settings_.min_samples, 10);
  int nearest = 0;
  double best = planar_norm(band_[0].x - start.x, band_[0].y - start.y);
  for (int i = 1; i <= look; ++i) {
    const double d = planar_norm(band_[static_cast<std::size_t>(i)].x - start.x, band_[static_cast<std::size_t>(i)].y - start.y);
    if (d > best) break;
    best = d;
    nearest = i;
  }
  if (nearest > 0) band_.erase(band_.begin() + 1, band_.begin() + nearest + 1 > band_.end() - 1 ? band_.end() - 1 : band_.begin() + nearest + 1);
  band_.front().x = start.x;
  band_.front().y = start.y;
  band_.front().theta = start.theta;
  band_.back() = {goal.x, goal.y, goal.theta, 0.0};
  return band_.size() >= 2;
}

Twist2D BandPlanner::command_from_band() const {
  // TEB extractVelocity over the first `control_look_ahead_poses` segments.
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, settings_.control_look_ahead_poses)),
                                              band_.size() - 1);
  double dt = 0.0;
  for (std::size_t i = 0; i < k; ++i) dt += band_[i].dt;
  dt = std::max(dt, 1e-3);
  const Knot& a = band_[0];
  const Knot& b = band_[k];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  Twist2D cmd;
  if (robot_.holonomic()) {
    cmd.vx = (c * dx + s * dy) / dt;
    cmd.vy = (-s * dx + c * dy) / dt;
  } else {
    // Signed speed: forward when the displacement points along the heading.
    const double forward = c * dx + s * dy;
    cmd.vx = planar_norm(dx, dy) / dt * (forward >= 0.0 ? 1.0 : -1.0);
  }
  cmd.omega = normalize_angle(b.theta - a.theta) / dt;
  cmd.vx = std::clamp(cmd.vx, -robot_.max_vel_x_backwards, robot_.max_vel_x);
  cmd.vy = std::clamp(cmd.vy, -robot_.max_vel_y, robot_.max_vel_y);
  cmd.omega = std::clamp(cmd.omega, -robot_.max_vel_theta, robot_.max_vel_theta);
  return cmd;
}

Status BandPlanner::check_feasible(const Costmap& costmap) const {
  // TEB isTrajectoryFeasible: the first poses may not touch lethal or inscribed cells (the
  // inflation layer marks cells closer than the footprint radius as inscribed), and, as TEB does
  // when two poses lie farther apart than the robot's radius, the segments between them are sampled
  // too (here every half cell), so that a band that jumps across a thin wall is refused.
  // hanav: the robot's own pose (0) is not tested (TEB tests poses 0 .. feasibility_check_no_poses;
  // here 1 .. feasibility_check_poses), and on the way out of bad cells a cell is accepted while the
  // cost does not rise (lethal only when it stands on lethal): where it stands is given, and refusing
  // it would hold a robot that touched an inflated cell still for ever (move_base's recovery
  // behaviours, which get TEB out of that, are not part of the planner).
  if (band_.empty()) return Status::ok();
  const auto bad = [](std::uint8_t c) { return c >= cost::kInscribed && c != cost::kUnknown; };
  std::uint8_t previous = costmap.cost_at(band_[0].x, band_[0].y);
  bool leaving = bad(previous);
  const auto blocked = [&](double x, double y) {
    const std::uint8_t c = costmap.cost_at(x, y);
    if (!bad(c)) {
      leaving = false;
      return -1;
    }
    if (leaving && c <= previous) {
      previous = c;
      return -1;
    }
    leaving = false;
    return static_cast<int>(c);
  };
  const int n = std::min(static_cast<int>(band_.size()), settings_.feasibility_check_poses + 1);
  const double step = std::max(0.5 * costmap.resolution(), 1e-3);
  for (int i = 1; i < n; ++i) {
    const Knot& a = band_[static_cast<std::size_t>(i - 1)];
    const Knot& k = band_[static_cast<std::size_t>(i)];
    const double length = planar_norm(k.x - a.x, k.y - a.y);
    // Clamped before the cast; `length` is finite (the band was checked for NaN before this check).
    const int samples = static_cast<int>(std::min(std::ceil(length / step), 100000.0));
    for (int j = 1; j <= std::max(samples, 1); ++j) {
      const double f = samples > 0 ? static_cast<double>(j) / samples : 1.0;
      const double x = a.x + f * (k.x - a.x);
      const double y = a.y + f * (k.y - a.y);
      if (const int c = blocked(x, y); c >= 0) {
        return Status::no_solution(fmt::format(
            "trajectory not feasible: pose {} at ({:.2f}, {:.2f}) is in collision (cost {})", i, x, y, c));
      }
    }
  }
  return Status::ok();
}

Status BandPlanner::build_problem(const PlanRequest& request, double multiplier) {
  TermCycle cycle;
  cycle.world = request.world;
  cycle.costmap = request.costmap;
  cycle.human_predictions = request.predictions;
  cycle.via_points = request.via_points.empty() ? std::span<const Pose2D>(via_points_) : request.via_points;
  cycle.robot = &robot_;
  cycle.start_velocity = request.robot.velocity;
  cycle.goal_velocity = request.goal_velocity;
  cycle.robot_band = band_;
  cycle.penalty_epsilon = settings_.penalty_epsilon;
  cycle.banded_humans = human_bands_.banded();
  cycle.mode = request.mode;
  bound_.clear();
  for (PlannerTerm& t : terms_) {
    if (!t.modes[static_cast<std::size_t>(request.mode)]) continue;  // not used in this mode (`modes:`)
    std::optional<TermSignature> got;
    Status s = guarded(t.name, [&] {
      Status prepared = t.term->prepare(cycle);
      if (prepared) got = t.term->signature();  // a hot call too: behind the guard
      return prepared;
    });
    if (!s) return Status(s.code(), fmt::format("term '{}': {}", t.name, s.message()));
    const TermSignature sig = got.value_or(TermSignature{});
    if (sig.residuals < 0 || sig.residuals > kMaxTermResiduals) {
      return Status::invalid(fmt::format("term '{}': {} residuals per window after prepare (0..{} allowed)", t.name, sig.residuals,
                                         kMaxTermResiduals));
    }
    if (sig.residuals == 0 && !t.constraint) continue;  // nothing to do this cycle (e.g. no humans in view)
    bound_.push_back({t.term.get(), t.adaptive_weight ? t.weight * multiplier : t.weight, t.constraint, t.name});
  }
  problem_.build(band_, human_bands_.problem_bands(), bound_);
  if (!problem_.fault().empty()) return Status::internal(problem_.fault());  // a signature() that threw in build
  return Status::ok();
}

Status BandPlanner::run_solver(const SolveOptions& options, SolveResult& solved) {
  if (Status thrown = guarded(solver_name_, [&] {
        solved = solver_->solve(problem_, options);
        return Status::ok();
      });
      !thrown) {
    return thrown;
  }
  // A term that threw: its exception stopped at the problem (the solver saw a failed evaluation).
  if (!problem_.fault().empty()) return Status::internal(problem_.fault());
  // A solver that reports success with NaN costs is as broken as one that says so.
  if (!std::isfinite(solved.final_cost) && solved.status != SolveStatus::kNumericalFailure &&
      solved.status != SolveStatus::kInvalidProblem) {
    solved.status = SolveStatus::kNumericalFailure;
  }
  if (solved.status == SolveStatus::kInfeasible) {
    return Status::no_solution(fmt::format("solver '{}': the hard constraints cannot all be met", solver_name_));
  }
  if (solved.status == SolveStatus::kNumericalFailure || solved.status == SolveStatus::kInvalidProblem) {
    return {StatusCode::kNumericalFailure, fmt::format("solver '{}' failed: {}", solver_name_, to_string(solved.status))};
  }
  return Status::ok();
}

PlanResult BandPlanner::solve_fixed(const PlanRequest& request, const SolveOptions& options) {
  PlanResult result;
  band_.clear();
  local_path(request, local_);
  init_band_from_path(local_, init_options(), band_);
  auto_resize(band_, {settings_.dt_ref, settings_.dt_hysteresis, settings_.min_samples, settings_.max_samples});
  update_human_bands(request);
  if (Status s = build_problem(request, 1.0); !s) return fail(std::move(result), std::move(s));
  const auto t0 = std::chrono::steady_clock::now();
  const Status s = run_solver(options, result.last_solve);
  result.plan_time_ms = ms_since(t0);
  result.solver_iterations = result.last_solve.iterations;
  if (!s) {
    result.final_cost = result.last_solve.final_cost;  // what the solver reported, for the bench table
    return fail(std::move(result), s);
  }
  problem_.commit();
  result.final_cost = problem_.cost();
  result.band = band_;
  human_bands_.trajectories(result.human_trajectories);
  result.status = Status::ok();
  return result;
}

PlanResult BandPlanner::plan(const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  // Bad input: a failure status and a zero command, never a crash.
  if (request.global_path == nullptr || request.global_path->size() < 2) {
    return fail(std::move(result), Status::invalid("band planner: the global path needs at least two poses"));
  }
  for (const Pose2D& p : *request.global_path) {
    if (!finite(p)) return fail(std::move(result), Status::invalid("band planner: the global path contains NaN or infinity"));
  }
  if (!finite(request.robot.pose) || !finite(request.robot.velocity) || !finite(request.goal)) {
    return fail(std::move(result), Status::invalid("band planner: the robot state or the goal contains NaN or infinity"));
  }
  if (robot_.max_vel_x < 0.01 || robot_.max_vel_theta <= 0.0) {
    return fail(std::move(result), Status::invalid("band planner: the robot's velocity limits are zero (max_vel_x < 0.01)"));
  }
  const double goal_distance = planar_norm(request.goal.x - request.robot.pose.x, request.goal.y - request.robot.pose.y);
  const double goal_angle = std::abs(normalize_angle(request.goal.theta - request.robot.pose.theta));
  if (goal_distance <= settings_.xy_goal_tolerance && goal_angle <= settings_.yaw_goal_tolerance) {
    band_.clear();
    liveness_.reset();
    result.status = Status::ok();
    result.goal_reached = true;
    result.plan_time_ms = ms_since(t0);
    return result;
  }
  const double remaining = local_path(request, local_);
  // TEB updateViaPointsContainer: a via point every >= global_plan_viapoint_sep along the local path.
  via_points_.clear();
  if (settings_.global_plan_viapoint_sep > 0.0 && request.via_points.empty()) {
    for (std::size_t i = 1; i < local_.size(); ++i) {
      const Pose2D& last = via_points_.empty() ? local_.front() : via_points_.back();
      if (planar_norm(local_[i].x - last.x, local_[i].y - last.y) >= settings_.global_plan_viapoint_sep) via_points_.push_back(local_[i]);
    }
  }
  const Pose2D& local_goal = local_.back();
  if (planar_norm(local_goal.x - local_.front().x, local_goal.y - local_.front().y) < 1e-6 &&
      std::abs(normalize_angle(local_goal.theta - local_.front().theta)) < 1e-6) {
    return fail(std::move(result), Status::invalid("band planner: the goal equals the start"));
  }
  if (!warm_start(request.robot.pose, local_goal)) {
    init_band_from_path(local_, init_options(), band_);
  }
  update_human_bands(request);
  const ResizeOptions resize{settings_.dt_ref, settings_.dt_hysteresis, settings_.min_samples, settings_.max_samples};
  const auto deadline = t0 + std::chrono::microseconds(static_cast<long>(settings_.solve_budget_ms * 1000.0));
  double multiplier = 1.0;
  for (int outer = 0; outer < settings_.outer_iterations; ++outer) {
    auto_resize(band_, resize);
    human_bands_.resize(resize);
    if (Status s = build_problem(request, multiplier); !s) return fail(std::move(result), std::move(s));
    SolveOptions options;
    options.max_iterations = settings_.inner_iterations;
    options.deadline = deadline;
    SolveResult solved;
    const Status s = run_solver(options, solved);
    result.last_solve = solved;
    result.solver_iterations += solved.iterations;
    if (!s) return fail(std::move(result), s);
    problem_.commit();
    multiplier *= settings_.weight_adapt_factor;
    if (solved.status == SolveStatus::kDeadline) break;
  }
  result.final_cost = problem_.cost();  // of the last bound problem, measured the same way for every solver
  // Hard limits (role: constraint) that the solver left violated make the plan unusable.
  const bool has_constraints = std::any_of(terms_.begin(), terms_.end(), [](const PlannerTerm& t) { return t.constraint; });
  if (has_constraints && !(result.last_solve.max_constraint_violation <= kConstraintTolerance)) {
    return fail(std::move(result), Status::no_solution(fmt::format("solver '{}' left hard constraints violated by {:.3g}",
                                                                 solver_name_, result.last_solve.max_constraint_violation)));
  }
  for (const Knot& k : band_) {
    if (!std::isfinite(k.x) || !std::isfinite(k.y) || !std::isfinite(k.theta) || !std::isfinite(k.dt)) {
      return fail(std::move(result), Status(StatusCode::kNumericalFailure, fmt::format("solver '{}' left NaN or infinity in the band", solver_name_)));
    }
  }
  human_bands_.trajectories(result.human_trajectories);
  for (const HumanPrediction& h : result.human_trajectories) {
    for (const TimedPose& p : h.path) {
      if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta) || !std::isfinite(p.t)) {
        return fail(std::move(result), Status(StatusCode::kNumericalFailure,
                                              fmt::format("band planner: the band of human {} contains NaN", h.human_id)));
      }
    }
  }
  if (request.costmap != nullptr) {
    if (Status s = check_feasible(*request.costmap); !s) return fail(std::move(result), std::move(s));
  }
  result.command = command_from_band();
  if (request.world != nullptr) {
    Status live = liveness_.observe(request.world->time, request.goal, remaining, result.command, human_in_the_way(request));
    if (!live) return fail(std::move(result), std::move(live));
  }
  result.band = band_;
  double t = 0.0;
  result.trajectory.reserve(band_.size());
  for (const Knot& k : band_) {
    result.trajectory.push_back({{k.x, k.y, k.theta}, {}, t});
    t += k.dt;
  }
  result.status = Status::ok();
  result.plan_time_ms = ms_since(t0);
  return result;
}

}  // namespace hanav::framework::optim
