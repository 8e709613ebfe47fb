hanav_plugin(human_safety
  SOURCES human_safety_layer.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_human_layer_common
  TESTS test/human_safety_test.cpp)
