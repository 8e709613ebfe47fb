hanav_plugin(replay
  SOURCES replay_human.cpp
  ENTRY plugin.cpp
  TESTS test/replay_test.cpp)
