// The `world.geometry:` block of a scenario file: bounds, resolution, walls, boxes and circles, each
// value checked (positive sizes, points of two numbers). Rasterisation is in world_map.cpp.
#include <fmt/format.h>

#include "framework/scenario/scenario_detail.hpp"

namespace hanav::framework::scenario::detail {

bool parse_geometry(const YAML::Node& g, const Fields& fields, Geometry& out) {
  if (!check_keys(g, {{"bounds", true}, {"resolution"}, {"walls"}, {"boxes"}, {"circles"}}, "world.geometry",
                  "the geometry block", fields.context())) {
    return false;
  }
  const std::size_t before = fields.context().diagnostics->size();
  Geometry geometry;
  if (const auto v = g["bounds"]) fields.corners(v, "world.geometry.bounds", geometry.min, geometry.max);
  if (const auto v = g["resolution"])
    fields.real(v, "world.geometry.resolution", RealRange::positive(), geometry.resolution);
  for_each_item(fields, g["walls"], "world.geometry.walls", "a list of walls {from, to, thickness}",
                [&](const YAML::Node& n, const std::string& k) {
                  Wall wall;
                  if (!check_keys(n, {{"from", true}, {"to", true}, {"thickness"}}, k, "a wall", fields.context()))
                    return;
                  if (n["from"]) fields.point(n["from"], k + ".from", wall.from);
                  if (n["to"]) fields.point(n["to"], k + ".to", wall.to);
                  if (n["thickness"])
                    fields.real(n["thickness"], k + ".thickness", {0.0, kMaxCoordinate, true, false}, wall.thickness);
                  geometry.walls.push_back(wall);
                });
  for_each_item(
      fields, g["boxes"], "world.geometry.boxes", "a list of boxes {center, size, yaw}",
      [&](const YAML::Node& n, const std::string& k) {
        Box box;
        if (!check_keys(n, {{"center", true}, {"size", true}, {"yaw"}}, k, "a box", fields.context())) return;
        if (n["center"]) fields.point(n["center"], k + ".center", box.center);
        if (n["size"] && fields.point(n["size"], k + ".size", box.size) && !(box.size.x > 0.0 && box.size.y > 0.0)) {
          fields.error(n["size"], k + ".size", fmt::format("{}.size must be positive on both axes", k));
        }
        if (n["yaw"]) fields.real(n["yaw"], k + ".yaw", RealRange::any(), box.yaw);
        geometry.boxes.push_back(box);
      });
  for_each_item(fields, g["circles"], "world.geometry.circles", "a list of circles {center, radius}",
                [&](const YAML::Node& n, const std::string& k) {
                  Circle circle;
                  if (!check_keys(n, {{"center", true}, {"radius", true}}, k, "a circle", fields.context())) return;
                  if (n["center"]) fields.point(n["center"], k + ".center", circle.center);
                  if (n["radius"]) fields.real(n["radius"], k + ".radius", {0.0, kMaxCoordinate, true, false}, circle.radius);
                  geometry.circles.push_back(circle);
                });
  out = std::move(geometry);
  return fields.context().diagnostics->size() == before;
}

}  // namespace hanav::framework::scenario::detail
