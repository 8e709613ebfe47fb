hanav_plugin(visibility
  SOURCES visibility_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/visibility_test.cpp)
