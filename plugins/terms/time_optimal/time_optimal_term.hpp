// `time_optimal` term: prefer fast trajectories (TEB EdgeTimeOptimal; mission_spec.md §1.5).
//
// What it is for: r = ΔT_i for every time step of the robot band, so the cost is weight · Σ ΔT_i²
// (the paper writes (Σ ΔT)²; the code sums squares). The window is a segment (knots i, i+1) so
// that every window holds exactly one free ΔT: a one-knot window over every knot would also bind
// the last knot, whose ΔT is fixed at 0. dr/dΔT_i = 1; nothing else enters.
//
// HATEB's cap_optimaltime_penalty / time_penalty_epsilon exist in its cfg but no edge uses them.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class TimeOptimalTerm final : public Term {
 public:
  static ParamSchema schema() { return {}; }

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;
};

}  // namespace hanav::plugins
