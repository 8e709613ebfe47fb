hanav_plugin(fixed_mode
  SOURCES fixed_mode_policy.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_mode_policy_common
  TESTS test/fixed_mode_test.cpp ../common/test/allocation_counter.cpp)
