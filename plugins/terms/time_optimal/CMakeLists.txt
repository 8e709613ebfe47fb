hanav_plugin(time_optimal
  SOURCES time_optimal_term.cpp
  ENTRY plugin.cpp
  TESTS test/time_optimal_test.cpp)
