hanav_plugin(shortest_path
  SOURCES shortest_path_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/shortest_path_test.cpp)
