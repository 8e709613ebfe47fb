# Scenario files (spec/scenario.md): loading with strict validation, the world as a costmap
# (map_server file or rasterised geometry, and written back as one), humans expanded for a seed.
add_library(hanav_scenario STATIC
  scenario_fields.cpp
  scenario_loader.cpp
  scenario_geometry.cpp
  scenario_humans.cpp
  scenario_replay.cpp
  expand_humans.cpp
  humans_text.cpp
  world_map.cpp)
target_link_libraries(hanav_scenario PUBLIC hanav_framework)
