hanav_plugin(dds_odometry
  SOURCES dds_odometry_source.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_dds_source_common
  TESTS test/dds_odometry_test.cpp)
