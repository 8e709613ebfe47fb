#include <dlfcn.h>

#include "ceres_solver.hpp"
#include "hanav/register.hpp"

namespace {

// Ceres' shared dependencies keep process-wide state in deliberately leaked singletons: glog fills
// gflags' flag registry, CHOLMOD's OpenMP starts libgomp. Unloading them together with this plugin
// would orphan that memory (LeakSanitizer reports ~8 kB at exit) and re-run their initialisation on
// a reload. So they stay resident (RTLD_NODELETE on the already loaded copies; a library that is
// not loaded is left alone); this plugin itself remains unloadable.
void keep_dependencies_resident() {
  for (const char* soname : {"libglog.so.1", "libgflags.so.2.2", "libgomp.so.1"}) {
    if (void* handle = dlopen(soname, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE); handle != nullptr) dlclose(handle);
  }
}

void register_ceres(hanav::Registrar& registrar) {
  keep_dependencies_resident();
  registrar.add(hanav::describe<hanav::plugins::ceres_solver::CeresSolver>(
      "ceres", "1.0.0", "Ceres Solver 2.1 trust-region least squares (one parameter block per knot)",
      hanav::plugins::ceres_solver::CeresSolver::schema()));
}

}  // namespace

HANAV_PLUGIN_LIBRARY(register_ceres)
