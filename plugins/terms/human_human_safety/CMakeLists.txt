hanav_plugin(human_human_safety
  SOURCES human_human_safety_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/human_human_safety_test.cpp)
