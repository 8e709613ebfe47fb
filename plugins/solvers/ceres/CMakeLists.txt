# Ceres 2.1 from Debian (libceres-dev): CeresConfig.cmake, target Ceres::ceres (its include
# directories are imported, hence -isystem: Ceres' and Eigen's headers do not trip our warnings).
find_package(Ceres 2.1 REQUIRED)

hanav_plugin(ceres
  SOURCES ceres_model.cpp ceres_solver.cpp
  ENTRY plugin.cpp
  LIBRARIES Ceres::ceres
  TESTS test/ceres_solver_test.cpp)
if(TARGET ceres_test)
  # The reference problems of the solver conformance suite (header-only, <hanav/...> only).
  target_include_directories(ceres_test PRIVATE ${hanav_SOURCE_DIR}/tests/conformance)
endif()
