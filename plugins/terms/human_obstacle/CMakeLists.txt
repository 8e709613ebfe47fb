hanav_plugin(human_obstacle
  SOURCES human_obstacle_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/human_obstacle_test.cpp)
# The test compares the residuals with the robot `obstacle` term's.
if(TARGET human_obstacle_test)
  target_link_libraries(human_obstacle_test PRIVATE hanav_obstacle_impl)
endif()
