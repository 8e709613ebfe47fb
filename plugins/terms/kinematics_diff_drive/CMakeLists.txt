hanav_plugin(kinematics_diff_drive
  SOURCES kinematics_diff_drive_term.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_term_common
  TESTS test/kinematics_diff_drive_test.cpp)
