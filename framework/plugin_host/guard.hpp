// The plugin boundary: every call from the host into a plugin goes through `guarded` - the cold
// ones (configure, reset) and the hot ones (layer updates, sources, predictors, the mode policy,
// the global planner, the solver, sinks, the simulator's driver and human models) - which turns any
// exception into a Status naming the plugin (ARCHITECTURE.md §3). Terms are called by the solver,
// so BandProblem shields them itself (band_problem_evaluation.cpp). No cost unless one throws.
#pragma once

#include <exception>
#include <string>
#include <string_view>

#include "hanav/status.hpp"

namespace hanav::framework {

template <class F>
Status guarded(std::string_view plugin_name, F&& call) noexcept {
  try {
    return call();
  } catch (const std::exception& e) {
    return Status::internal("plugin '" + std::string(plugin_name) + "' threw an exception: " + e.what());
  } catch (...) {
    return Status::internal("plugin '" + std::string(plugin_name) + "' threw a non-standard exception");
  }
}

}  // namespace hanav::framework
