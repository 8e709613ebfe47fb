# libFuzzer targets (issue #12), built only with -DHANAV_FUZZ=ON and clang: tests/fuzz/README.md.
# Everything of the project compiles with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); the targets link libFuzzer's main. The pipeline, scenario and --set targets
# validate against real plugins: those of the main build by default (HANAV_FUZZ_PLUGIN_DIR).
set(HANAV_FUZZ_PLUGIN_DIR "${PROJECT_SOURCE_DIR}/build/plugins" CACHE PATH
    "plugins the fuzz targets validate against (a gcc build's plugins load into the clang fuzzers)")
add_custom_target(hanav_fuzz_targets)
function(hanav_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE HANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             HANAV_FUZZ_PLUGIN_DIR="${HANAV_FUZZ_PLUGIN_DIR}")
  add_dependencies(hanav_fuzz_targets ${name})
endfunction()
hanav_fuzz_target(fuzz_pipeline hanav_framework)
hanav_fuzz_target(fuzz_scenario hanav_scenario hanav_framework)
hanav_fuzz_target(fuzz_map hanav_framework)
hanav_fuzz_target(fuzz_replay hanav_framework)
hanav_fuzz_target(fuzz_set hanav_framework)
hanav_fuzz_target(fuzz_plugin_file hanav_framework)
