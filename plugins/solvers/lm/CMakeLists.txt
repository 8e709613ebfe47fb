hanav_plugin(lm
  SOURCES lm_solver.cpp
  ENTRY plugin.cpp
  TESTS test/lm_test.cpp)
