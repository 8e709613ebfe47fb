// `via_point` term: pull the band through the via points taken along the global plan (TEB
// EdgeViaPoint; mission_spec.md §1.5, §1.6 global_plan_viapoint_sep).
//
// What it is for: one window per interior knot k; r = ‖p_k − via‖ when a via point is attached to
// knot k this cycle, else 0. The cost is weight · ‖p_k − via‖² (TEB weight_viapoint: 1; CoHAN 0.05).
//
// `prepare` attaches every via point of the cycle to a knot of the current band, as TEB
// AddEdgesViaPoints: the knot nearest to it (first of equals), searched from knot 0, or with
// via_points_ordered from two knots after the previous via point's knot; an index past n−2 becomes
// n−2 (the goal is fixed); an index 0 (the fixed start) skips the via point, or with
// via_points_ordered becomes 1. Unlike TEB, which adds one edge per via point, a knot keeps only
// the via point nearest to it (one residual per window). When the ordered search starts past the
// band's end TEB's search returns −1 and the via point lands on knot 1; here it lands on n−2.
// Nothing is attached for bands of fewer than 3 knots. The Jacobian is analytic: (p − via) / ‖p − via‖
// (0 on the via point).
#pragma once

#include <optional>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class ViaPointTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // The via point attached to `knot` by the last prepare (cold; for tests and diagnostics).
  [[nodiscard]] std::optional<Point2D> via_point_at(int knot) const;

 private:
  struct Attached {
    bool present = false;
    Point2D point;
    double distance = 0.0;  // to the knot of the band prepare saw
  };
  bool ordered_ = false;
  std::vector<Attached> knots_;  // indexed by knot
};

}  // namespace hanav::plugins
