#include "conflict_aware_model.hpp"
#include "hanav/register.hpp"

namespace {
void register_conflict_aware(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ConflictAwareModel>(
      "conflict_aware", "1.0.0",
      "InHuS-like goal-driven human: plans its path, approaches and waits when blocked; attitudes",
      hanav::plugins::ConflictAwareModel::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_conflict_aware)
