# Every algorithm is a plugin: one folder per plugin, grouped by kind. Plugins include only
# <hanav/...> headers (hanav::interfaces), never framework/ (tests/unit/plugin_isolation_test checks).

# Helpers shared by plugin unit tests (testing/*.hpp: Params from a schema, a fake PluginHost).
# Header-only, <hanav/...> includes only; a plugin's tests link it with
#   target_link_libraries(<name>_test PRIVATE hanav_plugin_testing)
add_library(hanav_plugin_testing INTERFACE)
target_include_directories(hanav_plugin_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hanav_plugin_testing INTERFACE hanav::interfaces)

# Every plugin MODULE exports only `hanav_abi` and `hanav_register`: hanav_add_plugin() links it
# with interfaces/cmake/hanav_plugin.map (libstdc++ template instances would otherwise be exported,
# some as STB_GNU_UNIQUE symbols that keep dlclose from unmapping the library).
add_subdirectory(layers/static_map)
add_subdirectory(layers/inflation)
add_subdirectory(global_planners/astar)
add_subdirectory(predictors/constant_velocity)
add_subdirectory(sinks/run_log)
add_subdirectory(solvers/lm)
add_subdirectory(solvers/ceres)
add_subdirectory(solvers/ipopt)
add_subdirectory(terms/common)
add_subdirectory(terms/velocity)
add_subdirectory(terms/acceleration)
add_subdirectory(terms/kinematics_diff_drive)
add_subdirectory(terms/time_optimal)
add_subdirectory(terms/shortest_path)
add_subdirectory(terms/obstacle)
add_subdirectory(terms/dynamic_obstacle)
add_subdirectory(terms/via_point)
add_subdirectory(human_models/common)
add_subdirectory(human_models/social_force)
add_subdirectory(human_models/static)
add_subdirectory(human_models/scripted)
add_subdirectory(human_models/ideal)
add_subdirectory(human_models/replay)
add_subdirectory(drivers/sim_base)
add_subdirectory(human_models/conflict_aware)
