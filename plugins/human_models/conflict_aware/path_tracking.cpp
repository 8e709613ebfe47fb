#include "path_tracking.hpp"

#include <algorithm>
#include <cmath>

namespace hanav::plugins::human_models {

namespace {

// Nearest point of segment [a, b] to p, as the distance from a along the segment.
double project(Vector2 a, Vector2 b, Vector2 p, double& length) {
  const Vector2 ab = b - a;
  length = ab.norm();
  if (length < 1e-12) return 0.0;
  return std::clamp(dot(p - a, ab) / length, 0.0, length);
}

}  // namespace

void PathTracking::straight(Vector2 from, Vector2 to) {
  path_.clear();
  const double heading = std::atan2(to.y - from.y, to.x - from.x);
  path_.push_back({from.x, from.y, heading});
  path_.push_back({to.x, to.y, heading});
  restart();
}

void PathTracking::update(Vector2 position, double search_m) {
  if (empty()) return;
  double best = 1e300;
  std::size_t best_segment = segment_;
  double best_along = along_;
  double searched = 0.0;
  for (std::size_t i = segment_; i + 1 < path_.size(); ++i) {
    double length = 0.0;
    double s = project(point(i), point(i + 1), position, length);
    if (i == segment_) s = std::max(s, along_);  // never move backwards
    const Vector2 dir = length > 1e-12 ? (1.0 / length) * (point(i + 1) - point(i)) : Vector2{};
    const Vector2 q = point(i) + s * dir;
    const double d = (position - q).norm();
    if (d < best) {
      best = d;
      best_segment = i;
      best_along = s;
    }
    searched += i == segment_ ? length - along_ : length;
    if (searched > search_m) break;
  }
  segment_ = best_segment;
  along_ = best_along;
}

Vector2 PathTracking::progress_point() const {
  if (path_.empty()) return {};
  if (path_.size() == 1) return point(0);
  const Vector2 a = point(segment_);
  const Vector2 b = point(segment_ + 1);
  const double length = (b - a).norm();
  return length > 1e-12 ? a + (along_ / length) * (b - a) : a;
}

Vector2 PathTracking::direction() const {
  // Over the next 0.25 m rather than along the current segment: a planned path starts with a
  // short hop from the exact start to its cell's centre, which may point anywhere.
  const Vector2 ahead = carrot(0.25) - progress_point();
  const double ahead_length = ahead.norm();
  if (ahead_length > 0.05) return (1.0 / ahead_length) * ahead;
  for (std::size_t i = segment_; i + 1 < path_.size(); ++i) {
    const Vector2 ab = point(i + 1) - point(i);
    const double length = ab.norm();
    if (length > 1e-12) return (1.0 / length) * ab;
  }
  for (std::size_t i = path_.size(); i-- > 1;) {  // at the end: the last segment's direction
    const Vector2 ab = point(i) - point(i - 1);
    const double length = ab.norm();
    if (length > 1e-12) return (1.0 / length) * ab;
  }
  return {};
}

Vector2 PathTracking::carrot(double distance) const {
  if (path_.empty()) return {};
  double left = distance + along_;
  for (std::size_t i = segment_; i + 1 < path_.size(); ++i) {
    const Vector2 ab = point(i + 1) - point(i);
    const double length = ab.norm();
    if (left <= length) return length > 1e-12 ? point(i) + (left / length) * ab : point(i);
    left -= length;
  }
  return point(path_.size() - 1);
}

double PathTracking::remaining() const {
  double total = -along_;
  for (std::size_t i = segment_; i + 1 < path_.size(); ++i) total += (point(i + 1) - point(i)).norm();
  return std::max(total, 0.0);
}

double PathTracking::first_contact(Vector2 centre, double half_width, double look_ahead) const {
  if (empty()) return -1.0;
  if (dot(centre - progress_point(), direction()) <= 0.0) return -1.0;  // beside or behind
  // A point of the path within look_ahead of arc length is within look_ahead in a straight line:
  // farther than that and half_width, nothing on the way can touch (most agents of a crowd).
  if ((centre - progress_point()).norm() > look_ahead + half_width + 1e-9) return -1.0;
  double travelled = 0.0;  // arc length from the progress point to the start of the piece
  for (std::size_t i = segment_; i + 1 < path_.size() && travelled <= look_ahead; ++i) {
    const Vector2 a = i == segment_ ? progress_point() : point(i);
    const Vector2 b = point(i + 1);
    double length = 0.0;
    const double s = project(a, b, centre, length);
    const double usable = std::min(length, look_ahead - travelled);  // clip the last piece
    const double s_clipped = std::min(s, usable);
    const Vector2 q = length > 1e-12 ? a + (s_clipped / length) * (b - a) : a;
    if ((centre - q).norm() <= half_width) return travelled + s_clipped;
    travelled += length;
  }
  return -1.0;
}

bool line_of_sight(const Costmap* map, Vector2 from, Vector2 to, int wall_cost) {
  if (map == nullptr || map->size_x() == 0) return true;
  const Vector2 d = to - from;
  const double length = d.norm();
  const double stride = 0.5 * map->resolution();
  const int samples = static_cast<int>(length / stride);
  for (int k = 1; k < samples; ++k) {
    const Vector2 p = from + (k * stride / length) * d;
    int mx = 0;
    int my = 0;
    if (!map->world_to_map(p.x, p.y, mx, my)) continue;  // outside the map hides nothing
    if (map->at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) >= wall_cost) return false;
  }
  return true;
}

bool in_field_of_view(Vector2 position, double heading, Vector2 target, double field_of_view, double range) {
  const Vector2 d = target - position;
  const double dist = d.norm();
  if (dist > range) return false;
  if (dist < 1e-9) return true;
  const double bearing = normalize_angle(std::atan2(d.y, d.x) - heading);
  return std::abs(bearing) <= 0.5 * field_of_view + 1e-12;
}

}  // namespace hanav::plugins::human_models
