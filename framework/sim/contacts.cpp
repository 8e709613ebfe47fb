#include "framework/sim/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace hanav::framework::sim {

double min_distance_swept(Point2D p0, Point2D p1, Point2D q0, Point2D q1) {
  // Relative position r(s) = r0 + s·d for s in [0, 1]; minimise |r(s)| (closest approach).
  const double r0x = p0.x - q0.x, r0y = p0.y - q0.y;
  const double dx = (p1.x - p0.x) - (q1.x - q0.x), dy = (p1.y - p0.y) - (q1.y - q0.y);
  const double dd = dx * dx + dy * dy;
  double s = dd > 1e-18 ? -(r0x * dx + r0y * dy) / dd : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return planar_norm(r0x + s * dx, r0y + s * dy);
}

namespace {

bool disc_hits_cells(const Costmap& map, Point2D c, double radius) {
  const double res = map.resolution();
  const double ox = map.geometry().origin_x, oy = map.geometry().origin_y;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  map.world_to_map(c.x - radius, c.y - radius, x0, y0);
  map.world_to_map(c.x + radius, c.y + radius, x1, y1);
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, static_cast<int>(map.size_x()) - 1), y1 = std::min(y1, static_cast<int>(map.size_y()) - 1);
  const double r2 = radius * radius;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (map.at(static_cast<unsigned>(x), static_cast<unsigned>(y)) != cost::kLethal) continue;
      const double nx = std::clamp(c.x, ox + x * res, ox + (x + 1) * res);
      const double ny = std::clamp(c.y, oy + y * res, oy + (y + 1) * res);
      if ((nx - c.x) * (nx - c.x) + (ny - c.y) * (ny - c.y) < r2) return true;
    }
  }
  return false;
}

}  // namespace

bool disc_hits_map(const Costmap& map, Point2D a, Point2D b, double radius) {
  const double length = planar_norm(b.x - a.x, b.y - a.y);
  const int samples = 1 + static_cast<int>(std::ceil(length / (0.5 * map.resolution())));
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    if (disc_hits_cells(map, {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)}, radius)) return true;
  }
  return false;
}

void ContactTracker::step(double t, const Costmap& map, Point2D a, Point2D b, std::span<const HumanTrack> before,
                          std::span<const HumanTrack> after, std::vector<ContactEvent>& events) {
  const bool map_now = disc_hits_map(map, a, b, robot_radius_);
  if (map_now && !map_contact_) events.push_back({t, 0});
  map_contact_ = map_now;

  std::vector<int> now;
  for (const HumanTrack& h : after) {
    Point2D q0{h.pose.x, h.pose.y};
    for (const HumanTrack& p : before)
      if (p.id == h.id) q0 = {p.pose.x, p.pose.y};
    if (min_distance_swept(a, b, q0, {h.pose.x, h.pose.y}) < robot_radius_ + h.radius) now.push_back(h.id);
  }
  for (int id : now)
    if (std::find(touching_.begin(), touching_.end(), id) == touching_.end()) events.push_back({t, id});
  touching_ = std::move(now);
}

}  // namespace hanav::framework::sim
