// kind `sink`: receives each cycle's output (e.g. `run_log`, `dds_publisher`).
//
// What it is for: logging and publishing. Sinks never change what the robot does.
// Lifecycle: configure -> consume* -> flush. `consume` is warm: it may append to buffered output
// but must not throw or block on the network; `flush` is cold and makes everything durable.
#pragma once

#include "hanav/plugin.hpp"
#include "hanav/world.hpp"

namespace hanav {

class Sink : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kSink;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  virtual Status consume(const CycleOutput& cycle) = 0;
  virtual Status flush() = 0;
};

}  // namespace hanav
