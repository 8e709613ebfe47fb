#include "via_point_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanav::plugins {

ParamSchema ViaPointTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::boolean("via_points_ordered", false)
                 .doc("attach via points in their order along the band, each at least two knots after the previous "
                      "(TEB via_points_ordered)"));
  return schema;
}

Status ViaPointTerm::configure(const Params& params, PluginHost& /*host*/) {
  ordered_ = params.boolean("via_points_ordered");
  return Status::ok();
}

TermSignature ViaPointTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 1,
          .residuals = 1,
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::optional<Point2D> ViaPointTerm::via_point_at(int knot) const {
  if (knot < 0 || knot >= static_cast<int>(knots_.size()) || !knots_[static_cast<std::size_t>(knot)].present) {
    return std::nullopt;
  }
  return knots_[static_cast<std::size_t>(knot)].point;
}

Status ViaPointTerm::prepare(const TermCycle& cycle) {
  const std::span<const Knot> band = cycle.robot_band;
  const int n = static_cast<int>(band.size());
  knots_.assign(band.size(), Attached{});
  if (n < 3) return Status::ok();  // no free knot to pull
  int search_from = 0;
  for (const Pose2D& via : cycle.via_points) {
    if (!std::isfinite(via.x) || !std::isfinite(via.y)) continue;
    // TEB TimedElasticBand::findClosestTrajectoryPose, from `search_from` (clamped to the band).
    int index = -1;
    double best = std::numeric_limits<double>::max();
    for (int i = std::min(search_from, n - 2); i < n; ++i) {
      const double d =
          planar_norm(band[static_cast<std::size_t>(i)].x - via.x, band[static_cast<std::size_t>(i)].y - via.y);
      if (d < best) {
        best = d;
        index = i;
      }
    }
    if (ordered_) search_from = index + 2;  // leave a free knot between consecutive via points
    index = std::min(index, n - 2);
    if (index < 1) {
      if (!ordered_) continue;  // at or behind the start: TEB skips it
      index = 1;
    }
    Attached& slot = knots_[static_cast<std::size_t>(index)];
    const Knot& k = band[static_cast<std::size_t>(index)];
    const double distance = planar_norm(k.x - via.x, k.y - via.y);
    if (!slot.present || distance < slot.distance) slot = {true, {via.x, via.y}, distance};
  }
  return Status::ok();
}

bool ViaPointTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  residuals[0] = 0.0;
  if (jacobian != nullptr) std::fill_n(jacobian, kKnotSize, 0.0);
  const Knot& p = input.robot[0];
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  if (input.first_index < 0 || input.first_index >= static_cast<int>(knots_.size())) return true;
  const Attached& via = knots_[static_cast<std::size_t>(input.first_index)];
  if (!via.present) return true;
  const double dx = p.x - via.point.x;
  const double dy = p.y - via.point.y;
  const double distance = planar_norm(dx, dy);
  residuals[0] = distance;
  if (jacobian != nullptr && distance > 0.0) {
    jacobian[0] = dx / distance;
    jacobian[1] = dy / distance;
  }
  return std::isfinite(residuals[0]);
}

}  // namespace hanav::plugins
