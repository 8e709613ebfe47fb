# The host: plugin loader, YAML configuration, costmap node, pipeline, rendering, CLI.
add_library(hanav_framework STATIC
  core/diagnostics.cpp
  core/log.cpp
  plugin_host/abi_check.cpp
  plugin_host/elf_probe.cpp
  plugin_host/plugin_registry.cpp
  config/yaml_file.cpp
  config/param_validation.cpp
  config/robot_profile.cpp
  config/node_schemas.cpp
  config/node_order.cpp
  config/pipeline.cpp
  costmap/layered_costmap.cpp
  optim/band.cpp
  optim/band_problem.cpp
  optim/band_problem_evaluation.cpp
  optim/band_problem_jacobian.cpp
  optim/human_bands.cpp
  optim/band_planner.cpp
  optim/liveness.cpp
  bench/bench_problems.cpp
  bench/bench_runner.cpp
  pipeline/pipeline.cpp
  pipeline/mode_step.cpp
  pipeline/prediction_step.cpp
  pipeline/runner.cpp
  render/png.cpp
  render/map_svg.cpp)
target_include_directories(hanav_framework PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hanav_framework PUBLIC hanav::interfaces yaml-cpp fmt::fmt ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_compile_definitions(hanav_framework PRIVATE
  HANAV_BUILD_DIR="${CMAKE_BINARY_DIR}"
  HANAV_BUILD_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}"
  HANAV_PLUGIN_INSTALL_RELATIVE="${HANAV_PLUGIN_INSTALL_DIR}"
  HANAV_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  HANAV_INSTALL_CONFIG_RELATIVE="${CMAKE_INSTALL_DATADIR}/hanav/configs")

# Scenario files, simulator, evaluation: each its own library (framework/<part>/CMakeLists.txt).
foreach(part scenario sim eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# What `hanav run` and `hanav eval` share (also used by tests/unit/episode_test).
add_library(hanav_runs STATIC app/scenario_runs.cpp app/scratch_dir.cpp)
target_link_libraries(hanav_runs PUBLIC hanav_sim hanav_eval hanav_scenario hanav_framework)

add_executable(hanav app/main.cpp app/cmd_plugins.cpp app/cmd_validate.cpp app/cmd_plan.cpp app/cmd_bench.cpp app/cmd_predict.cpp
  app/cmd_run.cpp app/cmd_soak.cpp app/cmd_view.cpp app/eval_shards.cpp app/cmd_eval.cpp app/cmd_live.cpp app/variants.cpp)
target_link_libraries(hanav PRIVATE hanav_runs hanav_framework hanav_scenario CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(hanav PRIVATE HANAV_VERSION_STRING="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(hanav PRIVATE Threads::Threads)
install(TARGETS hanav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hanav/configs)
