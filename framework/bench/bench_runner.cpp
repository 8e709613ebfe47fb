#include "framework/bench/bench_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "framework/config/param_validation.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/guard.hpp"

namespace hanav::framework::bench {

namespace {

struct TermChoice {
  const char* plugin;
  double weight;
  bool adaptive;
};

// The terms carry TEB's component weights as parameters (weight_max_vel_x 2, weight_kinematics_nh
// 1000, weight_obstacle 50, ...; mission_spec.md §1.8), so the pipeline weight is 1 for each; the
// obstacle term's weight adapts per outer iteration as TEB's does.
constexpr TermChoice kTerms[] = {
    {"velocity", 1.0, false},      {"acceleration", 1.0, false},  {"acceleration_start", 1.0, false},
    {"kinematics_diff_drive", 1.0, false},
    {"time_optimal", 1.0, false},  {"obstacle", 1.0, true},       {"dynamic_obstacle", 1.0, false},
};

// Joint problems (issue #8): every human-band and social term with its CoHAN defaults.
constexpr TermChoice kHumanTerms[] = {
    {"human_velocity", 1.0, false},     {"human_acceleration", 1.0, false}, {"human_acceleration_start", 1.0, false},
    {"human_time_optimal", 1.0, false}, {"human_via_point", 1.0, false},    {"human_obstacle", 1.0, false},
    {"human_kinematics", 1.0, false},   {"human_robot_safety", 1.0, false}, {"human_human_safety", 1.0, false},
    {"ttc", 1.0, false},                {"ttc_plus", 1.0, false},           {"relative_velocity", 1.0, false},
    {"visibility", 1.0, false},
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = static_cast<std::size_t>(std::ceil(pos));
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace

Status make_bench_planner(const PluginRegistry& registry, const std::string& solver_name, const BenchOptions& options,
                          optim::BandPlanner& planner, std::vector<std::unique_ptr<PluginHost>>& hosts,
                          bool human_bands) {
  const RobotLimits robot = bench_robot();
  std::vector<optim::PlannerTerm> terms;
  std::vector<TermChoice> choices(std::begin(kTerms), std::end(kTerms));
  if (human_bands) choices.insert(choices.end(), std::begin(kHumanTerms), std::end(kHumanTerms));
  for (const TermChoice& choice : choices) {
    if (std::find(options.without_terms.begin(), options.without_terms.end(), choice.plugin) != options.without_terms.end()) {
      continue;
    }
    const RegisteredPlugin* entry = registry.find(PluginKind::kTerm, choice.plugin);
    if (entry == nullptr) return Status::not_found(fmt::format("bench: term plugin '{}' is not registered", choice.plugin));
    PluginPtr<Term> term;
    if (Status s = registry.create<Term>(choice.plugin, term); !s) return s;
    hosts.push_back(std::make_unique<PluginHostImpl>(fmt::format("bench.{}", choice.plugin), robot));
    Params params;
    if (Status s = default_params(entry->descriptor.schema, params); !s) return s;
    if (Status s = guarded(choice.plugin, [&] { return term->configure(params, *hosts.back()); }); !s) return s;
    terms.push_back({choice.plugin, std::move(term), choice.weight, false, choice.adaptive});
  }
  const RegisteredPlugin* entry = registry.find(PluginKind::kSolver, solver_name);
  if (entry == nullptr) return Status::not_found(fmt::format("bench: solver plugin '{}' is not registered", solver_name));
  PluginPtr<Solver> solver;
  if (Status s = registry.create<Solver>(solver_name, solver); !s) return s;
  hosts.push_back(std::make_unique<PluginHostImpl>(fmt::format("bench.{}", solver_name), robot));
  Params params;
  if (Status s = default_params(entry->descriptor.schema, params); !s) return s;
  for (const auto& [name, value] : options.solver_params.values()) params.set(name, value);
  if (Status s = guarded(solver_name, [&] { return solver->configure(params, *hosts.back()); }); !s) return s;
  optim::BandPlannerSettings settings;
  settings.warm_start = options.warm_start;  // bench: every repetition solves the same problem from scratch
  settings.max_global_plan_lookahead_dist = 1e6;
  settings.inner_iterations = options.inner_iterations;
  settings.outer_iterations = options.outer_iterations;
  settings.penalty_epsilon = 0.1;
  settings.solve_budget_ms = 10000.0;
  settings.feasibility_check_poses = 0;
  if (human_bands) {
    settings.humans.max_bands = optim::kMaxHumanBands;
    settings.humans.front_only = false;
    settings.humans.radius = 1000.0;
  }
  return planner.configure(settings, robot, std::move(terms), std::move(solver), solver_name);
}

optim::PlanResult plan_once(optim::BandPlanner& planner, const BenchProblem& problem) {
  planner.reset();
  optim::PlanRequest request;
  request.robot = problem.world.robot;
  request.goal = problem.path.back();
  request.global_path = &problem.path;
  request.costmap = &problem.costmap;
  request.world = &problem.world;
  request.predictions = problem.predictions;
  if (problem.human_bands > 0) request.mode = PlanningMode::kDualBand;
  return planner.plan(request);
}

double max_limit_violation(const optim::Band& band, const RobotLimits& robot) {
  double worst = 0.0;
  double previous_v = 0.0, previous_w = 0.0, previous_dt = 0.0;
  for (std::size_t i = 0; i + 1 < band.size(); ++i) {
    const double dt = std::max(band[i].dt, 1e-9);
    const double dx = band[i + 1].x - band[i].x, dy = band[i + 1].y - band[i].y;
    const double forward = std::cos(band[i].theta) * dx + std::sin(band[i].theta) * dy;
    const double v = std::hypot(dx, dy) / dt * (forward >= 0 ? 1.0 : -1.0);
    const double w = normalize_angle(band[i + 1].theta - band[i].theta) / dt;
    worst = std::max({worst, v - robot.max_vel_x, -v - robot.max_vel_x_backwards, std::abs(w) - robot.max_vel_theta});
    if (i > 0) {
      const double t = 0.5 * (dt + previous_dt);
      worst = std::max({worst, std::abs(v - previous_v) / t - robot.acc_lim_x, std::abs(w - previous_w) / t - robot.acc_lim_theta});
    }
    previous_v = v, previous_w = w, previous_dt = dt;
  }
  return std::max(worst, 0.0);
}

std::vector<BenchRecord> run_bench(const PluginRegistry& registry, const std::vector<std::string>& solvers,
                                   const BenchOptions& options, Status& status) {
  std::vector<BenchRecord> records;
  if (options.mode != "cycle" && options.mode != "converged") {
    status = Status::invalid(fmt::format("bench: unknown mode '{}' (cycle or converged)", options.mode));
    return records;
  }
  const std::vector<BenchProblem> problems = make_bench_problems();
  const auto selected = [&](const BenchProblem& p) {
    return options.problem_filter.empty() || p.name.find(options.problem_filter) != std::string::npos;
  };
  const bool any_joint = std::any_of(problems.begin(), problems.end(),
                                     [&](const BenchProblem& p) { return p.human_bands > 0 && selected(p); });
  for (const std::string& solver : solvers) {
    optim::BandPlanner robot_planner, joint_planner;
    std::vector<std::unique_ptr<PluginHost>> hosts;
    status = make_bench_planner(registry, solver, options, robot_planner, hosts);
    if (!status) return records;
    if (any_joint) {
      status = make_bench_planner(registry, solver, options, joint_planner, hosts, /*human_bands=*/true);
      if (!status) return records;
    }
    for (const BenchProblem& problem : problems) {
      if (!selected(problem)) continue;
      optim::BandPlanner& planner = problem.human_bands > 0 ? joint_planner : robot_planner;
      BenchRecord record;
      record.problem = problem.name;
      record.solver = solver;
      record.humans = problem.humans;
      record.human_bands = problem.human_bands;
      std::vector<double> times;
      optim::PlanResult last;
      for (int k = 0; k < options.repetitions; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        if (options.mode == "converged") {
          optim::PlanRequest request;
          request.robot = problem.world.robot;
          request.goal = problem.path.back();
          request.global_path = &problem.path;
          request.costmap = &problem.costmap;
          request.world = &problem.world;
          request.predictions = problem.predictions;
          if (problem.human_bands > 0) request.mode = PlanningMode::kDualBand;
          SolveOptions solve;
          solve.max_iterations = options.converged_max_iterations;
          solve.function_tolerance = 1e-12;
          last = planner.solve_fixed(request, solve);
          times.push_back(last.plan_time_ms);
        } else {
          last = plan_once(planner, problem);
          times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
      }
      record.median_ms = percentile(times, 0.5);
      record.p95_ms = percentile(times, 0.95);
      record.max_ms = *std::max_element(times.begin(), times.end());
      record.poses = static_cast<int>(last.band.size());
      record.iterations = last.solver_iterations;
      record.final_cost = last.final_cost;
      record.max_violation = last.status ? max_limit_violation(last.band, bench_robot()) : 0.0;
      record.status = last.status ? "ok" : last.status.message();
      records.push_back(record);
    }
  }
  status = Status::ok();
  return records;
}

std::string markdown_table(const std::vector<BenchRecord>& records) {
  std::string out =
      "| problem | solver | poses | humans | human bands | median ms | p95 ms | max ms | iterations | final cost | max "
      "violation | status |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const BenchRecord& r : records) {
    out += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {} | {:.6g} | {:.3g} | {} |\n", r.problem,
                       r.solver, r.poses, r.humans, r.human_bands, r.median_ms, r.p95_ms, r.max_ms, r.iterations, r.final_cost,
                       r.max_violation, r.status);
  }
  return out;
}

}  // namespace hanav::framework::bench
