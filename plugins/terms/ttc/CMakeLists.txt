hanav_plugin(ttc
  SOURCES ttc_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/ttc_test.cpp)
