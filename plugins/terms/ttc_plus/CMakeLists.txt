hanav_plugin(ttc_plus
  SOURCES ttc_plus_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/ttc_plus_test.cpp)
