hanav_plugin(dds_humans
  SOURCES dds_humans_source.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_dds_source_common
  TESTS test/dds_humans_test.cpp)
