# Google Benchmark targets (not run by ctest: benchmarks measure, tests assert).
find_package(benchmark REQUIRED)
add_executable(hanav_benchmarks band_benchmark.cpp)
target_link_libraries(hanav_benchmarks PRIVATE hanav_framework benchmark::benchmark)
target_compile_definitions(hanav_benchmarks PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")

add_executable(hanav_predictor_benchmarks predictor_benchmark.cpp)
target_link_libraries(hanav_predictor_benchmarks PRIVATE hanav_framework benchmark::benchmark)
target_compile_definitions(hanav_predictor_benchmarks PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}"
                                                              HANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hanav_sink_benchmarks sink_benchmark.cpp)
target_link_libraries(hanav_sink_benchmarks PRIVATE hanav_framework hanav::dds benchmark::benchmark)
target_compile_definitions(hanav_sink_benchmarks PRIVATE HANAV_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(hanav_sink_benchmarks hanav_dds_publisher)
