hanav_plugin(sim_base
  SOURCES sim_base_driver.cpp
  ENTRY plugin.cpp
  TESTS test/sim_base_test.cpp)
