hanav_plugin(velocity
  SOURCES velocity_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_motion
  TESTS test/velocity_test.cpp)
