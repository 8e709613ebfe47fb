hanav_plugin(ideal
  SOURCES ideal_human.cpp
  ENTRY plugin.cpp
  TESTS test/ideal_test.cpp)
