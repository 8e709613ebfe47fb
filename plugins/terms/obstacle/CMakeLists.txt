hanav_plugin(obstacle
  SOURCES obstacle_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/obstacle_test.cpp)
