#include "human_via_point_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanav::plugins {

ParamSchema HumanViaPointTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("via_point_separation", 0.2)
                 .unit("m")
                 .doc("least distance between consecutive via points along the prediction; <= 0: none (CoHAN "
                      "global_plan_viapoint_sep 0.2)"));
  schema.add(ParamSpec::real("weight_viapoint", 0.5)
                 .at_least(0.0)
                 .doc("relative weight of the via-point residuals (CoHAN weight_human_viapoint)"));
  return schema;
}

Status HumanViaPointTerm::configure(const Params& params, PluginHost& /*host*/) {
  separation_ = params.real("via_point_separation");
  sqrt_weight_ = std::sqrt(params.real("weight_viapoint"));
  return Status::ok();
}

TermSignature HumanViaPointTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = 1,
          .residuals = any_ ? 1 : 0,
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::optional<Point2D> HumanViaPointTerm::via_point_at(int human_index, int knot) const {
  if (human_index < 0 || human_index >= static_cast<int>(bands_.size())) return std::nullopt;
  const std::vector<Attached>& knots = bands_[static_cast<std::size_t>(human_index)];
  if (knot < 0 || knot >= static_cast<int>(knots.size()) || !knots[static_cast<std::size_t>(knot)].present) {
    return std::nullopt;
  }
  return knots[static_cast<std::size_t>(knot)].point;
}

Status HumanViaPointTerm::prepare(const TermCycle& cycle) {
  bands_.assign(cycle.banded_humans.size(), {});
  any_ = false;
  for (std::size_t h = 0; h < cycle.banded_humans.size(); ++h) {
    const BandedHuman& human = cycle.banded_humans[h];
    bands_[h].assign(human.band.size(), Attached{});
    if (human.prediction == nullptr || !(separation_ > 0.0) || human.band.size() < 3) continue;
    attach(human.band, *human.prediction, bands_[h]);
    any_ = any_ || std::any_of(bands_[h].begin(), bands_[h].end(), [](const Attached& a) { return a.present; });
  }
  return Status::ok();
}

void HumanViaPointTerm::attach(std::span<const Knot> band, const TimedPath& path, std::vector<Attached>& knots) const {
  const int n = static_cast<int>(band.size());
  std::size_t previous = 0;  // the last via point (the path's first pose to begin with)
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2D& via = path[i].pose;
    if (!std::isfinite(via.x) || !std::isfinite(via.y)) continue;
    // TEB updateViaPointsContainer: a pose closer than the separation to the previous via point is skipped.
    const Pose2D& last = path[previous].pose;
    if (std::isfinite(last.x) && std::isfinite(last.y) && planar_norm(via.x - last.x, via.y - last.y) < separation_) {
      continue;
    }
    previous = i;
    // The nearest knot (first of equals), clamped to the free knots of the human band.
    int index = 0;
    double best = std::numeric_limits<double>::max();
    for (int k = 0; k < n; ++k) {
      const Knot& knot = band[static_cast<std::size_t>(k)];
      const double d = planar_norm(knot.x - via.x, knot.y - via.y);
      if (d < best) {
        best = d;
        index = k;
      }
    }
    index = std::clamp(index, 1, n - 2);
    Attached& slot = knots[static_cast<std::size_t>(index)];
    const Knot& k = band[static_cast<std::size_t>(index)];
    const double distance = planar_norm(k.x - via.x, k.y - via.y);
    if (!slot.present || distance < slot.distance) slot = {true, {via.x, via.y}, distance};
  }
}

bool HumanViaPointTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  if (residuals.empty()) return true;  // no via point this cycle (no window is bound)
  residuals[0] = 0.0;
  if (jacobian != nullptr) std::fill_n(jacobian, kKnotSize, 0.0);
  const Knot& p = input.human[0];
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  if (input.human_index < 0 || input.human_index >= static_cast<int>(bands_.size())) return true;
  const std::vector<Attached>& knots = bands_[static_cast<std::size_t>(input.human_index)];
  if (input.first_index < 0 || input.first_index >= static_cast<int>(knots.size())) return true;
  const Attached& via = knots[static_cast<std::size_t>(input.first_index)];
  if (!via.present) return true;
  const double dx = p.x - via.point.x;
  const double dy = p.y - via.point.y;
  const double distance = planar_norm(dx, dy);
  residuals[0] = sqrt_weight_ * distance;
  if (jacobian != nullptr && distance > 0.0) {
    jacobian[0] = sqrt_weight_ * dx / distance;
    jacobian[1] = sqrt_weight_ * dy / distance;
  }
  return std::isfinite(residuals[0]);
}

}  // namespace hanav::plugins
