// The episode player: one self-contained HTML page (inline script and style, nothing fetched) that
// plays a run folder's log (log_io.hpp): the map with metric axes and a scale bar, the robot and
// the humans (id, heading, state), the global path, the cycle's robot band and human bands coloured
// by planned time, an optional costmap overlay, the mode, command and cycle, and the time series
// with a cursor. `hanav view RUN_DIR` writes it; `hanav run --out` and `hanav eval` write one
// player.html per run folder (docs/simulation.md "Episode player").
//
// The run's CSV files are read back (csv_columns.hpp) and embedded as JSON columns of whole numbers
// (mm, ms, mrad), a third of the CSV size; the page decodes them. A file that is missing or
// truncated is named on the page, which shows what the others hold.
#pragma once

#include <filesystem>
#include <string>

#include "hanav/status.hpp"

namespace hanav::framework::eval {

// The page for the run folder `run_dir` (it reads steps, humans, timing, plans, global_plan,
// costmaps and events .csv, run.json, metrics.json, map.png). Invalid when the folder is not a run folder (neither
// run.json nor steps.csv), or run.json / metrics.json do not parse.
Status player_html(const std::filesystem::path& run_dir, std::string& html);

}  // namespace hanav::framework::eval
