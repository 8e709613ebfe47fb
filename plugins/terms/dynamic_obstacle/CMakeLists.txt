hanav_plugin(dynamic_obstacle
  SOURCES dynamic_obstacle_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/dynamic_obstacle_test.cpp)
