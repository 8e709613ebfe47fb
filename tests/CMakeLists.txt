# Tests (GoogleTest through ctest). Labels: unit, integration. Plugin unit tests live beside each
# plugin (plugins/<kind>/<name>/test) and are registered by hanav_plugin().
add_subdirectory(fixtures/plugins)
add_subdirectory(fixtures/abi_1_1)

function(hanav_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hanav_framework GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HANAV_FIXTURE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
    HANAV_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    HANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HANAV_BINARY="$<TARGET_FILE:hanav>")
  add_dependencies(${name} fixture_plugins hanav)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

hanav_unit_test(plugin_registry_test unit/plugin_registry_test.cpp)
hanav_unit_test(pipeline_validation_test unit/pipeline_validation_test.cpp)
hanav_unit_test(plugin_isolation_test unit/plugin_isolation_test.cpp)
hanav_unit_test(elf_probe_test unit/elf_probe_test.cpp)
# hanav::dds: loopback config, ROS 2 type names, typed readers and writers (domains: tests/README.md).
hanav_unit_test(dds_test unit/dds_test.cpp)
target_link_libraries(dds_test PRIVATE hanav::dds hanav_plugin_testing)
hanav_unit_test(cli_test unit/cli_test.cpp)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test hanav_static_map hanav_inflation hanav_astar hanav_run_log hanav_lm hanav_velocity
                 hanav_acceleration hanav_kinematics_diff_drive hanav_time_optimal hanav_obstacle hanav_dynamic_obstacle)
hanav_unit_test(layered_costmap_test unit/layered_costmap_test.cpp)
hanav_unit_test(time_histogram_test unit/time_histogram_test.cpp)
add_subdirectory(integration)
hanav_unit_test(band_planner_test unit/band_planner_test.cpp)
hanav_unit_test(liveness_test unit/liveness_test.cpp)
hanav_unit_test(band_problem_test unit/band_problem_test.cpp)
hanav_unit_test(abi_compat_test unit/abi_compat_test.cpp)
add_dependencies(abi_compat_test fixture_abi_1_1)
hanav_unit_test(human_bands_test unit/human_bands_test.cpp)
target_compile_definitions(human_bands_test PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(human_bands_test hanav_lm)
target_compile_definitions(band_planner_test PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(band_planner_test hanav_lm hanav_ipopt hanav_velocity hanav_acceleration hanav_time_optimal)
add_subdirectory(benchmarks)
add_subdirectory(conformance)
hanav_unit_test(eval_metrics_test unit/eval_metrics_test.cpp)
target_link_libraries(eval_metrics_test PRIVATE hanav_eval)
hanav_unit_test(eval_expectations_test unit/eval_expectations_test.cpp)
target_link_libraries(eval_expectations_test PRIVATE hanav_eval)
hanav_unit_test(eval_summary_test unit/eval_summary_test.cpp)
target_link_libraries(eval_summary_test PRIVATE hanav_eval nlohmann_json::nlohmann_json)
hanav_unit_test(eval_output_test unit/eval_output_test.cpp)
target_link_libraries(eval_output_test PRIVATE hanav_eval)
hanav_unit_test(scenario_loader_test unit/scenario_loader_test.cpp unit/scenario_world_test.cpp)
target_link_libraries(scenario_loader_test PRIVATE hanav_scenario)
hanav_unit_test(sim_test unit/sim_test.cpp)
target_link_libraries(sim_test PRIVATE hanav_sim)
hanav_unit_test(episode_test unit/episode_test.cpp)
target_link_libraries(episode_test PRIVATE hanav_runs)
target_compile_definitions(episode_test PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(episode_test hanav_sim_base hanav_static hanav_scripted hanav_astar hanav_static_map hanav_inflation
                 hanav_lm hanav_velocity hanav_acceleration hanav_kinematics_diff_drive hanav_time_optimal hanav_obstacle
                 hanav_dynamic_obstacle)
hanav_unit_test(cli_eval_shards_test unit/cli_eval_shards_test.cpp)
target_link_libraries(cli_eval_shards_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_eval_shards_test hanav_sim_base hanav_conflict_aware hanav_astar hanav_static_map hanav_inflation hanav_lm
                 hanav_velocity hanav_acceleration hanav_kinematics_diff_drive hanav_time_optimal hanav_obstacle
                 hanav_dynamic_obstacle)
hanav_unit_test(cli_run_test unit/cli_run_test.cpp)
target_link_libraries(cli_run_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_run_test hanav_sim_base hanav_conflict_aware hanav_astar hanav_static_map hanav_inflation hanav_lm
                 hanav_velocity hanav_acceleration hanav_kinematics_diff_drive hanav_time_optimal hanav_obstacle
                 hanav_dynamic_obstacle)

# Scenario tests (label `scenario`): whole simulated episodes through the command line; tools/test
# runs them, the sanitizer pass of .ci/run (label unit) does not.
hanav_unit_test(solver_scenarios_test scenarios/solver_scenarios_test.cpp)
target_link_libraries(solver_scenarios_test PRIVATE nlohmann_json::nlohmann_json)
set_tests_properties(solver_scenarios_test PROPERTIES LABELS scenario)
add_dependencies(solver_scenarios_test hanav_sim_base hanav_conflict_aware hanav_astar hanav_static_map hanav_inflation
                 hanav_lm hanav_ceres hanav_ipopt hanav_velocity hanav_acceleration hanav_kinematics_diff_drive
                 hanav_time_optimal hanav_obstacle hanav_dynamic_obstacle)
# `hanav run` with a dds_publisher sink read by this process, and with a dds_goal source this
# process sends a goal to (domains: tests/README.md).
hanav_unit_test(dds_run_test scenarios/dds_run_test.cpp)
target_link_libraries(dds_run_test PRIVATE hanav::dds)
set_tests_properties(dds_run_test PROPERTIES LABELS scenario)
add_dependencies(dds_run_test hanav_dds_publisher hanav_dds_goal)
# The live chain: fake_pepper + hanav live (configs/pipelines/pepper.yaml) + this process (tracker, RViz2).
hanav_unit_test(live_test scenarios/live_test.cpp)
target_link_libraries(live_test PRIVATE hanav::dds)
target_compile_definitions(live_test PRIVATE FAKE_PEPPER_BINARY="$<TARGET_FILE:fake_pepper>")
set_tests_properties(live_test PROPERTIES LABELS scenario)
hanav_unit_test(hateb_scenarios_test scenarios/hateb_scenarios_test.cpp)
target_link_libraries(hateb_scenarios_test PRIVATE nlohmann_json::nlohmann_json)
set_tests_properties(hateb_scenarios_test PROPERTIES LABELS scenario)
# Every plugin hateb_local uses: all term plugins (the conformance suite's list) and the rest.
hanav_term_plugin_targets(term_plugins)
add_dependencies(hateb_scenarios_test hanav_sim_base hanav_ideal hanav_scripted hanav_astar hanav_static_map
                 hanav_inflation hanav_lm hanav_constant_velocity hanav_goal_bayes hanav_behind_robot hanav_external
                 hanav_cohan_modes hanav_fixed_mode hanav_human_safety hanav_human_visibility
                 ${term_plugins})
add_dependencies(live_test fake_pepper hanav_pepper hanav_dds_humans hanav_dds_goal hanav_dds_publisher hanav_sim_base hanav_astar
                 hanav_static_map hanav_inflation hanav_lm hanav_constant_velocity hanav_goal_bayes hanav_behind_robot
                 hanav_external hanav_cohan_modes hanav_human_safety hanav_human_visibility ${term_plugins})
# Scenario files with `expect:` (tests/scenarios/*/*.yaml): `hanav run FILE` exits 0 only when every
# expectation holds. The plugins they need are those of hateb_scenarios_test (built before it).
file(GLOB hanav_expect_scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*/*.yaml)
foreach(scenario ${hanav_expect_scenarios})
  get_filename_component(scenario_name ${scenario} NAME_WE)
  add_test(NAME scenario_${scenario_name} COMMAND hanav run ${scenario})
  set_tests_properties(scenario_${scenario_name} PROPERTIES LABELS scenario)
endforeach()

hanav_unit_test(prediction_test unit/prediction_test.cpp)
target_link_libraries(prediction_test PRIVATE hanav_eval)
hanav_unit_test(cli_predict_test unit/cli_predict_test.cpp)
target_link_libraries(cli_predict_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_predict_test hanav_constant_velocity)
# Issue #12's soak in CI: five simulated minutes of crowd_hall with 30 respawning humans; exit 0
# only when the resident memory stays flat after the warm-up (the hour-long run: docs/robustness.md).
add_test(NAME soak_crowd_hall_5min
         COMMAND hanav soak ${CMAKE_SOURCE_DIR}/configs/scenarios/crowd_hall.yaml --set crowd.count=30 --duration 300
                 --every 30 --warmup 60)
set_tests_properties(soak_crowd_hall_5min PROPERTIES LABELS scenario)
# Issue #12's defects as a user met them (the binary: a crash would show as a signal).
hanav_unit_test(cli_robustness_test unit/cli_robustness_test.cpp)
add_dependencies(cli_robustness_test hanav_sim_base hanav_conflict_aware hanav_astar hanav_static_map hanav_inflation hanav_lm
                 hanav_velocity hanav_acceleration hanav_kinematics_diff_drive hanav_time_optimal hanav_obstacle
                 hanav_dynamic_obstacle)
# Issue #13's episode player in headless Chromium (installed by tools/deps.sh): plays pages that
# `hanav run --out` and `hanav view` wrote, checks the page's state and a screenshot.
add_test(NAME player_browser_test
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/browser/player_browser_test.sh $<TARGET_FILE:hanav> ${PROJECT_SOURCE_DIR})
set_tests_properties(player_browser_test PROPERTIES LABELS browser TIMEOUT 300)
