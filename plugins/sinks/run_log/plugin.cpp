#include "hanav/register.hpp"
#include "run_log_sink.hpp"

namespace {
void register_run_log(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::RunLogSink>(
      "run_log", "1.0.0", "one CSV row per control cycle", hanav::plugins::RunLogSink::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_run_log)
