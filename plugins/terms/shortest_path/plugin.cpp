#include "hanav/register.hpp"
#include "shortest_path_term.hpp"

namespace {
void register_shortest_path(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ShortestPathTerm>(
      "shortest_path", "1.0.0", "prefer short paths: cost weight * sum of |ds|^2 (TEB EdgeShortestPath)",
      hanav::plugins::ShortestPathTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_shortest_path)
