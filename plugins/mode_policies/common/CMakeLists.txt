# Helpers shared by the mode policy plugins (plugins/mode_policies/*): the candidate humans in front
# of the robot, CoHAN's visibility ray trace, the decision's buffers and its one-line reason.
# Compiled once and linked into each policy:
#   hanav_plugin(<name> ... LIBRARIES hanav_mode_policy_common ...)
add_library(hanav_mode_policy_common STATIC human_candidates.cpp line_of_sight.cpp)
target_include_directories(hanav_mode_policy_common PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(hanav_mode_policy_common PUBLIC hanav::interfaces)
set_target_properties(hanav_mode_policy_common PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(HANAV_BUILD_TESTS)
  add_executable(mode_policy_common_test test/mode_policy_common_test.cpp)
  target_link_libraries(mode_policy_common_test PRIVATE hanav_mode_policy_common GTest::gtest_main)
  add_test(NAME mode_policy_common_test COMMAND mode_policy_common_test)
  set_tests_properties(mode_policy_common_test PROPERTIES LABELS unit)
endif()
