hanav_plugin(relative_velocity
  SOURCES relative_velocity_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/relative_velocity_test.cpp)
