hanav_plugin(conflict_aware
  SOURCES conflict_aware_model.cpp conflict_manager.cpp path_tracking.cpp clearance_map.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_human_model_common
  TESTS test/conflict_aware_test.cpp test/path_tracking_test.cpp)
