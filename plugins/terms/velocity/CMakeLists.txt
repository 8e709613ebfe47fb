hanav_plugin(velocity
  SOURCES velocity_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/velocity_test.cpp)
