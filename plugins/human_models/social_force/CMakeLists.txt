hanav_plugin(social_force
  SOURCES social_force_model.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_human_model_common
  TESTS test/social_force_model_test.cpp)
