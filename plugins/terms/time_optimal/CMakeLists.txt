hanav_plugin(time_optimal
  SOURCES time_optimal_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/time_optimal_test.cpp)
