// `human_time_optimal` term: prefer fast human trajectories (HATEB EdgeTimeOptimal on the human
// bands, CoHAN AddEdgesTimeOptimalForHumans; mission_spec.md §2.2; CoHAN `g2o_types/edge_time_optimal.h`).
//
// What it is for: r = √weight_optimaltime · ΔT_i for every time step of every human band, so the
// cost is weight_optimaltime · Σ ΔT_i² (CoHAN weight_human_optimaltime: 3). The residual is the
// robot `time_optimal` term's (terms::time_step_residual); the window is a segment so that every
// window holds exactly one free ΔT.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class HumanTimeOptimalTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double sqrt_weight_ = 1.0;
};

}  // namespace hanav::plugins
