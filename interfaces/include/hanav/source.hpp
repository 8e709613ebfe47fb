// kind `source`: feeds the world model from outside (e.g. `dds_humans`, `dds_goal`).
//
// What it is for: live operation. A source fills the parts of the snapshot it owns (humans, goal,
// odometry) from the latest data it received.
// Lifecycle: configure -> poll* . `poll` is hot: no blocking, no allocation beyond the capacity of
// the snapshot's vectors, no throw, no logging. Stale data is reported as a non-ok status.
#pragma once

#include "hanav/plugin.hpp"
#include "hanav/world.hpp"

namespace hanav {

class Source : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kSource;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  virtual Status poll(double now, WorldSnapshot& world) = 0;
};

}  // namespace hanav
