// The scenario's world as a costmap: a map_server file, or `geometry:` rasterised onto a grid; and
// the way back, a costmap written as a map_server YAML + PGM pair for the pipeline's static_map
// layers (the simulator writes the world there before it builds the pipeline).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "framework/scenario/scenario.hpp"
#include "hanav/sdk/map_io.hpp"

namespace hanav::framework::scenario {
namespace {

// A geometry larger than a map may be (sdk::kMaxMapCells, 8192 x 8192) is refused rather than allocated.
constexpr double kMaxCells = static_cast<double>(sdk::kMaxMapCells);

// Squared distance from p to the segment [a, b].
double squared_distance_to_segment(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = 0.0;
  if (length2 > 0.0) t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0);
  const double ex = p.x - (a.x + t * dx);
  const double ey = p.y - (a.y + t * dy);
  return ex * ex + ey * ey;
}

// Marks lethal every cell of the grid whose centre lies in the world rectangle `box` and satisfies
// `inside(centre)`. Limiting the scan to the shape's bounding box keeps rasterisation linear in the
// shapes' areas.
template <class Inside>
void mark(Costmap& grid, const WorldBounds& box, Inside inside) {
  const CellBounds cells = grid.to_cells(box);
  for (int my = cells.min_y; my < cells.max_y; ++my) {
    for (int mx = cells.min_x; mx < cells.max_x; ++mx) {
      if (inside(grid.map_to_world(mx, my)))
        grid.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), cost::kLethal);
    }
  }
}

Status rasterise(const Geometry& g, Costmap& out) {
  if (!(g.resolution > 0.0) || !(g.max.x > g.min.x) || !(g.max.y > g.min.y)) {
    return Status::invalid("geometry: bounds must have min < max and the resolution must be > 0");
  }
  // A wall ring kEnclosure thick outside the bounds on every side: the free floor is exactly `bounds`.
  // A ring one cell thin let a band optimised against point obstacles slip through it into the
  // unknown space beyond the map (the nearest obstacle of a knot past the wall is the wall behind it),
  // and the robot followed; a building's walls are thicker than the robot's reach anyway.
  constexpr double kEnclosure = 1.0;  // m
  const double ring = std::max(1.0, std::ceil(kEnclosure / g.resolution - 1e-9));
  const double nx = std::ceil((g.max.x - g.min.x) / g.resolution - 1e-9) + 2.0 * ring;
  const double ny = std::ceil((g.max.y - g.min.y) / g.resolution - 1e-9) + 2.0 * ring;
  if (nx * ny > kMaxCells) {
    return Status::invalid(
        fmt::format("geometry: {:.0f} x {:.0f} cells at resolution {} m is too large (at most {:.0f} "
                    "cells); use a coarser resolution",
                    nx, ny, g.resolution, kMaxCells));
  }
  GridGeometry geometry;
  geometry.size_x = static_cast<unsigned>(nx);
  geometry.size_y = static_cast<unsigned>(ny);
  geometry.resolution = g.resolution;
  geometry.origin_x = g.min.x - ring * g.resolution;
  geometry.origin_y = g.min.y - ring * g.resolution;
  out.resize(geometry, cost::kFree);

  // The enclosure: every cell whose centre is not inside the closed bounds.
  for (unsigned my = 0; my < geometry.size_y; ++my) {
    for (unsigned mx = 0; mx < geometry.size_x; ++mx) {
      const Point2D c = out.map_to_world(static_cast<int>(mx), static_cast<int>(my));
      if (c.x < g.min.x || c.x > g.max.x || c.y < g.min.y || c.y > g.max.y) out.set(mx, my, cost::kLethal);
    }
  }
  for (const Wall& w : g.walls) {
    const double half = 0.5 * w.thickness;
    WorldBounds box;
    box.include(std::min(w.from.x, w.to.x) - half, std::min(w.from.y, w.to.y) - half);
    box.include(std::max(w.from.x, w.to.x) + half, std::max(w.from.y, w.to.y) + half);
    mark(out, box, [&](const Point2D& c) { return squared_distance_to_segment(c, w.from, w.to) <= half * half; });
  }
  for (const Box& b : g.boxes) {
    const double cos_yaw = std::cos(b.yaw);
    const double sin_yaw = std::sin(b.yaw);
    const double hx = 0.5 * b.size.x;
    const double hy = 0.5 * b.size.y;
    // Axis-aligned extent of the rotated rectangle.
    const double ex = std::abs(cos_yaw) * hx + std::abs(sin_yaw) * hy;
    const double ey = std::abs(sin_yaw) * hx + std::abs(cos_yaw) * hy;
    WorldBounds box;
    box.include(b.center.x - ex, b.center.y - ey);
    box.include(b.center.x + ex, b.center.y + ey);
    mark(out, box, [&](const Point2D& c) {
      // The cell centre in the box's own frame.
      const double dx = c.x - b.center.x;
      const double dy = c.y - b.center.y;
      const double lx = cos_yaw * dx + sin_yaw * dy;
      const double ly = -sin_yaw * dx + cos_yaw * dy;
      return std::abs(lx) <= hx && std::abs(ly) <= hy;
    });
  }
  for (const Circle& circle : g.circles) {
    WorldBounds box;
    box.include(circle.center.x - circle.radius, circle.center.y - circle.radius);
    box.include(circle.center.x + circle.radius, circle.center.y + circle.radius);
    const double r2 = circle.radius * circle.radius;
    mark(out, box, [&](const Point2D& c) {
      const double dx = c.x - circle.center.x;
      const double dy = c.y - circle.center.y;
      return dx * dx + dy * dy <= r2;
    });
  }
  return Status::ok();
}

}  // namespace

Status world_costmap(const World& world, Costmap& out) {
  if (world.geometry) return rasterise(*world.geometry, out);
  if (world.map.empty()) return Status::invalid("the world has neither a map file nor a geometry");
  sdk::MapLoadResult loaded = sdk::load_map(world.map.string());
  if (!loaded.status) return loaded.status;
  out = std::move(loaded.grid);
  return Status::ok();
}

bool disc_hits_lethal(const Costmap& grid, double x, double y, double radius) {
  WorldBounds box;
  box.include(x - radius, y - radius);
  box.include(x + radius, y + radius);
  const CellBounds cells = grid.to_cells(box);
  const double r2 = radius * radius;
  for (int my = cells.min_y; my < cells.max_y; ++my) {
    for (int mx = cells.min_x; mx < cells.max_x; ++mx) {
      if (grid.at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) != cost::kLethal) continue;
      const Point2D c = grid.map_to_world(mx, my);
      if ((c.x - x) * (c.x - x) + (c.y - y) * (c.y - y) <= r2) return true;
    }
  }
  return false;
}

Status write_map_files(const Costmap& grid, const std::filesystem::path& yaml_path) {
  if (grid.size_x() == 0 || grid.size_y() == 0) return Status::invalid(yaml_path.string() + ": the costmap is empty");
  const bool trinary = std::all_of(grid.cells().begin(), grid.cells().end(), [](std::uint8_t c) {
    return c == cost::kFree || c == cost::kLethal || c == cost::kUnknown;
  });
  // Trinary pixels, read back with the thresholds below (map_io.hpp): 255 -> p = 0 (free),
  // 0 -> p = 1 (lethal), 128 -> p = 0.498 (unknown, well away from both thresholds).
  const auto pixel = [trinary](std::uint8_t c) -> std::uint8_t {
    if (!trinary) return c;  // raw: the pixel is the cost
    if (c == cost::kLethal) return 0;
    if (c == cost::kUnknown) return 128;
    return 255;
  };
  std::filesystem::path image = yaml_path;
  image.replace_extension(".pgm");
  {
    std::ofstream pgm(image, std::ios::binary);
    if (!pgm) return Status::invalid(image.string() + ": cannot write the map image");
    pgm << "P5\n# written by hanav (framework/scenario/world_map.cpp)\n"
        << grid.size_x() << ' ' << grid.size_y() << "\n255\n";
    std::vector<char> row(grid.size_x());
    for (unsigned r = 0; r < grid.size_y(); ++r) {
      const unsigned my = grid.size_y() - 1 - r;  // image row 0 is the top of the map
      for (unsigned mx = 0; mx < grid.size_x(); ++mx) row[mx] = static_cast<char>(pixel(grid.at(mx, my)));
      pgm.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
    if (!pgm) return Status::invalid(image.string() + ": write error");
  }
  std::ofstream yaml(yaml_path);
  if (!yaml) return Status::invalid(yaml_path.string() + ": cannot write the map file");
  // `{}` prints the shortest text that reads back as the same double.
  // The image name single-quoted (YAML doubles a quote inside).
  std::string quoted = image.filename().string();
  for (std::size_t i = quoted.find('\''); i != std::string::npos; i = quoted.find('\'', i + 2))
    quoted.insert(i, 1, '\'');
  yaml << fmt::format(
      "image: '{}'\nresolution: {}\norigin: [{}, {}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
      "free_thresh: 0.196\nmode: {}\n",
      quoted, grid.resolution(), grid.geometry().origin_x, grid.geometry().origin_y, trinary ? "trinary" : "raw");
  if (!yaml) return Status::invalid(yaml_path.string() + ": write error");
  return Status::ok();
}

}  // namespace hanav::framework::scenario
