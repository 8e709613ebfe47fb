# One library, three plugins: acceleration, acceleration_start, acceleration_goal.
hanav_plugin(acceleration
  SOURCES acceleration_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_motion
  TESTS test/acceleration_test.cpp)
