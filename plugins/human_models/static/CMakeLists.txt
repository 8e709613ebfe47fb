# Plugin name `static` (a C++ keyword, so the class is StaticHuman); targets hanav_static, static_test.
hanav_plugin(static
  SOURCES static_human.cpp
  ENTRY plugin.cpp
  TESTS test/static_test.cpp)
