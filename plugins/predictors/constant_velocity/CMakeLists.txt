hanav_plugin(constant_velocity
  SOURCES constant_velocity_predictor.cpp
  ENTRY plugin.cpp
  TESTS test/constant_velocity_test.cpp)
