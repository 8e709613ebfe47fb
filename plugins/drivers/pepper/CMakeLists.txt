hanav_plugin(pepper
  SOURCES pepper_driver.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav::dds
  TESTS test/pepper_test.cpp)
