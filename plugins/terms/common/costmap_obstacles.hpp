// Point obstacles from the local costmap and their association with band knots, shared by the
// robot's `obstacle` term and the humans' `human_obstacle` term.
//
// What it is for: TEB treats every LETHAL (254) cell of the local costmap as a point obstacle
// ([CP] `ros.cpp::updateObstacleContainerWithCostmap`) and attaches obstacles to knots as
// AddEdgesObstacles does (non-legacy; mission_spec.md §1.5 "Obstacle association"):
//
//   - an obstacle with clearance d < min_distance · force_inclusion_factor is always attached;
//   - one with d > min_distance · cutoff_factor is ignored;
//   - of the rest only the closest on the left and the closest on the right are kept, the side
//     being sign(cross(heading, c − p)) (TEB HEAD's corrected test);
//   - all attached obstacles are ordered by d (ties by index) and the nearest max_per_knot kept.
//
//   std::vector<Point2D> points;
//   collect_lethal_cells(map, box, [](const Point2D&) { return true; }, points);    // cold
//   ObstacleAssociation association(rule);
//   association.build(points, association.reach(radius));                          // cold
//   association.associate(knot, radius, attached);                                  // cold, per knot
//
// The clearance d is the centre distance minus the disc's radius. Cold code: it may allocate.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/term.hpp"
#include "hanav/types.hpp"
#include "terms/common/penalty_derivatives.hpp"
#include "terms/common/point_buckets.hpp"

namespace hanav::plugins::terms {

// Appends the centre of every LETHAL cell of `map` inside `box` for which keep(centre) is true.
template <typename Keep>
void collect_lethal_cells(const Costmap& map, const WorldBounds& box, Keep&& keep, std::vector<Point2D>& out) {
  if (!(map.resolution() > 0.0) || map.size_x() == 0 || map.size_y() == 0) return;
  const CellBounds cells = map.to_cells(box);
  for (int my = cells.min_y; my < cells.max_y; ++my) {
    const std::uint8_t* row = map.cells().data() + map.index(0, static_cast<unsigned>(my));
    for (int mx = cells.min_x; mx < cells.max_x; ++mx) {
      if (row[mx] != cost::kLethal) continue;
      const Point2D c = map.map_to_world(mx, my);
      if (keep(c)) out.push_back(c);
    }
  }
}

// The obstacles attached to one knot, nearest first.
struct AttachedObstacles {
  int count = 0;
  std::array<Point2D, kMaxTermResiduals> centres{};
};

class ObstacleAssociation {
 public:
  struct Rule {
    double min_distance = 0.3;
    double force_inclusion_factor = 1.5;
    double cutoff_factor = 5.0;
    int max_per_knot = 4;  // <= kMaxTermResiduals
  };

  ObstacleAssociation() = default;
  explicit ObstacleAssociation(const Rule& rule) : rule_(rule) {}
  void set_rule(const Rule& rule) { rule_ = rule; }
  [[nodiscard]] const Rule& rule() const { return rule_; }

  // How far from a disc of `radius` (centre to centre) an obstacle can be attached.
  [[nodiscard]] double reach(double radius) const {
    return radius + rule_.min_distance * std::max(rule_.force_inclusion_factor, rule_.cutoff_factor);
  }

  // Sorts `points` for the nearest-first search; `points` must outlive the association's use.
  void build(std::span<const Point2D> points, double reach) {
    points_ = points;
    buckets_.build(points, reach);
  }

  void associate(const Knot& knot, double radius, AttachedObstacles& out) {
    const double force_distance = rule_.min_distance * rule_.force_inclusion_factor;
    const double cutoff_distance = rule_.min_distance * rule_.cutoff_factor;
    const double hx = std::cos(knot.theta);
    const double hy = std::sin(knot.theta);
    candidates_.clear();
    Candidate left{std::numeric_limits<double>::max(), -1};
    Candidate right{std::numeric_limits<double>::max(), -1};
    // Nearest first, ties by index: the order does not depend on the order the buckets are visited in.
    const auto nearer = [](const Candidate& a, const Candidate& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.point < b.point);
    };
    // Obstacles beyond both the inclusion and the cutoff distance are never attached, so the buckets
    // around the knot hold every candidate. They come nearest first: once a bucket is farther than the
    // inclusion distance and than the best obstacle on either side, no later one can be attached.
    // A point farther (centre to centre) than `beyond` is neither forced in nor nearer than the best
    // on either side: it is skipped on its squared distance, with a margin for rounding.
    double beyond2 = 0.0;
    const auto update_beyond = [&] {
      const double t =
          std::max(std::min(std::max(left.distance, right.distance), cutoff_distance), force_distance) + radius;
      beyond2 = (t * (1.0 + 1e-9) + 1e-9) * (t * (1.0 + 1e-9) + 1e-9);
    };
    update_beyond();
    buckets_.for_each_bucket_nearest_first(knot.x, knot.y, [&](double gap, std::span<const int> indices) {
      const double least = gap * (1.0 - 1e-12) - 1e-12 - radius;  // <= d of every point in it
      if (least >= force_distance && least > std::max(left.distance, right.distance)) return false;
      for (const int j : indices) {
        const Point2D& c = points_[static_cast<std::size_t>(j)];
        const double dx = c.x - knot.x;
        const double dy = c.y - knot.y;
        if (dx * dx + dy * dy > beyond2) continue;
        const double d = planar_norm(dx, dy) - radius;
        if (d < force_distance) {
          candidates_.push_back({d, j});
          continue;
        }
        if (d > cutoff_distance) continue;
        Candidate& side = hx * dy - hy * dx > 0.0 ? left : right;
        if (nearer({d, j}, side)) {
          side = {d, j};
          update_beyond();
        }
      }
      return true;
    });
    if (left.point >= 0) candidates_.push_back(left);
    if (right.point >= 0) candidates_.push_back(right);
    const std::size_t keep = std::min(candidates_.size(), static_cast<std::size_t>(rule_.max_per_knot));
    std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(keep), candidates_.end(),
                      nearer);
    out.count = static_cast<int>(keep);
    for (std::size_t k = 0; k < keep; ++k) out.centres[k] = points_[static_cast<std::size_t>(candidates_[k].point)];
  }

 private:
  struct Candidate {
    double distance = 0.0;
    int point = 0;
  };
  Rule rule_;
  std::span<const Point2D> points_;
  PointBuckets buckets_;
  std::vector<Candidate> candidates_;  // scratch of associate()
};

}  // namespace hanav::plugins::terms
