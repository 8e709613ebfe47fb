// Test helper for the human layers (human_safety, human_visibility): a configured layer on a grid
// of 0.05 m cells whose cell (centre_x, centre_y) has its centre at the world origin, so a human at
// (0, 0) sees cell offset k at exactly k · 0.05 m; and one host cycle as LayeredCostmap runs it
// (bounds of all layers, clear the window, update_costs).
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <limits>

#include "hanav/costmap.hpp"
#include "hanav/layer.hpp"
#include "hanav/world.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace hanav::testing {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline HumanTrack make_human(int id, double x, double y, double theta = 0.0, HumanState state = HumanState::kUnknown,
                             Twist2D velocity = {}) {
  HumanTrack h;
  h.id = id;
  h.pose = {x, y, theta};
  h.velocity = velocity;
  h.state = state;
  return h;
}

template <class LayerT>
struct HumanLayerFixture {
  explicit HumanLayerFixture(std::initializer_list<ParamOverride> overrides = {}, unsigned size_x = 101,
                             unsigned size_y = 101) {
    geometry.size_x = size_x;
    geometry.size_y = size_y;
    geometry.resolution = 0.05;
    centre_x = static_cast<int>(size_x / 2);
    centre_y = static_cast<int>(size_y / 2);
    geometry.origin_x = -(centre_x + 0.5) * geometry.resolution;
    geometry.origin_y = -(centre_y + 0.5) * geometry.resolution;
    const Status configured = layer.configure(params_from_schema(LayerT::schema(), overrides), host);
    EXPECT_TRUE(configured) << configured.message();
    EXPECT_TRUE(layer.on_geometry(geometry));
    master.resize(geometry);
  }

  void draw(const CellBounds& window) { layer.update_costs(LayerContext{&world, false}, master, window); }
  void draw() { draw(master.full_bounds()); }
  [[nodiscard]] WorldBounds bounds() {
    WorldBounds b;
    layer.update_bounds(LayerContext{&world, false}, b);
    return b;
  }
  // One host cycle (framework/costmap/layered_costmap.cpp): bounds, clear the window, draw it.
  void cycle() {
    const CellBounds window = master.to_cells(bounds());
    for (int y = window.min_y; y < window.max_y; ++y)
      for (int x = window.min_x; x < window.max_x; ++x)
        master.set(static_cast<unsigned>(x), static_cast<unsigned>(y), cost::kFree);
    if (!window.empty()) draw(window);
  }
  // The cost of the cell at (dx, dy) cells from the world origin.
  [[nodiscard]] int at(int dx, int dy) const {
    return master.at(static_cast<unsigned>(centre_x + dx), static_cast<unsigned>(centre_y + dy));
  }
  void set(int dx, int dy, std::uint8_t value) {
    master.set(static_cast<unsigned>(centre_x + dx), static_cast<unsigned>(centre_y + dy), value);
  }
  [[nodiscard]] int written_cells() const {
    int n = 0;
    for (const std::uint8_t c : master.cells()) n += c != cost::kFree ? 1 : 0;
    return n;
  }

  FakeHost host;
  LayerT layer;
  GridGeometry geometry;
  Costmap master;
  WorldSnapshot world;
  int centre_x = 0;
  int centre_y = 0;
};

}  // namespace hanav::testing
