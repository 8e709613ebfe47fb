# Episode metrics, scenario expectations, aggregates and their writers, CSV logs, SVG plots and the
# HTML report (framework/eval/*.hpp).
add_library(hanav_eval STATIC
  text.cpp
  metrics.cpp
  expectations.cpp
  summary.cpp
  log_io.cpp
  plots.cpp
  trajectory_plot.cpp
  prediction_eval.cpp
  prediction_plot.cpp
  report.cpp
  csv_columns.cpp
  run_record_io.cpp
  player.cpp)
target_link_libraries(hanav_eval PUBLIC hanav_framework PRIVATE nlohmann_json::nlohmann_json)

# The episode player's script and style live in framework/eval/player/ as plain files and are
# compiled in as string constants (player_assets.hpp, generated; re-generated when they change).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/player/player.js HANAV_PLAYER_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/player/player.css HANAV_PLAYER_CSS)
configure_file(player/player_assets.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/framework/eval/player_assets.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS player/player.js player/player.css)
target_include_directories(hanav_eval PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
