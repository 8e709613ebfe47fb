#include "human_time_optimal_term.hpp"

#include <cmath>

#include "terms/common/time_step.hpp"

namespace hanav::plugins {

ParamSchema HumanTimeOptimalTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("weight_optimaltime", 3.0)
                 .at_least(0.0)
                 .doc("relative weight of the human time steps (CoHAN weight_human_optimaltime)"));
  return schema;
}

Status HumanTimeOptimalTerm::configure(const Params& params, PluginHost& /*host*/) {
  sqrt_weight_ = std::sqrt(params.real("weight_optimaltime"));
  return Status::ok();
}

TermSignature HumanTimeOptimalTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = 2,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool HumanTimeOptimalTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  return terms::time_step_residual(input.human[0], sqrt_weight_, residuals, jacobian);
}

}  // namespace hanav::plugins
