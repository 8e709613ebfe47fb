#include "framework/costmap/layered_costmap.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include "framework/plugin_host/guard.hpp"

namespace hanav::framework {

LayeredCostmap::LayeredCostmap(CostmapSettings settings, std::vector<NamedLayer> layers)
    : settings_(settings), layers_(std::move(layers)) {}

Status LayeredCostmap::set_geometry(const GridGeometry& geometry) {
  master_.resize(geometry, cost::kFree);
  for (auto& l : layers_) {
    Status s = guarded(l.name, [&] { return l.layer->on_geometry(geometry); });
    if (!s) return Status(s.code(), l.name + ": " + s.message());
  }
  first_update_ = true;
  return Status::ok();
}

Status LayeredCostmap::initialise(const WorldSnapshot& world) {
  GridGeometry geometry;
  bool from_layer = false;
  if (!settings_.rolling_window) {
    for (auto& l : layers_) {
      if (auto g = l.layer->preferred_geometry()) {
        geometry = *g;
        from_layer = true;
        break;
      }
    }
  }
  if (!from_layer) {
    geometry.resolution = settings_.resolution;
    geometry.size_x = static_cast<unsigned>(std::lround(settings_.width / settings_.resolution));
    geometry.size_y = static_cast<unsigned>(std::lround(settings_.height / settings_.resolution));
    if (settings_.rolling_window) {
      geometry.origin_x = world.robot.pose.x - settings_.width / 2.0;
      geometry.origin_y = world.robot.pose.y - settings_.height / 2.0;
    } else {
      geometry.origin_x = settings_.origin_x;
      geometry.origin_y = settings_.origin_y;
    }
  }
  if (geometry.size_x == 0 || geometry.size_y == 0) return Status::invalid("costmap has zero size");
  initialised_ = true;
  return set_geometry(geometry);
}

Status LayeredCostmap::update(const WorldSnapshot& world) {
  if (!initialised_) {
    if (Status s = initialise(world); !s) return s;
  }
  if (settings_.rolling_window) {
    // Keep the window centred on the robot, snapped to whole cells so layers see stable cells.
    GridGeometry g = master_.geometry();
    const double res = g.resolution;
    const double ox = std::floor((world.robot.pose.x - settings_.width / 2.0) / res) * res;
    const double oy = std::floor((world.robot.pose.y - settings_.height / 2.0) / res) * res;
    if (ox != g.origin_x || oy != g.origin_y) {
      g.origin_x = ox;
      g.origin_y = oy;
      if (Status s = set_geometry(g); !s) return s;
    }
  }
  LayerContext context{&world, first_update_};
  WorldBounds bounds;
  // Hot calls behind the exception guard too: a layer that throws fails this update, named.
  for (auto& l : layers_) {
    const Status s = guarded(l.name, [&] {
      l.layer->update_bounds(context, bounds);
      return Status::ok();
    });
    if (!s) return s;
  }
  const CellBounds window = master_.to_cells(bounds);
  if (!window.empty()) {
    // As Nav2's LayeredCostmap::updateMap: clear the window, then let every layer write it.
    for (int y = window.min_y; y < window.max_y; ++y)
      for (int x = window.min_x; x < window.max_x; ++x) master_.set(static_cast<unsigned>(x), static_cast<unsigned>(y), cost::kFree);
    for (auto& l : layers_) {
      const Status s = guarded(l.name, [&] {
        l.layer->update_costs(context, master_, window);
        return Status::ok();
      });
      if (!s) return s;
    }
  }
  first_update_ = false;
  // The change counter: a 64-bit hash of the geometry and the cells, eight cells at a time
  // (multiply-xorshift mixing, as in MurmurHash's 64-bit finaliser; ~0.05 ms for 300 k cells).
  const auto mix = [](std::uint64_t h, std::uint64_t v) {
    h ^= v * 0x9e3779b97f4a7c15ULL;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    return h ^ (h >> 29);
  };
  const GridGeometry& g = master_.geometry();
  std::uint64_t h = mix(mix(g.size_x, g.size_y), std::bit_cast<std::uint64_t>(g.origin_x));
  h = mix(mix(h, std::bit_cast<std::uint64_t>(g.origin_y)), std::bit_cast<std::uint64_t>(g.resolution));
  const std::vector<std::uint8_t>& cells = master_.cells();
  std::size_t i = 0;
  for (; i + 8 <= cells.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, cells.data() + i, 8);
    h = mix(h, word);
  }
  for (; i < cells.size(); ++i) h = mix(h, cells[i]);
  if (version_ == 0 || h != content_hash_) ++version_;
  content_hash_ = h;
  return Status::ok();
}

}  // namespace hanav::framework
