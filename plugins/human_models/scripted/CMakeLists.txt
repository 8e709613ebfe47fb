hanav_plugin(scripted
  SOURCES scripted_human.cpp
  ENTRY plugin.cpp
  TESTS test/scripted_test.cpp)
