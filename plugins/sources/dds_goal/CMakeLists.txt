hanav_plugin(dds_goal
  SOURCES dds_goal_source.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_dds_source_common
  TESTS test/dds_goal_test.cpp)
