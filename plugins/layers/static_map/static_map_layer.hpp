// `static_map` layer: a saved map_server map (YAML + PGM) as the base layer of a costmap.
//
// What it is for: the first layer of a global costmap. It reads the map once in `configure`,
// offers the map's geometry to a non-rolling costmap (`preferred_geometry`), and on every cycle
// overwrites the master cells in the update window with the map's costs (Nav2
// `CostmapLayer::updateWithTrueOverwrite`, navigation2 `nav2_costmap_2d/src/costmap_layer.cpp`).
//
// The static map does not change while the pipeline runs: `update_bounds` asks for the whole grid
// only on the first cycle after `on_geometry` and adds nothing afterwards. Layers that change
// (obstacles, humans) ask for their own regions; inside those windows this layer restores the map
// before they draw.
//
// Geometry: when the master grid differs from the map (a rolling window, another resolution or
// origin), `on_geometry` resamples the map onto it by world coordinates: each master cell takes the
// map cells whose centres fall inside it (the highest known cost among them; unknown only when all
// are unknown), or, when the master is finer than the map, the map cell under its centre. Master
// cells outside the map are unknown (255), or free when `use_unknown` is false.
#pragma once

#include <optional>

#include "hanav/costmap.hpp"
#include "hanav/layer.hpp"
#include "hanav/params.hpp"
#include "hanav/sdk/map_io.hpp"

namespace hanav::plugins {

class StaticMapLayer final : public Layer {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] std::optional<GridGeometry> preferred_geometry() const override;
  Status on_geometry(const GridGeometry& geometry) override;
  void update_bounds(const LayerContext& context, WorldBounds& bounds) override;
  void update_costs(const LayerContext& context, Costmap& master, const CellBounds& window) override;

  // The map as loaded, in its own geometry (after `use_unknown`).
  [[nodiscard]] const Costmap& map() const { return map_; }
  [[nodiscard]] const sdk::MapMetadata& metadata() const { return metadata_; }

 private:
  [[nodiscard]] std::uint8_t outside_cost() const { return use_unknown_ ? cost::kUnknown : cost::kFree; }
  [[nodiscard]] std::uint8_t sample(double x0, double y0, double x1, double y1) const;

  bool use_unknown_ = true;
  bool configured_ = false;
  sdk::MapMetadata metadata_;
  Costmap map_;      // the map in its own geometry
  Costmap resampled_;  // the map on the master geometry (set by on_geometry)
};

}  // namespace hanav::plugins
