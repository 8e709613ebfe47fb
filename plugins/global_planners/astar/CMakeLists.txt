hanav_plugin(astar
  SOURCES astar_planner.cpp
  ENTRY plugin.cpp
  TESTS test/astar_test.cpp)
