# Helpers shared by the band terms (plugins/terms/*): header-only segment kinematics with gradients
# (and value-only forms), the derivatives of TEB's penalty functions, point buckets. <hanav/...>
# includes only, so any term plugin may link it:  hanav_plugin(<name> ... LIBRARIES hanav_term_common ...)
add_library(hanav_term_common INTERFACE)
target_include_directories(hanav_term_common INTERFACE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(hanav_term_common INTERFACE hanav::interfaces)

# The velocity and acceleration penalties, shared by the robot terms (velocity, acceleration) and the
# human-band terms (human_velocity, human_acceleration); compiled once, linked into each plugin:
#   hanav_plugin(<name> ... LIBRARIES hanav_term_motion ...)
add_library(hanav_term_motion STATIC velocity_penalty.cpp acceleration_penalty.cpp)
target_link_libraries(hanav_term_motion PUBLIC hanav_term_common)
set_target_properties(hanav_term_motion PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(HANAV_BUILD_TESTS)
  add_executable(term_common_test test/band_kinematics_test.cpp test/point_buckets_test.cpp)
  target_link_libraries(term_common_test PRIVATE hanav_term_common hanav_plugin_testing GTest::gtest_main)
  add_test(NAME term_common_test COMMAND term_common_test)
  set_tests_properties(term_common_test PROPERTIES LABELS unit)
endif()
