hanav_plugin(run_log
  SOURCES run_log_sink.cpp
  ENTRY plugin.cpp
  TESTS test/run_log_test.cpp)
