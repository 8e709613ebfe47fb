hanav_plugin(pepper
  SOURCES pepper_driver.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_dds_source_common
  TESTS test/pepper_test.cpp)
