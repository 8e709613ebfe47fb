hanav_plugin(human_visibility
  SOURCES human_visibility_layer.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_human_layer_common
  TESTS test/human_visibility_test.cpp)
