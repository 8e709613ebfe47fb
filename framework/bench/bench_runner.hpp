// Runs the bench problems with a solver and the standard robot term set, and summarises the
// planning-cycle times (issue #3 "hanav bench"; metric definitions in performance.md).
#pragma once

#include <string>

#include "hanav/params.hpp"
#include <vector>

#include "framework/bench/bench_problems.hpp"
#include "framework/optim/band_planner.hpp"
#include "framework/plugin_host/plugin_registry.hpp"

namespace hanav::framework::bench {

struct BenchRecord {
  std::string problem;
  std::string solver;
  int poses = 0;            // band size after the last repetition
  int humans = 0;
  int human_bands = 0;      // humans planned as bands (0 for robot-only problems)
  double median_ms = 0.0;   // one planning cycle: outer x inner iterations, from a fresh band
  double p95_ms = 0.0;
  double max_ms = 0.0;
  int iterations = 0;       // solver iterations of one cycle (all outer iterations)
  double final_cost = 0.0;  // sum of squared weighted residuals at the end of the cycle
  double max_violation = 0.0;  // largest excess over the velocity / acceleration limits on the band
  std::string status;       // "ok" or the planner's failure message
};

struct BenchOptions {
  int repetitions = 20;
  int outer_iterations = 4;
  int inner_iterations = 5;
  std::string problem_filter;  // substring of problem names; empty: all
  // "cycle": one planning cycle (outer x inner iterations, resizing) from a fresh band, the unit of
  // the latency targets. "converged": the same bound problem (fresh band, resized once) solved to
  // convergence by every solver, so times compare at equal final cost.
  std::string mode = "cycle";
  int converged_max_iterations = 200;
  bool warm_start = false;  // closed-loop use (the solver conformance suite): the band is kept across cycles
  Params solver_params;     // set over the solver's defaults (names and types of its schema)
  std::vector<std::string> without_terms;  // term plugins left out of the planner (e.g. for a test)
};

// Creates a band planner with `solver` and the standard terms (velocity, acceleration,
// kinematics_diff_drive, time_optimal, obstacle, dynamic_obstacle) from `registry`; with
// `human_bands`, also every human-band and social term (kHumanTerms), and up to 8 human bands.
Status make_bench_planner(const PluginRegistry& registry, const std::string& solver, const BenchOptions& options,
                          optim::BandPlanner& planner, std::vector<std::unique_ptr<PluginHost>>& hosts,
                          bool human_bands = false);

// One plan() call on `problem` from a fresh band (joint problems in DualBand mode, with their
// predictions).
optim::PlanResult plan_once(optim::BandPlanner& planner, const BenchProblem& problem);

std::vector<BenchRecord> run_bench(const PluginRegistry& registry, const std::vector<std::string>& solvers,
                                   const BenchOptions& options, Status& status);

// Largest excess of the band's velocities and accelerations over `robot`'s limits (0 = feasible).
double max_limit_violation(const optim::Band& band, const RobotLimits& robot);

std::string markdown_table(const std::vector<BenchRecord>& records);

}  // namespace hanav::framework::bench
