hanav_plugin(dds_publisher
  SOURCES dds_publisher_sink.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav::dds
  TESTS test/dds_publisher_test.cpp)
