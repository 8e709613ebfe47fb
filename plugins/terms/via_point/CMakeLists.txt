hanav_plugin(via_point
  SOURCES via_point_term.cpp
  ENTRY plugin.cpp
  TESTS test/via_point_test.cpp)
