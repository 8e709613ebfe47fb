hanav_plugin(human_time_optimal
  SOURCES human_time_optimal_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/human_time_optimal_test.cpp)
# The test compares the residuals with the robot `time_optimal` term's.
if(TARGET human_time_optimal_test)
  target_link_libraries(human_time_optimal_test PRIVATE hanav_time_optimal_impl)
endif()
