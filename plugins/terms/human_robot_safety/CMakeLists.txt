hanav_plugin(human_robot_safety
  SOURCES human_robot_safety_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/human_robot_safety_test.cpp)
