#include "static_map_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace hanav::plugins {

ParamSchema StaticMapLayer::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::required("map", ParamType::kPath)
                 .doc("map_server YAML file (image, resolution, origin, negate, thresholds, mode)"));
  schema.add(ParamSpec::boolean("use_unknown", true)
                 .doc("keep unknown cells (255) unknown; false turns them into free space (Nav2 "
                      "track_unknown_space)"));
  return schema;
}

Status StaticMapLayer::configure(const Params& params, PluginHost& host) {
  configured_ = false;
  use_unknown_ = params.boolean("use_unknown");
  sdk::MapLoadResult loaded = sdk::load_map(params.string("map"));
  if (!loaded.status) return loaded.status;
  metadata_ = std::move(loaded.meta);
  map_ = std::move(loaded.grid);
  if (!use_unknown_) std::replace(map_.cells().begin(), map_.cells().end(), cost::kUnknown, cost::kFree);
  if (metadata_.origin_yaw != 0.0) {
    host.log(LogLevel::kWarn, metadata_.yaml_path + ": origin yaw " + std::to_string(metadata_.origin_yaw) +
                                  " rad is ignored; the costmap is axis-aligned (as in Nav2)");
  }
  host.log(LogLevel::kInfo, "loaded " + metadata_.image_path + ": " + std::to_string(map_.size_x()) + " x " +
                                std::to_string(map_.size_y()) + " cells at " +
                                std::to_string(map_.resolution()) + " m, mode " + sdk::to_string(metadata_.mode));
  configured_ = true;
  return Status::ok();
}

std::optional<GridGeometry> StaticMapLayer::preferred_geometry() const {
  if (!configured_) return std::nullopt;
  return map_.geometry();
}

std::uint8_t StaticMapLayer::sample(double x0, double y0, double x1, double y1) const {
  const GridGeometry& g = map_.geometry();
  // Map cells whose centres lie in [x0, x1) x [y0, y1): centre of cell i is origin + (i + 0.5) res.
  const auto first = [&](double v, double origin, unsigned size) {
    return std::clamp(static_cast<long>(std::ceil((v - origin) / g.resolution - 0.5)), 0L, static_cast<long>(size));
  };
  const long ix0 = first(x0, g.origin_x, g.size_x);
  const long ix1 = first(x1, g.origin_x, g.size_x);
  const long iy0 = first(y0, g.origin_y, g.size_y);
  const long iy1 = first(y1, g.origin_y, g.size_y);
  if (ix0 >= ix1 || iy0 >= iy1) {
    // No map centre inside: the master cell is finer than the map, or lies outside it.
    const std::uint8_t c = map_.cost_at(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    return c == cost::kUnknown ? outside_cost() : c;
  }
  int known_max = -1;
  for (long iy = iy0; iy < iy1; ++iy) {
    for (long ix = ix0; ix < ix1; ++ix) {
      const std::uint8_t c = map_.at(static_cast<unsigned>(ix), static_cast<unsigned>(iy));
      if (c != cost::kUnknown) known_max = std::max(known_max, static_cast<int>(c));
    }
  }
  return known_max < 0 ? outside_cost() : static_cast<std::uint8_t>(known_max);
}

Status StaticMapLayer::on_geometry(const GridGeometry& geometry) {
  if (!configured_) return {StatusCode::kFailedPrecondition, "static_map: on_geometry called before configure"};
  if (geometry == map_.geometry()) {
    resampled_ = map_;
    return Status::ok();
  }
  resampled_.resize(geometry, outside_cost());
  const double r = geometry.resolution;
  for (unsigned my = 0; my < geometry.size_y; ++my) {
    const double y0 = geometry.origin_y + my * r;
    for (unsigned mx = 0; mx < geometry.size_x; ++mx) {
      const double x0 = geometry.origin_x + mx * r;
      resampled_.set(mx, my, sample(x0, y0, x0 + r, y0 + r));
    }
  }
  return Status::ok();
}

void StaticMapLayer::update_bounds(const LayerContext& context, WorldBounds& bounds) {
  // The map never changes: only the first cycle after on_geometry needs the whole grid redrawn.
  if (!context.first_update || resampled_.size_x() == 0 || resampled_.size_y() == 0) return;
  const Point2D lower_left = resampled_.map_to_world(0, 0);
  const Point2D upper_right = resampled_.map_to_world(static_cast<int>(resampled_.size_x()) - 1,
                                                      static_cast<int>(resampled_.size_y()) - 1);
  bounds.include(lower_left.x, lower_left.y);
  bounds.include(upper_right.x, upper_right.y);
}

void StaticMapLayer::update_costs(const LayerContext& /*context*/, Costmap& master, const CellBounds& window) {
  // updateWithTrueOverwrite: every cell of the window takes the map's value, unknown included.
  const int size_x = static_cast<int>(std::min(master.size_x(), resampled_.size_x()));
  const int size_y = static_cast<int>(std::min(master.size_y(), resampled_.size_y()));
  const int x0 = std::max(window.min_x, 0);
  const int x1 = std::min(window.max_x, size_x);
  const int y0 = std::max(window.min_y, 0);
  const int y1 = std::min(window.max_y, size_y);
  if (x0 >= x1 || y0 >= y1) return;
  const std::size_t count = static_cast<std::size_t>(x1 - x0);
  for (int my = y0; my < y1; ++my) {
    const auto mxu = static_cast<unsigned>(x0);
    const auto myu = static_cast<unsigned>(my);
    std::memcpy(master.cells().data() + master.index(mxu, myu),
                resampled_.cells().data() + resampled_.index(mxu, myu), count);
  }
}

}  // namespace hanav::plugins
