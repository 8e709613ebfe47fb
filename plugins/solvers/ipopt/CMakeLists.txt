# Ipopt 3.11.9 from Debian (coinor-libipopt-dev) has no CMake config, only ipopt.pc
# (-I/usr/include/coin -DHAVE_CSTDDEF; ecosystem.md §6.6). The imported target's include
# directories are -isystem, so Ipopt's headers do not trip our warnings.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

hanav_plugin(ipopt
  SOURCES gauss_newton_hessian.cpp constraint_curvature.cpp problem_nlp.cpp ipopt_solver.cpp
  ENTRY plugin.cpp
  LIBRARIES PkgConfig::IPOPT
  TESTS test/ipopt_solver_test.cpp)
if(TARGET ipopt_test)
  # The reference problems of the solver conformance suite (header-only, <hanav/...> only).
  target_include_directories(ipopt_test PRIVATE ${hanav_SOURCE_DIR}/tests/conformance)
endif()
