hanav_plugin(human_kinematics
  SOURCES human_kinematics_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/human_kinematics_test.cpp)
# The test compares the residuals with the robot `kinematics_diff_drive` term's.
if(TARGET human_kinematics_test)
  target_link_libraries(human_kinematics_test PRIVATE hanav_kinematics_diff_drive_impl)
endif()
