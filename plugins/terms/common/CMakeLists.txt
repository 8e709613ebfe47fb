# Header-only helpers shared by the band terms (plugins/terms/*): segment kinematics with gradients
# (and value-only forms), the derivatives of TEB's penalty functions, point buckets. <hanav/...>
# includes only, so any term plugin may link it:  hanav_plugin(<name> ... LIBRARIES hanav_term_common ...)
add_library(hanav_term_common INTERFACE)
target_include_directories(hanav_term_common INTERFACE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(hanav_term_common INTERFACE hanav::interfaces)

if(HANAV_BUILD_TESTS)
  add_executable(term_common_test test/band_kinematics_test.cpp test/point_buckets_test.cpp)
  target_link_libraries(term_common_test PRIVATE hanav_term_common hanav_plugin_testing GTest::gtest_main)
  add_test(NAME term_common_test COMMAND term_common_test)
  set_tests_properties(term_common_test PROPERTIES LABELS unit)
endif()
