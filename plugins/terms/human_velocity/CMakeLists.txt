hanav_plugin(human_velocity
  SOURCES human_velocity_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_motion
  TESTS test/human_velocity_test.cpp)
# The test compares the limit rows with the robot `velocity` term's.
if(TARGET human_velocity_test)
  target_link_libraries(human_velocity_test PRIVATE hanav_velocity_impl)
endif()
