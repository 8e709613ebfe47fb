# Code shared by the simulated-human models (plugins/human_models/*): the social-force walker
# (Moussaïd et al. 2009) and the waypoint/goal sequence. A small static library, <hanav/...>
# includes only; a model links it with
#   hanav_plugin(<name> ... LIBRARIES hanav_human_model_common)
# and includes "human_models/common/<file>.hpp".
add_library(hanav_human_model_common STATIC social_force.cpp)
target_include_directories(hanav_human_model_common PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(hanav_human_model_common PUBLIC hanav::interfaces)
set_target_properties(hanav_human_model_common PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(HANAV_BUILD_TESTS)
  add_executable(human_model_common_test test/social_force_test.cpp)
  target_link_libraries(human_model_common_test PRIVATE hanav_human_model_common hanav_plugin_testing GTest::gtest_main)
  add_test(NAME human_model_common_test COMMAND human_model_common_test)
  set_tests_properties(human_model_common_test PROPERTIES LABELS unit)
endif()
