hanav_plugin(human_via_point
  SOURCES human_via_point_term.cpp
  ENTRY plugin.cpp
  TESTS test/human_via_point_test.cpp)
