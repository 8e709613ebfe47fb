#include "inflation_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace hanav::plugins {

namespace {
// Distances are compared with this slack so that a radius of exactly k cells includes the cell at
// k * resolution despite rounding (0.55 / 0.05 = 11.000000000000002).
constexpr double kDistanceSlack = 1e-9;
}  // namespace

ParamSchema InflationLayer::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("inflation_radius", 0.55)
                 .unit("m")
                 .range(0.0, 50.0)
                 .doc("distance from a lethal cell beyond which no cost is added"));
  schema.add(ParamSpec::real("cost_scaling_factor", 10.0)
                 .unit("1/m")
                 .range(0.0, 1000.0)
                 .doc("exponential decay rate of the cost beyond the inscribed radius"));
  schema.add(ParamSpec::real("inscribed_radius", 0.0)
                 .unit("m")
                 .range(0.0, 50.0)
                 .doc("cells this close to a lethal cell get 253; 0 takes the robot's footprint_radius"));
  schema.add(ParamSpec::boolean("inflate_unknown", false)
                 .doc("let any positive inflation cost overwrite unknown cells (Nav2 inflate_unknown)"));
  return schema;
}

Status InflationLayer::configure(const Params& params, PluginHost& host) {
  inflation_radius_ = params.real("inflation_radius");
  cost_scaling_factor_ = params.real("cost_scaling_factor");
  const double inscribed = params.real("inscribed_radius");
  inflate_unknown_ = params.boolean("inflate_unknown");
  inscribed_radius_ = inscribed > 0.0 ? inscribed : host.robot().footprint_radius;
  if (!std::isfinite(inscribed_radius_) || inscribed_radius_ < 0.0) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's footprint_radius must be a finite number >= 0 (set inscribed_radius)");
  }
  if (inflation_radius_ < inscribed_radius_) {
    // Nav2 warns the same way (InflationLayer::onFootprintChanged): cells between the two radii
    // get no cost, so a planner can put the robot's centre where its footprint touches an obstacle.
    char text[256];
    std::snprintf(text, sizeof text,
                  "inflation_radius %.3f m is smaller than the inscribed radius %.3f m; set it at least as "
                  "large to keep the footprint clear of obstacles",
                  inflation_radius_, inscribed_radius_);
    host.log(LogLevel::kWarn, text);
  }
  configured_ = true;
  kernel_.clear();
  kernel_radius_ = 0;
  kernel_resolution_ = 0.0;
  return Status::ok();
}

std::uint8_t InflationLayer::cost_at_distance(double distance_m) const {
  if (distance_m <= 0.0) return cost::kLethal;
  if (distance_m > inflation_radius_ + kDistanceSlack) return cost::kFree;
  if (distance_m <= inscribed_radius_ + kDistanceSlack) return cost::kInscribed;
  // Nav2 computeCost: (INSCRIBED_INFLATED_OBSTACLE - 1) * exp(-k (d - r_inscribed)), truncated.
  const double factor = std::exp(-cost_scaling_factor_ * (distance_m - inscribed_radius_));
  return static_cast<std::uint8_t>((cost::kInscribed - 1) * factor);
}

Status InflationLayer::on_geometry(const GridGeometry& geometry) {
  if (!configured_) return {StatusCode::kFailedPrecondition, "inflation: on_geometry called before configure"};
  if (!(geometry.resolution > 0.0)) return Status::invalid("inflation: grid resolution must be > 0");
  kernel_resolution_ = geometry.resolution;
  kernel_radius_ = static_cast<int>(std::floor(inflation_radius_ / geometry.resolution + kDistanceSlack));
  const int side = 2 * kernel_radius_ + 1;
  kernel_.assign(static_cast<std::size_t>(side) * side, cost::kFree);
  for (int dy = -kernel_radius_; dy <= kernel_radius_; ++dy) {
    for (int dx = -kernel_radius_; dx <= kernel_radius_; ++dx) {
      const double d = geometry.resolution * std::hypot(static_cast<double>(dx), static_cast<double>(dy));
      kernel_[static_cast<std::size_t>(dy + kernel_radius_) * side + (dx + kernel_radius_)] = cost_at_distance(d);
    }
  }
  return Status::ok();
}

void InflationLayer::update_bounds(const LayerContext& /*context*/, WorldBounds& bounds) {
  // Cells up to inflation_radius around what earlier layers redraw may change (Nav2 updateBounds).
  if (bounds.empty()) return;
  bounds.min_x -= inflation_radius_;
  bounds.min_y -= inflation_radius_;
  bounds.max_x += inflation_radius_;
  bounds.max_y += inflation_radius_;
}

void InflationLayer::update_costs(const LayerContext& /*context*/, Costmap& master, const CellBounds& window) {
  if (kernel_radius_ == 0 || master.resolution() != kernel_resolution_) return;
  const int size_x = static_cast<int>(master.size_x());
  const int size_y = static_cast<int>(master.size_y());
  const int wx0 = std::max(window.min_x, 0);
  const int wy0 = std::max(window.min_y, 0);
  const int wx1 = std::min(window.max_x, size_x);
  const int wy1 = std::min(window.max_y, size_y);
  if (wx0 >= wx1 || wy0 >= wy1) return;

  const int r = kernel_radius_;
  const int side = 2 * r + 1;
  // Lethal cells up to R outside the window still inflate cells inside it.
  const int sx0 = std::max(wx0 - r, 0);
  const int sy0 = std::max(wy0 - r, 0);
  const int sx1 = std::min(wx1 + r, size_x);
  const int sy1 = std::min(wy1 + r, size_y);
  std::uint8_t* cells = master.cells().data();
  const auto at = [&](int x, int y) -> std::uint8_t& {
    return cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(size_x) + static_cast<std::size_t>(x)];
  };
  const auto lethal = [&](int x, int y) { return at(x, y) == cost::kLethal; };

  // Stamping never creates or removes lethal cells, so the boundary test below stays valid while
  // the master is being written.
  for (int sy = sy0; sy < sy1; ++sy) {
    for (int sx = sx0; sx < sx1; ++sx) {
      if (!lethal(sx, sy)) continue;
      const bool boundary = (sx > 0 && !lethal(sx - 1, sy)) || (sx + 1 < size_x && !lethal(sx + 1, sy)) ||
                            (sy > 0 && !lethal(sx, sy - 1)) || (sy + 1 < size_y && !lethal(sx, sy + 1));
      if (!boundary) continue;
      const int x0 = std::max(sx - r, wx0);
      const int x1 = std::min(sx + r + 1, wx1);
      const int y0 = std::max(sy - r, wy0);
      const int y1 = std::min(sy + r + 1, wy1);
      for (int y = y0; y < y1; ++y) {
        const std::uint8_t* kernel_row = kernel_.data() + static_cast<std::size_t>(y - sy + r) * side;
        for (int x = x0; x < x1; ++x) {
          const std::uint8_t c = kernel_row[x - sx + r];
          if (c == cost::kFree) continue;
          std::uint8_t& cell = at(x, y);
          if (cell == cost::kUnknown) {
            // Nav2 InflationLayer::updateCosts: unknown is replaced only by inscribed/lethal costs,
            // or by any positive cost with inflate_unknown.
            if (inflate_unknown_ || c >= cost::kInscribed) cell = c;
          } else if (c > cell) {
            cell = c;
          }
        }
      }
    }
  }
}

}  // namespace hanav::plugins
