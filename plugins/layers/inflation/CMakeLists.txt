hanav_plugin(inflation
  SOURCES inflation_layer.cpp
  ENTRY plugin.cpp
  TESTS test/inflation_test.cpp)
