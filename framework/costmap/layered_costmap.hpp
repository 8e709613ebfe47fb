// A costmap node: a master grid and its layers, updated with Nav2's two passes
// (ecosystem.md §1.2: update_bounds on every layer in order, then update_costs over the union).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framework/plugin_host/plugin_ptr.hpp"
#include "hanav/layer.hpp"

namespace hanav::framework {

struct CostmapSettings {
  double resolution = 0.05;
  bool rolling_window = false;
  double width = 10.0;   // m, used when no layer defines the geometry, and for rolling windows
  double height = 10.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
};

class LayeredCostmap {
 public:
  struct NamedLayer {
    std::string name;  // instance name for messages
    PluginPtr<Layer> layer;
  };

  LayeredCostmap(CostmapSettings settings, std::vector<NamedLayer> layers);

  // Chooses the geometry (first layer's preferred geometry, else the settings) and tells every
  // layer. Cold.
  Status initialise(const WorldSnapshot& world);
  // One cycle: moves a rolling window to the robot, then runs both passes. Hot (no allocation
  // unless the geometry changes).
  Status update(const WorldSnapshot& world);

  [[nodiscard]] const Costmap& costmap() const { return master_; }
  // Grows by one after each update that changed a cell or the geometry (a hash of both compared).
  [[nodiscard]] std::uint64_t version() const { return version_; }
  [[nodiscard]] std::size_t layer_count() const { return layers_.size(); }

 private:
  Status set_geometry(const GridGeometry& geometry);
  CostmapSettings settings_;
  std::vector<NamedLayer> layers_;
  Costmap master_;
  bool first_update_ = true;
  bool initialised_ = false;
  std::uint64_t version_ = 0;
  std::uint64_t content_hash_ = 0;
};

}  // namespace hanav::framework
