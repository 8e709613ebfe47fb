#include "hanav/register.hpp"
#include "lm_solver.hpp"

namespace {
void register_lm(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::lm::LmSolver>(
      "lm", "1.0.0", "sparse Levenberg-Marquardt exploiting the banded structure of timed elastic bands",
      hanav::plugins::lm::LmSolver::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_lm)
