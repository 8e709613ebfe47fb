hanav_plugin(static_map
  SOURCES static_map_layer.cpp
  ENTRY plugin.cpp
  LIBRARIES yaml-cpp
  TESTS test/static_map_test.cpp)
