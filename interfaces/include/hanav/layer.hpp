// kind `layer`: one layer of a layered costmap (Nav2 `Layer`, ecosystem.md §1.2).
//
// What it is for: a costmap node owns a master `Costmap` and a list of layers. Every cycle it calls
// `update_bounds` on every layer in list order (each grows the world rectangle it needs redrawn),
// then `update_costs` on every layer over the union of those bounds, in the same order.
// Lifecycle: configure -> on_geometry(master geometry) -> {update_bounds, update_costs}* .
// `on_geometry` is called again whenever the master grid is resized or moved (rolling window).
// Hot methods (`update_bounds`, `update_costs`) may not allocate, throw or log.
#pragma once

#include <optional>
#include <span>

#include "hanav/costmap.hpp"
#include "hanav/plugin.hpp"
#include "hanav/world.hpp"

namespace hanav {

struct LayerContext {
  const WorldSnapshot* world = nullptr;  // robot pose, humans, time
  bool first_update = false;             // true on the first cycle after on_geometry
};

class Layer : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kLayer;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  // A layer that defines the map's extent (e.g. `static_map`) returns it; a non-rolling costmap
  // takes its geometry from the first layer that has one.
  [[nodiscard]] virtual std::optional<GridGeometry> preferred_geometry() const { return std::nullopt; }
  // Cold: the master grid's geometry changed; allocate per-layer buffers here.
  virtual Status on_geometry(const GridGeometry& geometry) = 0;
  // Hot, pass 1: grow `bounds` by the world rectangle this layer will write.
  virtual void update_bounds(const LayerContext& context, WorldBounds& bounds) = 0;
  // Hot, pass 2: write cells of `master` inside `window` (already the union of all bounds).
  virtual void update_costs(const LayerContext& context, Costmap& master, const CellBounds& window) = 0;
};

}  // namespace hanav
