// `hanav view RUN_DIR [--out FILE]`: the episode player page of a run folder.
#include <fmt/format.h>

#include "framework/app/commands.hpp"
#include "framework/core/log.hpp"
#include "framework/eval/log_io.hpp"
#include "framework/eval/player.hpp"

namespace hanav::framework::app {

int run_view(const ViewCommandOptions& view) {
  std::string html;
  if (Status s = eval::player_html(view.run_dir, html); !s) {
    log::error("{}", s.message());
    return 2;
  }
  const std::filesystem::path out = view.out.empty() ? std::filesystem::path(view.run_dir) / "player.html" : std::filesystem::path(view.out);
  if (Status s = eval::write_text_file(out, html); !s) {
    log::error("{}", s.message());
    return 2;
  }
  fmt::print("{}\n", out.string());
  return 0;
}

}  // namespace hanav::framework::app
