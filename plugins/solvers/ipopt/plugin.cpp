#include "hanav/register.hpp"
#include "ipopt_solver.hpp"

namespace {
void register_ipopt(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ipopt_solver::IpoptSolver>(
      "ipopt", "1.0.0", "Ipopt 3.11 interior point: sum of squares with hard constraints and bounds",
      hanav::plugins::ipopt_solver::IpoptSolver::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_ipopt)
