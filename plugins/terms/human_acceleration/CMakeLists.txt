# One library, two plugins: human_acceleration, human_acceleration_start (no goal form: CoHAN never
# constrains a human's goal velocity).
hanav_plugin(human_acceleration
  SOURCES human_acceleration_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_motion
  TESTS test/human_acceleration_test.cpp)
# The test compares the residuals with the robot `acceleration` term's.
if(TARGET human_acceleration_test)
  target_link_libraries(human_acceleration_test PRIVATE hanav_acceleration_impl)
endif()
